// Yard generator: determinism, extent, blocks and low obstacles as configured and kept apart, the
// share of the floor they cover, connected free space on the fairness checks' flight space, the
// free start area, outward faces, config validation, the scenario world type and the shipped
// scenarios.
#include "ooe/worlds/yard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ooe/common/status.h"
#include "ooe/scenarios/placement.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/scenarios/tests/placement_check.h"
#include "ooe/sim/flight_space.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/objects.h"
#include "ooe/worlds/tests/box_util.h"
#include "ooe/worlds/walled_floor.h"

namespace ooe::worlds::yard_test {

using scenarios::describeWorld;
using scenarios::flightSpaceConfig;
using scenarios::LoadedWorld;
using scenarios::loadScenario;
using scenarios::loadWorld;
using scenarios::parseScenario;
using scenarios::Scenario;
using scenarios::WorldSummary;
namespace {

using scenarios::testutil::expectPeoplePlacedOutside;
using testutil::expectFacesExposedAndOutward;
using testutil::overlapVolume;
using testutil::sightline;

YardConfig config(uint64_t seed) {
  YardConfig c;
  c.seed = seed;
  return c;
}

// A yard scenario with the paper's planner: bounds on the footprint, start in the start area.
Scenario scene(const std::string& yard, double width_m = 30, double depth_m = 30) {
  const std::string yaml = "name: y\nclasses: [person]\nworld: {type: yard, yard: " + yard +
                           "}\nbounds_max_m: [" + std::to_string(width_m) + ", " +
                           std::to_string(depth_m) + ", 2.5]\nstart_m: [2.0, 2.0, 1.2]\n";
  return parseScenario(yaml, "y.yaml", "/nowhere");
}

TEST(Yard, SameSeedGivesIdenticalMeshOtherSeedAnother) {
  const Yard a = generateYard(config(7)), b = generateYard(config(7));
  EXPECT_EQ(a.mesh_W.vertices, b.mesh_W.vertices);
  EXPECT_EQ(a.mesh_W.triangles, b.mesh_W.triangles);
  EXPECT_EQ(a.mesh_W.normals, b.mesh_W.normals);
  EXPECT_EQ(a.cover_target, b.cover_target);
  EXPECT_GT(a.mesh_W.triangles.size(), 300u);
  const Yard c = generateYard(config(8));
  EXPECT_NE(a.mesh_W.vertices, c.mesh_W.vertices);
  EXPECT_NE(a.cover_target, c.cover_target);
  // More low obstacles leave the blocks as they were (a stream per stage).
  YardConfig more = config(7);
  more.low_obstacles = 30;
  const Yard d = generateYard(more);
  ASSERT_EQ(d.blocks_W.size(), a.blocks_W.size());
  for (size_t i = 0; i < a.blocks_W.size(); ++i) {
    EXPECT_EQ(d.blocks_W[i].min, a.blocks_W[i].min);
    EXPECT_EQ(d.blocks_W[i].max, a.blocks_W[i].max);
  }
}

TEST(Yard, BoundingBoxEqualsTheFootprint) {
  AlignedBox box = generateYard(YardConfig{}).mesh_W.bounds();
  EXPECT_NEAR(box.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(box.min.y(), 0.0, 1e-6);
  EXPECT_NEAR(box.min.z(), -kFloorThicknessM, 1e-6);
  EXPECT_NEAR(box.max.x(), 30.0, 1e-5);
  EXPECT_NEAR(box.max.y(), 30.0, 1e-5);
  EXPECT_NEAR(box.max.z(), 2.5, 1e-6);
  YardConfig c = config(3);
  c.width_m = 24.5;
  c.depth_m = 36.0;
  c.height_m = 3.0;
  c.block_max_height_m = 3.0;
  c.floor = false;
  box = generateYard(c).mesh_W.bounds();
  EXPECT_NEAR(box.min.z(), 0.0, 1e-6);
  EXPECT_NEAR(box.max.x(), 24.5, 1e-5);
  EXPECT_NEAR(box.max.y(), 36.0, 1e-5);
  EXPECT_NEAR(box.max.z(), 3.0, 1e-6);
}

TEST(Yard, BlocksAndLowObstaclesAsConfiguredKeptApart) {
  double least_cover = 1, most_cover = 0;
  size_t low = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Yard y = generateYard(config(seed));
    const YardConfig& c = y.config;
    const double area = (30.0 - 0.4) * (30.0 - 0.4);
    EXPECT_GE(y.cover_target, c.cover_min);
    EXPECT_LE(y.cover_target, c.cover_max);
    // Blocks are drawn until they cover the drawn share; the last may overshoot by one block.
    double covered = 0;
    for (const AlignedBox& b : y.blocks_W) {
      covered += b.size().x() * b.size().y();
      EXPECT_GE(std::min(b.size().x(), b.size().y()), c.block_min_m - 1e-9);
      EXPECT_LE(std::max(b.size().x(), b.size().y()), c.block_max_m + 1e-9);
      EXPECT_EQ(b.min.z(), 0.0);
      EXPECT_GE(b.max.z(), c.block_min_height_m);
      EXPECT_LE(b.max.z(), c.block_max_height_m);
    }
    EXPECT_NEAR(y.cover, covered / area, 1e-12);
    EXPECT_GE(y.cover, y.cover_target) << "seed " << seed;
    EXPECT_LT(y.cover, y.cover_target + 16.0 / area) << "seed " << seed;
    least_cover = std::min(least_cover, y.cover);
    most_cover = std::max(most_cover, y.cover);
    for (const AlignedBox& b : y.low_W) {
      EXPECT_GE(std::min(b.size().x(), b.size().y()), c.low_min_m - 1e-9);
      EXPECT_LE(std::max(b.size().x(), b.size().y()), c.low_max_m + 1e-9);
      EXPECT_GE(b.max.z(), kLowObstacleMinHeightM);
      EXPECT_LE(b.max.z(), kLowObstacleMaxHeightM);
    }
    low += y.low_W.size();
    // Every solid: gap_m from every other and from the walls, out of the start area.
    const auto& boxes = y.wall_boxes_W;
    ASSERT_EQ(boxes.size(), 4 + y.blocks_W.size() + y.low_W.size());
    for (size_t i = 4; i < boxes.size(); ++i) {
      for (size_t j = 0; j < boxes.size(); ++j) {
        if (j == i) continue;
        EXPECT_GE(distanceXy(boxes[i], boxes[j]), c.gap_m - 1e-9) << i << " " << j;
      }
      EXPECT_LT(overlapVolume(boxes[i], y.start_area_W), 1e-12);
    }
    for (size_t i = 0; i < 4; ++i)
      for (size_t j = i + 1; j < 4; ++j) EXPECT_LT(overlapVolume(boxes[i], boxes[j]), 1e-12);
  }
  EXPECT_GT(most_cover - least_cover, 0.03);  // The share is seeded.
  EXPECT_GT(low, 20u * 10);                   // 12 tried per yard: most fit.
}

TEST(Yard, FreeSpaceIsOneConnectedPieceOnTheFlightSpace) {
  // The defaults, and a crowded yard.
  const std::string cases[] = {"{seed: 1}", "{seed: 2}",
                               "{seed: 3, cover_min: 0.3, cover_max: 0.3, low_obstacles: 40}"};
  for (const std::string& yard : cases) {
    const Scenario s = scene(yard);
    const Yard y = generateYard(s.world.yard);
    const sim::FlightSpace space(y.mesh_W, s.bounds(), flightSpaceConfig(s));
    const Eigen::Vector3d start(s.start_m[0], s.start_m[1], s.start_m[2]);
    const std::vector<uint8_t> reach = space.reachable(start, {});
    const sim::SolidGrid& g = space.grid();
    auto reached = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3i l = (p / g.voxel_size_m).array().floor().cast<int>().matrix() - g.lo;
      return g.inside(l) && reach[g.linear(l)] != 0;
    };
    int flyable = 0, in_reach = 0;
    for (double z = s.planner.floor_m + 0.05; z < s.planner.ceiling_m; z += 0.2) {
      for (double yy = 0.05; yy < 30.0; yy += 0.1) {
        for (double x = 0.05; x < 30.0; x += 0.1) {
          const Eigen::Vector3d p(x, yy, z);
          // The inside of a block is enclosed: more than the clearance from its faces, never
          // reached.
          bool inside = false;
          for (const AlignedBox& b : y.blocks_W) inside = inside || b.contains(p);
          if (inside || !space.flyable(p)) continue;
          ++flyable;
          in_reach += reached(p);
        }
      }
    }
    // Much of the floor is flown over, the walls' and solids' clearance aside.
    EXPECT_GT(flyable, 0.4 * 300 * 300 * 9) << yard;
    EXPECT_EQ(in_reach, flyable) << yard;
  }
}

TEST(Yard, TheStartAreaIsFreeForEverySeed) {
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    YardConfig c = config(seed);
    c.cover_min = c.cover_max = 0.3;
    c.low_obstacles = 30;
    const Yard y = generateYard(c);
    EXPECT_NEAR(y.start_area_W.max.x(), c.start_clear_m, 1e-12);
    EXPECT_NEAR(y.start_area_W.max.y(), c.start_clear_m, 1e-12);
    for (size_t i = 4; i < y.wall_boxes_W.size(); ++i)
      ASSERT_LT(overlapVolume(y.wall_boxes_W[i], y.start_area_W), 1e-12) << "seed " << seed;
    // The documented start, (start_clear_m / 2, start_clear_m / 2, 1.2): 1.8 m from the walls,
    // 2 m from every solid, 1.2 m above the floor.
    const Eigen::Vector3d start(c.start_clear_m / 2, c.start_clear_m / 2, 1.2);
    EXPECT_GE(distanceToMesh(y.mesh_W, start), 1.2 - 1e-6) << "seed " << seed;
  }
}

