// Scenario files: defaults, every kind of bad input, the paper maze, toYaml.
#include "ooe/scenarios/scenario.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "ooe/common/status.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/tests/temp_files.h"

namespace ooe::scenarios::scenario_test {

using worlds::generateMaze;
using worlds::Maze;
using worlds::MazeConfig;
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(OOE_SOURCE_DIR) + "/scenarios";

std::string tempDir() { return worlds::testutil::processTempDir().string(); }

std::string writeFile(const std::string& name, const std::string& text) {
  return worlds::testutil::writeTempFile(name, text);
}

// The error message of loading `text` as a scenario file; fails the test when it loads.
std::string errorOf(const std::string& text, const std::string& name = "bad.yaml") {
  const std::string path = writeFile(name, text);
  try {
    loadScenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST(Scenario, DefaultsFillIn) {
  const Scenario s = loadScenario(writeFile("minimal.yaml", "name: minimal\n"));
  const Scenario d;
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.world.type, "maze");
  EXPECT_EQ(s.world.maze.rows, 8);
  EXPECT_EQ(s.world.maze.cell_m, 2.5);
  EXPECT_EQ(s.mission_s, 900.0);
  EXPECT_EQ(s.checkpoint_period_s, 30.0);
  EXPECT_EQ(s.camera.h_fov_deg, d.camera.h_fov_deg);
  EXPECT_EQ(s.camera.range_m, 4.0);
  EXPECT_EQ(s.mapper.voxel_size_m, 0.2);
  EXPECT_EQ(s.vehicle.collision_radius_m, 0.4);
  EXPECT_EQ(s.planner.ceiling_m, 2.25);
  EXPECT_EQ(s.bounds_max_m, d.bounds_max_m);
  EXPECT_TRUE(s.objects.empty());
  // A partly given section keeps the defaults of the rest.
  const Scenario p = loadScenario(writeFile("partial.yaml", "camera:\n  range_m: 6.0\n"));
  EXPECT_EQ(p.camera.range_m, 6.0);
  EXPECT_EQ(p.camera.h_fov_deg, d.camera.h_fov_deg);
  EXPECT_EQ(p.camera.width_px, d.camera.width_px);
  // An object with only a position gets the default person.
  const Scenario o =
      loadScenario(writeFile("obj.yaml", "objects:\n  - {id: p, position_m: [6, 6, 0]}\n"));
  ASSERT_EQ(o.objects.size(), 1u);
  EXPECT_EQ(o.objects[0].class_name, "person");
  EXPECT_EQ(o.objects[0].height_m, 1.75);
  EXPECT_EQ(o.objects[0].gt_box_size_m, (std::vector<double>{1.0, 1.0, 2.0}));
}

TEST(Scenario, UnknownKeysNameFileLineAndKey) {
  std::string e = errorOf("name: x\ncamra:\n  range_m: 3\n", "unknown_top.yaml");
  EXPECT_HAS(e, "unknown_top.yaml:2: camra: unknown key");
  e = errorOf("name: x\ncamera:\n  rang_m: 3\n", "unknown_nested.yaml");
  EXPECT_HAS(e, "unknown_nested.yaml:3: camera.rang_m: unknown key");
  e = errorOf("objects:\n  - id: a\n    colour: [1, 0, 0]\n");
  EXPECT_HAS(e, ":3: objects[0].colour: unknown key");
  e = errorOf("world:\n  maze:\n    sed: 3\n");
  EXPECT_HAS(e, ":3: world.maze.sed: unknown key");
}

TEST(Scenario, WrongTypesAreErrors) {
  EXPECT_HAS(errorOf("name: x\nmission_s: fifteen\n"), ":2: mission_s: expected a number");
  EXPECT_HAS(errorOf("camera:\n  width_px: 1.5\n"), ":2: camera.width_px: expected an integer");
  EXPECT_HAS(errorOf("camera: 5\n"), "camera: expected a mapping");
  EXPECT_HAS(errorOf("classes: person\n"), ":1: classes: expected a list");
  EXPECT_HAS(errorOf("stop_when_all_found: maybe\n"),
             "stop_when_all_found: expected true or false");
  EXPECT_HAS(errorOf("world:\n  maze:\n    seed: -4\n"),
             "world.maze.seed: expected a non-negative");
  EXPECT_HAS(errorOf("start_m: [1, two, 1]\n"), "start_m: element 1: expected a number");
  EXPECT_HAS(errorOf("objects: {id: a}\n"), "objects: expected a list");
  EXPECT_HAS(errorOf("mission_s: .nan\n"), "mission_s: must be a finite number");
  EXPECT_HAS(errorOf("mission_s: .inf\n"), "mission_s: must be a finite number");
  EXPECT_HAS(errorOf("name: [unclosed\n"), "invalid YAML");
}

TEST(Scenario, OutOfRangeValuesNameTheField) {
  std::string e = errorOf("name: x\nmapper:\n  voxel_size_m: -0.2\n", "negvox.yaml");
  EXPECT_HAS(e, "negvox.yaml:3: mapper.voxel_size_m: must be in [0.01, 5] m");
  EXPECT_HAS(errorOf("world:\n  maze:\n    cell_m: 1.0\n"), "world.maze.cell_m: corridors");
  EXPECT_HAS(errorOf("mission_s: 0\n"), "mission_s: must be in (0, 1e6] s");
  EXPECT_HAS(errorOf("found_min_voxels: 0\n"), "found_min_voxels: must be >= 1");
  EXPECT_HAS(errorOf("bounds_min_m: [0, 0, 3]\n"), "bounds_max_m: must exceed bounds_min_m");
  EXPECT_HAS(errorOf("world: {color_rgb: [2, 0, 0]}\n"), "world.color_rgb: must be 3 numbers");
  EXPECT_HAS(errorOf("world: {type: cloud}\n"),
             "world.type: must be one of building, maze, mesh, meshes, sdf, warehouse, yard, "
             "got 'cloud'");
  EXPECT_HAS(errorOf("objects:\n  - {id: a, class: car}\n"), ":2: objects[0].class: 'car'");
  EXPECT_HAS(errorOf("objects:\n  - {id: a, position_m: [6, 6, 0]}\n  - {id: a, position_m: "
                     "[3, 6, 0]}\n"),
             ":3: objects[1].id: duplicate object id 'a'");
  EXPECT_HAS(errorOf("objects:\n  - {id: a, import: {up_axis: q}}\n"),
             "objects[0].import.up_axis: must be z or y");
  // Several errors at once are all reported.
  e = errorOf("mission_s: -1\ncheckpoint_period_s: 0\n");
  EXPECT_HAS(e, "mission_s");
  EXPECT_HAS(e, "checkpoint_period_s");
}

// Each checkpoint writes a map file: a period below 0.1 s (down to 1e-300, which gave one
// checkpoint per controller step) is refused, naming the key; 0.1 s and 0.5 s are accepted.
TEST(Scenario, CheckpointPeriodHasAMinimum) {
  for (const char* bad : {"1e-300", "0.05", "0.0999", "0", "-1"}) {
    const std::string e = errorOf(std::string("name: x\ncheckpoint_period_s: ") + bad + "\n");
    EXPECT_HAS(e, "bad.yaml:2: checkpoint_period_s: must be >= 0.1 s");
  }
  for (const double ok : {0.1, 0.5, 30.0}) {
    const Scenario s =
        loadScenario(writeFile("period.yaml", "checkpoint_period_s: " + std::to_string(ok) + "\n"));
    EXPECT_EQ(s.checkpoint_period_s, ok);
  }
}

TEST(Scenario, MissingMeshesAreErrors) {
  std::string e = errorOf("objects:\n  - {id: a, mesh: nothere.obj, position_m: [6, 6, 0]}\n",
                          "missing_obj.yaml");
  EXPECT_HAS(e, "missing_obj.yaml:2: objects[0].mesh: mesh file not found");
  EXPECT_HAS(e, tempDir() + "/nothere.obj");  // Resolved against the scenario's folder.
  e = errorOf("world:\n  type: mesh\n  mesh: world.stl\n");
  EXPECT_HAS(e, ":3: world.mesh: mesh file not found");
  EXPECT_HAS(errorOf("world: {type: mesh}\n"), "world.mesh: required");
  // A mesh file that exists but is empty is an error naming it (not a crash).
  writeFile("empty_world.obj", "");
  EXPECT_HAS(errorOf("world: {type: mesh, mesh: empty_world.obj}\n"), "empty_world.obj");
  try {
    loadScenario(tempDir() + "/no_such_scenario.yaml");
    ADD_FAILURE();
  } catch (const InputError& e2) {
    EXPECT_HAS(e2.what(), "no_such_scenario.yaml: scenario file not found");
  }
}

TEST(Scenario, StartOutsideBoundsOrInAWallIsAnError) {
  EXPECT_HAS(errorOf("name: x\nstart_m: [30, 1.25, 1.2]\n", "outside.yaml"),
             "outside.yaml:2: start_m: (30, 1.25, 1.2) is outside the bounds");
  // Inside the outer wall (x in [0, 0.2]).
  EXPECT_HAS(errorOf("start_m: [0.1, 1.25, 1.2]\n"),
             ":1: start_m: (0.1, 1.25, 1.2) is inside a wall");
  // Free, but 0.3 m from the outer wall's face: closer than the 0.4 m collision radius.
  std::string e = errorOf("start_m: [0.5, 1.25, 1.2]\n");
  EXPECT_HAS(e, "start_m: (0.5, 1.25, 1.2) is 0.3 m from the world mesh");
  EXPECT_HAS(e, "vehicle.collision_radius_m = 0.4");
  // A smaller vehicle fits there.
  EXPECT_NO_THROW(loadScenario(writeFile("small_vehicle.yaml",
                                         "start_m: [0.5, 1.25, 1.2]\nvehicle: {collision_radius_m: "
                                         "0.25}\nplanner: {collision_radius_m: 0.25}\n")));
}

TEST(Scenario, PaperMazeIsThePapersSetUp) {
  const Scenario s = loadScenario(kScenarios + "/paper_maze.yaml");
  EXPECT_EQ(s.name, "paper_maze");
  EXPECT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.mission_s, 900.0);
  EXPECT_EQ(s.checkpoint_period_s, 30.0);
  EXPECT_EQ(s.found_min_voxels, 20);
  EXPECT_EQ(s.planner.ceiling_m, 2.25);
  EXPECT_EQ(s.camera.h_fov_deg, 80.0);
  EXPECT_EQ(s.camera.v_fov_deg, 50.0);
  EXPECT_EQ(s.mapper.voxel_size_m, 0.2);
  EXPECT_EQ(s.planner.params.at("ours").getDouble("object_gain_factor"), 3000.0);
  EXPECT_EQ(s.bounds_max_m, (std::vector<double>{20, 20, 2.5}));

  const LoadedWorld w = loadWorld(s);
  const AlignedBox b = w.world_mesh_W.bounds();
  EXPECT_NEAR(b.max.x(), 20.0, 1e-5);
  EXPECT_NEAR(b.max.y(), 20.0, 1e-5);
  EXPECT_NEAR(b.max.z(), 2.5, 1e-6);
  EXPECT_FALSE(w.wall_boxes_W.empty());
  ASSERT_EQ(w.objects.size(), 4u);
  // The people are those `ooe maze --seed 7 --people 4` places.
  const Maze maze = generateMaze(s.world.maze);
  const auto placed = placePeople(maze, 4, 0, 0);
  std::set<int> cells;
  for (size_t i = 0; i < 4; ++i) {
    const ObjectSpec& o = s.objects[i];
    EXPECT_NEAR(o.position_m[0], placed[i].foot_W.x(), 1e-9);
    EXPECT_NEAR(o.position_m[1], placed[i].foot_W.y(), 1e-9);
    EXPECT_NEAR(o.yaw_deg, placed[i].yaw_deg, 1e-9);
    const int cell = maze.cellAt(o.position_m[0], o.position_m[1]);
    EXPECT_TRUE(cells.insert(cell).second);
    EXPECT_GE(std::max(cell / 8, cell % 8), 2);  // Away from the start cell (0, 0).
    const LoadedObject& lo = w.objects[i];
    EXPECT_EQ(lo.class_id, 0);
    EXPECT_EQ(lo.color, (Rgb8{255, 115, 0}));
    // Ground-truth box: 1 x 1 x 2 m centred on the person's x, y, from its feet up.
    EXPECT_NEAR(lo.gt_box_W.min.x(), o.position_m[0] - 0.5, 1e-9);
    EXPECT_NEAR(lo.gt_box_W.max.y(), o.position_m[1] + 0.5, 1e-9);
    EXPECT_NEAR(lo.gt_box_W.min.z(), 0.0, 1e-9);
    EXPECT_NEAR(lo.gt_box_W.max.z(), 2.0, 1e-9);
    // Standing on the floor, 1.75 m tall, clear of every wall.
    const AlignedBox pb = lo.mesh_W.bounds();
    EXPECT_NEAR(pb.min.z(), 0.0, 1e-4);
    EXPECT_NEAR(pb.size().z(), 1.75, 0.01);
    for (const auto& wall : w.wall_boxes_W) {
      const bool apart =
          (pb.max.array() <= wall.min.array()).any() || (pb.min.array() >= wall.max.array()).any();
      EXPECT_TRUE(apart) << o.id << " intersects a wall";
    }
  }
}

TEST(Scenario, SmallMazeLoads) {
  const Scenario s = loadScenario(kScenarios + "/small_maze.yaml");
  EXPECT_EQ(s.world.maze.rows, 3);
  EXPECT_EQ(s.world.maze.cols, 3);
  EXPECT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.mission_s, 120.0);
  const LoadedWorld w = loadWorld(s);
  EXPECT_NEAR(w.world_mesh_W.bounds().max.x(), 7.5, 1e-5);
  EXPECT_EQ(w.objects.size(), 2u);
  EXPECT_TRUE(s.bounds().contains(s.startPose().translation()));
}

