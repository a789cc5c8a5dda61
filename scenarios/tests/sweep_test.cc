// Sweep files: grid expansion, seeds forms, overrides, and bad input (the format in sweep.h).
#include "ooe/scenarios/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ooe/common/status.h"
#include "ooe/worlds/tests/temp_files.h"

namespace ooe::scenarios::sweep_test {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(OOE_SOURCE_DIR) + "/scenarios";
const std::string kExperiments = std::string(OOE_SOURCE_DIR) + "/experiments";

fs::path testDir() { return worlds::testutil::processTempDir(); }

std::string writeFile(const std::string& name, const std::string& text) {
  return worlds::testutil::writeTempFile(name, text);
}

std::string errorOf(const std::string& text, const std::string& name = "bad_sweep.yaml") {
  try {
    loadSweep(writeFile(name, text));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST(Sweep, GoodFileExpandsTheGridInOrder) {
  const std::string path =
      writeFile("good.yaml", "scenarios: [" + kScenarios + "/small_maze.yaml, " + kScenarios +
                                 "/paper_maze.yaml]\nplanners: [ours, aeos]\nseeds: [3, 1, 2]\n");
  const SweepSpec s = loadSweep(path);
  ASSERT_EQ(s.scenario_paths.size(), 2u);
  EXPECT_EQ(s.seeds, (std::vector<uint64_t>{3, 1, 2}));
  EXPECT_FALSE(s.mission_minutes.has_value());
  EXPECT_TRUE(s.overrides_yaml.empty());
  const auto trials = expandTrials(s);
  ASSERT_EQ(trials.size(), 2u * 2u * 3u);
  EXPECT_EQ(trials[0].key(), "small_maze/ours/3");
  EXPECT_EQ(trials[1].key(), "small_maze/ours/1");
  EXPECT_EQ(trials[3].key(), "small_maze/aeos/3");
  EXPECT_EQ(trials[6].key(), "paper_maze/ours/3");
  EXPECT_EQ(trials.back().key(), "paper_maze/aeos/2");
  EXPECT_EQ(trials.back().scenario_path, kScenarios + "/paper_maze.yaml");
}

TEST(Sweep, SeedRangeRelativePathsMissionAndOverrides) {
  // Scenario paths are relative to the sweep file.
  const std::string rel = fs::relative(kScenarios + "/small_maze.yaml", testDir()).string();
  const std::string path =
      writeFile("range.yaml",
                "scenarios: [" + rel +
                    "]\nplanners: [ours]\nseeds: {from: 10, count: 4}\nmission_minutes: 1.5\n"
                    "overrides:\n  planner: {samples_per_step: 40}\n  camera:\n    range_m: 5\n");
  const SweepSpec s = loadSweep(path);
  EXPECT_EQ(s.seeds, (std::vector<uint64_t>{10, 11, 12, 13}));
  ASSERT_TRUE(s.mission_minutes.has_value());
  EXPECT_EQ(*s.mission_minutes, 1.5);
  EXPECT_EQ(s.scenario_paths[0], kScenarios + "/small_maze.yaml");
  const Scenario sc = loadScenarioForSweep(s.scenario_paths[0], s);
  EXPECT_EQ(sc.mission_s, 90.0);
  EXPECT_EQ(sc.planner.params.at("ours").getInt("samples_per_step"), 40);
  EXPECT_EQ(sc.camera.range_m, 5.0);
  EXPECT_EQ(sc.camera.h_fov_deg, 80.0);  // Untouched keys keep the scenario's values.
  EXPECT_EQ(sc.objects.size(), 2u);      // Lists in the scenario survive a mapping override.
  EXPECT_EQ(sc.world.maze.rows, 3);
  EXPECT_EQ(sc.source_path, kScenarios + "/small_maze.yaml");
  EXPECT_EQ(expandTrials(s).size(), 4u);
}

// --set key=value: over the file's overrides (a later --set wins), YAML values, nested keys;
// unknown keys and malformed sets are InputErrors naming --set and the key.
TEST(Sweep, SetOverridesGoOverTheFilesOverrides) {
  const std::string rel = fs::relative(kScenarios + "/small_maze.yaml", testDir()).string();
  const std::string path = writeFile(
      "set.yaml", "scenarios: [" + rel +
                      "]\nplanners: [ours]\nseeds: [1]\n"
                      "overrides:\n  planner: {samples_per_step: 40, object_gain_factor: 10}\n");
  SweepSpec s = loadSweep(path);
  addSetOverrides({"planner.ours.object_gain_factor=0", "detector.ground_truth.max_distance_m=6",
                   "camera.range_m=5", "camera.range_m=6"},
                  "--set", &s);
  const Scenario sc = loadScenarioForSweep(s.scenario_paths[0], s);
  EXPECT_EQ(sc.planner.params.at("ours").getDouble("object_gain_factor"),
            0.0);  // The --set over the file's 10.
  EXPECT_EQ(sc.planner.params.at("ours").getInt("samples_per_step"),
            40);  // The file's, untouched by --set.
  EXPECT_EQ(sc.detector.ground_truth.max_distance_m, 6.0);
  EXPECT_EQ(sc.camera.range_m, 6.0);  // The last --set of a key wins.
  for (const auto& [set, message] : std::vector<std::pair<std::string, std::string>>{
           {"planner.object_gain_factr=0", "planner.object_gain_factr: unknown key"},
           {"planner.ours.object_gain_factor", "expected key=value"},
           {"=3", "expected key=value"},
           {"planner..x=1", "empty key part"},
           {"planner.ours.object_gain_factor=abc",
            "planner.ours.object_gain_factor: expected a number"}}) {
    SweepSpec t = loadSweep(path);
    try {
      addSetOverrides({set}, "--set", &t);
      ADD_FAILURE() << set << " was accepted";
    } catch (const InputError& e) {
      EXPECT_HAS(e.what(), message);
      EXPECT_HAS(e.what(), "--set");
    }
  }
}

// grid: every combination of the listed values, first key slowest, named by its values; each
// variant's scenario carries its values over the file's overrides.
TEST(Sweep, GridExpandsEveryCombinationNamedByItsValues) {
  const std::string path =
      writeFile("grid.yaml", "scenarios: [" + kScenarios +
                                 "/small_maze.yaml]\nplanners: [ours, aeos]\nseeds: [1, 2]\n"
                                 "overrides: {planner: {samples_per_step: 40}}\n"
                                 "grid:\n"
                                 "  planner.ours.object_gain_factor: [0, 3000]\n"
                                 "  detector.ground_truth.max_distance_m: [4, 6.5, 10]\n");
  const SweepSpec s = loadSweep(path);
  ASSERT_EQ(s.variants.size(), 6u);
  EXPECT_EQ(s.variants[0].name, "object_gain_factor=0+max_distance_m=4");
  EXPECT_EQ(s.variants[1].name, "object_gain_factor=0+max_distance_m=6.5");
  EXPECT_EQ(s.variants[3].name, "object_gain_factor=3000+max_distance_m=4");
  EXPECT_EQ(s.variants[5].name, "object_gain_factor=3000+max_distance_m=10");
  const Scenario sc = loadScenarioForSweep(s.scenario_paths[0], s, &s.variants[4]);
  EXPECT_EQ(sc.planner.params.at("ours").getDouble("object_gain_factor"), 3000.0);
  EXPECT_EQ(sc.detector.ground_truth.max_distance_m, 6.5);
  EXPECT_EQ(sc.planner.params.at("ours").getInt("samples_per_step"),
            40);  // The file's overrides stay under the variant's.
  const Scenario plain = loadScenarioForSweep(s.scenario_paths[0], s);
  EXPECT_EQ(plain.planner.params.at("ours").getInt("samples_per_step"), 40);
  const auto trials = expandTrials(s);
  ASSERT_EQ(trials.size(), 6u * 2u * 2u);  // variant-major, then planner, then seed.
  EXPECT_EQ(trials[0].key(), "small_maze/object_gain_factor=0+max_distance_m=4/ours/1");
  EXPECT_EQ(trials[1].key(), "small_maze/object_gain_factor=0+max_distance_m=4/ours/2");
  EXPECT_EQ(trials[2].key(), "small_maze/object_gain_factor=0+max_distance_m=4/aeos/1");
  EXPECT_EQ(trials[4].variant, "object_gain_factor=0+max_distance_m=6.5");
  EXPECT_EQ(trials[4].scenarioKey(), "small_maze/object_gain_factor=0+max_distance_m=6.5");
  EXPECT_EQ(trials.back().key(), "small_maze/object_gain_factor=3000+max_distance_m=10/aeos/2");
  // Two keys with the same last part are named in full.
  const SweepSpec t = loadSweep(
      writeFile("grid2.yaml",
                "scenarios: [" + kScenarios +
                    "/small_maze.yaml]\nplanners: [ours]\nseeds: [1]\n"
                    "grid:\n  camera.range_m: [3]\n  detector.ground_truth.max_distance_m: [5]\n"
                    "  planner.ceiling_m: [2.0]\n  mapper.voxel_size_m: [0.2]\n"));
  ASSERT_EQ(t.variants.size(), 1u);
  EXPECT_EQ(t.variants[0].name, "range_m=3+max_distance_m=5+ceiling_m=2.0+voxel_size_m=0.2");
}

// variants: named override sets, in file order ({} or nothing: the sweep as it is); with a grid,
// every variant with every grid point.
TEST(Sweep, NamedVariantsAndTheirProductWithAGrid) {
  const std::string head = "scenarios: [" + kScenarios +
                           "/small_maze.yaml]\nplanners: [ours]\nseeds: [1]\n"
                           "variants:\n  reference: {}\n  slow: {vehicle: {v_max_m_s: 0.5}}\n"
                           "  blind:\n";
  const SweepSpec s = loadSweep(writeFile("variants.yaml", head));
  ASSERT_EQ(s.variants.size(), 3u);
  EXPECT_EQ(s.variants[0].name, "reference");
  EXPECT_EQ(s.variants[2].name, "blind");
  EXPECT_EQ(loadScenarioForSweep(s.scenario_paths[0], s, &s.variants[1]).planner.v_max_m_s, 0.5);
  const double v_default = loadScenarioForSweep(s.scenario_paths[0], s).planner.v_max_m_s;
  EXPECT_EQ(loadScenarioForSweep(s.scenario_paths[0], s, &s.variants[0]).planner.v_max_m_s,
            v_default);
  const SweepSpec g = loadSweep(writeFile(
      "variants_grid.yaml", head + "grid: {planner.ours.object_gain_factor: [0, 3000]}\n"));
  ASSERT_EQ(g.variants.size(), 6u);
  EXPECT_EQ(g.variants[0].name, "reference+object_gain_factor=0");
  EXPECT_EQ(g.variants[3].name, "slow+object_gain_factor=3000");
  const Scenario sc = loadScenarioForSweep(g.scenario_paths[0], g, &g.variants[3]);
  EXPECT_EQ(sc.planner.v_max_m_s, 0.5);
  EXPECT_EQ(sc.planner.params.at("ours").getDouble("object_gain_factor"), 3000.0);
  EXPECT_EQ(expandTrials(g).size(), 6u);
}

// Bad grids and variants: errors with file, line and key; --set of a key a variant sets.
TEST(Sweep, BadGridsAndVariantsAreErrorsWithFileAndLine) {
  const std::string head =
      "scenarios: [" + kScenarios + "/small_maze.yaml]\nplanners: [ours]\nseeds: [1]\n";
  EXPECT_HAS(
      errorOf(head + "grid:\n  planner.object_gain_factr: [0, 1]\n", "g1.yaml"),
      "g1.yaml:5: grid.planner.object_gain_factr[0]: planner.object_gain_factr: unknown key");
  EXPECT_HAS(errorOf(head + "grid:\n  planner.ours.object_gain_factor: 3000\n"),
             ":5: grid.planner.ours.object_gain_factor: expected a non-empty list of values");
  EXPECT_HAS(errorOf(head + "grid:\n  planner.ours.object_gain_factor: []\n"),
             "expected a non-empty list of values");
  EXPECT_HAS(errorOf(head + "grid:\n  camera.range_m: [3, -1]\n"),
             "grid.camera.range_m[1]: camera.range_m: must be");
  EXPECT_HAS(errorOf(head + "grid:\n  planner.ours.object_gain_factor: [1, 1]\n"),
             "grid.planner.ours.object_gain_factor[1]: duplicate value '1'");
  EXPECT_HAS(errorOf(head + "grid:\n  world.maze.seed: [[1, 2]]\n"), "grid values are scalars");
  EXPECT_HAS(errorOf(head + "grid:\n  world.mesh.file: [a/b.obj]\n"),
             "cannot name a results folder");
  EXPECT_HAS(errorOf(head + "grid:\n  planner..x: [1]\n"), "empty key part");
  EXPECT_HAS(errorOf(head + "grid: [1, 2]\n"), ":4: grid: expected a mapping");
  EXPECT_HAS(errorOf(head + "variants:\n  fast:\n    planner: {v_max_ms: 3}\n", "v1.yaml"),
             "v1.yaml:6: variants.fast.planner.v_max_ms: unknown key");
  EXPECT_HAS(errorOf(head + "variants:\n  a/b: {}\n"), ":5: variants.a/b: a variant name is");
  EXPECT_HAS(errorOf(head + "variants:\n  x+y: {}\n"), "variants.x+y: a variant name is");
  EXPECT_HAS(errorOf(head + "variants:\n  fast: 3\n"), "variants.fast: expected a mapping");
  EXPECT_HAS(errorOf(head + "variants: [a, b]\n"), ":4: variants: expected a mapping");
  EXPECT_HAS(errorOf(head + "varients: {}\n"), "varients: unknown key");
  EXPECT_HAS(errorOf(head + "grid:\n  name: [a, b]\n"), ":5: grid.name: a variant cannot change");
  EXPECT_HAS(errorOf(head + "variants:\n  x: {name: other}\n"),
             "variants.x.name: a variant cannot change");
  // --set of a key that a variant sets would make the variants equal.
  SweepSpec s = loadSweep(
      writeFile("set_grid.yaml", head + "grid: {detector.ground_truth.max_distance_m: [4, 6]}\n"));
  for (const std::string set :
       {"detector.ground_truth.max_distance_m=5", "detector.ground_truth={max_distance_m: 5}"}) {
    SweepSpec t = s;
    try {
      addSetOverrides({set}, "--set", &t);
      ADD_FAILURE() << set << " was accepted";
    } catch (const InputError& e) {
      EXPECT_HAS(e.what(), "--set detector.ground_truth");
      EXPECT_HAS(e.what(), "variant 'max_distance_m=4' sets it");
    }
  }
  addSetOverrides({"detector.ground_truth.min_visible_px=30"}, "--set", &s);  // Not a grid key.
  EXPECT_EQ(expandTrials(s).size(), 2u);
}

// Every sweep file shipped in experiments/ loads and expands; the ablation is one file of
// variants.
TEST(Sweep, ShippedSweepFilesLoad) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(kExperiments)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 5 || name.substr(name.size() - 5) != ".yaml") continue;
    ++files;
    SCOPED_TRACE(name);
    const SweepSpec s = loadSweep(e.path().string());
    EXPECT_FALSE(expandTrials(s).empty());
  }
  EXPECT_GE(files, 15);
  const SweepSpec ablation = loadSweep(kExperiments + "/ablation_sweep.yaml");
  ASSERT_EQ(ablation.variants.size(), 6u);
  EXPECT_EQ(ablation.variants[0].name, "object_gain_factor=0+max_distance_m=4");
  EXPECT_EQ(expandTrials(ablation).size(), 180u);
}