TEST(Yard, EveryFaceIsExposedAndWoundOutward) {
  // As Warehouse.EveryFaceIsExposedAndWoundOutward: outside each face free, inside it a solid.
  for (bool floor : {true, false}) {
    YardConfig c = config(5);
    c.floor = floor;
    const Yard y = generateYard(c);
    ASSERT_GT(y.low_W.size(), 3u);
    std::vector<AlignedBox> solids = y.wall_boxes_W;
    if (floor) solids.push_back(y.floor_box_W);
    expectFacesExposedAndOutward(y.mesh_W, solids, floor);
  }
}

TEST(Yard, InvalidConfigsNameTheField) {
  const std::pair<std::string, void (*)(YardConfig&)> cases[] = {
      {"width_m", [](YardConfig& c) { c.width_m = 0; }},
      {"width_m", [](YardConfig& c) { c.width_m = 3.5; }},
      {"depth_m", [](YardConfig& c) { c.depth_m = 2000; }},
      {"height_m", [](YardConfig& c) { c.height_m = 0; }},
      {"wall_m", [](YardConfig& c) { c.wall_m = 2; }},
      {"clearance_m", [](YardConfig& c) { c.clearance_m = -1; }},
      {"cover_min", [](YardConfig& c) { c.cover_min = -0.1; }},
      {"cover_max", [](YardConfig& c) { c.cover_max = 0.05; }},
      {"cover_max", [](YardConfig& c) { c.cover_max = 0.6; }},
      {"block_min_m", [](YardConfig& c) { c.block_min_m = 0; }},
      {"block_max_m", [](YardConfig& c) { c.block_max_m = 0.5; }},
      {"block_min_height_m", [](YardConfig& c) { c.block_min_height_m = 3.0; }},
      {"block_max_height_m", [](YardConfig& c) { c.block_max_height_m = 2.6; }},
      {"low_obstacles", [](YardConfig& c) { c.low_obstacles = -1; }},
      {"low_min_m", [](YardConfig& c) { c.low_min_m = 0; }},
      {"low_max_m", [](YardConfig& c) { c.low_max_m = 0.3; }},
      {"gap_m", [](YardConfig& c) { c.gap_m = 1.0; }},
      {"gap_m", [](YardConfig& c) { c.clearance_m = 1.0; }},
      {"start_clear_m", [](YardConfig& c) { c.start_clear_m = 2.0; }},
  };
  EXPECT_TRUE(YardConfig{}.isValid(nullptr));
  for (const auto& [field, breakIt] : cases) {
    YardConfig c;
    breakIt(c);
    std::string why;
    EXPECT_FALSE(c.isValid(&why)) << field;
    EXPECT_EQ(why.substr(0, field.size() + 1), field + ":") << why;
    EXPECT_THROW(generateYard(c), InputError) << field;
  }
}

