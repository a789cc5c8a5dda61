// Building-floor generator: determinism, doors, reachable rooms on the fairness checks' flight
// space, furniture inside rooms and clear of doors, size, outward faces, config validation, the
// scenario world type and fair people placement.
#include "ooe/worlds/building.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "ooe/common/status.h"
#include "ooe/scenarios/placement.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/sim/flight_space.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/tests/box_util.h"
#include "ooe/worlds/tests/temp_files.h"

namespace ooe::worlds {

using scenarios::describeWorld;
using scenarios::flightSpaceConfig;
using scenarios::LoadedWorld;
using scenarios::loadScenario;
using scenarios::loadWorld;
using scenarios::parseScenario;
using scenarios::PlacementConfig;
using scenarios::placePeople;
using scenarios::Scenario;
using scenarios::WorldSummary;
namespace {

namespace fs = std::filesystem;

BuildingConfig config(uint64_t seed, int cross = 1) {
  BuildingConfig c;
  c.seed = seed;
  c.cross_corridors = cross;
  return c;
}

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

double rectDistance(const AlignedBox& a, const AlignedBox& b) {
  const double dx = std::max({0.0, a.min.x() - b.max.x(), b.min.x() - a.max.x()});
  const double dy = std::max({0.0, a.min.y() - b.max.y(), b.min.y() - a.max.y()});
  return std::hypot(dx, dy);
}

using testutil::strictlyInside;

// Whether two boxes touch or overlap in x-y (closed).
bool touches(const AlignedBox& a, const AlignedBox& b) { return rectDistance(a, b) < 1e-9; }

// A building scenario: bounds on the footprint, start in the main corridor near x = 0.
Scenario scene(const std::string& building, double width_m = 20, double depth_m = 15) {
  const std::string yaml =
      "name: b\nclasses: [person]\nworld: {type: building, building: " + building +
      "}\nbounds_max_m: [" + std::to_string(width_m) + ", " + std::to_string(depth_m) +
      ", 2.5]\nstart_m: [1.5, " + std::to_string(depth_m / 2) + ", 1.2]\n";
  return parseScenario(yaml, "b.yaml", "/nowhere");
}

TEST(Building, SameSeedGivesByteIdenticalMeshFiles) {
  const fs::path dir = testutil::processTempDir();
  const std::string a = (dir / "a.obj").string(), b = (dir / "b.obj").string();
  sim::saveMesh(generateBuilding(config(7)).mesh_W, a);
  sim::saveMesh(generateBuilding(config(7)).mesh_W, b);
  const std::string bytes = readBytes(a);
  EXPECT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes, readBytes(b));
  // Another seed gives another floor.
  const Building b7 = generateBuilding(config(7)), b8 = generateBuilding(config(8));
  EXPECT_NE(b7.mesh_W.vertices, b8.mesh_W.vertices);
}

TEST(Building, RoomsOfSeveralSizesEachWithADoorToACorridor) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    for (int cross : {0, 1, 2}) {
      BuildingConfig c = config(seed, cross);
      if (cross == 2) c.width_m = 30;
      const Building b = generateBuilding(c);
      ASSERT_GE(b.rooms.size(), 4u);
      EXPECT_EQ(b.corridors_W.size(), static_cast<size_t>(cross + 1));
      double smallest = 1e9, largest = 0;
      for (size_t r = 0; r < b.rooms.size(); ++r) {
        const AlignedBox& room = b.rooms[r].box_W;
        const double along = room.size().x();
        smallest = std::min(smallest, along);
        largest = std::max(largest, along);
        EXPECT_GE(along, c.min_room_m - 1e-9);
        EXPECT_LE(along, c.max_room_m + 1e-9);
        int to_corridor = 0;
        for (int d : b.rooms[r].doors) {
          const BuildingDoor& door = b.doors[d];
          EXPECT_TRUE(door.room == static_cast<int>(r) || door.other_room == static_cast<int>(r));
          EXPECT_TRUE(touches(door.opening_W, room));
          EXPECT_NEAR(door.opening_W.min.z(), 0.0, 1e-12);  // Full height.
          EXPECT_NEAR(door.opening_W.max.z(), c.height_m, 1e-12);
          const double width = std::max(door.opening_W.size().x(), door.opening_W.size().y());
          EXPECT_NEAR(width, c.door_width_m, 1e-9);
          if (door.other_room >= 0) continue;
          for (const AlignedBox& corridor : b.corridors_W) {
            if (touches(door.opening_W, corridor)) ++to_corridor;
          }
        }
        EXPECT_GE(to_corridor, 1) << "room " << r << " seed " << seed;
      }
      EXPECT_GT(largest - smallest, 0.1) << "seed " << seed;  // Several sizes.
    }
  }
}