TEST(Sweep, UnknownKeysAreErrorsWithFileAndLine) {
  const std::string sc = kScenarios + "/small_maze.yaml";
  EXPECT_HAS(errorOf("scenarios: [" + sc + "]\nplanners: [ours]\nseeds: [1]\nplaners: [x]\n",
                     "unknown.yaml"),
             "unknown.yaml:4: planers: unknown key");
  EXPECT_HAS(errorOf("scenarios: [" + sc +
                         "]\nplanners: [ours]\nseeds: [1]\noverrides:\n"
                         "  planner: {sample_per_step: 4}\n",
                     "override.yaml"),
             "override.yaml:5: overrides.planner.sample_per_step: unknown key");
  EXPECT_HAS(errorOf("scenarios: [" + sc +
                     "]\nplanners: [ours]\nseeds: [1]\noverrides:\n"
                     "  mapper: {voxel_size_m: -1}\n"),
             "overrides.mapper.voxel_size_m: must be in [0.01, 5] m");
}

TEST(Sweep, BadSeedsAreErrors) {
  const std::string head = "scenarios: [" + kScenarios + "/small_maze.yaml]\nplanners: [ours]\n";
  EXPECT_HAS(errorOf(head + "seeds: [1, -2]\n"), ":3: seeds[1]: expected a non-negative integer");
  EXPECT_HAS(errorOf(head + "seeds: [1, x]\n"), "seeds[1]: expected a non-negative integer");
  EXPECT_HAS(errorOf(head + "seeds: []\n"), "seeds: must list at least one seed");
  EXPECT_HAS(errorOf(head + "seeds: [4, 4]\n"), "seeds: duplicate seed 4");
  EXPECT_HAS(errorOf(head + "seeds: {from: 1, count: 0}\n"), "seeds.count: must be in");
  EXPECT_HAS(errorOf(head + "seeds: {from: 1}\n"), "seeds.count: required");
  EXPECT_HAS(errorOf(head + "seeds: {from: 1, count: 3, step: 2}\n"), "seeds.step: unknown key");
  EXPECT_HAS(errorOf(head + "seeds: 7\n"),
             "seeds: expected a list of seeds or {from: N, count: K}");
  EXPECT_HAS(errorOf(head), "seeds: required");
}

TEST(Sweep, OtherBadInput) {
  EXPECT_HAS(errorOf("scenarios: [nothere.yaml]\nplanners: [ours]\nseeds: [1]\n"),
             ":1: scenarios: scenario file not found");
  const std::string sc = kScenarios + "/small_maze.yaml";
  EXPECT_HAS(errorOf("scenarios: [" + sc + "]\nplanners: []\nseeds: [1]\n"),
             "planners: must list at least one planner");
  EXPECT_HAS(errorOf("scenarios: [" + sc + "]\nplanners: [ours, ours]\nseeds: [1]\n"),
             "duplicate planner 'ours'");
  EXPECT_HAS(errorOf("scenarios: [" + sc + "]\nplanners: [a/b]\nseeds: [1]\n"),
             "bad planner name 'a/b'");
  EXPECT_HAS(errorOf("scenarios: [" + sc + "]\nplanners: [ours]\nseeds: [1]\nmission_minutes: 0\n"),
             "mission_minutes: must be in (0, ");
  try {
    loadSweep("/nonexistent/sweep.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_HAS(e.what(), "/nonexistent/sweep.yaml: sweep file not found");
  }
}

}  // namespace
}  // namespace ooe::scenarios::sweep_test