TEST(Yard, IsAWorldTypeOfScenarios) {
  const Scenario s = scene("{seed: 4}");
  EXPECT_EQ(s.world.yard.seed, 4u);
  const LoadedWorld w = loadWorld(s);
  const Yard g = generateYard(s.world.yard);
  EXPECT_EQ(w.world_mesh_W.vertices, g.mesh_W.vertices);
  EXPECT_EQ(w.wall_boxes_W.size(), g.wall_boxes_W.size());
  ASSERT_EQ(w.notes.size(), 1u);
  EXPECT_EQ(w.notes[0].rfind("yard: " + std::to_string(g.blocks_W.size()) + " blocks", 0), 0u)
      << w.notes[0];
  try {
    scene("{gap_m: 0.5}");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.yard.gap_m"), std::string::npos) << e.what();
  }
  try {
    parseScenario("name: y\nworld: {type: building, yard: {seed: 3}}\n", "y.yaml", "/nowhere");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.yard: has no effect for world type building"),
              std::string::npos)
        << e.what();
  }
  const Eigen::Vector3d in = g.blocks_W.front().center();
  EXPECT_THROW(parseScenario("name: y\nworld: {type: yard, yard: {seed: 4}}\nbounds_max_m: [30, "
                             "30, 2.5]\nstart_m: [" +
                                 std::to_string(in.x()) + ", " + std::to_string(in.y()) + ", " +
                                 std::to_string(in.z()) + "]\n",
                             "y.yaml", "/nowhere"),
               InputError);
}