TEST(Scenario, ToYamlRoundTripsEveryField) {
  const Scenario s = loadScenario(kScenarios + "/paper_maze.yaml");
  const std::string y1 = toYaml(s);
  EXPECT_HAS(y1, "voxel_size_m: 0.2  # ");  // Values with their comments.
  EXPECT_HAS(y1, "ceiling_m: 2.25");
  EXPECT_HAS(y1, "- id: \"person_1\"");
  const Scenario back = parseScenario(y1, "resolved.yaml", kScenarios);
  Scenario copy = back;
  copy.source_path = s.source_path;
  EXPECT_EQ(toYaml(copy), y1);
  EXPECT_EQ(back.objects.size(), 4u);
  EXPECT_EQ(back.planner.params.at("aeos").getDouble("aeos_tau"), 1e5);
}

TEST(Scenario, DnnNetworkFilesResolveAgainstTheScenarioFolderLikeMeshes) {
  const std::string y =
      "name: t\nworld: {type: maze, maze: {rows: 1, cols: 2}}\nbounds_min_m: [0, 0, 0]\n"
      "bounds_max_m: [5, 2.5, 2.5]\nstart_m: [1.25, 1.25, 1.2]\n"
      "detector: {type: dnn, dnn: {model_path: nets/yolo.weights, config_path: nets/yolo.cfg}}\n";
  const Scenario s = parseScenario(y, "t.yaml", "/data/study");
  EXPECT_EQ(s.detector.dnn.model_path, "/data/study/nets/yolo.weights");
  EXPECT_EQ(s.detector.dnn.config_path, "/data/study/nets/yolo.cfg");
  const std::string abs = y.substr(0, y.find("detector:")) +
                          "detector: {type: dnn, dnn: {model_path: /models/a.onnx}}\n";
  EXPECT_EQ(parseScenario(abs, "t.yaml", "/data/study").detector.dnn.model_path, "/models/a.onnx");
}

