// ESDF: the incremental update equals a batch rebuild, both are within the quasi-Euclidean bound
// of a brute-force search over the field's sources, and the field is close to the true distance
// in a room.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "ooe/mapping/semantic_map.h"
#include "ooe/mapping/tests/test_scenes.h"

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

// The field's sources, from the map's TSDF (semantic_map.h): free-side band voxels (value =
// TSDF) and free voxels outside the band next to an inside band voxel (value = half the step to
// it: the TSDF jumps across the surface there).
struct BruteForce {
  std::vector<std::pair<Eigen::Vector3d, double>> sources;
  std::vector<VoxelIndex> free_voxels;  // Positive, outside the band.
  int jump_sources = 0;
};

BruteForce bruteForceSources(const SemanticMap& map) {
  BruteForce out;
  const double r = map.voxelSize();
  const double band = map.config().esdf_fixed_band_voxels * r;
  for (const VoxelIndex& v : map.observedVoxels()) {
    double t = 0;
    map.tsdf(v, &t, nullptr);
    if (t >= 0 && t <= band) out.sources.push_back({map.centerOf(v), t});
    if (t <= band) continue;
    out.free_voxels.push_back(v);
    double jump = 1e9;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z) {
          const VoxelIndex u = v + VoxelIndex(x, y, z);
          double tu = 0;
          if (u == v || !map.tsdf(u, &tu, nullptr) || tu >= 0 || tu < -band) continue;
          jump = std::min(jump, 0.5 * r * std::sqrt(x * x + y * y + z * z));
        }
    if (jump < 1e9) {
      out.sources.push_back({map.centerOf(v), jump});
      ++out.jump_sources;
    }
  }
  return out;
}

// Every free voxel outside the band holds a path value: no smaller than the straight-line value
// min over sources (value + |centre - source|) (less esdf_min_diff_m for the incremental field:
// smaller band changes are not propagated) and at most `bound` times it. Only where no obstacle
// lies between a voxel and its sources (the field is a free-space path length): a closed empty
// room. Returns the worst ratio.
double expectWithinBoundOfBruteForce(const SemanticMap& map, double bound, int* checked_out) {
  const double lower_tol_m = map.config().esdf_min_diff_m + 1e-4;
  const BruteForce bf = bruteForceSources(map);
  const double max_d = map.config().esdf_max_distance_m;
  int checked = 0, bad = 0;
  double worst = 1, sum = 0;
  for (const VoxelIndex& v : bf.free_voxels) {
    const Eigen::Vector3d p = map.centerOf(v);
    double brute = 1e9;
    for (const auto& [q, t] : bf.sources) brute = std::min(brute, t + (p - q).norm());
    double d = 0;
    EXPECT_TRUE(map.esdfDistance(v, &d));
    if (bound * brute > max_d) {
      EXPECT_GE(d, std::min(brute, max_d) - lower_tol_m);
      continue;
    }
    ++checked;
    worst = std::max(worst, d / brute);
    sum += d / brute;
    if (d < brute - lower_tol_m || d > bound * brute + 1e-4) {
      if (++bad < 6) ADD_FAILURE() << p.transpose() << " esdf " << d << " brute " << brute;
    }
  }
  EXPECT_EQ(bad, 0) << "worst ratio " << worst;
  EXPECT_LT(sum / std::max(checked, 1), 1.04);  // On average well inside the bound.
  std::printf(
      "ESDF vs brute force: %d voxels, %zu sources (%d at TSDF jumps), mean ratio %.4f, "
      "worst %.4f\n",
      checked, bf.sources.size(), bf.jump_sources, sum / std::max(checked, 1), worst);
  if (checked_out) *checked_out += checked;
  return worst;
}

// Chamfer paths with steps 1, sqrt2, sqrt3 are never shorter than straight lines and at most
// (sqrt3 + 1) / sqrt6 = 11.5 % longer (direction (2, 1, 1); 8 % is the 2-D bound of steps 1,
// sqrt2, direction (2, 1)).
const double kChamferBound = (std::sqrt(3.0) + 1) / std::sqrt(6.0);

// Compares the incremental field with a batch rebuild of the same TSDF (which then replaces it):
// the field is a graph shortest path, one value whatever the update order. Tolerance:
// esdf_min_diff_m (band changes below it are not propagated), 0 gives exact equality.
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

