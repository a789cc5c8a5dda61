#include "ooe/sim/free_space.h"

#include <gtest/gtest.h>

#include "ooe/sim/tests/test_meshes.h"

namespace ooe::sim {
namespace {

using testing::appendMesh;
using testing::makeBox;

TEST(TriangleBoxOverlap, SeparatingAxesDecide) {
  const Eigen::Vector3d c(0, 0, 0), h(0.5, 0.5, 0.5);
  // Crosses the box.
  EXPECT_TRUE(triangleBoxOverlap(c, h, {-2, 0, 0}, {2, 0.1, 0}, {0, 0, 2}));
  // Fully inside.
  EXPECT_TRUE(triangleBoxOverlap(c, h, {0.1, 0.1, 0.1}, {0.2, 0.1, 0.1}, {0.1, 0.2, 0.1}));
  // Beyond a face.
  EXPECT_FALSE(triangleBoxOverlap(c, h, {0.6, -1, -1}, {0.6, 1, -1}, {0.6, 0, 1}));
  // Its bounds overlap the box, its plane misses it (a tilted plane past the corner).
  EXPECT_FALSE(triangleBoxOverlap(c, h, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}));
  EXPECT_TRUE(triangleBoxOverlap(c, h, {1.4, 0, 0}, {0, 1.4, 0}, {0, 0, 1.4}));
  // Bounds and plane overlap, an edge-cross axis separates (the triangle passes the corner).
  EXPECT_FALSE(triangleBoxOverlap(c, h, {0.9, 0.3, -5}, {0.3, 0.9, -5}, {0.6, 0.6, 5}));
}

// A closed room 4 x 3 m (walls outside it, floor below z = 0), no roof, 0.2 m voxels. Surfaces on
// voxel faces mark both sides: the outermost voxel layer along walls and floor is solid, leaving
// 18 x 13 columns of 10 layers (centres 0.3 ... 2.1 m, at most the 2.25 m ceiling). A wall across
// at x in [1.9, 2.1] touches the voxels [1.8, 2.0) and [2.0, 2.2): 8 columns on either side. A box
// [0.4, 0.8]^2 x [0, 2] on the floor touches voxels 1..4 in x and y, layers up to [2.0, 2.2).
TEST(ExplorableFreeVoxels, RoomCountsMatchTheGeometry) {
  TriangleMesh world;
  appendMesh(&world, makeBox({-0.2, -0.2, -0.2}, {4.2, 3.2, 0}));  // Floor.
  appendMesh(&world, makeBox({-0.2, -0.2, 0}, {0, 3.2, 2.5}));     // Walls.
  appendMesh(&world, makeBox({4, -0.2, 0}, {4.2, 3.2, 2.5}));
  appendMesh(&world, makeBox({-0.2, -0.2, 0}, {4.2, 0, 2.5}));
  appendMesh(&world, makeBox({-0.2, 3, 0}, {4.2, 3.2, 2.5}));
  const AlignedBox bounds{{0, 0, 0}, {4, 3, 2.5}};
  EXPECT_EQ(explorableFreeVoxels(world, {}, bounds, 2.25, 0.2, {1, 1, 1.2}).size(), 18u * 13 * 10);
  appendMesh(&world, makeBox({1.9, -0.2, 0}, {2.1, 3.2, 2.5}));
  EXPECT_EQ(explorableFreeVoxels(world, {}, bounds, 2.25, 0.2, {1, 1, 1.2}).size(), 8u * 13 * 10);
  EXPECT_EQ(explorableFreeVoxels(world, {}, bounds, 2.25, 0.2, {3, 1, 1.2}).size(), 8u * 13 * 10);
  appendMesh(&world, makeBox({0.4, 0.4, 0}, {0.8, 0.8, 2.0}));
  const auto v = explorableFreeVoxels(world, {}, bounds, 2.25, 0.2, {1, 1, 1.2});
  EXPECT_EQ(v.size(), 8u * 13 * 10 - 4 * 4 * 10);
  // Sorted (z, y, x), every one inside the bounds under the ceiling.
  for (size_t i = 1; i < v.size(); ++i) {
    const auto& a = v[i - 1];
    const auto& b = v[i];
    EXPECT_TRUE(std::tie(a.z(), a.y(), a.x()) < std::tie(b.z(), b.y(), b.x()));
  }
  for (const auto& i : v) {
    const Eigen::Vector3d c = (i.cast<double>().array() + 0.5) * 0.2;
    EXPECT_TRUE(bounds.contains(c));
    EXPECT_LE(c.z(), 2.25);
  }
  // A start inside a solid and all its neighbours solid: nothing.
  EXPECT_TRUE(explorableFreeVoxels(world, {}, bounds, 2.25, 0.2, {0.6, 0.6, 1.0}).empty());
  // The same box as a solid box instead of triangles: the same voxels.
  world.triangles.resize(world.triangles.size() - 12);
  EXPECT_EQ(explorableFreeVoxels(world, {}, bounds, 2.25, 0.2, {1, 1, 1.2}).size(), 8u * 13 * 10);
  EXPECT_EQ(explorableFreeVoxels(world, {AlignedBox{{0.4, 0.4, 0}, {0.8, 0.8, 2.0}}}, bounds, 2.25,
                                 0.2, {1, 1, 1.2}),
            v);
}

}  // namespace
}  // namespace ooe::sim
