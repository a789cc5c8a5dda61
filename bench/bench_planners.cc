// Planning step time of each planner on a half-explored paper maze: median and p95 per step, with
// the breakdown into sampling, collision checks and gain ray casting (eq. 3-5). Goal: median
// <= 10 ms per step for "ours" on one core.
//
// World: the paper maze (worlds::generateMaze, seed 7, 8 x 8 cells of 2.5 m, 2.5 m walls) on a
// 0.2 m grid. "Half-explored": the west half (x < 10 m) is observed (corridors free, walls
// occupied), the east half unknown, and a labelled map-frontier cluster sits on the frontier (a
// person seen but not yet mapped). Two map backends: the dense grid (planners/grid_map.h) and a
// block-hashed copy (16^3 voxel blocks in a hash map, as Voxblox and mapping::SemanticMap store
// them) so the lookup cost of the real map is represented. The vehicle flies each returned segment
// (teleported to its end); the map is static during the run.
#include <algorithm>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "ooe/bench/harness.h"
#include "ooe/planners/grid_map.h"
#include "ooe/planners/planner.h"
#include "ooe/worlds/maze.h"

namespace {

using namespace ooe;
using namespace ooe::planners;

// The grid's contents in hashed 16^3 blocks: same answers, the real map's kind of lookup.
class BlockHashView : public MapView {
 public:
  explicit BlockHashView(const DenseGridMap& grid, const Eigen::Vector3d& origin)
      : grid_(grid), vs_(grid.voxelSize()) {
    const VoxelIndex o = grid.indexOf(origin + Eigen::Vector3d::Constant(0.5 * vs_));
    for (int z = 0; z < grid.dims().z(); ++z)
      for (int y = 0; y < grid.dims().y(); ++y)
        for (int x = 0; x < grid.dims().x(); ++x) {
          const VoxelIndex v = o + VoxelIndex(x, y, z);
          Block& b = blocks_[key(v)];
          b.cls[local(v)] = static_cast<uint8_t>(grid.voxelClass(v));
          b.label[local(v)] = static_cast<int16_t>(grid.label(v));
        }
  }
  double voxelSize() const override { return vs_; }
  VoxelClass voxelClass(const VoxelIndex& v) const override {
    auto it = blocks_.find(key(v));
    return it == blocks_.end() ? VoxelClass::kUnknown
                               : static_cast<VoxelClass>(it->second.cls[local(v)]);
  }
  bool isMapFrontier(const VoxelIndex& v) const override {
    if (voxelClass(v) != VoxelClass::kUnknown) return false;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx || dy || dz) && voxelClass(v + VoxelIndex(dx, dy, dz)) == VoxelClass::kFree)
            return true;
    return false;
  }
  int label(const VoxelIndex& v) const override {
    auto it = blocks_.find(key(v));
    return it == blocks_.end() ? 0 : it->second.label[local(v)];
  }
  bool distance(const Eigen::Vector3d& p, double* d) const override {
    if (voxelClass(indexOf(p)) == VoxelClass::kUnknown) return false;
    return grid_.distance(p, d);  // ESDF values from the grid, after the block lookup above.
  }

 private:
  struct Block {
    uint8_t cls[4096] = {};
    int16_t label[4096] = {};
  };
  static int64_t key(const VoxelIndex& v) {
    const int64_t bx = v.x() >> 4, by = v.y() >> 4, bz = v.z() >> 4;
    return ((bx + (1 << 20)) << 42) | ((by + (1 << 20)) << 21) | (bz + (1 << 20));
  }
  static int local(const VoxelIndex& v) {
    return ((v.z() & 15) * 16 + (v.y() & 15)) * 16 + (v.x() & 15);
  }
  const DenseGridMap& grid_;
  double vs_;
  std::unordered_map<int64_t, Block> blocks_;
};

struct World {
  AlignedBox bounds{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(20, 20, 2.5)};
  Eigen::Vector3d origin{-0.4, -0.4, -0.2};
  DenseGridMap map{origin, Eigen::Vector3i(104, 104, 15), 0.2};
  Viewpoint start{Eigen::Vector3d(6.25, 8.75, 1.2), 0.0};
};