// A closed 2.8 x 2.8 x 2.2 m room seen from its centre in all directions: the field against its
// definition (brute force) and against the room's true geometry.
void checkRoom(double band_voxels, double bound, double max_mean_error_m, double max_error_m) {
  Scene room;
  room.planes.push_back({Eigen::Vector3d::UnitX(), 0.13});
  room.planes.push_back({-Eigen::Vector3d::UnitX(), -2.93});
  room.planes.push_back({Eigen::Vector3d::UnitY(), 0.11});
  room.planes.push_back({-Eigen::Vector3d::UnitY(), -2.91});
  room.planes.push_back({Eigen::Vector3d::UnitZ(), 0.07});
  room.planes.push_back({-Eigen::Vector3d::UnitZ(), -2.27});
  MapConfig config;
  config.esdf_fixed_band_voxels = band_voxels;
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
  int compared = 0;
  expectIncrementalEqualsBatch(map, &compared);
  int checked = 0;
  expectWithinBoundOfBruteForce(map, bound, &checked);
  EXPECT_GT(checked, 500);

  // Against the room's true geometry: the distance from a free voxel's centre to the nearest wall.
  const double band = map.config().esdf_fixed_band_voxels * map.voxelSize();
  const double max_d = map.config().esdf_max_distance_m;
  double sum_err = 0, worst_err = 0;
  int n = 0;
  for (const VoxelIndex& v : map.observedVoxels()) {
    double t = 0, d = 0;
    map.tsdf(v, &t, nullptr);
    if (t <= band || !map.esdfDistance(v, &d)) continue;
    const Eigen::Vector3d p = map.centerOf(v);
    double truth = 1e9;
    for (const auto& pl : room.planes) truth = std::min(truth, pl.normal.dot(p) - pl.offset);
    if (truth < 0 || truth > max_d - 0.3) continue;
    sum_err += std::abs(d - truth);
    worst_err = std::max(worst_err, std::abs(d - truth));
    ++n;
  }
  std::printf("ESDF vs true room distance: %d voxels, mean |error| %.3f m, worst %.3f m\n", n,
              sum_err / n, worst_err);
  ASSERT_GT(n, 500);
  EXPECT_LT(sum_err / n, max_mean_error_m);
  EXPECT_LT(worst_err, max_error_m);

  // And the field is close to the analytic room distance in the middle of the room.
  double d = 0;
  ASSERT_TRUE(map.distance(c, &d));
  EXPECT_NEAR(d, 1.1, 0.12);  // Nearest walls: floor at 1.10 m, ceiling at 1.10 m.
  Eigen::Vector3d g;
  ASSERT_TRUE(map.gradient(Eigen::Vector3d(1.5, 1.5, 0.5), &g));
  EXPECT_GT(g.z(), 0.9);  // Near the floor the distance grows upwards.
}

// Bound to brute force: with a one-voxel band an 8 % bound holds (7.5 % measured); with the
// default two-voxel band, paths relayed through band voxels start from their projective TSDF
// values and reach 9.3 %, inside the 11.5 % chamfer bound. Error against the true room (mean /
// worst): measured 0.051 / 0.149 m (one-voxel band) and 0.029 / 0.162 m (default band); the field
// before TSDF-jump sources and band relays gave 0.050 / 0.339 m and 0.038 / 0.189 m (and worst
// ratios to brute force of 5.5 and 1.34).
TEST(Esdf, RoomWithin8PercentOfBruteForceAndNearTrueGeometryOneVoxelBand) {
  checkRoom(1.0, 1.08, 0.065, 0.16);
}
TEST(Esdf, RoomWithinChamferBoundOfBruteForceAndNearTrueGeometryDefaultBand) {
  checkRoom(MapConfig{}.esdf_fixed_band_voxels, kChamferBound, 0.035, 0.17);
}

// The scene and flight of IncrementalEqualsBatchOverAFlight... (the box goes away after frame 4).
std::vector<Frame> flightFrames() {
  Scene with_box;
  with_box.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});
  with_box.boxes.push_back({Eigen::Vector3d(2.05, -0.43, 0.03), Eigen::Vector3d(2.65, 0.37, 1.03)});
  with_box.boxes.push_back({Eigen::Vector3d(1.0, 1.5, 0.0), Eigen::Vector3d(3.5, 1.7, 2.5)});
  Scene without_box = with_box;
  without_box.boxes.erase(without_box.boxes.begin());
  std::vector<Frame> frames;
  for (int i = 0; i < 15; ++i) {
    const Eigen::Vector3d cam(0.1 * i, -0.3 + 0.05 * i, 1.0 + 0.03 * i);
    frames.push_back(render(i < 4 ? with_box : without_box, paperCamera(),
                            lookAt(cam, Eigen::Vector3d(2.3, 0.2, 0.5))));
  }
  return frames;
}

