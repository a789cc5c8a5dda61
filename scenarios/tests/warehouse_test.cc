// Warehouse generator: determinism, extent, rack rows and aisles as configured, pallets that leave
// every aisle passable, every aisle flown end to end on the fairness checks' flight space, the free
// start band, outward faces, config validation, the scenario world type and the shipped scenarios.
#include "ooe/worlds/warehouse.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ooe/common/status.h"
#include "ooe/scenarios/placement.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/scenarios/tests/placement_check.h"
#include "ooe/sim/flight_space.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/objects.h"
#include "ooe/worlds/tests/box_util.h"
#include "ooe/worlds/walled_floor.h"

namespace ooe::worlds::warehouse_test {

using scenarios::describeWorld;
using scenarios::flightSpaceConfig;
using scenarios::LoadedWorld;
using scenarios::loadScenario;
using scenarios::loadWorld;
using scenarios::ObjectSpec;
using scenarios::parseScenario;
using scenarios::Scenario;
using scenarios::WorldSummary;
namespace {

using scenarios::testutil::expectPeoplePlacedOutside;
using testutil::expectFacesExposedAndOutward;
using testutil::overlapVolume;
using testutil::sightline;

WarehouseConfig config(uint64_t seed, int cross = 1) {
  WarehouseConfig c;
  c.seed = seed;
  c.cross_aisles = cross;
  return c;
}

// A warehouse scenario with the paper's planner: bounds on the footprint, start in the start band.
Scenario scene(const std::string& warehouse, double width_m = 30, double depth_m = 20) {
  const std::string yaml =
      "name: w\nclasses: [person]\nworld: {type: warehouse, warehouse: " + warehouse +
      "}\nbounds_max_m: [" + std::to_string(width_m) + ", " + std::to_string(depth_m) +
      ", 2.5]\nstart_m: [1.7, " + std::to_string(depth_m / 2) + ", 1.2]\n";
  return parseScenario(yaml, "w.yaml", "/nowhere");
}

// The x spans of the rack segments (between the bands and cross aisles).
std::vector<std::pair<double, double>> segments(const Warehouse& w) {
  const WarehouseConfig& c = w.config;
  std::vector<std::pair<double, double>> out;
  double x = c.wall_m + c.start_aisle_m;
  for (const AlignedBox& a : w.cross_aisles_W) {
    out.emplace_back(x, a.min.x());
    x = a.max.x();
  }
  out.emplace_back(x, c.width_m - c.wall_m - c.end_aisle_m);
  return out;
}

TEST(Warehouse, SameSeedGivesIdenticalMeshOtherSeedAnother) {
  const Warehouse a = generateWarehouse(config(7)), b = generateWarehouse(config(7));
  EXPECT_EQ(a.mesh_W.vertices, b.mesh_W.vertices);
  EXPECT_EQ(a.mesh_W.triangles, b.mesh_W.triangles);
  EXPECT_EQ(a.mesh_W.normals, b.mesh_W.normals);
  EXPECT_EQ(a.wall_boxes_W.size(), b.wall_boxes_W.size());
  EXPECT_GT(a.mesh_W.triangles.size(), 250u);
  const Warehouse c = generateWarehouse(config(8));
  EXPECT_NE(a.mesh_W.vertices, c.mesh_W.vertices);
  // More pallets leave the racks as they were (a stream per stage).
  WarehouseConfig more = config(7);
  more.pallets = 12;
  const Warehouse d = generateWarehouse(more);
  ASSERT_EQ(d.racks.size(), a.racks.size());
  for (size_t i = 0; i < a.racks.size(); ++i) {
    EXPECT_EQ(d.racks[i].box_W.min, a.racks[i].box_W.min);
    EXPECT_EQ(d.racks[i].box_W.max, a.racks[i].box_W.max);
  }
}

TEST(Warehouse, BoundingBoxEqualsTheFootprint) {
  AlignedBox box = generateWarehouse(WarehouseConfig{}).mesh_W.bounds();
  EXPECT_NEAR(box.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(box.min.y(), 0.0, 1e-6);
  EXPECT_NEAR(box.min.z(), -kFloorThicknessM, 1e-6);
  EXPECT_NEAR(box.max.x(), 30.0, 1e-5);
  EXPECT_NEAR(box.max.y(), 20.0, 1e-5);
  EXPECT_NEAR(box.max.z(), 2.5, 1e-6);
  WarehouseConfig c = config(3, 2);
  c.width_m = 41.5;
  c.depth_m = 17.0;
  c.height_m = 3.0;
  c.floor = false;
  box = generateWarehouse(c).mesh_W.bounds();
  EXPECT_NEAR(box.min.z(), 0.0, 1e-6);
  EXPECT_NEAR(box.max.x(), 41.5, 1e-5);
  EXPECT_NEAR(box.max.y(), 17.0, 1e-5);
  EXPECT_NEAR(box.max.z(), 3.0, 1e-6);
}

TEST(Warehouse, RackRowsFormAislesOfTheConfiguredWidth) {
  double shortest = 1e9, longest = 0, lowest = 1e9, highest = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    for (int cross : {0, 1, 2}) {
      const Warehouse w = generateWarehouse(config(seed, cross));
      const WarehouseConfig& c = w.config;
      // The defaults: 19.6 m between the walls hold 5 rows of 1 m and 6 aisles of 2.433 m.
      ASSERT_EQ(w.rows, 5);
      EXPECT_NEAR(w.aisle_clear_m, (20.0 - 0.4 - 5.0) / 6, 1e-9);
      ASSERT_EQ(w.aisles_W.size(), 6u);
      EXPECT_EQ(w.cross_aisles_W.size(), static_cast<size_t>(cross));
      for (size_t i = 0; i < w.aisles_W.size(); ++i) {
        EXPECT_GE(w.aisles_W[i].size().y(), c.aisle_width_m);
        EXPECT_NEAR(w.aisles_W[i].size().x(), 30.0 - 0.4, 1e-9);  // Wall to wall: 29.6 m long.
      }
      for (const AlignedBox& a : w.cross_aisles_W) EXPECT_NEAR(a.size().x(), 2.4, 1e-9);
      const auto segs = segments(w);
      for (const auto& [s0, s1] : segs) EXPECT_GE(s1 - s0, c.rack_min_length_m - 1e-9);
      // Racks: in their row, in a segment, of the configured size, apart by the configured gaps.
      std::vector<std::vector<const WarehouseRack*>> by_row(w.rows);
      for (const WarehouseRack& r : w.racks) {
        by_row[r.row].push_back(&r);
        const double y0 = c.wall_m + w.aisle_clear_m + r.row * (1.0 + w.aisle_clear_m);
        EXPECT_NEAR(r.box_W.min.y(), y0, 1e-9);
        EXPECT_NEAR(r.box_W.size().y(), c.rack_depth_m, 1e-9);
        EXPECT_EQ(r.box_W.min.z(), 0.0);
        EXPECT_GE(r.box_W.max.z(), c.rack_min_height_m);
        EXPECT_LE(r.box_W.max.z(), c.rack_max_height_m);
        EXPECT_GE(r.box_W.size().x(), c.rack_min_length_m - 1e-9);
        EXPECT_LE(r.box_W.size().x(), c.rack_max_length_m + 1e-9);
        bool in_segment = false;
        for (const auto& [s0, s1] : segs)
          in_segment = in_segment || (r.box_W.min.x() >= s0 - 1e-9 && r.box_W.max.x() <= s1 + 1e-9);
        EXPECT_TRUE(in_segment) << "seed " << seed;
        shortest = std::min(shortest, r.box_W.size().x());
        longest = std::max(longest, r.box_W.size().x());
        lowest = std::min(lowest, r.box_W.max.z());
        highest = std::max(highest, r.box_W.max.z());
      }
      for (const auto& row : by_row) {
        ASSERT_GE(row.size(), static_cast<size_t>(cross + 1));
        // Each segment's first rack starts at the segment, so a cross aisle is exactly its width.
        for (const auto& [s0, s1] : segs) {
          bool starts = false;
          for (const WarehouseRack* r : row)
            starts = starts || std::fabs(r->box_W.min.x() - s0) < 1e-9;
          EXPECT_TRUE(starts);
        }
        for (size_t i = 0; i + 1 < row.size(); ++i) {
          const double gap = row[i + 1]->box_W.min.x() - row[i]->box_W.max.x();
          EXPECT_GE(gap, c.rack_gap_min_m - 1e-9);
          bool across = false;  // Or a cross aisle lies between them.
          for (const AlignedBox& a : w.cross_aisles_W)
            across = across || (a.min.x() >= row[i]->box_W.max.x() - 1e-9 &&
                                a.max.x() <= row[i + 1]->box_W.min.x() + 1e-9);
          if (!across) {
            EXPECT_LE(gap, c.rack_gap_max_m + 1e-9);
          }
        }
      }
    }
  }
  // Seeded variation over the defaults' ranges.
  EXPECT_LT(shortest, 4.0);
  EXPECT_GT(longest, 7.0);
  EXPECT_LT(lowest, 2.1);
  EXPECT_GT(highest, 2.3);
}

TEST(Warehouse, SolidsStandApartAndOutOfBandsAndCrossAisles) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Warehouse w = generateWarehouse(config(seed, seed % 3 == 0 ? 2 : 1));
    const auto& boxes = w.wall_boxes_W;
    ASSERT_EQ(boxes.size(), 4 + w.racks.size() + w.pallets.size());
    for (size_t i = 0; i < boxes.size(); ++i) {
      for (size_t j = i + 1; j < boxes.size(); ++j) {
        ASSERT_LT(overlapVolume(boxes[i], boxes[j]), 1e-12) << i << " " << j;
        // Walls meet each other; racks and pallets touch nothing.
        if (j < 4) continue;
        EXPECT_GT(distanceXy(boxes[i], boxes[j]), 0.04) << i << " " << j;
      }
      if (i < 4) continue;
      // Racks may reach a band's or a cross aisle's edge, never into it.
      EXPECT_LT(overlapVolume(boxes[i], w.start_band_W), 1e-12) << "seed " << seed;
      for (const AlignedBox& a : w.cross_aisles_W) EXPECT_LT(overlapVolume(boxes[i], a), 1e-12);
      EXPECT_LE(boxes[i].max.x(), 30.0 - 0.2 - w.config.end_aisle_m + 1e-9);
    }
  }
}

