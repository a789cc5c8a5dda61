#include "ooe/sim/flight_space.h"

#include <gtest/gtest.h>

#include "ooe/sim/tests/test_meshes.h"

namespace ooe::sim {
namespace {

using testing::appendMesh;
using testing::makeBox;

// A closed corridor 10 m long (x) and `width` m wide (y), walls 2.5 m high, a floor at z = 0.
TriangleMesh corridor(double width) {
  TriangleMesh world;
  appendMesh(&world, makeBox({-0.2, -0.2, -0.2}, {10.2, width + 0.2, 0}));
  appendMesh(&world, makeBox({-0.2, -0.2, 0}, {0, width + 0.2, 2.5}));
  appendMesh(&world, makeBox({10, -0.2, 0}, {10.2, width + 0.2, 2.5}));
  appendMesh(&world, makeBox({-0.2, -0.2, 0}, {10.2, 0, 2.5}));
  appendMesh(&world, makeBox({-0.2, width, 0}, {10.2, width + 0.2, 2.5}));
  return world;
}

size_t count(const std::vector<uint8_t>& v) {
  size_t n = 0;
  for (uint8_t x : v) n += x;
  return n;
}

TEST(FlightSpace, ClearanceFromTheWallsIsTheTrueDistance) {
  const FlightSpace fs(corridor(2.0), AlignedBox{{0, 0, 0}, {10, 2, 2.5}}, FlightSpaceConfig{});
  // Mid-corridor, 1 m from either side wall; 0.5 m above the floor; within a voxel (0.1 m).
  EXPECT_NEAR(fs.worldDistance({5.05, 1.05, 1.25}), 0.95, 0.1);
  EXPECT_NEAR(fs.worldDistance({5.05, 0.35, 1.25}), 0.35, 0.1);
  EXPECT_NEAR(fs.worldDistance({0.55, 1.05, 1.25}), 0.55, 0.1);
  EXPECT_EQ(fs.worldDistance({5.05, -0.1, 1.25}), 0.0);  // In the wall.
  // The flyable band: at least 0.6 m from the walls, between 0.5 and 2.25 m high.
  EXPECT_TRUE(fs.flyable({5.05, 1.05, 1.25}));
  EXPECT_FALSE(fs.flyable({5.05, 0.45, 1.25}));
  EXPECT_FALSE(fs.flyable({5.05, 1.05, 0.35}));
  EXPECT_FALSE(fs.flyable({5.05, 1.05, 2.35}));
  // Reachable volume: x in [0.6, 9.4], y in [0.6, 1.4], z in [0.5, 2.25], less a voxel per side
  // (distances run between voxel centres): 8.8 x 0.8 x 1.75 = 12.3 m^3 at most.
  const double v =
      static_cast<double>(count(fs.reachable({1.05, 1.05, 1.25}, {}))) * fs.voxelVolume();
  EXPECT_GT(v, 0.7 * 12.3);
  EXPECT_LE(v, 12.3 + 1e-9);
}

TEST(FlightSpace, APersonMidCorridorClosesIt) {
  const FlightSpace fs(corridor(2.0), AlignedBox{{0, 0, 0}, {10, 2, 2.5}}, FlightSpaceConfig{});
  // 0.5 x 0.5 x 1.75 m in the middle: 0.75 m to either wall, less than the 0.8 m kept from it,
  // and too tall to pass over under the ceiling.
  const AlignedBox person{{4.75, 0.75, 0}, {5.25, 1.25, 1.75}};
  const std::vector<double> cut = fs.cutOffVolumes({1.05, 1.05, 1.25}, {person});
  ASSERT_EQ(cut.size(), 1u);
  // Beyond it: x in [6.05, 9.4] of the band, about 3.35 x 0.8 x 1.75 = 4.7 m^3.
  EXPECT_GT(cut[0], 0.6 * 4.7);
  EXPECT_LT(cut[0], 4.7 + 1e-9);
  // Standing against a wall of a 3 m corridor it leaves a way past.
  const FlightSpace wide(corridor(3.0), AlignedBox{{0, 0, 0}, {10, 3, 2.5}}, FlightSpaceConfig{});
  const AlignedBox by_wall{{4.75, 0.0, 0}, {5.25, 0.5, 1.75}};
  EXPECT_EQ(wide.cutOffVolumes({1.05, 1.55, 1.25}, {by_wall}), std::vector<double>{0.0});
  // With another against the opposite wall a 0.4 m gap is left between their keep-outs (y in
  // [1.3, 1.7]): neither closes it. One in the middle of the wide corridor does.
  const AlignedBox other{{4.75, 2.5, 0}, {5.25, 3.0, 1.75}};
  EXPECT_EQ(wide.cutOffVolumes({1.05, 1.55, 1.25}, {by_wall, other}),
            (std::vector<double>{0.0, 0.0}));
  const AlignedBox middle{{4.75, 1.25, 0}, {5.25, 1.75, 1.75}};
  const std::vector<double> both = wide.cutOffVolumes({1.05, 1.55, 1.25}, {by_wall, middle});
  EXPECT_EQ(both[0], 0.0);  // The middle one closes the corridor whether by_wall is there or not.
  EXPECT_GT(both[1], 0.6 * 3.35 * 1.8 * 1.75);
}

// A 6 x 3 m room split at x = 3 by a wall with a door over y in [door_lo, door_hi] (none when
// door_lo >= door_hi).
TriangleMesh twoRooms(double door_lo, double door_hi) {
  TriangleMesh world;
  appendMesh(&world, makeBox({-0.2, -0.2, -0.2}, {6.2, 3.2, 0}));
  appendMesh(&world, makeBox({-0.2, -0.2, 0}, {0, 3.2, 2.5}));
  appendMesh(&world, makeBox({6, -0.2, 0}, {6.2, 3.2, 2.5}));
  appendMesh(&world, makeBox({-0.2, -0.2, 0}, {6.2, 0, 2.5}));
  appendMesh(&world, makeBox({-0.2, 3, 0}, {6.2, 3.2, 2.5}));
  if (door_lo >= door_hi) {
    appendMesh(&world, makeBox({2.9, 0, 0}, {3.1, 3.0, 2.5}));
  } else {
    appendMesh(&world, makeBox({2.9, 0, 0}, {3.1, door_lo, 2.5}));
    appendMesh(&world, makeBox({2.9, door_hi, 0}, {3.1, 3.0, 2.5}));
  }
  return world;
}

TEST(FlightSpace, TheWidestWayToARoomBehindANarrowDoorNamesTheDoor) {
  const AlignedBox bounds{{0, 0, 0}, {6, 3, 2.5}};
  const AlignedBox person{{4.75, 1.25, 0}, {5.25, 1.75, 1.75}};
  const Eigen::Vector3d start(1.05, 1.55, 1.25);
  // A 1.0 m door: the way through it keeps at most 0.5 m from the jambs, less than the 0.6 m
  // the vehicle needs, and that is where the way is narrowest.
  const FlightSpace narrow(twoRooms(1.0, 2.0), bounds, FlightSpaceConfig{});
  EXPECT_FALSE(narrow.reachesNear(narrow.reachable(start, {person}), person, 1.5));
  const FlightSpace::WidestWay w = narrow.widestWay(start, {person}, person, 1.5);
  ASSERT_TRUE(w.found);
  EXPECT_NEAR(w.clearance_m, 0.5, 0.1);
  EXPECT_NEAR(w.narrowest_W.x(), 3.0, 0.15);
  EXPECT_NEAR(w.narrowest_W.y(), 1.5, 0.15);
  // A 1.6 m door leaves 0.8 m: flyable, and the widest way's clearance says so.
  const FlightSpace wide(twoRooms(0.7, 2.3), bounds, FlightSpaceConfig{});
  EXPECT_TRUE(wide.reachesNear(wide.reachable(start, {person}), person, 1.5));
  EXPECT_GE(wide.widestWay(start, {person}, person, 1.5).clearance_m,
            FlightSpaceConfig{}.world_clearance_m);
  // Flight space the bare 0.4 m radius reaches and the 0.6 m clearance does not: the far room's,
  // (6 - 3.1 - 2 x 0.6) x (3 - 2 x 0.6) x 1.75 = 5.4 m^3, within a voxel per side (6.2 m^3).
  const std::vector<FlightSpace::NarrowRegion> past =
      narrow.regionsPastNarrowPassages(start, {}, 0.4);
  ASSERT_FALSE(past.empty());
  EXPECT_GT(past[0].volume_m3, 0.7 * 5.4);
  EXPECT_LT(past[0].volume_m3, 6.2);
  ASSERT_TRUE(past[0].way.found);
  EXPECT_NEAR(past[0].way.clearance_m, 0.5, 0.1);
  EXPECT_NEAR(past[0].way.narrowest_W.x(), 3.0, 0.15);
  EXPECT_TRUE(wide.regionsPastNarrowPassages(start, {}, 0.4).empty());
  // Walled off: no way at any clearance.
  const FlightSpace sealed(twoRooms(0, 0), bounds, FlightSpaceConfig{});
  EXPECT_FALSE(sealed.widestWay(start, {person}, person, 1.5).found);
}

TEST(FlightSpace, BoxesIntersectingTheWorld) {
  const FlightSpace fs(corridor(2.0), AlignedBox{{0, 0, 0}, {10, 2, 2.5}}, FlightSpaceConfig{});
  EXPECT_FALSE(fs.intersectsWorld({{4.75, 0.75, 0}, {5.25, 1.25, 1.75}}));    // On the floor.
  EXPECT_FALSE(fs.intersectsWorld({{4.75, 0.0, 0}, {5.25, 0.5, 1.75}}));      // Against a wall.
  EXPECT_TRUE(fs.intersectsWorld({{4.75, -0.4, 0}, {5.25, 0.3, 1.75}}));      // Into the wall.
  EXPECT_TRUE(fs.intersectsWorld({{4.75, 0.75, -0.5}, {5.25, 1.25, 1.25}}));  // Sunk in the floor.
}

}  // namespace
}  // namespace ooe::sim
