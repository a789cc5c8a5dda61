// ESDF: the incremental update equals a batch rebuild, and the batch field is within the
// quasi-Euclidean bound of a brute-force nearest-surface search.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "mapping/semantic_map.h"
#include "mapping/tests/test_scenes.h"

namespace ooe::mapping {
namespace {

using test::lookAt;
using test::paperCamera;
using test::render;
using test::Scene;

std::map<std::tuple<int, int, int>, double> snapshot(const SemanticMap& map) {
  std::map<std::tuple<int, int, int>, double> out;
  for (const VoxelIndex& v : map.observedVoxels()) {
    double d = 0;
    EXPECT_TRUE(map.esdfDistance(v, &d));
    out[{v.x(), v.y(), v.z()}] = d;
  }
  return out;
}

// Compares the incremental field with a batch rebuild of the same TSDF (which then replaces it).
// Tolerance: esdf_min_diff_m (band changes below it are not propagated), 0 gives exact equality.
void expectIncrementalEqualsBatch(SemanticMap& map, int* compared) {
  const double tol = map.config().esdf_min_diff_m + 1e-4;
  const auto incremental = snapshot(map);
  map.rebuildEsdf();
  const auto batch = snapshot(map);
  ASSERT_EQ(incremental.size(), batch.size());
  int bad = 0;
  for (const auto& [k, d] : incremental) {
    const double b = batch.at(k);
    if (std::abs(d - b) > tol) {
      if (++bad < 5)
        ADD_FAILURE() << "voxel " << std::get<0>(k) << "," << std::get<1>(k) << ","
                      << std::get<2>(k) << " incremental " << d << " batch " << b;
    }
  }
  EXPECT_EQ(bad, 0);
  *compared += static_cast<int>(incremental.size());
}

TEST(Esdf, IncrementalEqualsBatchOverAFlightWithAnObjectThatGoesAway) {
  MapConfig config;
  config.esdf_min_diff_m = 0;  // Every band change propagates: exact equality expected.
  SemanticMap map(config);
  Scene with_box, without_box;
  with_box.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});  // Floor.
  with_box.boxes.push_back({Eigen::Vector3d(2.05, -0.43, 0.03), Eigen::Vector3d(2.65, 0.37, 1.03)});
  with_box.boxes.push_back(
      {Eigen::Vector3d(1.0, 1.5, 0.0), Eigen::Vector3d(3.5, 1.7, 2.5)});  // Wall.
  without_box = with_box;
  without_box.boxes.erase(without_box.boxes.begin());
  int compared = 0;
  for (int i = 0; i < 15; ++i) {
    const Scene& scene = i < 4 ? with_box : without_box;  // The box disappears: raise wavefront.
    const Eigen::Vector3d cam(0.1 * i, -0.3 + 0.05 * i, 1.0 + 0.03 * i);
    map.integrate(render(scene, paperCamera(), lookAt(cam, Eigen::Vector3d(2.3, 0.2, 0.5))));
    if (i == 3) {
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(2.1, 0.0, 0.5)), VoxelClass::kOccupied);
    }
    if (i % 3 == 2) expectIncrementalEqualsBatch(map, &compared);
  }
  EXPECT_GT(compared, 5000);
  // The box is gone: its former front face is free with a positive distance.
  double d = 0;
  ASSERT_TRUE(map.distance(Eigen::Vector3d(2.1, 0.0, 0.5), &d));
  EXPECT_GT(d, 0.1);
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(2.1, 0.0, 0.5)), VoxelClass::kFree);
}

