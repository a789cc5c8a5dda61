// People placed fairly in any world: on the floor, clear of the world, reachable, closing no
// passage (checked by describeWorld, the validator's own test), deterministic in the seed.
#include "ooe/scenarios/placement.h"

#include <gtest/gtest.h>

#include <string>

#include "ooe/common/status.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/sim/flight_space.h"
#include "ooe/worlds/maze.h"

namespace ooe::scenarios {

using worlds::MazeConfig;
namespace {

Scenario scene(const std::string& world, const std::string& bounds) {
  return parseScenario("name: t\nclasses: [person]\nworld: " + world + "\nbounds_max_m: " + bounds +
                           "\nstart_m: [1.25, 1.25, 1.2]\n",
                       "t.yaml", "/nowhere");
}

bool hasWarning(const WorldSummary& s, const std::string& text) {
  for (const auto& w : s.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

// The placed scenario passes the validator's fairness checks.
void expectFair(Scenario s, const std::vector<ObjectSpec>& people) {
  s.objects = people;
  const WorldSummary summary = describeWorld(s, loadWorld(s));
  EXPECT_FALSE(hasWarning(summary, "closes a passage")) << summary.warnings.front();
  EXPECT_FALSE(hasWarning(summary, "intersects the world")) << summary.warnings.front();
  EXPECT_FALSE(hasWarning(summary, "the floor")) << summary.warnings.front();
  EXPECT_FALSE(hasWarning(summary, "cannot be reached")) << summary.warnings.front();
}

// A person placed later may not shut in one placed before: in the maze of `ooe maze --seed 121`
// (5 people), person_5's keep-out closed the only way to within reach of person_2, and validate
// named it.
TEST(Placement, NoPersonShutsInOnePlacedBefore) {
  MazeConfig m;
  m.seed = 121;
  const Scenario s = mazeScenario(m, "maze_121");
  PlacementConfig c;
  c.people = 5;
  c.seed = 121;
  const std::vector<ObjectSpec> p = placePeople(s, c);
  ASSERT_EQ(p.size(), 5u);
  expectFair(s, p);
}

TEST(Placement, APersonInACorridorLeavesTheWayOpen) {
  // 1 x 4 cells: a 2.1 m corridor where anyone mid-corridor closes it (ranges_test).
  const Scenario s = scene("{maze: {rows: 1, cols: 4}}", "[10, 2.5, 2.5]");
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    PlacementConfig c;
    c.people = 1;
    c.seed = seed;
    const std::vector<ObjectSpec> p = placePeople(s, c);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].id, "person_1");
    EXPECT_GE(std::abs(p[0].position_m[0] - 1.25), 3.0);  // min_start_distance_m.
    expectFair(s, p);
    // Off the corridor's axis: the way past is on one side of them. (Near the dead end at
    // x = 9.8 the pocket beyond a person is under kClosesPassageM3, so the axis is allowed there.)
    if (p[0].position_m[0] < 7.0) {
      EXPECT_GT(std::abs(p[0].position_m[1] - 1.25), 0.2)
          << "seed " << seed << " x " << p[0].position_m[0] << " yaw " << p[0].yaw_deg;
    }
  }
}

TEST(Placement, DeterministicInTheSeedAndFairInALargerMaze) {
  const Scenario s = scene("{maze: {seed: 5, rows: 5, cols: 5}}", "[12.5, 12.5, 2.5]");
  PlacementConfig c;
  c.people = 4;
  c.seed = 7;
  const std::vector<ObjectSpec> a = placePeople(s, c), b = placePeople(s, c);
  ASSERT_EQ(a.size(), 4u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position_m, b[i].position_m);
    EXPECT_EQ(a[i].yaw_deg, b[i].yaw_deg);
    for (size_t j = 0; j < i; ++j) {
      EXPECT_GE(std::hypot(a[i].position_m[0] - a[j].position_m[0],
                           a[i].position_m[1] - a[j].position_m[1]),
                2.0);
    }
  }
  expectFair(s, a);
  c.seed = 8;
  EXPECT_NE(placePeople(s, c)[0].position_m, a[0].position_m);
}

TEST(Placement, AgainstWallsPutsBacksToWalls) {
  const Scenario s = scene("{maze: {seed: 5, rows: 4, cols: 4}}", "[10, 10, 2.5]");
  PlacementConfig c;
  c.people = 3;
  c.mode = "against_walls";
  const std::vector<ObjectSpec> p = placePeople(s, c);
  const sim::FlightSpace space(loadWorld(s).world_mesh_W, s.bounds(), flightSpaceConfig(s));
  for (const ObjectSpec& o : p) {
    EXPECT_LE(space.worldDistance({o.position_m[0], o.position_m[1], 1.0}), c.wall_distance_max_m)
        << o.id;
  }
  expectFair(s, p);
}

TEST(Placement, TooManyPeopleIsAnError) {
  const Scenario s = scene("{maze: {rows: 1, cols: 3}}", "[7.5, 2.5, 2.5]");
  PlacementConfig c;
  c.people = 6;
  try {
    placePeople(s, c);
    FAIL() << "six people fit in a 7.5 m corridor";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("of 6 people fit"), std::string::npos) << e.what();
  }
  c.mode = "upside_down";
  EXPECT_THROW(placePeople(s, c), InputError);
}

TEST(Placement, PeopleOfAMeshFileAreCheckedWithItsExtentAndWrittenWithIt) {
  const Scenario s = scene("{maze: {seed: 5, rows: 5, cols: 5}}", "[12.5, 12.5, 2.5]");
  PlacementConfig c;
  c.people = 3;
  c.mesh = std::string(OOE_SOURCE_DIR) + "/scenarios/public/people/smpl_male.obj";
  c.import.up_axis = "y";
  const std::vector<ObjectSpec> p = placePeople(s, c);
  ASSERT_EQ(p.size(), 3u);
  for (const ObjectSpec& o : p) {
    EXPECT_EQ(o.mesh, c.mesh);
    EXPECT_EQ(o.import.up_axis, "y");
  }
  expectFair(s, p);
  // Read Z up, the file's figure lies on its back, 1.75 m long: a different placement.
  c.import.up_axis = "z";
  const std::vector<ObjectSpec> lying = placePeople(s, c);
  ASSERT_EQ(lying.size(), 3u);
  EXPECT_NE(lying[0].position_m, p[0].position_m);
  c.import.up_axis = "x";
  std::string why;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("import"), std::string::npos) << why;
}

}  // namespace
}  // namespace ooe::scenarios
