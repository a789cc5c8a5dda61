// Fairness and the planners' reachability agree on generated worlds: a maze made as `ooe maze
// --scenario-out` makes it (default placement) validates without a warning, and `ours` does not
// end `exhausted` with a person unfound in it. The two seeds are mazes where it did, before the
// fairness checks counted half a map voxel on both clearances (a person left a passage with under
// 0.1 m of slack: validate passed it, the planner's map could not). The full check, 50 mazes and
// 10 building floors with ours, volumetric and frontier, is in docs/worlds.md.
#include <gtest/gtest.h>

#include <cstdio>

#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/placement.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/worlds/maze.h"

namespace ooe::runner::generated_worlds_test {
namespace {

// What `ooe maze --seed S --people K --scenario-out F` writes: the paper's 8 x 8 maze, the start
// in cell (0, 0), people placed by ooe place's rules with the maze's seed.
scenarios::Scenario generatedMaze(uint64_t seed, int people) {
  worlds::MazeConfig m;
  m.seed = seed;
  scenarios::Scenario s = scenarios::mazeScenario(m, "maze_" + std::to_string(seed));
  s.source_path = "/virtual/" + s.name + ".yaml";
  scenarios::PlacementConfig pc;
  pc.people = people;
  pc.seed = seed;
  s.objects = scenarios::placePeople(s, pc);
  return s;
}

// Under the sanitizers the trials fly the first 3 of their 15 simulated minutes: the same code,
// at 7x the cost; the tests stage flies them whole, where the defects these guard against showed.
void shortenUnderSanitizers([[maybe_unused]] scenarios::Scenario* s) {
#if OOE_SANITIZED
  s->mission_s = 180.0;
#endif
}

// (maze seed, people): one test each, so that the two trials run in parallel.
class GeneratedWorlds : public ::testing::TestWithParam<std::pair<uint64_t, int>> {};

TEST_P(GeneratedWorlds, OursReachesEveryPersonValidationCallsReachable) {
  const auto [seed, people] = GetParam();
  scenarios::Scenario s = generatedMaze(seed, people);
  shortenUnderSanitizers(&s);
  const scenarios::WorldSummary summary = scenarios::describeWorld(s, scenarios::loadWorld(s));
  for (const std::string& w : summary.warnings) ADD_FAILURE() << s.name << ": " << w;
  testutil::TempDir dir("ooe_generated_worlds_test");
  Trial trial(s, "ours", 1);
  const TrialResult r = trial.run(dir.str());
  int found = 0;
  for (const auto& t : r.found_s) found += t.has_value();
  std::printf("%s: %s at %.0f s, %d of %d found\n", s.name.c_str(),
              r.status == TrialStatus::kExhausted ? "exhausted" : "ended", r.sim_time_s, found,
              people);
  EXPECT_FALSE(r.collided) << s.name;
  if (r.status == TrialStatus::kExhausted) {
    EXPECT_EQ(found, people) << s.name << ": exhausted with a person unfound: " << r.message;
  }
}

// frontier turning only to quarters with something unknown (look_around: unknown) in maze_100:
// it braked twice on its way past person_5, and from where it stopped the way back read 0.54 m
// from the walls in the grown map where its last search needed 0.6 m; with half the lattice cut
// off it ended `exhausted` with person_1 unfound at 509 s (94.5 % observed). Its last search
// trusts the way it flew (planner.frontier.trail_esdf_margin_m).
TEST(GeneratedWorldsFrontier, TheWayFlownLeadsBackToTheFrontierLeftBehind) {
  scenarios::Scenario s = generatedMaze(100, 5);
  s.planner.params.at("frontier").set("look_around", std::string("unknown"));
  shortenUnderSanitizers(&s);
  testutil::TempDir dir("ooe_generated_worlds_test");
  Trial trial(s, "frontier", 1);
  const TrialResult r = trial.run(dir.str());
  int found = 0;
  for (const auto& t : r.found_s) found += t.has_value();
  EXPECT_FALSE(r.collided);
  if (r.status == TrialStatus::kExhausted) {
    EXPECT_EQ(found, 5) << "exhausted with a person unfound: " << r.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Mazes, GeneratedWorlds,
                         ::testing::Values(std::pair<uint64_t, int>{100, 5},
                                           std::pair<uint64_t, int>{129, 4}),
                         [](const auto& info) {
                           return "maze_" + std::to_string(info.param.first);
                         });

}  // namespace
}  // namespace ooe::runner::generated_worlds_test