TEST(Warehouse, PalletsLeaveEveryAislePassable) {
  size_t pallets = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    WarehouseConfig c = config(seed);
    c.pallets = 12;
    const Warehouse w = generateWarehouse(c);
    pallets += w.pallets.size();
    for (size_t i = 0; i < w.pallets.size(); ++i) {
      const WarehousePallet& p = w.pallets[i];
      const AlignedBox& aisle = w.aisles_W[p.aisle];
      EXPECT_GE(p.box_W.max.z(), kPalletMinHeightM);
      EXPECT_LE(p.box_W.max.z(), kPalletMaxHeightM);
      EXPECT_GE(p.box_W.size().x(), kPalletMinLengthM - 1e-9);
      EXPECT_LE(p.box_W.size().x(), kPalletMaxLengthM + 1e-9);
      EXPECT_GE(p.box_W.min.y(), aisle.min.y() + kPalletGapM - 1e-9);
      EXPECT_LE(p.box_W.max.y(), aisle.max.y() - kPalletGapM + 1e-9);
      // Against one side, leaving 2 * clearance_m + 0.2 m beside it.
      const bool south = std::fabs(p.box_W.min.y() - aisle.min.y() - kPalletGapM) < 1e-9;
      const bool north = std::fabs(p.box_W.max.y() - aisle.max.y() + kPalletGapM) < 1e-9;
      EXPECT_TRUE(south || north);
      EXPECT_GE(aisle.size().y() - p.box_W.size().y() - kPalletGapM,
                2 * c.clearance_m + 0.2 - 1e-9);
      bool in_segment = false;
      for (const auto& [s0, s1] : segments(w))
        in_segment = in_segment || (p.box_W.min.x() >= s0 - 1e-9 && p.box_W.max.x() <= s1 + 1e-9);
      EXPECT_TRUE(in_segment);
      // At most one pallet narrows an aisle at any x.
      for (size_t j = i + 1; j < w.pallets.size(); ++j) {
        const WarehousePallet& q = w.pallets[j];
        if (q.aisle != p.aisle) continue;
        const double apart =
            std::max(q.box_W.min.x() - p.box_W.max.x(), p.box_W.min.x() - q.box_W.max.x());
        EXPECT_GE(apart, 2 * c.clearance_m - 1e-9);
      }
    }
  }
  EXPECT_GT(pallets, 200u);  // 30 halls of 12 tried: most fit.
}

