// Components registered at run time (a plugin's, or a user program's) with sections of their own:
// a planner, a detector and a world source, read from a scenario file like the built-ins' keys.
// Its own test binary: registering changes every scenario's resolved YAML in the process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "ooe/common/config.h"
#include "ooe/common/status.h"
#include "ooe/detection/detector.h"
#include "ooe/planners/planner.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/tests/temp_files.h"

namespace ooe::scenarios {
namespace {

namespace fs = std::filesystem;

std::string writeFile(const std::string& name, const std::string& text) {
  return worlds::testutil::writeTempFile(name, text);
}

std::string errorOf(const std::string& text) {
  try {
    loadScenario(writeFile("bad.yaml", text));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

// A world of one wall slab across x = wall_x_m; a detector that sees nothing; a planner that
// turns in place.
void registerAll() {
  static bool done = false;
  if (done) return;
  done = true;
  Params world;
  world.addDouble("wall_x_m", 5.0, "x of the wall [m]", 0.5, 100.0)
      .addDouble("height_m", 2.5, "wall height [m]", 0.1, 20.0);
  registerWorldSource(
      "slab",
      [](const WorldSpec& w, const WorldSourceContext&) {
        const Params& p = w.params.at("slab");
        if (p.getDouble("height_m") > 10) throw InputError("height_m: taller than the hall");
        WorldGeometry g;
        const double x = p.getDouble("wall_x_m");
        g.wall_boxes_W.push_back(AlignedBox{Eigen::Vector3d(x, -20, 0),
                                            Eigen::Vector3d(x + 0.2, 20, p.getDouble("height_m"))});
        sim::appendBox(g.wall_boxes_W.back(), &g.mesh_W);
        return g;
      },
      world);
  Params detector;
  detector.addInt("min_pixels", 50, "smallest box [px]", 1, 100000);
  detection::registerDetector(
      "blind",
      [](const detection::DetectorConfig&, const detection::DetectorContext&)
          -> std::unique_ptr<detection::Detector> { return nullptr; },
      detector);
  Params planner;
  planner.addDouble("turn_deg", 90.0, "turn per step [deg]", 1.0, 360.0)
      .addCheck([](const Params& p, std::string* why) {
        if (p.getDouble("turn_deg") != 180.0) return true;
        return invalid(why, "turn_deg", "180 turns back and forth");
      });
  planners::registerPlanner(
      "spinner", [](const planners::PlannerContext&) { return nullptr; }, {}, planner);
}

TEST(Registry, SectionsOfRegisteredComponentsReadLikeBuiltIns) {
  registerAll();
  const Scenario s = loadScenario(writeFile("ok.yaml",
                                            "world:\n"
                                            "  type: slab\n"
                                            "  slab: {wall_x_m: 8}\n"
                                            "detector: {type: blind, blind: {min_pixels: 9}}\n"
                                            "planner: {spinner: {turn_deg: 45}}\n"
                                            "bounds_max_m: [7, 5, 2.5]\n"));
  EXPECT_DOUBLE_EQ(s.world.params.at("slab").getDouble("wall_x_m"), 8.0);
  EXPECT_DOUBLE_EQ(s.world.params.at("slab").getDouble("height_m"), 2.5);  // Default.
  EXPECT_EQ(s.detector.params.at("blind").getInt("min_pixels"), 9);
  EXPECT_DOUBLE_EQ(s.planner.params.at("spinner").getDouble("turn_deg"), 45.0);
  const LoadedWorld w = loadWorld(s);
  EXPECT_EQ(w.world_mesh_W.triangles.size(), 12u);
  EXPECT_DOUBLE_EQ(w.world_mesh_W.bounds().min.x(), 8.0);
  ASSERT_EQ(w.wall_boxes_W.size(), 1u);

  // The resolved scenario prints every section with its defaults and comments, and reads back.
  const std::string yaml = toYaml(s);
  EXPECT_HAS(yaml, "  slab:\n    wall_x_m: 8");
  EXPECT_HAS(yaml, "    height_m: 2.5");
  EXPECT_HAS(yaml, "# x of the wall [m]");
  EXPECT_HAS(yaml, "  blind:\n    min_pixels: 9");
  EXPECT_HAS(yaml, "  spinner:\n    turn_deg: 45");
  const Scenario again = loadScenario(writeFile("again.yaml", yaml));
  const std::string again_yaml = toYaml(again);  // The same but for the "# source:" line.
  EXPECT_EQ(again_yaml.substr(again_yaml.find("\nname:")), yaml.substr(yaml.find("\nname:")));

  const std::vector<std::string> types = worldTypes();
  EXPECT_NE(std::find(types.begin(), types.end(), "slab"), types.end());
  const std::vector<std::string> detectors = detection::detectorTypes();
  EXPECT_NE(std::find(detectors.begin(), detectors.end(), "blind"), detectors.end());
}

TEST(Registry, BadValuesNameFileLineAndKey) {
  registerAll();
  EXPECT_HAS(errorOf("world:\n  type: slab\n  slab: {wall_x: 8}\n"),
             "bad.yaml:3: world.slab.wall_x: unknown key");
  EXPECT_HAS(errorOf("world:\n  type: slab\n  slab:\n    wall_x_m: 0.1\n"),
             "bad.yaml:4: world.slab.wall_x_m: must be in [0.5, 100]");
  EXPECT_HAS(errorOf("world:\n  type: slab\n  slab: {wall_x_m: .nan}\n"), "world.slab.wall_x_m");
  EXPECT_HAS(errorOf("planner:\n  spinner: {turn_deg: 180}\n"),
             "planner.spinner.turn_deg: 180 turns back and forth");
  EXPECT_HAS(errorOf("detector:\n  blind: {min_pixels: two}\n"), "detector.blind.min_pixels");
  // A section for a type that is not chosen is an error, never ignored.
  EXPECT_HAS(errorOf("world:\n  slab: {wall_x_m: 8}\n"),
             "world.slab: has no effect for world type maze (set world.type: slab)");
  EXPECT_HAS(errorOf("detector:\n  blind: {min_pixels: 9}\n"),
             "detector.blind: has no effect for detector type ground_truth");
  EXPECT_HAS(errorOf("world:\n  type: slab\n  maze: {rows: 3}\n"),
             "world.maze: has no effect for world type slab");
  EXPECT_HAS(errorOf("world:\n  type: slab\n  mesh: x.obj\n"),
             "world.mesh: has no effect for world type slab");
  // What the source refuses, at validation, with its section's name.
  EXPECT_HAS(errorOf("world:\n  type: slab\n  slab: {height_m: 12}\n"),
             "world.slab: height_m: taller than the hall");
  // A start inside the source's wall.
  EXPECT_HAS(errorOf("world:\n  type: slab\n  slab: {wall_x_m: 1}\nstart_m: [1.1, 1, 1]\n"),
             "start_m: (1.1, 1, 1) is inside a wall");
  EXPECT_HAS(errorOf("world: {type: cloud}\n"),
             "world.type: must be one of building, maze, mesh, meshes, sdf, slab, warehouse, yard");
  EXPECT_HAS(errorOf("detector: {type: sharp}\n"), "blind, color, dnn, ground_truth, hog");
}

TEST(Registry, NamesMustBeFreeKeys) {
  EXPECT_THROW(registerWorldSource("maze", {}, {}), std::invalid_argument);
  EXPECT_THROW(registerWorldSource("color_rgb", {}, {}), std::invalid_argument);
  EXPECT_THROW(detection::registerDetector("dnn", {}, {}), std::invalid_argument);
  EXPECT_THROW(detection::registerDetector("Blind-2", {}, {}), std::invalid_argument);
  Params p;
  p.addInt("n", 1, "n");
  EXPECT_THROW(planners::registerPlanner("ceiling_m", {}, {}, p), std::invalid_argument);
}

// The built-in detectors register as a user's do, each with its checks, whether its section is
// set, and the files it reads.
TEST(Registry, BuiltInDetectorsRegisterWithTheirChecksAndFiles) {
  std::map<std::string, detection::DetectorRegistration> by_type;
  for (auto& r : detection::detectorRegistrations()) by_type.emplace(r.type, r);
  for (const char* t : {"ground_truth", "color", "dnn", "hog"}) {
    ASSERT_TRUE(by_type.count(t)) << t;
    EXPECT_TRUE(by_type.at(t).check && by_type.at(t).section_set) << t;
  }
  detection::DetectorConfig c;
  c.color.min_area_px = 31;
  EXPECT_TRUE(by_type.at("color").section_set(c));
  EXPECT_FALSE(by_type.at("hog").section_set(c));
  std::string why;
  EXPECT_FALSE(by_type.at("dnn").check(c, &why));
  EXPECT_EQ(why, "dnn.model_path: is required for type dnn");
  c.dnn.model_path = "m.onnx";
  std::vector<std::string> files;
  by_type.at("dnn").paths(&c, [&](std::string* p) { files.push_back(*p); });
  EXPECT_EQ(files, (std::vector<std::string>{"m.onnx", ""}));
  EXPECT_FALSE(by_type.at("ground_truth").paths);
}

// The built-in world sources register as a user's do, each with its keys of world:, its checks,
// the key its build errors are reported under and the files it reads.
TEST(Registry, BuiltInWorldSourcesRegisterWithTheirKeysChecksAndFiles) {
  std::map<std::string, WorldSourceRegistration> by_type;
  for (auto& r : worldSourceRegistrations()) by_type.emplace(r.type, r);
  for (const char* t : {"maze", "building", "warehouse", "yard", "mesh", "meshes", "sdf"}) {
    ASSERT_TRUE(by_type.count(t)) << t;
    EXPECT_TRUE(by_type.at(t).keys) << t;
  }
  WorldSpec w;
  w.maze.rows = 5;
  w.file = "hall.world";
  EXPECT_EQ(by_type.at("maze").keys(w)[0], (std::pair<std::string, bool>{"maze", true}));
  EXPECT_EQ(by_type.at("yard").keys(w)[0], (std::pair<std::string, bool>{"yard", false}));
  EXPECT_EQ(by_type.at("sdf").build_key, "world.file");
  std::vector<std::string> errors, files;
  const auto err = [&](const std::string& k, const std::string& m) {
    errors.push_back(k + ": " + m);
  };
  EXPECT_FALSE(by_type.at("sdf").check(w, err));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "world.file: SDF file not found: hall.world");
  w.model_path = {"models"};
  by_type.at("sdf").paths(&w, [&](std::string* p) { files.push_back(*p); });
  EXPECT_EQ(files, (std::vector<std::string>{"hall.world", "models"}));
  EXPECT_FALSE(by_type.at("maze").check);
  EXPECT_THROW(registerWorldSource("yard", {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace ooe::scenarios