TEST(Building, EveryRoomIsReachableOnTheFlightSpace) {
  // The defaults, and a longer floor with two cross corridors and crowded rooms.
  const std::pair<std::string, double> cases[] = {
      {"{seed: 1}", 20},
      {"{seed: 2}", 20},
      {"{seed: 3}", 20},
      {"{seed: 4, width_m: 30, cross_corridors: 2, furniture_per_room: 6, rubble: 20}", 30}};
  for (const auto& [building, width_m] : cases) {
    const Scenario s = scene(building, width_m);
    const Building b = generateBuilding(s.world.building);
    ASSERT_GT(b.furniture.size(), b.rooms.size());
    const sim::FlightSpace space(b.mesh_W, s.bounds(), flightSpaceConfig(s));
    const Eigen::Vector3d start(s.start_m[0], s.start_m[1], s.start_m[2]);
    const std::vector<uint8_t> reach = space.reachable(start, {});
    const sim::SolidGrid& g = space.grid();
    auto reached = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3i l = (p / g.voxel_size_m).array().floor().cast<int>().matrix() - g.lo;
      return g.inside(l) && reach[g.linear(l)] != 0;
    };
    for (size_t r = 0; r < b.rooms.size(); ++r) {
      const AlignedBox& room = b.rooms[r].box_W;
      // The room's middle at 1.6 m (above any table or rubble; shelves stand at walls).
      bool middle = false;
      for (double dx = -0.3; dx <= 0.3; dx += 0.1) {
        for (double dy = -0.3; dy <= 0.3; dy += 0.1) {
          middle = middle ||
                   reached(Eigen::Vector3d(room.center().x() + dx, room.center().y() + dy, 1.6));
        }
      }
      EXPECT_TRUE(middle) << "room " << r << " of " << building;
      // And all of its flight space between the planner's floor and ceiling: no pockets.
      int flyable = 0, in_reach = 0;
      for (double z = s.planner.floor_m + 0.05; z < s.planner.ceiling_m; z += 0.1) {
        for (double y = room.min.y() + 0.05; y < room.max.y(); y += 0.1) {
          for (double x = room.min.x() + 0.05; x < room.max.x(); x += 0.1) {
            const Eigen::Vector3d p(x, y, z);
            if (!space.flyable(p)) continue;
            ++flyable;
            in_reach += reached(p);
          }
        }
      }
      EXPECT_GT(flyable, 1000) << "room " << r;
      EXPECT_EQ(in_reach, flyable) << "room " << r << " of " << building;
    }
  }
}

TEST(Building, FurnitureStaysInItsRoomClearOfDoorsAndApart) {
  size_t tables = 0, shelves = 0, rubble = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Building b = generateBuilding(config(seed));
    const BuildingConfig& c = b.config;
    for (const FurniturePiece& p : b.furniture) {
      ASSERT_GE(p.room, 0);
      const AlignedBox& room = b.rooms[p.room].box_W;
      for (int a = 0; a < 2; ++a) {
        EXPECT_GE(p.box_W.min[a], room.min[a] + kFurnitureGapM - 1e-9);
        EXPECT_LE(p.box_W.max[a], room.max[a] - kFurnitureGapM + 1e-9);
      }
      EXPECT_EQ(p.box_W.min.z(), 0.0);
      for (const BuildingDoor& d : b.doors) {
        EXPECT_GE(rectDistance(p.box_W, d.opening_W), c.door_clear_m - 1e-9);
      }
      switch (p.kind) {
        case FurnitureKind::kTable:
          ++tables;
          EXPECT_EQ(p.box_W.max.z(), kTableHeightM);
          break;
        case FurnitureKind::kShelf:
          ++shelves;
          EXPECT_EQ(p.box_W.max.z(), kShelfHeightM);
          EXPECT_NEAR(std::min(p.box_W.size().x(), p.box_W.size().y()), kShelfDepthM, 1e-9);
          break;
        case FurnitureKind::kRubble:
          ++rubble;
          EXPECT_GE(p.box_W.max.z(), kRubbleMinHeightM);
          EXPECT_LE(p.box_W.max.z(), kRubbleMaxHeightM);
          break;
        case FurnitureKind::kCounter:
          ADD_FAILURE() << "a counter on a floor with counters_per_room 0";
          break;
      }
    }
    // No solid overlaps another (walls touch, furniture stands apart).
    testutil::expectNoOverlaps(b.wall_boxes_W);
    EXPECT_EQ(b.wall_boxes_W.size() - b.furniture.size() > 10, true);
  }
  // Ten floors of ~12 rooms: each kind appears, and most rubble fits.
  EXPECT_GT(tables, 20u);
  EXPECT_GT(shelves, 20u);
  EXPECT_GT(rubble, 40u);
}

