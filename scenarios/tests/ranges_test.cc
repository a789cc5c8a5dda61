// Numbers and keys that would pass validation only to fail (or do nothing) inside a trial: out of
// their documented range, or a world key that has no effect for the world's type.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ooe/common/status.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/scenario_io.h"

namespace ooe::scenarios::ranges_test {
namespace {

// parseScenario's message for `body` after a minimal header; "" when it is accepted.
std::string errorOf(const std::string& body) {
  try {
    parseScenario("name: t\nclasses: [person]\n" + body, "bad.yaml", "/nowhere");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Ranges, AbsurdNumbersAreRefusedNamingFileLineAndKey) {
  const struct {
    std::string body, message;
  } cases[] = {
      {"mission_s: 1e308\n", "bad.yaml:3: mission_s: must be in (0, 1e6] s"},
      {"mission_s: 1000001\n", "bad.yaml:3: mission_s: must be in (0, 1e6] s"},
      {"start_yaw_deg: 1e308\n", "bad.yaml:3: start_yaw_deg: must be in [-360, 360]"},
      {"bounds_max_m: [1e308, 20, 2.5]\n", "bad.yaml:3: bounds_max_m: coordinates must be within"},
      {"bounds_min_m: [-1e5, 0, 0]\n", "bad.yaml:3: bounds_min_m: coordinates must be within"},
      {"mapper: {voxel_size_m: 1e-300}\n", "mapper.voxel_size_m: must be in [0.01, 5] m"},
      {"mapper: {voxel_size_m: 1e308}\n", "mapper.voxel_size_m: must be in [0.01, 5] m"},
      {"mission_s: .inf\n", "mission_s: must be a finite number"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c.body);
    EXPECT_NE(e.find(c.message), std::string::npos) << c.body << " gave: " << e;
  }
  // The edges of the ranges pass.
  EXPECT_EQ(errorOf("mission_s: 1e6\nstart_yaw_deg: -360\nmapper: {voxel_size_m: 0.01}\n"), "");
  EXPECT_EQ(errorOf("mapper: {voxel_size_m: 5}\n"), "");
}

TEST(Ranges, WorldKeysWithoutEffectForTheTypeAreErrors) {
  // Without type: mesh the world is a maze; a mesh there was silently ignored.
  EXPECT_NE(errorOf("world: {mesh: house.obj}\n")
                .find("bad.yaml:3: world.mesh: has no effect for world type maze (set type: mesh)"),
            std::string::npos);
  EXPECT_NE(errorOf("world: {import: {up_axis: y}}\n")
                .find("world.import: has no effect for world type maze"),
            std::string::npos);
  EXPECT_NE(errorOf("world:\n  type: mesh\n  mesh: house.obj\n  maze: {rows: 3}\n")
                .find("world.maze: has no effect for world type mesh"),
            std::string::npos);
  // The keys of the type given pass this check (the maze's own keys are fine).
  EXPECT_EQ(
      errorOf("world: {type: maze, maze: {rows: 3, cols: 3}}\nbounds_max_m: [7.5, 7.5, 2.5]\n"),
      "");
}

// A detector section other than the chosen type's was silently ignored.
TEST(Ranges, DetectorSectionsWithoutEffectForTheTypeAreErrors) {
  EXPECT_NE(errorOf("detector: {color: {min_area_px: 50}}\n")
                .find("bad.yaml:3: detector.color: has no effect for detector type ground_truth "
                      "(set detector.type: color)"),
            std::string::npos);
  EXPECT_NE(errorOf("detector:\n  type: color\n  ground_truth: {max_distance_m: 6}\n")
                .find("detector.ground_truth: has no effect for detector type color"),
            std::string::npos);
  EXPECT_NE(errorOf("detector: {dnn: {input_size_px: 320}}\n")
                .find("detector.dnn: has no effect for detector type ground_truth"),
            std::string::npos);
  // The chosen type's own section passes.
  EXPECT_EQ(errorOf("detector: {type: color, color: {min_area_px: 50}}\n"), "");
  EXPECT_EQ(errorOf("detector: {ground_truth: {max_distance_m: 6}}\n"), "");
}

bool hasWarning(const WorldSummary& w, const std::string& text) {
  for (const auto& m : w.warnings)
    if (m.find(text) != std::string::npos) return true;
  return false;
}

// describeWorld (ooe validate): a valid world that looks wrong is named with the key to look at.
TEST(Ranges, WorldsThatLookWrongAreWarnedAbout) {
  const std::string head =
      "name: t\nclasses: [person]\nworld: {maze: {rows: 2, cols: 2}}\n"
      "bounds_max_m: [5, 5, 2.5]\nstart_m: [1.25, 1.25, 1.2]\n";
  const Scenario ok =
      parseScenario(head + "objects:\n  - {id: p, class: person, position_m: [3.75, 3.75, 0]}\n",
                    "ok.yaml", "/nowhere");
  const WorldSummary good = describeWorld(ok, loadWorld(ok));
  for (const char* wrong : {"up axis", "scale", "covers", "feet"})
    EXPECT_FALSE(hasWarning(good, wrong)) << wrong;
  EXPECT_GT(good.triangles, 0u);
  EXPECT_NEAR(good.extent_W.max.x(), 5.0, 1e-9);
  EXPECT_NEAR(good.extent_W.max.z(), 2.5, 1e-9);

  const Scenario floating =
      parseScenario(head + "objects:\n  - {id: p, class: person, position_m: [3.75, 3.75, 0.5]}\n",
                    "f.yaml", "/nowhere");
  EXPECT_TRUE(hasWarning(describeWorld(floating, loadWorld(floating)),
                         "object p: its feet are 0.50 m above the floor"));
  const Scenario sunk =
      parseScenario(head + "objects:\n  - {id: p, class: person, position_m: [3.75, 3.75, -0.3]}\n",
                    "s.yaml", "/nowhere");
  EXPECT_TRUE(hasWarning(describeWorld(sunk, loadWorld(sunk)), "0.30 m below the floor"));
  // Bounds four times the maze: it covers a quarter of their floor.
  const Scenario wide = parseScenario(
      "name: t\nclasses: [person]\nworld: {maze: {rows: 2, cols: 2}}\nbounds_max_m: [10, 10, "
      "2.5]\nstart_m: [1.25, 1.25, 1.2]\n",
      "w.yaml", "/nowhere");
  EXPECT_TRUE(hasWarning(describeWorld(wide, loadWorld(wide)), "the world covers 25 % of the"));

  // A mesh world lying on its side (5 m tall, 1 m wide) and one in centimetres.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ooe_ranges_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "tower.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 5\nf 1 2 3\nf 1 3 4\n";
  const Scenario tower = parseScenario(
      "name: t\nclasses: [person]\nworld: {type: mesh, mesh: tower.obj}\n"
      "bounds_min_m: [-5, -5, 0]\nbounds_max_m: [5, 5, 6]\nstart_m: [3, 3, 1]\n",
      "t.yaml", dir.string());
  EXPECT_TRUE(hasWarning(describeWorld(tower, loadWorld(tower)), "a wrong up axis?"));
  const Scenario cm = parseScenario(
      "name: t\nclasses: [person]\nworld: {type: mesh, mesh: tower.obj, import: {scale: "
      "0.01}}\nbounds_min_m: [-5, -5, 0]\nbounds_max_m: [5, 5, 6]\nstart_m: [3, 3, 1]\n",
      "c.yaml", dir.string());
  EXPECT_TRUE(hasWarning(describeWorld(cm, loadWorld(cm)), "a wrong scale?"));

  // A 20 x 20 m room (a floor of 80 x 80 quads and a wall) with one stray triangle 100 km up, as
  // a public world may ship one: no axis or scale warning, a note.
  {
    std::ofstream obj(dir / "stray.obj");
    for (int j = 0; j <= 80; ++j)
      for (int i = 0; i <= 80; ++i) obj << "v " << 0.25 * i << " " << 0.25 * j << " 0\n";
    for (int j = 0; j < 80; ++j)
      for (int i = 0; i < 80; ++i) {
        const int a = j * 81 + i + 1;
        obj << "f " << a << " " << a + 1 << " " << a + 82 << "\nf " << a << " " << a + 82 << " "
            << a + 81 << "\n";
      }
    obj << "v 0 20 0\nv 20 20 0\nv 20 20 2.5\nv 0 20 2.5\nf 6562 6563 6564\nf 6562 6564 6565\n";
    obj << "v 5 5 100000\nv 5.2 5 100000\nv 5 5.2 100000\nf 6566 6567 6568\n";
  }
  const Scenario stray = parseScenario(
      "name: t\nclasses: [person]\nworld: {type: mesh, mesh: stray.obj}\n"
      "bounds_min_m: [0, 0, 0]\nbounds_max_m: [20, 20, 2.5]\nstart_m: [3, 3, 1]\n",
      "s.yaml", dir.string());
  const WorldSummary ws = describeWorld(stray, loadWorld(stray));
  EXPECT_FALSE(hasWarning(ws, "a wrong scale?"));
  EXPECT_FALSE(hasWarning(ws, "a wrong up axis?"));
  bool noted = false;
  for (const std::string& n : ws.notes) noted = noted || n.find("a stray model") != n.npos;
  EXPECT_TRUE(noted);
  EXPECT_GT(ws.extent_W.max.z(), 99999.0);  // The extent reported is all of it.
  fs::remove_all(dir);
}

// A world mesh is read once per process, and again when the file changes.
TEST(Ranges, WorldMeshIsReadAgainWhenTheFileChanges) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ooe_mesh_cache_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string yaml =
      "name: t\nclasses: [person]\nworld: {type: mesh, mesh: floor.obj}\n"
      "bounds_min_m: [-5, -5, 0]\nbounds_max_m: [5, 5, 3]\nstart_m: [0, 0, 1]\n";
  std::ofstream(dir / "floor.obj") << "v -5 -5 0\nv 5 -5 0\nv 5 5 0\nv -5 5 0\nf 1 2 3\n";
  const Scenario a = parseScenario(yaml, "a.yaml", dir.string());
  EXPECT_EQ(loadWorld(a).world_mesh_W.triangles.size(), 1u);
  EXPECT_EQ(loadWorld(a).world_mesh_W.triangles.size(), 1u);  // From the cache: the same.
  std::ofstream(dir / "floor.obj") << "v -5 -5 0\nv 5 -5 0\nv 5 5 0\nv -5 5 0\nf 1 2 3\nf 1 3 4\n";
  EXPECT_EQ(loadWorld(a).world_mesh_W.triangles.size(), 2u);  // Edited: read again.
  fs::remove_all(dir);
}

// A person mid-corridor closes the way on (the 0.96 m between them and either wall of the 2.1 m
// corridor is less than the 0.7 m kept from walls plus the 0.9 m kept from people: the planner's
// 0.6 and 0.8 m, each plus half the map's 0.2 m voxel), one with its
// back to a wall does not; in 3-D, a low crate in the corridor can be flown over. A person half in
// a wall is named too. (Any world: the flight space is computed from the mesh.)
TEST(Ranges, PeopleWhoClosePassagesAreNamed) {
  const auto summary = [](const std::string& world, const std::string& object) {
    const Scenario s = parseScenario("name: t\nclasses: [person]\nworld: " + world +
                                         "\nbounds_max_m: [7.5, 2.5, 2.5]\nstart_m: [1.25, "
                                         "1.25, 1.2]\nobjects:\n  - " +
                                         object + "\n",
                                     "c.yaml", "/nowhere");
    return describeWorld(s, loadWorld(s));
  };
  const auto person = [](double y) {
    return "{id: p, class: person, position_m: [3.75, " + std::to_string(y) + ", 0], yaw_deg: 90}";
  };
  const std::string corridor = "{maze: {rows: 1, cols: 3}}";
  const WorldSummary middle = summary(corridor, person(1.25));
  EXPECT_TRUE(hasWarning(middle, "object p closes a passage"));
  EXPECT_TRUE(hasWarning(middle, "vehicle.collision_radius_m + planner.esdf_margin_m"));
  EXPECT_TRUE(hasWarning(middle, "0.90 m from people: planner.object_clearance_m"));
  const WorldSummary side = summary(corridor, person(0.45));
  EXPECT_FALSE(hasWarning(side, "closes a passage")) << side.warnings.front();
  EXPECT_FALSE(hasWarning(side, "intersects the world")) << side.warnings.front();
  // 1 m tall: 1.8 m over it to the 2.25 m ceiling, enough above 0.8 m of keep-out.
  const WorldSummary crate =
      summary(corridor, "{id: p, class: person, position_m: [3.75, 1.25, 0], height_m: 1.0}");
  EXPECT_FALSE(hasWarning(crate, "closes a passage"));
  // Into the wall at y = 0.2 (its shoulders reach 0.25 m either side of the foot point).
  const WorldSummary wall =
      summary(corridor, "{id: p, class: person, position_m: [3.75, 0.3, 0], yaw_deg: 0}");
  EXPECT_TRUE(hasWarning(wall, "object p intersects the world")) << wall.warnings.size();
}

// Doors a small drone's body fits through but its planner's clearances do not: 0.9 m office
// doors, a 0.2 m drone. With a 0.2 m ESDF margin it needs 2 x (0.2 + 0.2 + 0.1) = 1.0 m and the
// rooms behind the doors are named; with 0.1 m (0.8 m needed) nothing is.
TEST(Ranges, FlightSpacePastDoorsNarrowerThanTheVehicleNeedsIsNamed) {
  const auto summary = [](double margin_m) {
    const Scenario s = parseScenario(
        "name: t\nclasses: [person]\nworld: {type: building, building: {seed: 1, door_width_m: "
        "0.9, clearance_m: 0.3, door_clear_m: 0.6}}\nbounds_max_m: [20, 15, 2.5]\nstart_m: [1.5, "
        "7.5, 1.2]\nvehicle: {collision_radius_m: 0.2}\nplanner: {collision_radius_m: 0.2, "
        "esdf_margin_m: " +
            std::to_string(margin_m) + "}\n",
        "d.yaml", "/nowhere");
    return describeWorld(s, loadWorld(s));
  };
  const WorldSummary tight = summary(0.2);
  EXPECT_TRUE(hasWarning(tight, "lie only past passages narrower than the vehicle needs"))
      << tight.warnings.size();
  EXPECT_TRUE(hasWarning(tight, "where the planners need 1.00 m"));
  EXPECT_FALSE(hasWarning(summary(0.1), "narrower than the vehicle needs"));
}

// A person the vehicle cannot come within 1.5 m of is named with the reason: behind another
// person's keep-out, or the narrowest point of the widest way there and the clearance it needs.
TEST(Ranges, PeopleOutOfReachAreNamedWithWhy) {
  const auto summary = [](const std::string& extra, const std::string& objects) {
    const Scenario s = parseScenario(
        "name: t\nclasses: [person]\nworld: {maze: {rows: 1, cols: 3}}"
        "\nbounds_max_m: [7.5, 2.5, 2.5]\nstart_m: [1.25, 1.25, 1.2]"
        "\nobjects:\n" +
            objects + extra,
        "c.yaml", "/nowhere");
    return describeWorld(s, loadWorld(s));
  };
  const std::string far = "  - {id: far, class: person, position_m: [6.9, 0.45, 0], yaw_deg: 90}\n";
  const std::string mid =
      "  - {id: mid, class: person, position_m: [3.75, 1.25, 0], yaw_deg: 90}\n";
  EXPECT_FALSE(hasWarning(summary("", far), "cannot be reached"));
  EXPECT_TRUE(
      hasWarning(summary("", mid + far), "object far cannot be reached past the other people"));
  EXPECT_FALSE(hasWarning(summary("", mid + far), "object mid cannot be reached"));
  // A 0.8 m vehicle needs 0.8 + 0.2 + 0.1 = 1.1 m from the walls of the 2.1 m corridor: nowhere.
  const WorldSummary wide =
      summary("planner: {collision_radius_m: 0.8}\nvehicle: {collision_radius_m: 0.8}\n", far);
  EXPECT_TRUE(
      hasWarning(wide, "object far cannot be reached: the vehicle comes no closer than 1.5 m"))
      << (wide.warnings.empty() ? "" : wide.warnings.front());
  EXPECT_TRUE(hasWarning(wide, "where it needs 1.10 m"));
}

}  // namespace
}  // namespace ooe::scenarios::ranges_test