TEST(Warehouse, EveryAisleIsFlownEndToEndOnTheFlightSpace) {
  // The defaults, two cross aisles and a crowded hall.
  const std::string cases[] = {"{seed: 1}", "{seed: 2, cross_aisles: 2}",
                               "{seed: 3, pallets: 20, rack_gap_max_m: 3.0}"};
  for (const std::string& warehouse : cases) {
    const Scenario s = scene(warehouse);
    const Warehouse w = generateWarehouse(s.world.warehouse);
    const sim::FlightSpace space(w.mesh_W, s.bounds(), flightSpaceConfig(s));
    const Eigen::Vector3d start(s.start_m[0], s.start_m[1], s.start_m[2]);
    const std::vector<uint8_t> reach = space.reachable(start, {});
    const sim::SolidGrid& g = space.grid();
    auto reached = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3i l = (p / g.voxel_size_m).array().floor().cast<int>().matrix() - g.lo;
      return g.inside(l) && reach[g.linear(l)] != 0;
    };
    // Along each aisle, every 0.1 m from wall to wall, some point of its cross-section is reached.
    for (size_t a = 0; a < w.aisles_W.size(); ++a) {
      const AlignedBox& aisle = w.aisles_W[a];
      int blocked = 0;
      const double end_m = flightSpaceConfig(s).world_clearance_m + 0.05;  // From the end walls.
      for (double x = aisle.min.x() + end_m; x < aisle.max.x() - end_m; x += 0.1) {
        bool any = false;
        for (double y = aisle.min.y() + 0.05; y < aisle.max.y() && !any; y += 0.1)
          for (double z = 0.55; z < 2.25 && !any; z += 0.1) any = reached({x, y, z});
        blocked += !any;
      }
      EXPECT_EQ(blocked, 0) << "aisle " << a << " of " << warehouse;
    }
    // And all of the hall's flight space: no pockets.
    int flyable = 0, in_reach = 0;
    for (double z = s.planner.floor_m + 0.05; z < s.planner.ceiling_m; z += 0.2) {
      for (double y = 0.05; y < 20.0; y += 0.1) {
        for (double x = 0.05; x < 30.0; x += 0.1) {
          const Eigen::Vector3d p(x, y, z);
          if (!space.flyable(p)) continue;
          ++flyable;
          in_reach += reached(p);
        }
      }
    }
    EXPECT_GT(flyable, 100000) << warehouse;
    EXPECT_EQ(in_reach, flyable) << warehouse;
  }
}