TEST(Esdf, BatchWithinQuasiEuclideanBoundOfBruteForce) {
  // A closed 2.8 x 2.8 x 2.2 m room seen from its centre in all directions.
  Scene room;
  room.planes.push_back({Eigen::Vector3d::UnitX(), 0.13});
  room.planes.push_back({-Eigen::Vector3d::UnitX(), -2.93});
  room.planes.push_back({Eigen::Vector3d::UnitY(), 0.11});
  room.planes.push_back({-Eigen::Vector3d::UnitY(), -2.91});
  room.planes.push_back({Eigen::Vector3d::UnitZ(), 0.07});
  room.planes.push_back({-Eigen::Vector3d::UnitZ(), -2.27});
  // A one-voxel band: this test checks the chamfer propagation against brute force from the band's
  // sites; a wider band (the default 2) makes fixed band voxels block some shortest paths.
  MapConfig config;
  config.esdf_fixed_band_voxels = 1.0;
  SemanticMap map(config);
  const Eigen::Vector3d c(1.52, 1.51, 1.17);
  for (int pitch = -2; pitch <= 2; ++pitch)
    for (int yaw = 0; yaw < 8; ++yaw) {
      const double a = yaw * M_PI / 4, e = pitch * 0.4;
      const Eigen::Vector3d d(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e));
      map.integrate(render(room, paperCamera(), lookAt(c, c + d)));
    }
  for (double z : {-1.0, 1.0})
    map.integrate(render(room, paperCamera(), lookAt(c, c + z * Eigen::Vector3d::UnitZ())));
  int compared_inc = 0;
  expectIncrementalEqualsBatch(map, &compared_inc);

  const double r = map.voxelSize();
  const double band = map.config().esdf_fixed_band_voxels * r;
  const double max_d = map.config().esdf_max_distance_m;
  std::vector<std::pair<Eigen::Vector3d, double>> fixed;
  std::vector<VoxelIndex> free_voxels;
  for (const VoxelIndex& v : map.observedVoxels()) {
    double t = 0;
    map.tsdf(v, &t, nullptr);
    if (std::abs(t) <= band && t >= 0) fixed.push_back({map.centerOf(v), t});
    if (t > band) free_voxels.push_back(v);
  }
  ASSERT_GT(fixed.size(), 300u);
  ASSERT_GT(free_voxels.size(), 500u);
  int checked = 0, bad = 0;
  double worst_ratio = 1, sum_ratio = 0;
  const double kChamferBound = (std::sqrt(3.0) + 1) / std::sqrt(6.0);
  for (const VoxelIndex& v : free_voxels) {
    const Eigen::Vector3d p = map.centerOf(v);
    double brute = 1e9;
    for (const auto& [q, t] : fixed) brute = std::min(brute, t + (p - q).norm());
    double d = 0;
    ASSERT_TRUE(map.esdfDistance(v, &d));
    if (brute > max_d / kChamferBound) {
      EXPECT_GE(d, std::min(brute, max_d) - 1e-4);
      continue;
    }
    ++checked;
    worst_ratio = std::max(worst_ratio, d / brute);
    sum_ratio += d / brute;
    // Chamfer paths with steps 1, sqrt2, sqrt3 are never shorter than straight lines and at most
    // sqrt3 + 1 over sqrt6 = 11.5 % longer (direction (2, 1, 1); the 8 % figure is the 2-D bound of
    // steps 1, sqrt2, direction (2, 1)).
    if (d < brute - 1e-4 || d > kChamferBound * brute + 1e-4) {
      if (++bad < 6) ADD_FAILURE() << p.transpose() << " esdf " << d << " brute " << brute;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_EQ(bad, 0) << "worst ratio " << worst_ratio;
  EXPECT_LT(sum_ratio / checked, 1.04);  // On average well inside the bound.
  std::printf("ESDF vs brute force: %d voxels, mean ratio %.4f, worst %.4f\n", checked,
              sum_ratio / checked, worst_ratio);
  // And the field is close to the analytic room distance in the middle of the room.
  double d = 0;
  ASSERT_TRUE(map.distance(c, &d));
  EXPECT_NEAR(d, 1.1, 0.12);  // Nearest walls: floor at 1.10 m, ceiling at 1.10 m.
  Eigen::Vector3d g;
  ASSERT_TRUE(map.gradient(Eigen::Vector3d(1.5, 1.5, 0.5), &g));
  EXPECT_GT(g.z(), 0.9);  // Near the floor the distance grows upwards.
}

}  // namespace
}  // namespace ooe::mapping