TEST(Scenario, MeshWorldLoadsRelativeToTheScenarioFile) {
  MazeConfig c;
  c.rows = 2;
  c.cols = 3;
  const Maze maze = generateMaze(c);
  sim::saveMesh(maze.mesh_W, tempDir() + "/world_maze.ply");
  const Scenario s = loadScenario(
      writeFile("mesh_world.yaml",
                "world: {type: mesh, mesh: world_maze.ply}\nbounds_max_m: [7.5, 5, 2.5]\n"));
  EXPECT_EQ(s.world.mesh, tempDir() + "/world_maze.ply");
  const LoadedWorld w = loadWorld(s);
  EXPECT_EQ(w.world_mesh_W.numTriangles(), maze.mesh_W.numTriangles());
  EXPECT_TRUE(w.wall_boxes_W.empty());
  // The start check uses the mesh's triangles: against the outer wall is still an error.
  EXPECT_HAS(errorOf("world: {type: mesh, mesh: world_maze.ply}\nbounds_max_m: [7.5, 5, 2.5]\n"
                     "start_m: [0.1, 1.25, 1.2]\n"),
             "start_m: (0.1, 1.25, 1.2) is inside the world mesh");
  // A thick solid (a 3 m cube on a floor): its centre is 1.5 m from every face, farther than the
  // collision radius, and still inside.
  sim::TriangleMesh block;
  for (const Eigen::Vector3d& lo : {Eigen::Vector3d(-5, -5, -0.1), Eigen::Vector3d(2, 2, 0)}) {
    const Eigen::Vector3d hi = lo.z() < 0 ? Eigen::Vector3d(10, 10, 0) : Eigen::Vector3d(5, 5, 3);
    const int base = static_cast<int>(block.vertices.size());
    for (int k = 0; k < 8; ++k) {
      block.vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                  k & 4 ? hi.z() : lo.z());
    }
    for (const Eigen::Vector3i& t :
         {Eigen::Vector3i(0, 2, 1), Eigen::Vector3i(1, 2, 3), Eigen::Vector3i(4, 5, 6),
          Eigen::Vector3i(5, 7, 6), Eigen::Vector3i(0, 1, 4), Eigen::Vector3i(1, 5, 4),
          Eigen::Vector3i(2, 6, 3), Eigen::Vector3i(3, 6, 7), Eigen::Vector3i(0, 4, 2),
          Eigen::Vector3i(2, 4, 6), Eigen::Vector3i(1, 3, 5), Eigen::Vector3i(3, 7, 5)}) {
      block.triangles.push_back(t + Eigen::Vector3i::Constant(base));
    }
  }
  sim::saveMesh(block, tempDir() + "/block.stl");
  const std::string head =
      "world: {type: mesh, mesh: block.stl}\nbounds_min_m: [-5, -5, 0]\n"
      "bounds_max_m: [10, 10, 3]\n";
  EXPECT_HAS(errorOf(head + "start_m: [3.5, 3.5, 1.5]\n"),
             "start_m: (3.5, 3.5, 1.5) is inside the world mesh");
  EXPECT_NO_THROW(loadScenario(writeFile("beside_block.yaml", head + "start_m: [0, 0, 1.5]\n")));
}

}  // namespace
}  // namespace ooe::scenarios::scenario_test