// Placement seeds 1 .. kPlacementSeeds.
class YardPlacement : public ::testing::TestWithParam<uint64_t> {};

TEST_P(YardPlacement, PeopleArePlacedFairlyNeverInsideABlock) {
  // A container is thicker than a person: placement keeps people out of it by the world's boxes.
  const Scenario s = scene("{seed: 1}");
  const Yard y = generateYard(s.world.yard);
  expectPeoplePlacedOutside(s, y.wall_boxes_W, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Seeds, YardPlacement,
                         ::testing::Range<uint64_t>(1, scenarios::testutil::kPlacementSeeds + 1));

TEST(Yard, TheShippedScenariosValidateWithoutWarnings) {
  for (const char* name : {"yard_a", "yard_b", "open_yard_a", "open_yard_b", "open_yard_c"}) {
    const Scenario s =
        loadScenario(std::string(OOE_SOURCE_DIR) + "/scenarios/long_sight/" + name + ".yaml");
    EXPECT_EQ(s.world.type, "yard");
    ASSERT_EQ(s.objects.size(), 4u) << name;
    const WorldSummary summary = describeWorld(s, loadWorld(s));
    for (const std::string& warning : summary.warnings) ADD_FAILURE() << name << ": " << warning;
  }
}

// The share of the points of a 1 m grid at 1.2 m height, outside every solid and 4 - 10 m from a
// person (beyond the depth range, within the detector's reach), from which the person's chest
// (1.2 m up) is in plain view: no box on the line.
double farViewShare(const Scenario& s, const Yard& y) {
  int seen = 0, all = 0;
  for (const auto& o : s.objects) {
    const Eigen::Vector3d chest(o.position_m[0], o.position_m[1], 1.2);
    for (double x = 0.5; x < y.config.width_m; x += 1.0)
      for (double yy = 0.5; yy < y.config.depth_m; yy += 1.0) {
        const Eigen::Vector3d p(x, yy, 1.2);
        const double d = (p - chest).norm();
        if (d < 4.0 || d > 10.0) continue;
        bool inside = false;
        for (const AlignedBox& b : y.wall_boxes_W) inside = inside || b.contains(p);
        if (inside) continue;
        ++all;
        seen += sightline(y.wall_boxes_W, p, (chest - p) / d) >= d;
      }
  }
  return all > 0 ? static_cast<double>(seen) / all : 0.0;
}

TEST(Yard, InTheOpenYardsPeopleAreInViewFromAfar) {
  // What makes them long-sightline worlds for the object term: a person is seen (colour reaches
  // 10 m) from most of the yard beyond the 4 m depth range; the yards of blocks hide them more.
  const auto share = [](const char* name) {
    const Scenario s =
        loadScenario(std::string(OOE_SOURCE_DIR) + "/scenarios/long_sight/" + name + ".yaml");
    return farViewShare(s, generateYard(s.world.yard));
  };
  const double blocks = std::max(share("yard_a"), share("yard_b"));
  for (const char* name : {"open_yard_a", "open_yard_b", "open_yard_c"}) {
    const double open = share(name);
    EXPECT_GE(open, 0.8) << name;
    EXPECT_GT(open, blocks + 0.1) << name << " against the yards of blocks (" << blocks << ")";
  }
}

}  // namespace
}  // namespace ooe::worlds::yard_test