// Office floors: doors of seeded widths in [door_width_m, door_width_max_m], counters along the
// walls; the rooms and door places stay those of the floor with one width.
TEST(Building, OfficeDoorsDrawTheirWidthsAndCountersStandAlongWalls) {
  size_t counters = 0;
  double narrowest = 1e9, widest = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    BuildingConfig c = config(seed);
    c.corridor_width_m = 1.8;
    c.door_width_m = 0.8;
    c.min_room_m = 2.5;
    c.max_room_m = 5.2;
    c.clearance_m = 0.35;
    c.door_clear_m = 0.6;
    const Building one_width = generateBuilding(c);
    c.door_width_max_m = 1.0;
    c.counters_per_room = 1;
    const Building b = generateBuilding(c);
    ASSERT_EQ(b.rooms.size(), one_width.rooms.size());
    for (size_t r = 0; r < b.rooms.size(); ++r) {
      EXPECT_EQ(b.rooms[r].box_W.min, one_width.rooms[r].box_W.min);
      EXPECT_EQ(b.rooms[r].box_W.max, one_width.rooms[r].box_W.max);
    }
    ASSERT_EQ(b.doors.size(), one_width.doors.size());
    for (const BuildingDoor& d : b.doors) {
      const double width = std::max(d.opening_W.size().x(), d.opening_W.size().y());
      if (d.entrance) {
        EXPECT_NEAR(width, c.door_width_m, 1e-9);
        continue;
      }
      EXPECT_GE(width, c.door_width_m - 1e-9);
      EXPECT_LE(width, c.door_width_max_m + 1e-9);
      narrowest = std::min(narrowest, width);
      widest = std::max(widest, width);
    }
    for (const FurniturePiece& p : b.furniture) {
      if (p.kind != FurnitureKind::kCounter) continue;
      ++counters;
      EXPECT_EQ(p.box_W.min.z(), 0.0);
      EXPECT_EQ(p.box_W.max.z(), kCounterHeightM);
      EXPECT_NEAR(std::min(p.box_W.size().x(), p.box_W.size().y()), kCounterDepthM, 1e-9);
      // Its back kFurnitureGapM from one of its room's walls.
      const AlignedBox& room = b.rooms[p.room].box_W;
      const double gap = std::min({p.box_W.min.x() - room.min.x(), room.max.x() - p.box_W.max.x(),
                                   p.box_W.min.y() - room.min.y(), room.max.y() - p.box_W.max.y()});
      EXPECT_NEAR(gap, kFurnitureGapM, 1e-9);
      for (const BuildingDoor& d : b.doors) {
        EXPECT_GE(rectDistance(p.box_W, d.opening_W), c.door_clear_m - 1e-9);
      }
    }
    testutil::expectNoOverlaps(b.wall_boxes_W);
  }
  EXPECT_LT(narrowest, 0.85);  // The range is drawn from, not one width.
  EXPECT_GT(widest, 0.95);
  EXPECT_GT(counters, 40u);  // Most rooms of ten floors fit theirs.
}

// A small drone (0.2 m, 0.1 m voxels, 0.05 m ESDF margin) reaches every room of an office floor
// on the fairness checks' flight space, through doors of 0.8 - 1.0 m.
TEST(Building, ASmallDroneReachesEveryOfficeRoom) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    Scenario s = scene("{seed: " + std::to_string(seed) +
                       ", corridor_width_m: 1.8, door_width_m: 0.8, door_width_max_m: 1.0, "
                       "counters_per_room: 1, min_room_m: 2.5, max_room_m: 5.2, clearance_m: "
                       "0.35, door_clear_m: 0.6}");
    s.vehicle.collision_radius_m = 0.2;
    s.mapper.voxel_size_m = 0.1;
    s.planner.esdf_margin_m = 0.05;
    const Building b = generateBuilding(s.world.building);
    const sim::FlightSpace space(b.mesh_W, s.bounds(), flightSpaceConfig(s));
    const Eigen::Vector3d start(s.start_m[0], s.start_m[1], s.start_m[2]);
    const std::vector<uint8_t> reach = space.reachable(start, {});
    const sim::SolidGrid& g = space.grid();
    for (size_t r = 0; r < b.rooms.size(); ++r) {
      const AlignedBox& room = b.rooms[r].box_W;
      int in_reach = 0;
      for (double y = room.min.y() + 0.05; y < room.max.y(); y += 0.1) {
        for (double x = room.min.x() + 0.05; x < room.max.x(); x += 0.1) {
          const Eigen::Vector3i l =
              (Eigen::Vector3d(x, y, 1.6) / g.voxel_size_m).array().floor().cast<int>().matrix() -
              g.lo;
          in_reach += g.inside(l) && reach[g.linear(l)] != 0;
        }
      }
      EXPECT_GT(in_reach, 100) << "room " << r << " of floor " << seed;
    }
  }
}