void buildWorld(World* w) {
  worlds::MazeConfig mc;
  mc.seed = 7;
  const worlds::Maze maze = worlds::generateMaze(mc);
  const double half = 10.0;
  // Observed half: everything with x < 10 m is free, then walls and floor overwrite.
  w->map.fillBox({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(half, 20, 2.5)}, VoxelClass::kFree);
  for (const AlignedBox& b : maze.wall_boxes_W) {
    AlignedBox obs = b;
    obs.max.x() = std::min(obs.max.x(), half);
    if (obs.max.x() > obs.min.x()) w->map.fillBox(obs, VoxelClass::kOccupied);
  }
  w->map.fillBox({Eigen::Vector3d(-0.4, -0.4, -0.2), Eigen::Vector3d(half, 20.4, 0.0)},
                 VoxelClass::kOccupied);
  // A labelled map-frontier cluster on the frontier (x just above 10 m), 3 x 8 voxels.
  for (double y = 12.1; y < 12.7; y += 0.2)
    for (double z = 0.3; z < 1.9; z += 0.2) {
      const VoxelIndex v = w->map.indexOf(Eigen::Vector3d(half + 0.1, y, z));
      if (w->map.isMapFrontier(v)) w->map.setLabel(v, 1);
    }
  w->map.updateEsdf();
}

struct Breakdown {
  std::vector<double> total, sampling, collision, gain;
  std::vector<double> frontier;  // Steps that flew to a frontier (a global search each).
  std::vector<double> nodes, evals;
};

Breakdown runPlanner(const std::string& name, const World& w, const MapView& view, int steps) {
  PlannerContext c;
  c.bounds_W = w.bounds;
  c.start_W = w.start.position;
  c.seed = 1234;
  auto planner = makePlanner(name, c);
  PlannerInput in;
  in.view = &view;
  in.current = w.start;
  Breakdown b;
  for (int i = 0; i < steps; ++i) {
    const PlanResult r = planner->plan(in);
    if (r.status == PlanStatus::kExhausted) break;
    b.total.push_back(r.stats.time_ms);
    b.sampling.push_back(r.stats.sampling_ms);
    b.collision.push_back(r.stats.collision_ms);
    b.gain.push_back(r.stats.gain_ms);
    b.nodes.push_back(r.stats.nodes_in_tree);
    b.evals.push_back(r.stats.gain_evaluations);
    if (r.stats.action == "frontier") b.frontier.push_back(r.stats.time_ms);
    if (r.status == PlanStatus::kOk && !r.segment.waypoints.empty())
      in.current = r.segment.waypoints.back();
  }
  return b;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::max(5, std::atoi(argv[1])) : 60;
  World w;
  buildWorld(&w);
  BlockHashView hashed(w.map, w.origin);
  ooe::bench::Suite suite("planners");
  for (const std::string& name : plannerNames()) {  // Every registered planner.
    for (int backend = 0; backend < 2; ++backend) {
      const MapView& view = backend == 0 ? static_cast<const MapView&>(w.map) : hashed;
      const std::string tag = name + (backend == 0 ? "_grid" : "_hashed");
      const Breakdown b = runPlanner(name, w, view, steps);
      ooe::bench::Options o;
      o.unit = "step";
      o.warmup = 0;
      suite.addSamples(tag + "_step", b.total, o);
      suite.addSamples(tag + "_sampling", b.sampling, o);
      suite.addSamples(tag + "_collision", b.collision, o);
      suite.addSamples(tag + "_gain", b.gain, o);
      if (!b.frontier.empty()) suite.addSamples(tag + "_frontier_search_step", b.frontier, o);
      suite.note(tag + "_steps", std::to_string(b.total.size()));
      suite.note(tag + "_median_nodes", std::to_string(median(b.nodes)));
      suite.note(tag + "_median_gain_evals", std::to_string(median(b.evals)));
    }
  }
  suite.note("goal", "ours median <= 10 ms per step on one core");
  suite.note("peak_rss_mib", std::to_string(ooe::bench::peakRssMiB()));
  suite.print();
  suite.writeJson("bench_planners.json");
  return 0;
}
