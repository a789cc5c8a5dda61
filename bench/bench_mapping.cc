// Mapping benchmark (paper §III-C): TSDF + ESDF update per 320x200 frame at 0.2 m on the paper
// maze, the same frames through each TSDF integrator side by side and through OctoMap
// (insertPointCloud, 0.2 m, same max range), the memory of a fully explored map and the size of its
// checkpoint.
//
// Frames are synthesised analytically: depth by exact ray-box intersection against the generated
// paper maze's wall boxes and floor (worlds::generateMaze, the default paper maze), along a tour
// that visits every cell (depth-first over the maze's passages, a 360 deg look-around in each new
// cell), 1.2 m above the floor.
//
//   bench_mapping [--frames N] [--octomap-frames N] [--json FILE]

#include <octomap/octomap.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "ooe/bench/harness.h"
#include "ooe/common/camera.h"
#include "ooe/common/frame.h"
#include "ooe/mapping/object_hypotheses.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/worlds/maze.h"

namespace {

using ooe::AlignedBox;
using ooe::Frame;
using ooe::PinholeCamera;
using ooe::Transformation;

double rayBox(const AlignedBox& b, const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d) {
  double t0 = 0, t1 = 1e30;
  for (int i = 0; i < 3; ++i) {
    double ta = (b.min[i] - o[i]) * inv_d[i], tb = (b.max[i] - o[i]) * inv_d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return 1e30;
  }
  return t0 > 0 ? t0 : 1e30;
}

// Signed distance from p to the union of the boxes (negative inside one).
double boxesDistance(const std::vector<AlignedBox>& boxes, const Eigen::Vector3d& p) {
  double best = 1e30;
  for (const AlignedBox& b : boxes) {
    const Eigen::Vector3d q = (p - b.min).cwiseMin(b.max - p);  // > 0 inside, per axis.
    double d;
    if ((q.array() >= 0).all()) {
      d = -q.minCoeff();
    } else {
      d = (p - p.cwiseMax(b.min).cwiseMin(b.max)).norm();
    }
    best = std::min(best, d);
  }
  return best;
}

// Depth frame of the boxes seen from T_W_C (boxes culled to the camera's range first).
Frame renderBoxes(const std::vector<AlignedBox>& boxes, const PinholeCamera& cam,
                  const Transformation& T_W_C) {
  Frame f;
  f.camera = cam;
  f.T_W_C = T_W_C;
  f.depth_m = ooe::DepthImage(cam.width(), cam.height(), 0.f);
  const Eigen::Vector3d o = T_W_C.translation();
  std::vector<AlignedBox> near;
  for (const AlignedBox& b : boxes) {
    const Eigen::Vector3d q = o.cwiseMax(b.min).cwiseMin(b.max);
    if ((q - o).norm() <= cam.rangeM() * 1.8) near.push_back(b);
  }
  for (int row = 0; row < cam.height(); ++row) {
    for (int col = 0; col < cam.width(); ++col) {
      const Eigen::Vector3d d_C = cam.rayDirection(Eigen::Vector2d(col + 0.5, row + 0.5));
      const Eigen::Vector3d d_W = T_W_C.linear() * d_C;
      const Eigen::Vector3d inv(1.0 / d_W.x(), 1.0 / d_W.y(), 1.0 / d_W.z());
      double t = 1e30;
      for (const AlignedBox& b : near) t = std::min(t, rayBox(b, o, inv));
      const double z = t * d_C.z();
      if (t < 1e29 && z >= cam.nearM() && z <= cam.rangeM())
        f.depth_m.at(col, row) = static_cast<float>(z);
    }
  }
  return f;
}

Transformation cameraPose(const Eigen::Vector3d& p, double yaw) {
  // Body at p with yaw; camera looking along body x (optical frame), as CameraConfig::T_B_C.
  Transformation T = ooe::poseFromXyzYaw(p, yaw);
  Transformation T_B_C = Transformation::Identity();
  T_B_C.linear() = ooe::R_B_C_forward();
  return T * T_B_C;
}

// Poses of a tour over every cell: depth-first over open passages, 0.25 m steps, facing the
// direction of travel, with a 360 deg look-around (8 x 45 deg) on entering a cell.
std::vector<Transformation> tour(const ooe::worlds::Maze& maze, double height) {
  const auto& L = maze.layout;
  std::vector<Transformation> poses;
  std::vector<bool> seen(L.rows * L.cols, false);
  double yaw = 0;
  auto visit = [&](auto&& self, int r, int c) -> void {
    seen[r * L.cols + c] = true;
    const Eigen::Vector2d cc = maze.cellCenter(r, c);
    for (int k = 0; k < 8; ++k)
      poses.push_back(cameraPose(Eigen::Vector3d(cc.x(), cc.y(), height), yaw + k * M_PI / 4));
    for (int n : L.neighbours(r, c)) {
      const int nr = n / L.cols, nc = n % L.cols;
      if (seen[n]) continue;
      const Eigen::Vector2d nn = maze.cellCenter(nr, nc);
      auto walk = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        const Eigen::Vector2d d = b - a;
        yaw = std::atan2(d.y(), d.x());
        const int steps = static_cast<int>(std::ceil(d.norm() / 0.25));
        for (int s = 1; s <= steps; ++s) {
          const Eigen::Vector2d p = a + d * (static_cast<double>(s) / steps);
          poses.push_back(cameraPose(Eigen::Vector3d(p.x(), p.y(), height), yaw));
        }
      };
      walk(cc, nn);
      self(self, nr, nc);
      walk(nn, cc);
    }
  };
  visit(visit, 0, 0);
  return poses;
}

