#pragma once
// The placement check the generators' tests share: people placed by ooe place's rules never stand
// inside a solid, and the placed scenario validates without a warning.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/scenarios/placement.h"
#include "ooe/scenarios/scenario.h"

namespace ooe::scenarios::testutil {

// Placement seeds the generators' tests place people with (one test each: they run in parallel).
// Two under the sanitizers: the code is the same for every seed, and the tests stage runs all six.
#if OOE_SANITIZED
inline constexpr uint64_t kPlacementSeeds = 2;
#else
inline constexpr uint64_t kPlacementSeeds = 6;
#endif

// Places 4 people in `s` with placement seed `seed`: none has its mid-height point inside one of
// `solids`, and describeWorld warns of nothing.
inline void expectPeoplePlacedOutside(const Scenario& s, const std::vector<AlignedBox>& solids,
                                      uint64_t seed) {
  Scenario placed = s;
  PlacementConfig pc;
  pc.people = 4;
  pc.seed = seed;
  pc.candidate_pitch_m = 0.5;  // Coarser than the default: the test stays quick.
  placed.objects = placePeople(placed, pc);
  ASSERT_EQ(placed.objects.size(), 4u);
  for (const ObjectSpec& o : placed.objects) {
    const Eigen::Vector3d middle(o.position_m[0], o.position_m[1], 0.5 * o.height_m);
    for (const AlignedBox& b : solids) EXPECT_FALSE(b.contains(middle)) << o.id;
  }
  const WorldSummary summary = describeWorld(placed, loadWorld(placed));
  for (const std::string& warning : summary.warnings) ADD_FAILURE() << warning;
}

}  // namespace ooe::scenarios::testutil
