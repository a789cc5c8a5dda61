// The planner's last try before it ends a mission exhausted. A U-shaped maze (2 x 4 cells, seed 2:
// the way from the start runs north, east along the top row, south at the east end, then west
// into the bottom row's dead end) with a person standing in the east end's turn: the gap beside
// them is wide enough for the vehicle (ooe validate finds no passage closed) but narrower than
// the frontier search's 0.4 m lattice can thread. With only that lattice, ours ended exhausted at
// 75 s with the second person, in the dead end, unfound and 90 % of the maze observed; the search
// on the map's 0.2 m voxel pitch gets it through.

#include <gtest/gtest.h>

#include <string>

#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"

namespace ooe::runner {
namespace {

scenarios::Scenario uMaze() {
  scenarios::Scenario s;
  s.name = "u_maze";
  s.source_path = "/virtual/u_maze.yaml";
  s.world.maze.seed = 2;
  s.world.maze.rows = 2;
  s.world.maze.cols = 4;
  s.world.maze.extra_openings = 0;
  s.bounds_max_m = {10, 5, 2.5};
  s.start_m = {1.25, 1.25, 1.2};
  s.mission_s = 300;
  scenarios::ObjectSpec turn;
  turn.id = "in_the_turn";
  turn.position_m = {8.0, 2.5, 0.0};
  scenarios::ObjectSpec dead_end;
  dead_end.id = "in_the_dead_end";
  dead_end.position_m = {4.0, 1.0, 0.0};
  s.objects = {turn, dead_end};
  return s;
}

TEST(DeadEnd, FineFrontierSearchThreadsAGapPastAPerson) {
  const scenarios::Scenario s = uMaze();
  // The scene is fair by the validator's flight space.
  const scenarios::WorldSummary summary = scenarios::describeWorld(s, scenarios::loadWorld(s));
  EXPECT_TRUE(summary.warnings.empty()) << summary.warnings.front();
  const testutil::TempDir dir("ooe_dead_end_test");
  for (uint64_t seed : {1, 2, 3}) {
    const TrialResult r = Trial(s, "ours", seed).run(dir / std::to_string(seed));
    ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
    EXPECT_NE(r.status, TrialStatus::kCollided) << "seed " << seed;
    ASSERT_EQ(r.found_s.size(), 2u);
    EXPECT_TRUE(r.found_s[0].has_value()) << "seed " << seed;
    EXPECT_TRUE(r.found_s[1].has_value()) << "seed " << seed << ": " << r.message;
    EXPECT_GT(r.final_coverage, 0.99) << "seed " << seed << ": " << r.message;
  }
}

// The frontier baseline has the same last try. In maze_a (6 x 6 cells, no loops, people against
// walls) its lattice alone left the last frontier unreached: every run ended exhausted with 83 %
// observed and a person unfound (932 of 7220 lattice points reachable).
TEST(DeadEnd, FrontierBaselineReachesTheLastFrontier) {
  const scenarios::Scenario s =
      scenarios::loadScenario(std::string(OOE_SOURCE_DIR) + "/scenarios/mazes/maze_a.yaml");
  const testutil::TempDir dir("ooe_dead_end_frontier_test");
  const TrialResult r = Trial(s, "frontier", 1).run(dir / "1");
  ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
  EXPECT_NE(r.status, TrialStatus::kCollided) << r.message;
  for (size_t k = 0; k < r.found_s.size(); ++k)
    EXPECT_TRUE(r.found_s[k].has_value()) << s.objects[k].id << ": " << r.message;
  EXPECT_GT(r.final_coverage, 0.99) << r.message;
}

}  // namespace
}  // namespace ooe::runner
