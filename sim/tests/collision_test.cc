#include "ooe/sim/collision.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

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

// Three placed copies of one figure (legs, body and arms of boxes, scaled and turned as a scenario
// places a person) against the same figures baked into the world mesh: the same contacts, at the
// same fractions to float precision, with one BVH for the three.
TEST(Collision, InstancesOfOneMeshCollideAsTheMeshPlacedInTheWorld) {
  auto figure =
      std::make_shared<TriangleMesh>(testing::makeBox({-0.1, -0.15, 0}, {0.1, -0.03, 0.5}));
  testing::appendMesh(figure.get(), testing::makeBox({-0.1, 0.03, 0}, {0.1, 0.15, 0.5}));
  testing::appendMesh(figure.get(), testing::makeBox({-0.12, -0.2, 0.5}, {0.12, 0.2, 1.0}));
  testing::appendMesh(figure.get(), testing::makeBox({-0.05, -0.3, 0.55}, {0.05, 0.3, 0.62}));
  TriangleMesh baked = wallWorld();
  std::vector<MeshInstance> instances;
  const double scales[] = {1.75, 1.6, 1.9};
  const double yaws[] = {0.0, 0.7, -2.2};
  const Eigen::Vector3d feet[] = {{0.5, 1.0, 0.0}, {-1.5, -2.0, 0.0}, {0.8, -3.2, 0.0}};
  for (int i = 0; i < 3; ++i) {
    MeshInstance inst;
    inst.mesh_M = figure;
    inst.scale_M = scales[i];
    inst.T_W_M = Transformation::Identity();
    inst.T_W_M.linear() = Eigen::AngleAxisd(yaws[i], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    inst.T_W_M.translation() = feet[i];
    instances.push_back(inst);
    Transformation T = inst.T_W_M;
    T.linear() *= scales[i];
    TriangleMesh placed = *figure;
    placed.transform(T);
    testing::appendMesh(&baked, placed);
  }
  const CollisionWorld a(baked, 0.4), b(wallWorld(), instances, 0.4), walls(wallWorld(), 0.4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-4.0, 3.0), z(0.3, 2.2);
  int hits = 0, contacts = 0, figure_hits = 0;
  for (int n = 0; n < 400; ++n) {
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng)), q(xy(rng), xy(rng), z(rng));
    EXPECT_EQ(a.collides(p), b.collides(p)) << p.transpose();
    contacts += a.collides(p);
    const auto fa = a.sweepFraction(p, q), fb = b.sweepFraction(p, q);
    ASSERT_EQ(fa.has_value(), fb.has_value()) << p.transpose() << " -> " << q.transpose();
    if (fa) {
      ++hits;
      const auto fw = walls.sweepFraction(p, q);
      if (!fw || *fw > *fa + 1e-6) ++figure_hits;  // A figure met first.
      // Float precision over segments of up to 10 m.
      EXPECT_NEAR(*fa, *fb, 1e-5) << p.transpose() << " -> " << q.transpose();
    }
  }
  // Both kinds of outcome, many times.
  EXPECT_GT(contacts, 20);
  EXPECT_GT(hits, 100);
  EXPECT_LT(hits, 390);
  EXPECT_GT(figure_hits, 20);
  // A segment that passes beside the second figure and one that runs into it.
  EXPECT_FALSE(b.sweepFraction({-1.5, 0.5, 1.0}, {-1.5, 0.0, 1.0}).has_value());
  EXPECT_TRUE(b.sweepFraction({-1.5, 0.0, 1.0}, {-1.5, -2.0, 1.0}).has_value());
  EXPECT_THROW(CollisionWorld(wallWorld(), {MeshInstance{}}, 0.4), InputError);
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