TEST(Building, BoundingBoxEqualsTheFootprint) {
  BuildingConfig c = config(3, 2);
  c.width_m = 27.5;
  c.depth_m = 16.0;
  c.height_m = 3.0;
  AlignedBox box = generateBuilding(c).mesh_W.bounds();
  EXPECT_NEAR(box.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(box.min.y(), 0.0, 1e-6);
  EXPECT_NEAR(box.min.z(), -kFloorThicknessM, 1e-6);
  EXPECT_NEAR(box.max.x(), 27.5, 1e-5);
  EXPECT_NEAR(box.max.y(), 16.0, 1e-5);
  EXPECT_NEAR(box.max.z(), 3.0, 1e-6);
  c.floor = false;
  box = generateBuilding(c).mesh_W.bounds();
  EXPECT_NEAR(box.min.z(), 0.0, 1e-6);
  EXPECT_NEAR(box.max.x(), 27.5, 1e-5);
  // The defaults: about 20 x 15 x 2.5 m.
  box = generateBuilding(BuildingConfig{}).mesh_W.bounds();
  EXPECT_NEAR(box.max.x(), 20.0, 1e-5);
  EXPECT_NEAR(box.max.y(), 15.0, 1e-5);
  EXPECT_NEAR(box.max.z(), 2.5, 1e-6);
}

TEST(Building, EveryFaceIsExposedAndWoundOutward) {
  // Just outside a face (along its normal) is free; just inside is a solid. A face between two
  // touching solids, or wound inward, fails one of the two.
  for (bool floor : {true, false}) {
    BuildingConfig c = config(5);
    c.floor = floor;
    const Building b = generateBuilding(c);
    std::vector<AlignedBox> solids = b.wall_boxes_W;
    if (floor) solids.push_back(b.floor_box_W);
    const auto& m = b.mesh_W;
    ASSERT_GT(m.triangles.size(), 500u);
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      const Eigen::Vector3d p0 = m.vertices[m.triangles[t][0]].cast<double>();
      const Eigen::Vector3d p1 = m.vertices[m.triangles[t][1]].cast<double>();
      const Eigen::Vector3d p2 = m.vertices[m.triangles[t][2]].cast<double>();
      const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0).normalized();
      const Eigen::Vector3d mid = (p0 + p1 + p2) / 3.0;
      bool out = false, in = false;
      for (const AlignedBox& s : solids) {
        out = out || strictlyInside(s, mid + 1e-3 * n);
        in = in || strictlyInside(s, mid - 1e-3 * n);
      }
      ASSERT_FALSE(out) << "triangle " << t << " faces into a solid (floor " << floor << ")";
      ASSERT_TRUE(in) << "triangle " << t << " has no solid behind it (floor " << floor << ")";
    }
  }
}

