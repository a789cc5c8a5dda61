#include "ooe/sim/collision.h"

#include <gtest/gtest.h>

#include "ooe/common/status.h"
#include "ooe/sim/tests/test_meshes.h"
#include "ooe/sim/trajectory.h"

namespace ooe::sim {
namespace {

// A 0.2 m thick wall: x in [2, 2.2], y in [-5, 5], z in [0, 3]; and a floor slab below z = 0.
TriangleMesh wallWorld() {
  TriangleMesh m = testing::makeBox({2, -5, 0}, {2.2, 5, 3});
  testing::appendMesh(&m, testing::makeBox({-5, -5, -0.2}, {5, 5, 0}));
  return m;
}

TEST(Collision, SphereNearWallCollidesFartherDoesNot) {
  const CollisionWorld world(wallWorld(), 0.4);
  EXPECT_TRUE(world.collides({2.0 - 0.3, 0, 1.5}));   // 0.3 m from the face: overlaps.
  EXPECT_FALSE(world.collides({2.0 - 0.5, 0, 1.5}));  // 0.5 m: free.
  EXPECT_TRUE(world.collides({2.2 + 0.3, 1, 1.5}));   // Other side of the wall.
  EXPECT_FALSE(world.collides({2.2 + 0.5, 1, 1.5}));
  EXPECT_TRUE(world.collides({0, 0, 0.35}));  // Floor.
  EXPECT_FALSE(world.collides({0, 0, 0.45}));
  // Near an edge: the wall top at z = 3, 0.3 m above it collides, 0.5 m does not.
  EXPECT_TRUE(world.collides({2.1, 0, 3.3}));
  EXPECT_FALSE(world.collides({2.1, 0, 3.5}));
}

TEST(Collision, SweepThroughWallIsCaughtWithTheFirstContact) {
  const CollisionWorld world(wallWorld(), 0.4);
  const auto hit = world.sweep({0, 0, 1.5}, {4, 0, 1.5});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->x(), 2.0 - 0.4, 0.02);  // Centre one radius before the face.
  EXPECT_NEAR(hit->y(), 0.0, 1e-6);
  // Both endpoints free, the wall in between: a discrete check at the ends would miss it.
  EXPECT_FALSE(world.collides({1.0, 0, 1.5}));
  EXPECT_FALSE(world.collides({3.5, 0, 1.5}));
  EXPECT_TRUE(world.sweep({1.0, 0, 1.5}, {3.5, 0, 1.5}).has_value());
  // Parallel to the wall at 0.5 m: free.
  EXPECT_FALSE(world.sweep({1.5, -3, 1.5}, {1.5, 3, 1.5}).has_value());
  // Starting in collision reports the start.
  const auto start = world.sweep({1.75, 0, 1.5}, {1.0, 0, 1.5});
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR(start->x(), 1.75, 1e-9);
}

TEST(Collision, FirstCollisionOfATrajectorySaysWhereAndWhen) {
  const CollisionWorld world(wallWorld(), 0.4);
  VehicleConfig vc;
  const std::vector<Waypoint> path = {{{0, 0, 1.5}, 0.0}, {{4, 0, 1.5}, 0.0}};
  const auto traj = makeTrajectory(vc, path);
  const auto ev = firstCollision(*traj, world, 0.01, 100.0);
  ASSERT_TRUE(ev.has_value());
  EXPECT_NEAR(ev->position_W.x(), 1.6, 0.02);
  // Trapezoid: 0.5 m accelerating in 1 s, then 1 m/s: x = 1.6 at t = 1 + 1.1 = 2.1 s.
  EXPECT_NEAR(ev->time_s, 100.0 + 2.1, 0.03);
  const std::vector<Waypoint> free_path = {{{0, 0, 1.5}, 0.0}, {{1.5, 1, 1.5}, 1.0}};
  EXPECT_FALSE(firstCollision(*makeTrajectory(vc, free_path), world, 0.01).has_value());
}

TEST(Collision, EmptyWorldNeverCollidesAndBadRadiusIsAnError) {
  const CollisionWorld empty(TriangleMesh{}, 0.4);
  EXPECT_FALSE(empty.collides({0, 0, 0}));
  EXPECT_FALSE(empty.sweep({0, 0, 0}, {1, 0, 0}).has_value());
  EXPECT_THROW(CollisionWorld(wallWorld(), 0.0), InputError);
}

}  // namespace
}  // namespace ooe::sim