TEST(Warehouse, TheStartBandIsFreeForEverySeed) {
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    WarehouseConfig c = config(seed, static_cast<int>(seed % 3));
    c.pallets = 20;
    const Warehouse w = generateWarehouse(c);
    EXPECT_NEAR(w.start_band_W.min.x(), c.wall_m, 1e-12);
    EXPECT_NEAR(w.start_band_W.max.x(), c.wall_m + c.start_aisle_m, 1e-12);
    for (size_t i = 4; i < w.wall_boxes_W.size(); ++i)
      ASSERT_LT(overlapVolume(w.wall_boxes_W[i], w.start_band_W), 1e-12) << "seed " << seed;
    // The documented start, (wall_m + start_aisle_m / 2, depth_m / 2, 1.2): 1.5 m from the west
    // wall and every rack, 1.2 m above the floor.
    const Eigen::Vector3d start(c.wall_m + c.start_aisle_m / 2, c.depth_m / 2, 1.2);
    EXPECT_GE(distanceToMesh(w.mesh_W, start), 1.2 - 1e-6) << "seed " << seed;
  }
}

TEST(Warehouse, EveryFaceIsExposedAndWoundOutward) {
  // Just outside a face (along its normal) is free; just inside is a solid. A face between two
  // touching solids, or wound inward, fails one of the two. Points near each corner and the middle
  // of every triangle; the floor's top is one face under everything standing on it (whose bottoms
  // are not emitted), so only its inside is checked.
  for (bool floor : {true, false}) {
    WarehouseConfig c = config(5, 2);
    c.floor = floor;
    c.pallets = 10;
    const Warehouse w = generateWarehouse(c);
    ASSERT_GT(w.pallets.size(), 3u);
    std::vector<AlignedBox> solids = w.wall_boxes_W;
    if (floor) solids.push_back(w.floor_box_W);
    expectFacesExposedAndOutward(w.mesh_W, solids, floor);
  }
}

