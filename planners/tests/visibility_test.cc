#include "ooe/planners/visibility.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ooe/planners/grid_map.h"

namespace ooe::planners {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An all-unknown 12 x 12 x 6 m box (the exploration bounds) around the origin.
struct EmptyBox {
  DenseGridMap map{Eigen::Vector3d(-6, -6, -3), Eigen::Vector3i(60, 60, 30), 0.2};
  AlignedBox bounds{Eigen::Vector3d(-6, -6, -3), Eigen::Vector3d(6, 6, 3)};
  CachedMapView cache;
  EmptyBox() {
    cache.reset(&map, bounds);
    cache.beginStep(&map);
  }
};

// Volume of the azimuth x elevation frustum: R^3 / 3 * h_fov * (sin(el_max) - sin(el_min)).
double frustumVoxels(const PlannerConfig& c, double vs, double h_fov_rad) {
  const double el = 0.5 * c.camera_v_fov_deg * kPi / 180.0;
  return std::pow(c.camera_range_m, 3) / 3.0 * h_fov_rad * 2.0 * std::sin(el) / std::pow(vs, 3);
}

TEST(Visibility, EmptyBoxCountMatchesFrustumVolume) {
  EmptyBox w;
  for (double f_sub : {1.0, 3.0}) {
    PlannerConfig c;
    c.ray_subsampling = f_sub;
    VisibilityCaster caster(c, w.bounds, 0.2);
    const Eigen::Vector3d p(0.03, 0.07, 0.11);
    const double expected = frustumVoxels(c, 0.2, 80.0 * kPi / 180.0);
    const VisCounts fov = caster.castFov(w.cache, p, 0.3, 0.0);
    EXPECT_NEAR(fov.unknown, expected, 0.1 * expected) << "f_sub " << f_sub;
    EXPECT_EQ(fov.free, 0.0);
    EXPECT_EQ(fov.occupied, 0.0);
    caster.castPanorama(w.cache, p);
    const double full = frustumVoxels(c, 0.2, 2 * kPi);
    EXPECT_NEAR(caster.panoramaTotals().unknown, full, 0.1 * full) << "f_sub " << f_sub;
    for (double yaw : {0.0, 1.0, -2.5, 3.1}) {
      EXPECT_NEAR(caster.window(yaw).unknown, expected, 0.1 * expected) << "yaw " << yaw;
    }
  }
}

TEST(Visibility, SubsamplingCutsRaysNotTheCount) {
  EmptyBox w;
  PlannerConfig c1, c3;
  c1.ray_subsampling = 1.0;
  c3.ray_subsampling = 3.0;
  VisibilityCaster a(c1, w.bounds, 0.2), b(c3, w.bounds, 0.2);
  EXPECT_LT(b.raysPerFov() * 5, a.raysPerFov());  // ~9x fewer rays.
  const Eigen::Vector3d p(0.05, -0.02, 0.3);
  const VisCounts ca = a.castFov(w.cache, p, -1.2, 0.0);
  const VisCounts cb = b.castFov(w.cache, p, -1.2, 0.0);
  EXPECT_NEAR(cb.unknown, ca.unknown, 0.1 * ca.unknown);
  EXPECT_LT(cb.voxels_visited * 3, ca.voxels_visited);
}

TEST(Visibility, NothingIsCountedBehindAWall) {
  EmptyBox w;
  // Free in front of the camera (x < 2), an occupied wall at x in [2, 2.2], unknown behind it.
  w.map.fillBox({Eigen::Vector3d(-6, -6, -3), Eigen::Vector3d(2.0, 6, 3)}, VoxelClass::kFree);
  w.map.fillBox({Eigen::Vector3d(2.0, -6, -3), Eigen::Vector3d(2.2, 6, 3)}, VoxelClass::kOccupied);
  w.cache.beginStep(&w.map);
  PlannerConfig c;
  VisibilityCaster caster(c, w.bounds, 0.2);
  const VisCounts v = caster.castFov(w.cache, Eigen::Vector3d(0.05, 0.05, 0.05), 0.0, 0.0);
  EXPECT_EQ(v.unknown, 0.0);
  EXPECT_GT(v.occupied, 0.0);
  EXPECT_GT(v.free, 0.0);
  // Looking away from the wall: all observed free space, nothing unknown, nothing occupied.
  const VisCounts back = caster.castFov(w.cache, Eigen::Vector3d(0.05, 0.05, 0.05), kPi, 0.0);
  EXPECT_EQ(back.unknown, 0.0);
  EXPECT_EQ(back.occupied, 0.0);
  // Control: without the wall the space behind x = 2 is seen.
  EmptyBox open;
  open.map.fillBox({Eigen::Vector3d(-6, -6, -3), Eigen::Vector3d(2.0, 6, 3)}, VoxelClass::kFree);
  open.cache.beginStep(&open.map);
  VisibilityCaster caster2(c, open.bounds, 0.2);
  EXPECT_GT(caster2.castFov(open.cache, Eigen::Vector3d(0.05, 0.05, 0.05), 0.0, 0.0).unknown, 50.0);
}

TEST(Visibility, LabelledFrontierVoxelsCountOnlyInTheirDirection) {
  EmptyBox w;
  w.map.fillBox({Eigen::Vector3d(-6, -6, -3), Eigen::Vector3d(1.0, 6, 3)}, VoxelClass::kFree);
  // A 1 x 3 x 3 cluster of labelled frontier voxels at x index 5 (centre 1.1 m), straight ahead.
  int n = 0;
  for (int y = -1; y <= 1; ++y)
    for (int z = -1; z <= 1; ++z, ++n) w.map.setLabel(VoxelIndex(5, y, z), 1);
  // A labelled surface voxel elsewhere does not count in eq. (4).
  w.map.setClass(VoxelIndex(-5, 0, 0), VoxelClass::kOccupied);
  w.map.setLabel(VoxelIndex(-5, 0, 0), 1);
  w.cache.beginStep(&w.map);
  PlannerConfig c;
  VisibilityCaster caster(c, w.bounds, 0.2);
  caster.castPanorama(w.cache, Eigen::Vector3d(0.1, 0.1, 0.1));
  EXPECT_NEAR(caster.window(0.0).labelled_frontier, n, 0.5);  // Near: deduplicated, exact.
  EXPECT_EQ(caster.window(kPi).labelled_frontier, 0.0);
  EXPECT_GT(caster.window(kPi).labelled, 0.0);  // The surface voxel is labelled, not frontier.
  VisCounts best;
  const double yaw = caster.bestYaw(12, 3000.0, &best);
  EXPECT_NEAR(yaw, 0.0, 1e-9);
  EXPECT_GT(best.labelled_frontier, 0.0);
}

TEST(Visibility, ResolutionFactorFollowsDepth) {
  // One labelled frontier voxel plane at depth z: the AEOS term is exp(-coeff z^2) per voxel.
  for (double depth : {0.7, 1.3}) {
    EmptyBox w;
    w.map.fillBox({Eigen::Vector3d(-6, -6, -3), Eigen::Vector3d(depth - 0.1, 6, 3)},
                  VoxelClass::kFree);
    const int xi = static_cast<int>(std::floor(depth / 0.2));
    w.map.setLabel(VoxelIndex(xi, 0, 0), 1);
    w.cache.beginStep(&w.map);
    PlannerConfig c;
    VisibilityCaster caster(c, w.bounds, 0.2);
    const double coeff = 0.5;
    const Eigen::Vector3d p(0.1, 0.1, 0.1);
    const VisCounts v = caster.castFov(w.cache, p, 0.0, coeff);
    const double z = (xi + 0.5) * 0.2 - p.x();
    ASSERT_GT(v.labelled, 0.0);
    EXPECT_NEAR(v.labelled_resolution / v.labelled, std::exp(-coeff * z * z), 1e-9);
  }
}

}  // namespace
}  // namespace ooe::planners