// esdf_update = on_demand queues 15 frames (an object appearing and going away) and runs one
// update at the first read; every_frame runs 15. With esdf_min_diff_m = 0 the fields are equal
// (to float rounding, as the incremental field and a rebuild are).
TEST(Esdf, OnDemandUpdateEqualsEveryFrameUpdate) {
  MapConfig lazy_config, eager_config;
  lazy_config.esdf_min_diff_m = eager_config.esdf_min_diff_m = 0;
  lazy_config.esdf_update = "on_demand";
  eager_config.esdf_update = "every_frame";
  SemanticMap lazy(lazy_config), eager(eager_config);
  for (const Frame& f : flightFrames()) {
    lazy.integrate(f);
    eager.integrate(f);
    EXPECT_TRUE(lazy.esdfPending());
    EXPECT_FALSE(eager.esdfPending());
  }
  EXPECT_EQ(lazy.esdfUpdateStats().updates, 0);
  EXPECT_EQ(eager.esdfUpdateStats().updates, 15);
  EXPECT_GT(eager.lastIntegrateStats().esdf_voxels_changed, 0);
  EXPECT_EQ(lazy.lastIntegrateStats().esdf_voxels_changed, 0);  // Not run inside integrate().
  const auto a = snapshot(lazy);  // The first read brings the ESDF up to date.
  EXPECT_FALSE(lazy.esdfPending());
  EXPECT_EQ(lazy.esdfUpdateStats().updates, 1);
  // Each queued voxel once, although consecutive frames update mostly the same voxels.
  EXPECT_LT(lazy.esdfUpdateStats().voxels_queued, eager.esdfUpdateStats().voxels_queued / 3);
  const auto b = snapshot(eager);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 3000u);
  // Equal up to float rounding: equally long paths summed in another order (1e-6 ties in relax).
  int bad = 0;
  for (const auto& [k, d] : a) bad += std::abs(d - b.at(k)) > 1e-5;
  EXPECT_EQ(bad, 0);
  double d = 0;
  ASSERT_TRUE(lazy.distance(Eigen::Vector3d(2.1, 0.0, 0.5), &d));  // Where the box was.
  EXPECT_GT(d, 0.1);
  // Nothing new: reads do not run another update.
  lazy.updateEsdf();
  EXPECT_EQ(lazy.esdfUpdateStats().updates, 1);
}

// Concurrent const readers of a map with queued work: exactly one of them updates the ESDF and all
// read the up-to-date field.
TEST(Esdf, ConcurrentReadersOfAQueuedMapReadTheUpdatedField) {
  const std::vector<Frame> frames = flightFrames();
  SemanticMap reference(MapConfig{}), shared(MapConfig{});
  for (const Frame& f : frames) {
    reference.integrate(f);
    shared.integrate(f);
  }
  reference.updateEsdf();
  const std::vector<VoxelIndex> voxels = reference.observedVoxels();
  ASSERT_GT(voxels.size(), 3000u);
  ASSERT_TRUE(shared.esdfPending());
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> readers;
  for (int t = 0; t < 4; ++t) {
    readers.emplace_back([&, t] {
      for (size_t i = t; i < voxels.size(); i += 4) {
        double a = 0, b = 0;
        const bool ha = shared.esdfDistance(voxels[i], &a);
        const bool hb = reference.esdfDistance(voxels[i], &b);
        if (ha != hb || a != b) ++mismatches[t];
      }
    });
  }
  for (auto& r : readers) r.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(mismatches[t], 0) << "reader " << t;
  EXPECT_EQ(shared.esdfUpdateStats().updates, 1);
}

// The incremental update only works on what integration changed: re-integrating a frame queues
// band voxels only (free space carved again stays off the queue), and a view of a far place
// leaves every ESDF value of the mapped one as it was, with no more work than that frame's voxels.
TEST(Esdf, UpdateWorkIsBoundedByWhatIntegrationChanged) {
  const std::vector<Frame> frames = flightFrames();
  SemanticMap map(MapConfig{});
  for (const Frame& f : frames) map.integrate(f);
  map.updateEsdf();
  const int64_t queued0 = map.esdfUpdateStats().voxels_queued;
  map.integrate(frames.back());
  const int updated = map.lastIntegrateStats().voxels_updated;
  map.updateEsdf();
  const int64_t requeued = map.esdfUpdateStats().voxels_queued - queued0;
  EXPECT_GT(updated, 1000);
  EXPECT_LT(requeued, updated / 2) << "free space carved again was queued";
  const auto before = snapshot(map);
  ASSERT_GT(before.size(), 3000u);
  // A wall 30 m away, seen from 27 m: nothing of it lies within the ESDF's 2 m of the first map.
  Scene far;
  far.planes.push_back({Eigen::Vector3d(-1, 0, 0), -30.05});
  const Eigen::Vector3d cam(27.0, 0.01, 1.0);
  map.integrate(render(far, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX())));
  const int far_updated = map.lastIntegrateStats().voxels_updated;
  const int64_t queued1 = map.esdfUpdateStats().voxels_queued;
  const int64_t changed1 = map.esdfUpdateStats().voxels_changed;
  const auto after = snapshot(map);
  EXPECT_LE(map.esdfUpdateStats().voxels_queued - queued1, far_updated);
  EXPECT_GT(after.size(), before.size() + 1000);
  int moved = 0;
  for (const auto& [k, d] : before) moved += after.at(k) != d;
  EXPECT_EQ(moved, 0);
  // Its changes stay near the new wall: within 2 m (the ESDF's reach) of what the frame saw.
  EXPECT_LE(map.esdfUpdateStats().voxels_changed - changed1,
            static_cast<int64_t>(after.size() - before.size()) * 3);
}

TEST(Esdf, ConfigRejectsAnUnknownUpdateMode) {
  MapConfig config;
  config.esdf_update = "sometimes";
  std::string why;
  EXPECT_FALSE(config.isValid(&why));
  EXPECT_NE(why.find("esdf_update"), std::string::npos) << why;
}

}  // namespace
}  // namespace ooe::mapping