TEST(Warehouse, InvalidConfigsNameTheField) {
  const std::pair<std::string, void (*)(WarehouseConfig&)> cases[] = {
      {"width_m", [](WarehouseConfig& c) { c.width_m = 0; }},
      {"width_m", [](WarehouseConfig& c) { c.cross_aisles = 4; }},
      {"depth_m", [](WarehouseConfig& c) { c.depth_m = 5; }},
      {"height_m", [](WarehouseConfig& c) { c.height_m = -1; }},
      {"wall_m", [](WarehouseConfig& c) { c.wall_m = 0; }},
      {"aisle_width_m", [](WarehouseConfig& c) { c.aisle_width_m = 1.9; }},
      {"aisle_width_m", [](WarehouseConfig& c) { c.clearance_m = 1.2; }},
      {"cross_aisles", [](WarehouseConfig& c) { c.cross_aisles = -1; }},
      {"cross_aisle_width_m", [](WarehouseConfig& c) { c.cross_aisle_width_m = 1.0; }},
      {"start_aisle_m", [](WarehouseConfig& c) { c.start_aisle_m = 0.5; }},
      {"end_aisle_m", [](WarehouseConfig& c) { c.end_aisle_m = 0.0; }},
      {"rack_depth_m", [](WarehouseConfig& c) { c.rack_depth_m = 0; }},
      {"rack_min_length_m", [](WarehouseConfig& c) { c.rack_min_length_m = -1; }},
      {"rack_max_length_m", [](WarehouseConfig& c) { c.rack_max_length_m = 2.0; }},
      {"rack_min_height_m", [](WarehouseConfig& c) { c.rack_min_height_m = 0; }},
      {"rack_max_height_m", [](WarehouseConfig& c) { c.rack_max_height_m = 2.6; }},
      {"rack_gap_min_m", [](WarehouseConfig& c) { c.rack_gap_min_m = 0; }},
      {"rack_gap_max_m", [](WarehouseConfig& c) { c.rack_gap_max_m = 0.3; }},
      {"pallets", [](WarehouseConfig& c) { c.pallets = -1; }},
      {"clearance_m", [](WarehouseConfig& c) { c.clearance_m = -0.1; }},
  };
  EXPECT_TRUE(WarehouseConfig{}.isValid(nullptr));
  for (const auto& [field, breakIt] : cases) {
    WarehouseConfig c;
    breakIt(c);
    std::string why;
    EXPECT_FALSE(c.isValid(&why)) << field;
    EXPECT_EQ(why.substr(0, field.size() + 1), field + ":") << why;
    EXPECT_THROW(generateWarehouse(c), InputError) << field;
  }
}