TEST(Building, InvalidConfigsNameTheField) {
  const std::pair<std::string, void (*)(BuildingConfig&)> cases[] = {
      {"width_m", [](BuildingConfig& c) { c.width_m = 5; }},
      {"depth_m", [](BuildingConfig& c) { c.depth_m = 6; }},
      {"height_m", [](BuildingConfig& c) { c.height_m = 0; }},
      {"wall_m", [](BuildingConfig& c) { c.wall_m = -0.1; }},
      {"corridor_width_m", [](BuildingConfig& c) { c.corridor_width_m = 1.0; }},
      {"door_width_m", [](BuildingConfig& c) { c.door_width_m = 1.0; }},
      {"door_width_max_m", [](BuildingConfig& c) { c.door_width_max_m = 1.5; }},
      {"door_width_max_m", [](BuildingConfig& c) { c.door_width_max_m = 2.6; }},
      {"min_room_m", [](BuildingConfig& c) { c.door_width_max_m = 2.4, c.min_room_m = 2.7; }},
      {"min_room_m", [](BuildingConfig& c) { c.min_room_m = 1.5; }},
      {"max_room_m", [](BuildingConfig& c) { c.max_room_m = 5.0; }},
      {"cross_corridors", [](BuildingConfig& c) { c.cross_corridors = -1; }},
      {"width_m", [](BuildingConfig& c) { c.cross_corridors = 4; }},
      {"connecting_doors", [](BuildingConfig& c) { c.connecting_doors = 1.5; }},
      {"furniture_per_room", [](BuildingConfig& c) { c.furniture_per_room = -1; }},
      {"counters_per_room", [](BuildingConfig& c) { c.counters_per_room = 101; }},
      {"furniture_min_m", [](BuildingConfig& c) { c.furniture_min_m = 0; }},
      {"furniture_max_m", [](BuildingConfig& c) { c.furniture_max_m = 0.5; }},
      {"rubble", [](BuildingConfig& c) { c.rubble = -2; }},
      {"clearance_m", [](BuildingConfig& c) { c.clearance_m = -1; }},
      {"door_clear_m", [](BuildingConfig& c) { c.door_clear_m = -1; }},
  };
  EXPECT_TRUE(BuildingConfig{}.isValid(nullptr));
  for (const auto& [field, breakIt] : cases) {
    BuildingConfig c;
    breakIt(c);
    std::string why;
    EXPECT_FALSE(c.isValid(&why)) << field;
    EXPECT_EQ(why.substr(0, field.size() + 1), field + ":") << why;
    EXPECT_THROW(generateBuilding(c), InputError) << field;
  }
}

TEST(Building, IsAWorldTypeOfScenarios) {
  const Scenario s = scene("{seed: 4, rubble: 2}");
  EXPECT_EQ(s.world.building.seed, 4u);
  const LoadedWorld w = loadWorld(s);
  const Building b = generateBuilding(s.world.building);
  EXPECT_EQ(w.world_mesh_W.vertices, b.mesh_W.vertices);
  EXPECT_EQ(w.wall_boxes_W.size(), b.wall_boxes_W.size());
  // A bad value names its key; a building section for another type is an error.
  try {
    scene("{door_width_m: 0.5}");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.building.door_width_m"), std::string::npos)
        << e.what();
  }
  try {
    parseScenario("name: b\nworld: {type: maze, building: {seed: 3}}\n", "b.yaml", "/nowhere");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.building: has no effect for world type maze"),
              std::string::npos)
        << e.what();
  }
  // A start inside a piece of furniture or a wall is an error (the boxes are checked).
  const AlignedBox& wall = b.wall_boxes_W.front();
  const Eigen::Vector3d in = wall.center();
  EXPECT_THROW(parseScenario("name: b\nworld: {type: building, building: {seed: 4, rubble: 2}}\n"
                             "bounds_max_m: [20, 15, 2.5]\nstart_m: [" +
                                 std::to_string(in.x()) + ", " + std::to_string(in.y()) + ", " +
                                 std::to_string(in.z()) + "]\n",
                             "b.yaml", "/nowhere"),
               InputError);
}

TEST(Building, FourPeopleArePlacedFairly) {
  Scenario s = scene("{seed: 2}");
  PlacementConfig pc;
  pc.people = 4;
  pc.seed = 3;
  pc.candidate_pitch_m = 0.5;  // Coarser than the default: the test stays quick.
  s.objects = placePeople(s, pc);
  ASSERT_EQ(s.objects.size(), 4u);
  const WorldSummary summary = describeWorld(s, loadWorld(s));
  for (const std::string& w : summary.warnings) ADD_FAILURE() << w;
}

TEST(Building, TheShippedFloorsValidateWithoutWarnings) {
  for (const char* file : {"building_floor.yaml", "office/office_a.yaml", "office/office_b.yaml",
                           "office/office_c.yaml"}) {
    const Scenario s = loadScenario(std::string(OOE_SOURCE_DIR) + "/scenarios/" + file);
    EXPECT_EQ(s.world.type, "building");
    ASSERT_EQ(s.objects.size(), 4u) << file;
    const WorldSummary summary = describeWorld(s, loadWorld(s));
    for (const std::string& w : summary.warnings) ADD_FAILURE() << file << ": " << w;
  }
}

}  // namespace
}  // namespace ooe::worlds
