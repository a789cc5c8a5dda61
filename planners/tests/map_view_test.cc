#include <gtest/gtest.h>

#include "ooe/common/rng.h"
#include "ooe/planners/grid_map.h"
#include "ooe/planners/node_grid.h"

namespace ooe::planners {
namespace {

TEST(DenseGridMap, FrontierAndEsdfFollowTheContract) {
  DenseGridMap map(Eigen::Vector3d::Zero(), Eigen::Vector3i(10, 10, 10), 0.2);
  map.fillBox({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, 2, 2)}, VoxelClass::kFree);
  map.setClass(VoxelIndex(2, 5, 5), VoxelClass::kOccupied);
  map.updateEsdf();
  // Voxel x index 5 (centre 1.1) is unknown next to free x index 4 (centre 0.9): frontier.
  EXPECT_TRUE(map.isMapFrontier(VoxelIndex(5, 3, 3)));
  EXPECT_FALSE(map.isMapFrontier(VoxelIndex(7, 3, 3)));  // Unknown, no free neighbour.
  EXPECT_FALSE(map.isMapFrontier(VoxelIndex(3, 3, 3)));  // Free.
  double d = 0;
  ASSERT_TRUE(map.distance(map.centerOf(VoxelIndex(2, 5, 8)), &d));
  EXPECT_NEAR(d, 0.6, 1e-6);  // Three voxels from the occupied one.
  EXPECT_FALSE(map.distance(map.centerOf(VoxelIndex(8, 5, 5)), &d));  // Unobserved.
}

TEST(CachedMapView, ReturnsTheViewsAnswersAndForgetsPerStep) {
  DenseGridMap map(Eigen::Vector3d::Zero(), Eigen::Vector3i(10, 10, 10), 0.2);
  map.fillBox({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, 2, 2)}, VoxelClass::kFree);
  map.setLabel(VoxelIndex(5, 3, 3), 2);
  CachedMapView cache;
  cache.reset(&map, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(2.0)});
  cache.beginStep(&map);
  EXPECT_TRUE(cache.info(VoxelIndex(5, 3, 3)).labelled_frontier);
  EXPECT_EQ(cache.info(VoxelIndex(1, 1, 1)).cls, VoxelClass::kFree);
  map.setClass(VoxelIndex(1, 1, 1), VoxelClass::kOccupied);
  EXPECT_EQ(cache.info(VoxelIndex(1, 1, 1)).cls, VoxelClass::kFree);  // Memo within a step.
  cache.beginStep(&map);
  EXPECT_EQ(cache.info(VoxelIndex(1, 1, 1)).cls, VoxelClass::kOccupied);
}

TEST(NodeGrid, NearestAndRadiusMatchBruteForce) {
  std::vector<Eigen::Vector3d> pts;
  NodeGrid grid(1.0);
  Rng rng(7);
  for (int i = 0; i < 300; ++i) {
    pts.emplace_back(uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, 0, 3));
    grid.insert(i, pts.back());
  }
  for (int i = 0; i < 100; i += 3) grid.remove(i, pts[i]);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d p(uniform(rng, -12, 12), uniform(rng, -12, 12), uniform(rng, -1, 4));
    int brute = -1;
    double best = 1e300;
    int in_radius = 0;
    for (int i = 0; i < 300; ++i) {
      if (i < 100 && i % 3 == 0) continue;
      const double d2 = (pts[i] - p).squaredNorm();
      if (d2 < best) best = d2, brute = i;
      if (d2 <= 1.6 * 1.6) ++in_radius;
    }
    EXPECT_EQ(grid.nearest(p, pts), brute);
    EXPECT_EQ(static_cast<int>(grid.within(p, 1.6, pts, 1000).size()), in_radius);
  }
}

}  // namespace
}  // namespace ooe::planners
