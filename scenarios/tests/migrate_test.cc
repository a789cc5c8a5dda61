// Old scenario and sweep files: keys read into their new places (with a warning), conflicting
// values refused, and `ooe migrate`'s rewrite keeping comments and giving the same scenario.
#include "ooe/scenarios/migrate.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "ooe/common/config.h"
#include "ooe/common/files.h"
#include "ooe/common/status.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/scenarios/sweep.h"
#include "ooe/worlds/tests/temp_files.h"

namespace ooe::scenarios::migrate_test {
namespace {

const std::string kScenarios = std::string(OOE_SOURCE_DIR) + "/scenarios";

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

Scenario parse(const std::string& text) { return parseScenario(text, "s.yaml", "."); }

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

std::string migrated(const std::string& text, std::vector<std::string>* changes = nullptr) {
  std::vector<std::string> c;
  const std::string out = migrateFileText(text, "f.yaml", &c);
  if (changes != nullptr) *changes = c;
  return out;
}

TEST(Migrate, MovedKeysNameTheirNewPlace) {
  EXPECT_EQ(movedKey("planner.object_gain_factor"), "planner.ours.object_gain_factor");
  EXPECT_EQ(movedKey("planner.dead_end"), "planner.ours.dead_end");
  EXPECT_EQ(movedKey("planner.aeos_tau"), "planner.aeos.aeos_tau");
  EXPECT_EQ(movedKey("planner.frontier_min_cluster_voxels"),
            "planner.frontier.frontier_min_cluster_voxels");
  EXPECT_EQ(movedKey("planner.v_max_m_s"), "vehicle.v_max_m_s");
  EXPECT_EQ(movedKey("planner.camera_h_fov_deg"), "camera.h_fov_deg");
  EXPECT_EQ(movedKey("planner.camera_width_px"), "camera.width_px");
  // Shared keys and the new places stay.
  EXPECT_FALSE(movedKey("planner.ceiling_m"));
  EXPECT_FALSE(movedKey("planner.frontier_lattice_m"));
  EXPECT_FALSE(movedKey("planner.ours.object_gain_factor"));
  EXPECT_FALSE(movedKey("planner.object_gain_factors"));
  // Every old key is gone from the new schema, every new one is in it.
  const std::vector<std::string> shared = configKeys(planners::PlannerConfig{});
  for (const KeyMove& m : keyMoves()) {
    const std::string old_key = m.from.substr(m.from.find('.') + 1);
    EXPECT_EQ(std::count(shared.begin(), shared.end(), old_key), 0) << m.from;
  }
}

TEST(Migrate, AnOldFileLoadsAsItsNewLayout) {
  const std::string old_text =
      "planner:\n"
      "  ceiling_m: 2.0\n"
      "  object_gain_factor: 1000\n"
      "  samples_per_step: 12\n"
      "  aeos_gamma: 0.7\n"
      "  frontier_min_cluster_voxels: 3\n"
      "  v_max_m_s: 0.5\n"
      "  camera_h_fov_deg: 70\n";
  const std::string new_text =
      "vehicle: {v_max_m_s: 0.5}\n"
      "camera: {h_fov_deg: 70}\n"
      "planner:\n"
      "  ceiling_m: 2.0\n"
      "  ours: {object_gain_factor: 1000, samples_per_step: 12}\n"
      "  aeos: {aeos_gamma: 0.7}\n"
      "  frontier: {frontier_min_cluster_voxels: 3}\n";
  const Scenario a = parse(old_text), b = parse(new_text);
  EXPECT_EQ(toYaml(a), toYaml(b));
  EXPECT_EQ(a.planner.params.at("ours").getDouble("object_gain_factor"), 1000.0);
  EXPECT_EQ(a.planner.params.at("ours").getInt("samples_per_step"), 12);
  EXPECT_EQ(a.planner.params.at("aeos").getDouble("aeos_gamma"), 0.7);
  EXPECT_EQ(a.planner.params.at("frontier").getInt("frontier_min_cluster_voxels"), 3);
  EXPECT_EQ(a.vehicle.v_max_m_s, 0.5);
  // The planner plans for the vehicle and the camera the scenario flies.
  EXPECT_EQ(a.plannerConfig().v_max_m_s, 0.5);
  EXPECT_EQ(a.plannerConfig().camera_h_fov_deg, 70.0);
  EXPECT_EQ(a.planner.v_max_m_s, 0.5);
  // The warnings name file, line, old and new key.
  YAML::Node root = YAML::Load(old_text);
  yamlio::ErrorSink sink{"s.yaml", {}};
  const std::vector<std::string> notes = migrateScenarioTree(root, &sink);
  EXPECT_TRUE(sink.errors.empty());
  ASSERT_EQ(notes.size(), 6u);
  EXPECT_HAS(notes[0], "s.yaml:4: planner.samples_per_step is now planner.ours.samples_per_step");
  EXPECT_HAS(notes[1], "s.yaml:3: planner.object_gain_factor is now");
}

TEST(Migrate, TheVehicleGivenTwiceMustAgree) {
  // Equal: the planner's copy goes.
  EXPECT_EQ(parse("vehicle: {v_max_m_s: 0.5}\nplanner: {v_max_m_s: 0.50}\n").vehicle.v_max_m_s,
            0.5);
  // Different: an error naming both keys and the line.
  const std::string e =
      errorOf("vehicle:\n  collision_radius_m: 0.3\nplanner:\n  collision_radius_m: 0.5\n");
  EXPECT_HAS(e, "s.yaml:4: planner.collision_radius_m: is now vehicle.collision_radius_m");
  EXPECT_HAS(e, "(0.5 against 0.3)");
  // An old key and its new place with different values.
  EXPECT_HAS(errorOf("planner: {object_gain_factor: 1, ours: {object_gain_factor: 2}}\n"),
             "planner.object_gain_factor: is now planner.ours.object_gain_factor");
}

TEST(Migrate, TheRewriteKeepsCommentsAndGivesTheSameScenario) {
  const std::string old_text =
      "# A scenario of an older ooe.\n"
      "name: old\n"
      "vehicle:                # Table I\n"
      "  v_max_m_s: 1.0\n"
      "planner:\n"
      "  v_max_m_s: 1.0\n"
      "  ceiling_m: 2.0          # below the walls\n"
      "  object_gain_factor: 1000 # beta\n"
      "  aeos_tau: 1.0e5\n"
      "  ours_tracked:\n"
      "    confirmed_min_detections: 3\n"
      "  a_max_m_s2: 0.8\n"
      "mapper:\n"
      "  voxel_size_m: 0.2\n";
  std::vector<std::string> changes;
  const std::string text = migrated(old_text, &changes);
  EXPECT_EQ(changes.size(), 4u);
  EXPECT_EQ(text,
            "# A scenario of an older ooe.\n"
            "name: old\n"
            "vehicle:                # Table I\n"
            "  v_max_m_s: 1.0\n"
            "  a_max_m_s2: 0.8\n"
            "planner:\n"
            "  ceiling_m: 2.0          # below the walls\n"
            "  ours_tracked:\n"
            "    confirmed_min_detections: 3\n"
            "  ours:\n"
            "    object_gain_factor: 1000 # beta\n"
            "  aeos:\n"
            "    aeos_tau: 1.0e5\n"
            "mapper:\n"
            "  voxel_size_m: 0.2\n");
  EXPECT_EQ(toYaml(parse(text)), toYaml(parse(old_text)));
  // Nothing left to do the second time.
  EXPECT_EQ(migrated(text, &changes), text);
  EXPECT_TRUE(changes.empty());
}

TEST(Migrate, SectionsThatExistOrAreFlowOrEmptyAfterwards) {
  // Into an existing block section, at its end.
  EXPECT_EQ(migrated("planner:\n  ours:\n    value: relative\n  dead_end: backtrack\n"),
            "planner:\n  ours:\n    value: relative\n    dead_end: backtrack\n");
  // One-line flow mappings are written again; an empty planner section goes.
  EXPECT_EQ(migrated("vehicle: {collision_radius_m: 0.3}\nplanner: {collision_radius_m: 0.3}\n"),
            "vehicle: {collision_radius_m: 0.3}\n");
  EXPECT_EQ(migrated("planner: {object_gain_factor: 0, ceiling_m: 2}\n"),
            "planner: {ceiling_m: 2, ours: {object_gain_factor: 0}}\n");
  // A vehicle section is added where the file had none.
  EXPECT_EQ(migrated("name: x\nplanner:\n  v_max_m_s: 0.5  # slow\n"),
            "name: x\nvehicle:\n  v_max_m_s: 0.5  # slow\n");
  // Conflicts are errors here too.
  EXPECT_THROW(migrated("vehicle: {v_max_m_s: 1}\nplanner: {v_max_m_s: 2}\n"), InputError);
}

TEST(Migrate, SweepFilesGridKeysOverridesAndVariants) {
  const std::string old_text =
      "scenarios: [paper_maze.yaml]\n"
      "planners: [ours]\n"
      "seeds: [1]\n"
      "overrides: {planner: {value: relative}}\n"
      "variants:\n"
      "  slow:\n"
      "    planner: {v_max_m_s: 0.5}\n"
      "grid:\n"
      "  planner.object_gain_factor: [0, 3000]  # beta\n";
  const std::string text = migrated(old_text);
  EXPECT_EQ(text,
            "scenarios: [paper_maze.yaml]\n"
            "planners: [ours]\n"
            "seeds: [1]\n"
            "overrides: {planner: {ours: {value: relative}}}\n"
            "variants:\n"
            "  slow:\n"
            "    vehicle: {v_max_m_s: 0.5}\n"
            "grid:\n"
            "  planner.ours.object_gain_factor: [0, 3000]  # beta\n");
  // The old sweep over a new scenario file runs the same trials as the new one.
  for (const std::string& t : {old_text, text}) {
    const std::string path = worlds::testutil::writeTempFile(
        "migrate_sweep.yaml",
        "scenarios: [" + kScenarios + "/paper_maze.yaml]\n" + t.substr(t.find('\n') + 1));
    const SweepSpec s = loadSweep(path);
    ASSERT_EQ(s.variants.size(), 2u);
    EXPECT_EQ(s.variants[1].name, "slow+object_gain_factor=3000");
    const Scenario sc = loadScenarioForSweep(s.scenario_paths[0], s, &s.variants[0]);
    EXPECT_EQ(sc.planner.params.at("ours").getDouble("object_gain_factor"), 0.0);
    EXPECT_EQ(sc.planner.params.at("ours").getString("value"), "relative");
    EXPECT_EQ(sc.vehicle.v_max_m_s, 0.5);
    EXPECT_EQ(sc.plannerConfig().v_max_m_s, 0.5);
  }
  // --set with an old key reaches the new one.
  SweepSpec s = loadSweep(worlds::testutil::writeTempFile(
      "migrate_set.yaml",
      "scenarios: [" + kScenarios + "/paper_maze.yaml]\nplanners: [ours]\nseeds: [1]\n"));
  addSetOverrides({"planner.discount_lambda=1.5"}, "--set", &s);
  EXPECT_EQ(loadScenarioForSweep(s.scenario_paths[0], s)
                .planner.params.at("ours")
                .getDouble("discount_lambda"),
            1.5);
}

TEST(Migrate, EveryFileInTheRepositoryIsMigrated) {
  for (const char* f : {"scenarios/paper_maze.yaml", "scenarios/large_maze.yaml",
                        "scenarios/real_flight_room.yaml", "scenarios/mazes/maze_a.yaml",
                        "experiments/value_sweep.yaml", "experiments/object_term_sweep.yaml"}) {
    const std::string text = ooe::readFile(std::string(OOE_SOURCE_DIR) + "/" + f);
    std::vector<std::string> changes;
    EXPECT_EQ(migrateFileText(text, f, &changes), text) << f;
    EXPECT_TRUE(changes.empty()) << f << ": " << (changes.empty() ? "" : changes[0]);
  }
}

}  // namespace
}  // namespace ooe::scenarios::migrate_test