double octomapInsert(octomap::OcTree* tree, const Frame& f, int stride) {
  octomap::Pointcloud cloud;
  const Eigen::Vector3d o = f.T_W_C.translation();
  for (int row = stride / 2; row < f.depth_m.height(); row += stride)
    for (int col = stride / 2; col < f.depth_m.width(); col += stride) {
      const float z = f.depth_m.at(col, row);
      if (!(z > 0)) continue;
      const Eigen::Vector3d p = f.T_W_C * f.camera.backProjectPixel(col, row, z);
      cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                      static_cast<float>(p.z()));
    }
  tree->insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), f.camera.rangeM());
  return static_cast<double>(cloud.size());
}

// Thread CPU time [ms]: the figures for "one core" on a shared, loaded machine (wall time counts
// the time other processes hold the core).
double cpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Per-frame CPU-time samples of `reps` runs of fn (fn processes n frames).
template <class F>
std::vector<double> cpuSamples(int reps, double n, F&& fn) {
  std::vector<double> out;
  for (int r = 0; r < reps; ++r) {
    const double t0 = cpuMs();
    fn();
    out.push_back((cpuMs() - t0) / n);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int max_frames = 1 << 30, octo_frames = 40;
  char buf_note[160];
  std::string json = "bench_mapping.json";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) max_frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--octomap-frames")) octo_frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--json")) json = argv[i + 1];
  }
  ooe::bench::Suite suite("mapping");
  const ooe::worlds::Maze maze = ooe::worlds::generateMaze(ooe::worlds::MazeConfig{});
  std::vector<AlignedBox> boxes = maze.wall_boxes_W;
  if (maze.floor_box_W.size().norm() > 0) boxes.push_back(maze.floor_box_W);
  const PinholeCamera cam = PinholeCamera::fromConfig(ooe::CameraConfig{});
  std::vector<Transformation> poses = tour(maze, 1.2);
  if (static_cast<int>(poses.size()) > max_frames) poses.resize(max_frames);
  std::printf("paper maze: %zu boxes, tour of %zu frames (320x200, 80x50 deg, 4 m)\n", boxes.size(),
              poses.size());

  // 1. Full tour: TSDF + ESDF per frame into one map (fully explored at the end).
  const double rss_before = ooe::bench::peakRssMiB();
  ooe::mapping::MapConfig config;      // 0.2 m, the default integrator.
  config.esdf_update = "every_frame";  // Per-frame ESDF figures; on_demand is timed in 1b.
  ooe::mapping::SemanticMap map(config);
  std::vector<double> total_ms, cpu_ms, tsdf_ms, esdf_ms;
  std::vector<Frame> octo_set;
  const int octo_every =
      std::max<int>(1, static_cast<int>(poses.size()) / std::max(octo_frames, 1));
  for (size_t i = 0; i < poses.size(); ++i) {
    Frame f = renderBoxes(boxes, cam, poses[i]);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuMs();
    map.integrate(f);
    cpu_ms.push_back(cpuMs() - c0);
    const auto t1 = std::chrono::steady_clock::now();
    total_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    tsdf_ms.push_back(map.lastIntegrateStats().tsdf_ms);
    esdf_ms.push_back(map.lastIntegrateStats().esdf_ms);
    if (static_cast<int>(i) % octo_every == 0 && static_cast<int>(octo_set.size()) < octo_frames)
      octo_set.push_back(std::move(f));
  }
  suite.addSamples("tour_tsdf_esdf_wall", total_ms, {.unit = "frame"});
  suite.addSamples("tour_tsdf_esdf_cpu", cpu_ms, {.unit = "frame"});
  suite.addSamples("tour_tsdf_only_wall", tsdf_ms, {.unit = "frame"});
  suite.addSamples("tour_esdf_only_wall", esdf_ms, {.unit = "frame"});
  const double rss_after = ooe::bench::peakRssMiB();

  // 1a. Where the integrators disagree: the tour through a projective and a fast map, every voxel
  // either observed compared by class, the disagreements binned by their true distance to the
  // maze (the boxes' signed distance) and judged against it (occupied iff within r/2 of a wall
  // or inside one; free iff farther).
  {
    ooe::mapping::MapConfig pc = config, fc = config;
    pc.integrator = "projective";
    fc.integrator = "fast";
    pc.esdf_update = fc.esdf_update = "on_demand";
    ooe::mapping::SemanticMap proj(pc), fast(fc);
    for (const Transformation& T : poses) {
      const Frame f = renderBoxes(boxes, cam, T);
      proj.integrate(f);
      fast.integrate(f);
    }
    std::vector<ooe::mapping::VoxelIndex> all = proj.observedVoxels();
    const std::vector<ooe::mapping::VoxelIndex> more = fast.observedVoxels();
    all.insert(all.end(), more.begin(), more.end());
    std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
      return std::tie(a.z(), a.y(), a.x()) < std::tie(b.z(), b.y(), b.x());
    });
    all.erase(std::unique(all.begin(), all.end()), all.end());
    const double r = config.voxel_size_m;
    long differ = 0, occupancy_differ = 0, near_wall = 0, proj_right = 0, fast_right = 0;
    long only_proj = 0, only_fast = 0;
    for (const ooe::mapping::VoxelIndex& v : all) {
      const ooe::mapping::VoxelClass a = proj.voxelClass(v), b = fast.voxelClass(v);
      if (a == b) continue;
      ++differ;
      only_proj += b == ooe::mapping::VoxelClass::kUnknown;
      only_fast += a == ooe::mapping::VoxelClass::kUnknown;
      if (a == ooe::mapping::VoxelClass::kUnknown || b == ooe::mapping::VoxelClass::kUnknown)
        continue;
      ++occupancy_differ;
      const double d = boxesDistance(boxes, proj.centerOf(v));
      near_wall += std::abs(d) <= 1.5 * r;
      const bool truly_occupied = d <= 0.5 * r;
      proj_right += (a == ooe::mapping::VoxelClass::kOccupied) == truly_occupied;
      fast_right += (b == ooe::mapping::VoxelClass::kOccupied) == truly_occupied;
    }
    std::snprintf(
        buf_note, sizeof(buf_note),
        "%zu observed by either; %ld differ: %ld seen by projective only, %ld by fast only",
        all.size(), differ, only_proj, only_fast);
    suite.note("integrators_disagree", buf_note);
    std::snprintf(buf_note, sizeof(buf_note),
                  "%ld (%.2f %%); %ld of them within 1.5 r of a wall; right by the boxes: "
                  "projective %ld, fast %ld",
                  occupancy_differ, 100.0 * occupancy_differ / std::max<size_t>(all.size(), 1),
                  near_wall, proj_right, fast_right);
    suite.note("integrators_occupied_vs_free", buf_note);
  }

  // 1b. The same tour with the ESDF on demand (the default), brought up to date every 20 frames
  // (2 s at 10 Hz: about how often a trial plans). Per-frame cost = the updates' total / frames.
  {
    ooe::mapping::MapConfig lazy_config;
    lazy_config.esdf_update = "on_demand";
    ooe::mapping::SemanticMap lazy(lazy_config);
    std::vector<double> per_update_ms;
    double tsdf_total_ms = 0;
    for (size_t i = 0; i < poses.size(); ++i) {
      lazy.integrate(renderBoxes(boxes, cam, poses[i]));
      tsdf_total_ms += lazy.lastIntegrateStats().tsdf_ms;
      if (i % 20 == 19 || i + 1 == poses.size()) {
        const auto t0 = std::chrono::steady_clock::now();
        lazy.updateEsdf();
        per_update_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
    }
    suite.addSamples("tour_esdf_on_demand_every_20_frames", per_update_ms, {.unit = "update"});
    double esdf_total_ms = 0, eager_total_ms = 0;
    for (double v : per_update_ms) esdf_total_ms += v;
    for (double v : esdf_ms) eager_total_ms += v;
    const double frames = static_cast<double>(poses.size());
    std::snprintf(buf_note, sizeof(buf_note), "%.3f ms/frame (every frame: %.3f; ratio %.2fx)",
                  esdf_total_ms / frames, eager_total_ms / frames,
                  esdf_total_ms > 0 ? eager_total_ms / esdf_total_ms : 0.0);
    suite.note("esdf_on_demand_per_frame", buf_note);
    std::snprintf(buf_note, sizeof(buf_note), "%.3f ms/frame",
                  (tsdf_total_ms + esdf_total_ms) / frames);
    suite.note("tsdf_plus_esdf_on_demand_per_frame", buf_note);
  }

  // 2. Memory and checkpoint of the explored map.
  const std::string ckpt = (std::filesystem::temp_directory_path() /
                            ("bench_mapping_" + std::to_string(::getpid()) + ".map"))
                               .string();
  suite.run("checkpoint_save", [&] { (void)map.save(ckpt); }, {.warmup = 1, .repetitions = 5});
  const auto ckpt_bytes = std::filesystem::file_size(ckpt);
  suite.run("checkpoint_load",
            [&] { ooe::bench::doNotOptimize(ooe::mapping::SemanticMap::load(ckpt).numBlocks()); },
            {.warmup = 1, .repetitions = 5});
  std::filesystem::remove(ckpt);
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%.2f", map.memoryBytes() / 1048576.0);
  suite.note("map_memory_MiB", buf);
  std::snprintf(buf, sizeof(buf), "%.1f (growth during tour %.1f)", rss_after,
                rss_after - rss_before);
  suite.note("peak_rss_MiB", buf);
  suite.note("map_blocks", std::to_string(map.numBlocks()));
  suite.note("observed_voxels", std::to_string(map.observedVoxels().size()));
  suite.note("occupied_voxels", std::to_string(map.occupiedVoxelCenters().size()));
  std::snprintf(buf, sizeof(buf), "%.1f KiB", ckpt_bytes / 1024.0);
  suite.note("checkpoint_size", buf);

  // 2b. Object hypotheses (ours_tracked's step), on the labels of a late paper-maze map: 8 people
  // of 40 surface labels each, 600 frontier labels in 30 patches pointing past them or nowhere, 60
  // single ghost labels on walls; the explored map's occupied voxels stand in for the surfaces.
  {
    const std::vector<Eigen::Vector3d> occ = map.occupiedVoxelCenters();
    std::vector<ooe::mapping::LabelledVoxel> labels;
    const auto add = [&](const Eigen::Vector3d& c, bool frontier, const Eigen::Vector3d& dir) {
      ooe::mapping::LabelledVoxel v;
      v.index = map.indexOf(c);
      v.center_W = map.centerOf(v.index);
      v.frontier = frontier;
      v.direction_W = dir;
      v.detections = frontier ? 3 : 12;
      labels.push_back(v);
    };
    for (size_t p = 0; p < 8 && !occ.empty(); ++p) {
      const Eigen::Vector3d& c = occ[(p * 7919) % occ.size()];
      for (int k = 0; k < 40; ++k)
        add(c + Eigen::Vector3d(0.2 * (k % 2), 0.2 * ((k / 2) % 2), 0.2 * (k / 4)), false,
            Eigen::Vector3d(3, 0, 0));
    }
    for (int p = 0; p < 30; ++p)
      for (int k = 0; k < 20; ++k)
        add(Eigen::Vector3d(1.0 + 0.6 * p, 2.0 + 0.2 * (k % 5), 0.4 + 0.2 * (k / 5)), true,
            Eigen::Vector3d(p % 3 == 0 ? 0.0 : 4.0, p % 3 == 0 ? 4.0 : 0.0, 0.0));
    for (int g = 0; g < 60 && !occ.empty(); ++g)
      add(occ[(static_cast<size_t>(g) * 104729) % occ.size()], false, Eigen::Vector3d(0, 0, 1));
    const ooe::mapping::HypothesisConfig hc;
    suite.run(
        "object_hypotheses",
        [&] { ooe::bench::doNotOptimize(ooe::mapping::buildHypotheses(labels, hc).of_voxel); },
        {.warmup = 2, .repetitions = 50, .unit = "update"});
    suite.note("object_hypotheses_labels", std::to_string(labels.size()));
  }

  // 3. The same recorded frames through each integrator and through OctoMap, fresh maps each
  // repetition, CPU time per frame. "map update": integrate() with the ESDF left queued (TSDF and
  // labels: what OctoMap's insertion does); "with ESDF": the ESDF brought up to date every frame.
  const double n = static_cast<double>(octo_set.size());
  const int stride = [&] {
    ooe::mapping::MapConfig fast = config;
    fast.integrator = "fast";
    return ooe::mapping::SemanticMap(fast).pixelStride(cam);
  }();
  for (const char* integrator : {"projective", "fast", "merged"}) {
    ooe::mapping::MapConfig update = config;
    update.integrator = integrator;
    update.esdf_update = "on_demand";
    ooe::mapping::MapConfig with_esdf = update;
    with_esdf.esdf_update = "every_frame";
    double projected = 0, updated = 0;
    suite.addSamples(std::string(integrator) + "_map_update_cpu",
                     cpuSamples(5, n,
                                [&] {
                                  ooe::mapping::SemanticMap m(update);
                                  projected = updated = 0;
                                  for (const Frame& f : octo_set) {
                                    m.integrate(f);
                                    projected += m.lastIntegrateStats().voxels_projected;
                                    updated += m.lastIntegrateStats().voxels_updated;
                                  }
                                }),
                     {.unit = "frame"});
    suite.addSamples(std::string(integrator) + "_with_esdf_cpu",
                     cpuSamples(5, n,
                                [&] {
                                  ooe::mapping::SemanticMap m(with_esdf);
                                  for (const Frame& f : octo_set) m.integrate(f);
                                }),
                     {.unit = "frame"});
    std::snprintf(buf_note, sizeof(buf_note), "%.0f updated, %.0f projected", updated / n,
                  projected / n);
    suite.note(std::string(integrator) + "_voxels_per_frame", buf_note);
  }
  double points = 0;
  suite.addSamples("octomap_all_pixels_cpu",
                   cpuSamples(3, n,
                              [&] {
                                octomap::OcTree tree(0.2);
                                points = 0;
                                for (const Frame& f : octo_set)
                                  points += octomapInsert(&tree, f, 1);
                              }),
                   {.unit = "frame"});
  suite.note("octomap_points_per_frame", std::to_string(static_cast<int>(points / n)));
  suite.addSamples("octomap_same_stride_cpu",
                   cpuSamples(3, n,
                              [&] {
                                octomap::OcTree tree(0.2);
                                for (const Frame& f : octo_set) octomapInsert(&tree, f, stride);
                              }),
                   {.unit = "frame"});
  suite.note("octomap_same_stride", std::to_string(stride) + " (the fast integrator's)");
  suite.compare("projective_vs_fast", "projective_map_update_cpu", "fast_map_update_cpu");
  suite.compare("projective_vs_octomap_same_stride", "projective_map_update_cpu",
                "octomap_same_stride_cpu");
  suite.compare("fast_vs_octomap_same_stride", "fast_map_update_cpu", "octomap_same_stride_cpu");
  suite.compare("projective_vs_octomap_all_pixels", "projective_map_update_cpu",
                "octomap_all_pixels_cpu");
  suite.compare("projective_with_esdf_vs_octomap_same_stride", "projective_with_esdf_cpu",
                "octomap_same_stride_cpu");
  suite.print();
  suite.writeJson(json);
  return 0;
}
