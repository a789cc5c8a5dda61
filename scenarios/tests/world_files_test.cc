#include "ooe/worlds/world_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ooe/common/camera.h"
#include "ooe/common/status.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/renderer.h"

namespace ooe::worlds {

using scenarios::LoadedWorld;
using scenarios::loadScenario;
using scenarios::loadWorld;
using scenarios::Scenario;
namespace {
namespace fs = std::filesystem;

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A unit cube [0, 1]^3 as OBJ, faces CCW from outside.
const char* kCubeObj = R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3
f 1 3 2
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 4 8 7
f 4 7 3
f 1 5 8
f 1 8 4
f 2 3 7
f 2 7 6
)";

// A model folder as Gazebo lays one out: model.config naming two SDF versions (the newer is read),
// the model's pose (replaced by an include's), a mesh body scaled (2, 1, 0.5) and a link drawn by
// its collision cylinder only, 1.2 m up.
void writeCrateModel(const fs::path& models) {
  writeFile(models / "crate/model.config", R"(<?xml version="1.0"?>
<model>
  <name>crate</name>
  <sdf version="1.4">missing_old.sdf</sdf>
  <sdf version="1.6">model.sdf</sdf>
</model>
)");
  writeFile(models / "crate/model.sdf", R"(<?xml version="1.0"?>
<sdf version="1.6">
  <model name="crate">
    <pose>9 9 9 0 0 0</pose>
    <link name="body">
      <visual name="v">
        <geometry><mesh><uri>model://crate/meshes/crate.obj</uri><scale>2 1 0.5</scale></mesh></geometry>
      </visual>
    </link>
    <link name="lid">
      <collision name="c">
        <pose>0 0 1.2 0 0 0</pose>
        <geometry><cylinder><radius>0.2</radius><length>0.4</length></cylinder></geometry>
      </collision>
    </link>
  </model>
</sdf>
)");
  writeFile(models / "crate/meshes/crate.obj", kCubeObj);
}

class SdfWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("ooe_sdf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    writeCrateModel(dir_ / "models");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string world(const std::string& body) {
    const fs::path p = dir_ / "test.world";
    writeFile(p, "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n<world name=\"w\">\n" + body +
                     "</world>\n</sdf>\n");
    return p.string();
  }
  std::vector<std::string> modelPath() const { return {(dir_ / "models").string()}; }
  std::string errorOf(const std::string& body) {
    try {
      loadSdfWorld(world(body), modelPath());
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

void expectBox(const AlignedBox& b, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(b.min[a], lo[a], 1e-5) << "axis " << a;
    EXPECT_NEAR(b.max[a], hi[a], 1e-5) << "axis " << a;
  }
}

// The wall model: yawed 90 degrees at x = 3, its link 1 m up and its visual 0.25 m more, a box
// 4 x 0.2 x 2.5 m: in the world x in [2.9, 3.1], y in [-2, 2], z in [0, 2.5].
const char* kWallModel = R"(<model name="wall">
  <static>true</static>
  <pose>3 0 0 0 0 1.5707963267948966</pose>
  <link name="l">
    <pose>0 0 1 0 0 0</pose>
    <visual name="v"><pose>0 0 0.25 0 0 0</pose>
      <geometry><box><size>4 0.2 2.5</size></box></geometry></visual>
    <collision name="c"><geometry><box><size>9 9 9</size></box></geometry></collision>
  </link>
</model>
)";

TEST_F(SdfWorld, ComposesModelLinkAndVisualPoses) {
  SdfWorldInfo info;
  const sim::TriangleMesh m = loadSdfWorld(world(kWallModel), modelPath(), &info);
  // The visual is drawn; the link's 9 m collision box is not.
  expectBox(m.bounds(), {2.9, -2, 0}, {3.1, 2, 2.5});
  EXPECT_EQ(info.models, 1);
  EXPECT_EQ(info.visuals, 1);
}

TEST_F(SdfWorld, IncludeFindsModelConfigAndItsPoseReplacesTheModels) {
  SdfWorldInfo info;
  const sim::TriangleMesh m = loadSdfWorld(world(R"(
<include><uri>model://crate</uri><pose>2 3 0 0 0 0</pose></include>
)"),
                                           modelPath(), &info);
  // Body: the cube scaled to [0, 2] x [0, 1] x [0, 0.5] at (2, 3, 0); the lid's cylinder
  // (collision only) r = 0.2 about (2, 3), z in [1.0, 1.4].
  expectBox(m.bounds(), {1.8, 2.8, 0}, {4, 4, 1.4});
  EXPECT_EQ(info.models, 1);
  EXPECT_EQ(info.visuals, 2);

  // Yawed 45 degrees at (-2, 3): the body's corners (0,0), (2,0), (2,1), (0,1) turn to x =
  // (x - y) / sqrt 2, y = (x + y) / sqrt 2.
  const double s = std::sqrt(0.5);
  const sim::TriangleMesh yawed = loadSdfWorld(world(R"(
<include><uri>model://crate</uri><pose>-2 3 0 0 0 0.7853981633974483</pose></include>
)"),
                                               modelPath());
  expectBox(yawed.bounds(), {-2 - s, 2.8, 0}, {-2 + 2 * s, 3 + 3 * s, 1.4});
}

TEST_F(SdfWorld, RenderedDepthMatchesTheComposedPoses) {
  const sim::TriangleMesh m = loadSdfWorld(world(std::string(kWallModel) + R"(
<include><uri>model://crate</uri><pose>2 3 0 0 0 0</pose></include>
)"),
                                           modelPath());
  CameraConfig cc;
  sim::Renderer renderer(sim::makeScene(m, Rgb8{200, 200, 200}, {}), cc, sim::RendererConfig{});
  // Facing +x from (0, 0, 1.25): the wall's face at x = 2.9 fills the middle of the image (depth
  // along the optical axis, from the camera, which sits ahead of the body).
  Frame f = renderer.render(poseFromXyzYaw(0, 0, 1.25, 0) * cc.T_B_C());
  for (int dv : {-20, 0, 20}) {
    for (int du : {-40, 0, 40}) {
      EXPECT_NEAR(f.depth_m.at(cc.width_px / 2 + du, cc.height_px / 2 + dv),
                  2.9 - f.T_W_C.translation().x(), 0.01);
    }
  }
  // Facing +y from (3.5, 0.5, 0.25): the crate's face at y = 3 (x in [2, 4], z in [0, 0.5]).
  f = renderer.render(poseFromXyzYaw(3.5, 0.5, 0.25, M_PI / 2) * cc.T_B_C());
  EXPECT_NEAR(f.depth_m.at(cc.width_px / 2, cc.height_px / 2), 3 - f.T_W_C.translation().y(), 0.01);
}

TEST_F(SdfWorld, GazebosOwnGroundPlaneAndSunStandInWhenNotOnTheModelPath) {
  SdfWorldInfo info;
  const sim::TriangleMesh m = loadSdfWorld(world(R"(
<include><uri>model://sun</uri></include>
<include><uri>model://ground_plane</uri></include>
)"),
                                           modelPath(), &info);
  expectBox(m.bounds(), {-50, -50, -0.1}, {50, 50, 0});
  ASSERT_EQ(info.notes.size(), 2u);
  EXPECT_NE(info.notes[0].find("sun"), std::string::npos);
  EXPECT_NE(info.notes[1].find("ground plane"), std::string::npos);
}

// What SDF has and ooe does not read is said by file and line, and the rest of the world loads:
// a heightmap visual, an actor, a population, a saved state.
TEST_F(SdfWorld, WhatIsNotReadIsSaidByFileAndLine) {
  SdfWorldInfo info;
  const sim::TriangleMesh m = loadSdfWorld(world(std::string(kWallModel) + R"(
<model name="terrain"><static>true</static><link name="l"><visual name="v"><geometry>
<heightmap><uri>file://t.png</uri></heightmap></geometry></visual></link></model>
<actor name="walker"><skin><filename>walk.dae</filename></skin></actor>
<population name="crowd"><model_count>3</model_count></population>
<state world_name="w"></state>
)"),
                                           modelPath(), &info);
  expectBox(m.bounds(), {2.9, -2, 0}, {3.1, 2, 2.5});  // The wall alone.
  const auto said = [&](const std::string& text) {
    for (const std::string& n : info.notes)
      if (n.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(said("test.world:16: geometry <heightmap> skipped")) << info.notes.size();
  EXPECT_TRUE(said("test.world:17: <actor name=\"walker\"> skipped: animated actors"));
  EXPECT_TRUE(said("test.world:18: <population name=\"crowd\"> skipped"));
  EXPECT_TRUE(said("test.world:19: <state> skipped"));
}

TEST_F(SdfWorld, PlanesSpheresNestedModelsAndDegrees) {
  const sim::TriangleMesh m = loadSdfWorld(world(R"(
<model name="outer"><pose>10 0 0 0 0 0</pose>
  <model name="inner"><pose degrees="true">0 5 0 0 0 90</pose>
    <link name="l"><visual name="v"><pose>1 0 1 0 0 0</pose>
      <geometry><sphere><radius>0.5</radius></sphere></geometry></visual></link>
  </model>
  <link name="floor"><visual name="v">
    <geometry><plane><normal>0 0 1</normal><size>4 2</size></plane></geometry></visual></link>
</model>
)"),
                                           modelPath());
  // The sphere: inner's x axis is the world's y, so its visual (1, 0, 1) lands at (10, 6, 1).
  // The plane: a slab 4 x 2 under z = 0 about (10, 0).
  const AlignedBox b = m.bounds();
  EXPECT_NEAR(b.min.x(), 8, 1e-5);
  EXPECT_NEAR(b.max.x(), 12, 1e-5);
  EXPECT_NEAR(b.min.y(), -1, 1e-5);
  EXPECT_NEAR(b.max.y(), 6.5, 1e-5);
  EXPECT_NEAR(b.min.z(), -0.1, 1e-5);
  EXPECT_NEAR(b.max.z(), 1.5, 1e-5);
}

TEST_F(SdfWorld, ErrorsNameTheFileLineAndWhat) {
  std::string e = errorOf("<include><uri>model://nothing</uri></include>\n");
  EXPECT_NE(e.find("test.world:4: cannot find model://nothing along world.model_path ("),
            std::string::npos)
      << e;
  e = errorOf(R"(<model name="m"><pose>1 2 3 4 5</pose></model>)");
  EXPECT_NE(e.find("test.world:4: <pose> must have 6 numbers, got 5"), std::string::npos) << e;
  e = errorOf(R"(<model name="m"><pose>1 2 x 0 0 0</pose></model>)");
  EXPECT_NE(e.find("<pose>: 'x' is not a number"), std::string::npos) << e;
  e = errorOf(R"(<model name="m"><link name="l"><visual name="v"><geometry>
<boxx/></geometry></visual></link></model>)");
  EXPECT_NE(e.find("geometry <boxx> is not supported"), std::string::npos) << e;
  e = errorOf(R"(<model name="m"><pose relative_to="other">0 0 0 0 0 0</pose></model>)");
  EXPECT_NE(e.find("relative_to=\"other\"> is not supported"), std::string::npos) << e;
  e = errorOf(R"(<model name="m"><link name="l"><visual name="v"><geometry>
<mesh><uri>meshes/none.obj</uri></mesh></geometry></visual></link></model>)");
  EXPECT_NE(e.find("mesh meshes/none.obj not found"), std::string::npos) << e;
  e = errorOf(R"(<model name="m"><link name="l"><visual name="v"><geometry>
<mesh><uri>https://fuel.gazebosim.org/x.dae</uri></mesh></geometry></visual></link></model>)");
  EXPECT_NE(e.find("download the model"), std::string::npos) << e;
  e = errorOf("<model name=\"m\"><link>\n");
  EXPECT_NE(e.find("invalid XML"), std::string::npos) << e;
  e = errorOf("");
  EXPECT_NE(e.find("no <model> or <include>"), std::string::npos) << e;
}

// The AWS RoboMaker worlds name their meshes file://models/<model>/meshes/..., relative to the
// package root on Gazebo's resource path (the parent of their models/ folder).
TEST_F(SdfWorld, RelativeFileUrisResolveUnderTheModelPathsParent) {
  writeFile(dir_ / "models/shelf/model.config",
            "<?xml version=\"1.0\"?>\n<model><name>shelf</name><sdf version=\"1.6\">model.sdf</sdf>"
            "</model>\n");
  writeFile(dir_ / "models/shelf/model.sdf", R"(<?xml version="1.0"?>
<sdf version="1.6"><model name="shelf"><link name="l"><visual name="v"><geometry>
<mesh><uri>file://models/shelf/meshes/shelf.obj</uri></mesh></geometry></visual></link></model></sdf>
)");
  writeFile(dir_ / "models/shelf/meshes/shelf.obj", kCubeObj);
  const sim::TriangleMesh m = loadSdfWorld(
      world("<include><uri>model://shelf</uri><pose>4 0 0 0 0 0</pose></include>\n"), modelPath());
  expectBox(m.bounds(), {4, 0, 0}, {5, 1, 1});
  // A name that differs from the file's in case only is read, with a note.
  writeFile(dir_ / "models/shelf/model.sdf", R"(<?xml version="1.0"?>
<sdf version="1.6"><model name="shelf"><link name="l"><visual name="v"><geometry>
<mesh><uri>file://models/shelf/meshes/Shelf.OBJ</uri></mesh></geometry></visual></link></model></sdf>
)");
  SdfWorldInfo info;
  const sim::TriangleMesh c =
      loadSdfWorld(world("<include><uri>model://shelf</uri></include>\n"), modelPath(), &info);
  expectBox(c.bounds(), {0, 0, 0}, {1, 1, 1});
  bool noted = false;
  for (const std::string& n : info.notes) noted = noted || n.find("differs in case") != n.npos;
  EXPECT_TRUE(noted);
  // Not found anywhere: the error says where it looked.
  writeFile(dir_ / "models/shelf/model.sdf", R"(<?xml version="1.0"?>
<sdf version="1.6"><model name="shelf"><link name="l"><visual name="v"><geometry>
<mesh><uri>file://models/shelf/meshes/none.obj</uri></mesh></geometry></visual></link></model></sdf>
)");
  const std::string e = errorOf("<include><uri>model://shelf</uri></include>\n");
  EXPECT_NE(e.find("world.model_path folder's parent"), std::string::npos) << e;
}

TEST_F(SdfWorld, MeshPartsArePosedAndScaled) {
  const std::string cube = (dir_ / "models/crate/meshes/crate.obj").string();
  MeshPart a;
  a.file = cube;
  a.scale = {2, 1, 1};
  a.pose = {1, 0, 0, 0, 0, M_PI / 2};  // Scaled to [0, 2] x [0, 1], turned to x in [-1, 0].
  MeshPart b;
  b.file = cube;
  b.pose = {5, 5, 1, 0, 0, 0};
  const sim::TriangleMesh m = loadMeshParts({a});
  expectBox(m.bounds(), {0, 0, 0}, {1, 2, 1});
  const sim::TriangleMesh both = loadMeshParts({a, b});
  expectBox(both.bounds(), {0, 0, 0}, {6, 6, 2});
  EXPECT_EQ(both.triangles.size(), 24u);

  b.file = (dir_ / "none.obj").string();
  try {
    loadMeshParts({a, b});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parts[1].file"), std::string::npos) << e.what();
  }
  std::string why;
  a.scale = {1, 0, 1};
  EXPECT_FALSE(isValidPart(a, &why));
  EXPECT_EQ(why.rfind("scale:", 0), 0u) << why;
  a.scale = {1, 1, 1};
  a.up_axis = "x";
  EXPECT_FALSE(isValidPart(a, &why));
  EXPECT_EQ(why.rfind("up_axis:", 0), 0u) << why;
  EXPECT_EQ(autoUpAxis("a/b.DAE"), "y");
  EXPECT_EQ(autoUpAxis("a/b.glb"), "y");
  EXPECT_EQ(autoUpAxis("a/b.obj"), "z");
}

TEST_F(SdfWorld, ScenarioResolvesPathsAndChecksKeys) {
  world(std::string(kWallModel) + "<include><uri>model://crate</uri><pose>2 3 0 0 0 0</pose>" +
        "</include>\n");
  const auto scenario = [&](const std::string& world_yaml) {
    const fs::path p = dir_ / "s.yaml";
    writeFile(p, "name: sdf_test\nworld:\n" + world_yaml +
                     "bounds_min_m: [-1, -3, 0]\nbounds_max_m: [5, 5, 2.5]\n"
                     "start_m: [0, 0, 1.2]\n");
    return p.string();
  };
  const Scenario s =
      loadScenario(scenario("  type: sdf\n  file: test.world\n"
                            "  model_path: [models]\n"));
  EXPECT_EQ(s.world.file, (dir_ / "test.world").string());
  ASSERT_EQ(s.world.model_path.size(), 1u);
  EXPECT_EQ(s.world.model_path[0], (dir_ / "models").string());
  const LoadedWorld w = loadWorld(s);
  expectBox(w.world_mesh_W.bounds(), {1.8, -2, 0}, {4, 4, 2.5});

  const auto errorOfScenario = [&](const std::string& world_yaml) {
    try {
      loadScenario(scenario(world_yaml));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  std::string e = errorOfScenario("  type: sdf\n  file: none.world\n");
  EXPECT_NE(e.find("world.file: SDF file not found"), std::string::npos) << e;
  e = errorOfScenario("  type: sdf\n  file: test.world\n");  // No model_path: crate unknown.
  EXPECT_NE(e.find("world.file: "), std::string::npos) << e;
  EXPECT_NE(e.find("cannot find model://crate"), std::string::npos) << e;
  e = errorOfScenario("  type: sdf\n  file: test.world\n  model_path: [nowhere]\n");
  EXPECT_NE(e.find("world.model_path[0]: folder not found"), std::string::npos) << e;
  e = errorOfScenario("  type: maze\n  file: test.world\n");
  EXPECT_NE(e.find("world.file: has no effect for world type maze (set type: sdf)"),
            std::string::npos)
      << e;
  e = errorOfScenario("  type: meshes\n");
  EXPECT_NE(e.find("world.parts: required for world type meshes"), std::string::npos) << e;
  e = errorOfScenario(
      "  type: meshes\n  parts: [{file: models/crate/meshes/crate.obj, "
      "pose: [0, 0, 0, 0, 0]}]\n");
  EXPECT_NE(e.find("world.parts[0].pose: must be 6 numbers"), std::string::npos) << e;

  const Scenario parts = loadScenario(
      scenario("  type: meshes\n  parts:\n    - {file: models/crate/meshes/crate.obj, pose: [2, 2, "
               "0, 0, 0, 0], scale: [1, 1, 2]}\n"));
  expectBox(loadWorld(parts).world_mesh_W.bounds(), {2, 2, 0}, {3, 3, 2});
}

}  // namespace
}  // namespace ooe::worlds