TEST(Warehouse, IsAWorldTypeOfScenarios) {
  const Scenario s = scene("{seed: 4, pallets: 3}");
  EXPECT_EQ(s.world.warehouse.seed, 4u);
  const LoadedWorld w = loadWorld(s);
  const Warehouse g = generateWarehouse(s.world.warehouse);
  EXPECT_EQ(w.world_mesh_W.vertices, g.mesh_W.vertices);
  EXPECT_EQ(w.wall_boxes_W.size(), g.wall_boxes_W.size());
  ASSERT_EQ(w.notes.size(), 1u);
  EXPECT_EQ(w.notes[0].rfind("warehouse: 5 rack rows, ", 0), 0u) << w.notes[0];
  // A bad value names its key; a warehouse section for another type is an error.
  try {
    scene("{aisle_width_m: 1.5}");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.warehouse.aisle_width_m"), std::string::npos)
        << e.what();
  }
  try {
    parseScenario("name: w\nworld: {type: maze, warehouse: {seed: 3}}\n", "w.yaml", "/nowhere");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.warehouse: has no effect for world type maze"),
              std::string::npos)
        << e.what();
  }
  // A start inside a rack is an error (the boxes are checked).
  const Eigen::Vector3d in = g.racks.front().box_W.center();
  EXPECT_THROW(parseScenario("name: w\nworld: {type: warehouse, warehouse: {seed: 4, pallets: "
                             "3}}\nbounds_max_m: [30, 20, 2.5]\nstart_m: [" +
                                 std::to_string(in.x()) + ", " + std::to_string(in.y()) + ", " +
                                 std::to_string(in.z()) + "]\n",
                             "w.yaml", "/nowhere"),
               InputError);
}

// Placement seeds 1 .. kPlacementSeeds.
class WarehousePlacement : public ::testing::TestWithParam<uint64_t> {};

TEST_P(WarehousePlacement, PeopleArePlacedFairlyNeverInsideARack) {
  // A rack is thicker than a person: its inside is enclosed by its faces' voxels, not solid, and
  // placement must keep people out of it by the world's boxes.
  const Scenario s = scene("{seed: 1}");
  const Warehouse w = generateWarehouse(s.world.warehouse);
  expectPeoplePlacedOutside(s, w.wall_boxes_W, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Seeds, WarehousePlacement,
                         ::testing::Range<uint64_t>(1, scenarios::testutil::kPlacementSeeds + 1));

TEST(Warehouse, TheShippedScenariosValidateWithoutWarnings) {
  for (const char* name : {"warehouse_a", "warehouse_b", "warehouse_c"}) {
    const Scenario s =
        loadScenario(std::string(OOE_SOURCE_DIR) + "/scenarios/long_sight/" + name + ".yaml");
    EXPECT_EQ(s.world.type, "warehouse");
    ASSERT_EQ(s.objects.size(), 4u) << name;
    const LoadedWorld w = loadWorld(s);
    const WorldSummary summary = describeWorld(s, w);
    for (const std::string& warning : summary.warnings) ADD_FAILURE() << name << ": " << warning;
    // Each person can be seen from 8 m or more along an aisle (at 1.2 m, over every pallet).
    for (const ObjectSpec& o : s.objects) {
      const Eigen::Vector3d p(o.position_m[0], o.position_m[1], 1.2);
      double longest = 0;
      for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                       Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, -1, 0)})
        longest = std::max(longest, sightline(w.wall_boxes_W, p, d));
      EXPECT_GE(longest, 8.0) << name << " " << o.id;
    }
  }
}

}  // namespace
}  // namespace ooe::worlds::warehouse_test
