#include "ooe/planners/frontier_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace ooe::planners {

namespace {

constexpr double kMaxShortcutM = 6.0;  // Longest straight piece of a shortened path.
constexpr double kThinM = 1.0;         // Evaluated goal candidates lie at least this far apart.

// Lattice points along one axis: n points s apart, centred in [lo, hi].
void axisLattice(double lo, double hi, double s, double* origin, int* n) {
  const double length = std::max(0.0, hi - lo);
  *n = std::max(1, static_cast<int>(std::floor(length / s + 1e-9)) + 1);
  *origin = lo + 0.5 * (length - (*n - 1) * s);
}

std::pair<int, int> edgeKey(int i, int j) { return {std::min(i, j), std::max(i, j)}; }

// The map with voxel classes read from the search's class grid where it covers them (the
// traversability probes ask thousands of times); everything else from the map itself.
class GridClassView : public MapView {
 public:
  GridClassView(const MapView& map, const VoxelIndex& lo, const Eigen::Vector3i& dims,
                const std::vector<uint8_t>& cls)
      : map_(map), lo_(lo), dims_(dims), cls_(cls) {}
  double voxelSize() const override { return map_.voxelSize(); }
  VoxelClass voxelClass(const VoxelIndex& index) const override {
    const VoxelIndex q = index - lo_;
    if ((q.array() < 0).any() || (q.array() >= dims_.array()).any()) return map_.voxelClass(index);
    return static_cast<VoxelClass>(
        cls_[(static_cast<size_t>(q.z()) * dims_.y() + q.y()) * dims_.x() + q.x()]);
  }
  bool isMapFrontier(const VoxelIndex& index) const override { return map_.isMapFrontier(index); }
  int label(const VoxelIndex& index) const override { return map_.label(index); }
  bool distance(const Eigen::Vector3d& p_W, double* distance_m) const override {
    return map_.distance(p_W, distance_m);
  }

 private:
  const MapView& map_;
  VoxelIndex lo_;
  Eigen::Vector3i dims_;
  const std::vector<uint8_t>& cls_;
};

}  // namespace

FrontierSearch::FrontierSearch(const PlannerConfig& config, const Region& bounds_W)
    : config_(config), bounds_(bounds_W), spacing_(config.frontier_lattice_m) {
  const double z_lo = std::max(bounds_W.box.min.z(), config.floor_m);
  const double z_hi = std::min(bounds_W.box.max.z(), config.ceiling_m);
  axisLattice(bounds_W.box.min.x(), bounds_W.box.max.x(), spacing_, &origin_.x(), &dims_.x());
  axisLattice(bounds_W.box.min.y(), bounds_W.box.max.y(), spacing_, &origin_.y(), &dims_.y());
  axisLattice(z_lo, z_hi, spacing_, &origin_.z(), &dims_.z());
}

Eigen::Vector3d FrontierSearch::point(int i) const {
  const int x = i % dims_.x(), y = (i / dims_.x()) % dims_.y(), z = i / (dims_.x() * dims_.y());
  return origin_ + spacing_ * Eigen::Vector3d(x, y, z);
}

bool FrontierSearch::isBarred(const Eigen::Vector3d& p) const {
  const double r2 = config_.frontier_blacklist_radius_m * config_.frontier_blacklist_radius_m;
  for (const Eigen::Vector3d& b : barred_)
    if ((b - p).squaredNorm() <= r2) return true;
  return false;
}

bool FrontierSearch::search(const MapView& map, VisibilityCaster* caster,
                            const Traversability& trav, const Viewpoint& from, double beta,
                            FrontierGoal* goal, FrontierSearchStats* stats, PlanStats* plan_stats,
                            const FrontierSearchMode& mode) {
  *stats = FrontierSearchStats{};
  stats->barred = barredCount();

  // 1. Voxel classes over the bounds (one voxel of margin), the frontier voxels, and every free
  //    voxel's distance to the nearest one through free space (26-connected breadth-first steps,
  //    up to frontier_view_distance_m): frontier behind a wall is not near.
  const VoxelIndex lo = map.indexOf(bounds_.box.min) - VoxelIndex::Ones();
  const VoxelIndex hi = map.indexOf(bounds_.box.max) + VoxelIndex::Ones();
  const Eigen::Vector3i d = hi - lo + VoxelIndex::Ones();
  auto lin = [&](int x, int y, int z) {
    return static_cast<int>((static_cast<size_t>(z) * d.y() + y) * d.x() + x);
  };
  const int nv = d.x() * d.y() * d.z();
  const uint8_t kUnknown = static_cast<uint8_t>(VoxelClass::kUnknown);
  const uint8_t kFree = static_cast<uint8_t>(VoxelClass::kFree);
  std::vector<uint8_t> cls(nv);
  map.voxelClasses(lo, d, cls.data());
  int offsets[27];
  for (int k = 0; k < 27; ++k) offsets[k] = lin(k % 3, (k / 3) % 3, k / 9) - lin(1, 1, 1);
  const double view_distance_m =
      mode.view_distance_m > 0 ? mode.view_distance_m : config_.frontier_view_distance_m;
  const int max_steps =
      std::max(1, std::min(250, static_cast<int>(std::ceil(view_distance_m / map.voxelSize()))));
  std::vector<uint8_t> steps(nv, 255);
  std::vector<int> wave, next_wave;
  // Each unknown voxel of the grid's interior whose centre lies in the bounds, under the ceiling.
  const auto forEachUnknownInBounds = [&](const auto& fn) {
    for (int z = 1; z + 1 < d.z(); ++z) {
      const double cz = map.centerOf(lo + VoxelIndex(0, 0, z)).z();
      if (cz < bounds_.box.min.z() || cz > bounds_.box.max.z() || cz > config_.ceiling_m) continue;
      for (int y = 1; y + 1 < d.y(); ++y)
        for (int x = 1; x + 1 < d.x(); ++x) {
          const int i = lin(x, y, z);
          if (cls[i] != kUnknown) continue;
          if (!bounds_.contains(map.centerOf(lo + VoxelIndex(x, y, z)))) continue;
          fn(i);
        }
    }
  };
  // Clusters below the minimum size: their voxels are marked and seed nothing.
  std::vector<uint8_t> small_cluster;
  if (mode.min_cluster_voxels > 1) {
    small_cluster.assign(nv, 0);
    std::vector<uint8_t> is_frontier(nv, 0);
    forEachUnknownInBounds([&](int i) {
      for (const int o : offsets) {
        if (cls[i + o] == kFree) {
          is_frontier[i] = 1;
          break;
        }
      }
    });
    std::vector<uint8_t> seen(nv, 0);
    std::vector<int> cluster, stack;
    for (int i = 0; i < nv; ++i) {
      if (!is_frontier[i] || seen[i]) continue;
      cluster.clear();
      stack.assign(1, i);
      seen[i] = 1;
      while (!stack.empty()) {
        const int c = stack.back();
        stack.pop_back();
        cluster.push_back(c);
        for (const int o : offsets) {
          const int j = c + o;  // Frontier voxels are interior: j stays in the grid.
          if (is_frontier[j] && !seen[j]) {
            seen[j] = 1;
            stack.push_back(j);
          }
        }
      }
      if (static_cast<int>(cluster.size()) < mode.min_cluster_voxels) {
        for (const int c : cluster) small_cluster[c] = 1;
      } else {
        ++stats->frontier_clusters;
      }
    }
  }
  if (mode.targets != nullptr) {
    for (const VoxelIndex& t : *mode.targets) {
      const VoxelIndex q = t - lo;
      if ((q.array() < 1).any() || (q.array() + 1 >= d.array()).any()) continue;
      const int i = lin(q.x(), q.y(), q.z());
      ++stats->frontier_voxels;
      for (const int o : offsets) {
        const int j = i + o;
        if (cls[j] == kFree && steps[j] == 255) {
          steps[j] = 1;
          wave.push_back(j);
        }
      }
    }
  }
  if (mode.targets == nullptr)
    forEachUnknownInBounds([&](int i) {
      if (!small_cluster.empty() && small_cluster[i]) return;
      bool frontier = false;
      for (const int o : offsets) {
        const int j = i + o;
        if (cls[j] == kFree) {
          frontier = true;
          if (steps[j] == 255) {
            steps[j] = 1;
            wave.push_back(j);
          }
        }
      }
      stats->frontier_voxels += frontier;
    });
  for (int step = 2; step <= max_steps && !wave.empty(); ++step) {
    next_wave.clear();
    for (const int i : wave) {
      const int x = i % d.x(), y = (i / d.x()) % d.y(), z = i / (d.x() * d.y());
      if (x == 0 || y == 0 || z == 0 || x + 1 == d.x() || y + 1 == d.y() || z + 1 == d.z())
        continue;  // The margin layer is not expanded (its neighbours lie outside the grid).
      for (const int o : offsets) {
        const int j = i + o;
        if (cls[j] == kFree && steps[j] == 255) {
          steps[j] = static_cast<uint8_t>(step);
          next_wave.push_back(j);
        }
      }
    }
    wave.swap(next_wave);
  }
  auto nearFrontier = [&](const Eigen::Vector3d& p) {
    const VoxelIndex q = map.indexOf(p) - lo;
    if ((q.array() < 0).any() || (q.array() >= d.array()).any()) return false;
    return steps[lin(q.x(), q.y(), q.z())] <= max_steps;
  };

  // 2. Dijkstra over the lattice from the vehicle.
  const GridClassView fast(map, lo, d, cls);
  // The gain casts read the same classes through the grid (their memo is this search's).
  if (!search_cache_ready_) {
    search_cache_.reset(&fast, bounds_.box);
    search_cache_ready_ = true;
  }
  search_cache_.beginStep(&fast);
  const int n = dims_.x() * dims_.y() * dims_.z();
  stats->lattice_points = n;
  const double radius = config_.collision_radius_m + config_.esdf_margin_m;
  std::vector<int8_t> state(n, -1);  // -1 not yet checked, 0 blocked, 1 traversable.
  std::vector<float> clear(n, 0.f);
  auto nodeOk = [&](int i) {
    if (state[i] < 0) {
      const Eigen::Vector3d p = point(i);
      double c = 0.0;
      state[i] = trav.isTraversable(fast, p, &c) ? 1 : 0;
      if (state[i] == 1) clear[i] = static_cast<float>(c);
    }
    return state[i] == 1;
  };
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);  // -2: joined to the vehicle directly.
  std::vector<uint8_t> settled(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  // Joined to the vehicle: lattice points within two spacings whose straight line passes the full
  // segment check; none (the vehicle in a tight spot), then within four.
  const Eigen::Vector3i base =
      ((from.position - origin_) / spacing_).array().floor().cast<int>().matrix();
  for (int reach = 2; reach <= 4 && queue.empty(); reach += 2)
    for (int dz = 1 - reach; dz <= reach; ++dz)
      for (int dy = 1 - reach; dy <= reach; ++dy)
        for (int dx = 1 - reach; dx <= reach; ++dx) {
          const Eigen::Vector3i q = base + Eigen::Vector3i(dx, dy, dz);
          if ((q.array() < 0).any() || (q.array() >= dims_.array()).any()) continue;
          const int i = index(q.x(), q.y(), q.z());
          const double len = (point(i) - from.position).norm();
          if (len > reach * spacing_ || !nodeOk(i)) continue;
          if (!trav.isSegmentTraversable(fast, from.position, point(i))) continue;
          if (len < dist[i]) {
            dist[i] = len;
            parent[i] = -2;
            queue.push({len, i});
          }
        }

  const double v = config_.v_max_m_s, a = config_.a_max_m_s2;
  auto travelTime = [&](double length) { return length / v + v / a; };
  const int budget = mode.max_candidates == 0  ? config_.frontier_max_candidates
                     : mode.max_candidates < 0 ? std::numeric_limits<int>::max()
                                               : mode.max_candidates;
  const double goal_clearance2 = config_.object_clearance_m * config_.object_clearance_m;
  const auto goalClear = [&](const Eigen::Vector3d& p) {
    if (mode.goals_clear_of == nullptr) return true;
    for (const Eigen::Vector3d& c : *mode.goals_clear_of)
      if ((c - p).squaredNorm() < goal_clearance2) return false;
    return true;
  };
  int best = -1;
  double best_score = 0, best_yaw = 0;
  std::vector<Eigen::Vector3d> evaluated_at;
  VisCounts best_counts;
  while (!queue.empty()) {
    const auto [di, i] = queue.top();
    queue.pop();
    if (settled[i]) continue;
    settled[i] = 1;
    ++stats->reached;
    const Eigen::Vector3d p = point(i);
    if (nearFrontier(p) && !isBarred(p) && goalClear(p)) {
      ++stats->candidates;
      // Candidates thinned to one per kThinM: small pockets of frontier near the vehicle must not
      // use up the evaluations a farther frontier needs.
      bool thin = false;
      for (const Eigen::Vector3d& e : evaluated_at)
        if ((e - p).squaredNorm() < kThinM * kThinM) {
          thin = true;
          break;
        }
      if (!thin && stats->evaluated < budget) {
        evaluated_at.push_back(p);
        ++stats->evaluated;
        ++plan_stats->gain_evaluations;
        caster->castPanorama(search_cache_, p);
        VisCounts c;
        const double yaw = caster->bestYaw(config_.yaw_directions, beta, &c);
        const double g = c.unknown + beta * caster->objectCount(c);
        const double score = g / travelTime(di);
        if (g >= config_.frontier_min_gain && score > best_score) {
          best = i;
          best_score = score;
          best_yaw = yaw;
          best_counts = c;
          if (mode.nearest) break;  // Dijkstra order: the first acceptable goal is the nearest.
        }
      }
    }
    // Budget spent and a goal in hand: no farther point can be evaluated, the choice is made.
    if (best >= 0 && stats->evaluated >= budget) break;
    const int x = i % dims_.x(), y = (i / dims_.x()) % dims_.y(), z = i / (dims_.x() * dims_.y());
    for (int k = 0; k < 27; ++k) {
      const int dx = k % 3 - 1, dy = (k / 3) % 3 - 1, dz = k / 9 - 1;
      if (k == 13) continue;
      const int qx = x + dx, qy = y + dy, qz = z + dz;
      if (qx < 0 || qy < 0 || qz < 0 || qx >= dims_.x() || qy >= dims_.y() || qz >= dims_.z())
        continue;
      const int j = index(qx, qy, qz);
      if (settled[j] || !nodeOk(j)) continue;
      const double len = spacing_ * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
      if (di + len >= dist[j]) continue;
      const bool lipschitz = clear[i] + clear[j] > 2.0 * radius + len;
      if (!lipschitz && !trav.isTraversable(fast, 0.5 * (p + point(j)))) continue;
      if (std::find(bad_edges_.begin(), bad_edges_.end(), edgeKey(i, j)) != bad_edges_.end())
        continue;
      dist[j] = di + len;
      parent[j] = i;
      queue.push({dist[j], j});
    }
  }
  if (best < 0) return false;

  // 4. The lattice path, shortened where straight lines pass the full segment check.
  std::vector<int> chain;
  for (int i = best; i >= 0; i = parent[i]) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  std::vector<Eigen::Vector3d> pts{from.position};
  for (int i : chain) pts.push_back(point(i));
  std::vector<Eigen::Vector3d> path{from.position};
  size_t at = 0;
  bool truncated = false;
  while (at + 1 < pts.size()) {
    if (!trav.isSegmentTraversable(fast, pts[at], pts[at + 1])) {
      // A lattice edge the coarse test let through: never again, stop before it.
      if (at > 0) bad_edges_.push_back(edgeKey(chain[at - 1], chain[at]));
      truncated = true;
      break;
    }
    size_t next = at + 1;
    while (next + 1 < pts.size() && (pts[next + 1] - pts[at]).norm() <= kMaxShortcutM &&
           trav.isSegmentTraversable(fast, pts[at], pts[next + 1]))
      ++next;
    path.push_back(pts[next]);
    at = next;
  }
  if (path.size() < 2) return false;

  goal->waypoints.clear();
  goal->waypoints.push_back(from);
  goal->travel_s = 0;
  for (size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector3d step = path[k] - path[k - 1];
    const bool last = k + 1 == path.size();
    const double heading = std::atan2(step.y(), step.x());
    const double yaw = last && !truncated ? best_yaw : heading;
    goal->travel_s +=
        segmentTime(config_, step.norm(), wrapAngle(yaw - goal->waypoints.back().yaw_rad));
    goal->waypoints.push_back(Viewpoint{path[k], yaw});
  }
  goal->gain_expl = best_counts.unknown;
  goal->gain_obj = caster->objectCount(best_counts);
  goal->gain = best_counts.unknown + beta * goal->gain_obj;
  return true;
}

bool FrontierSearch::searchReleasingKeepOut(const MapView& map, VisibilityCaster* caster,
                                            Traversability* trav, const Viewpoint& from,
                                            double beta, bool release_keep_out, FrontierGoal* goal,
                                            FrontierSearchStats* stats, PlanStats* plan_stats,
                                            const FrontierSearchMode& mode) {
  if (search(map, caster, *trav, from, beta, goal, stats, plan_stats, mode)) return true;
  if (!release_keep_out || !trav->hasKeepOut()) return false;
  FrontierSearchMode released = mode;
  return searchReleasingInSteps(trav, &released, [&] {
    return search(map, caster, *trav, from, beta, goal, stats, plan_stats, released);
  });
}

FrontierSearch* fineFrontierSearch(const PlannerConfig& config, const Region& bounds_W,
                                   double voxel_size_m, std::unique_ptr<FrontierSearch>* fine) {
  if (config.frontier_lattice_m <= voxel_size_m + 1e-9) return nullptr;
  if (!*fine) {
    PlannerConfig c = config;
    c.frontier_lattice_m = voxel_size_m;
    *fine = std::make_unique<FrontierSearch>(c, bounds_W);
  }
  return fine->get();
}

}  // namespace ooe::planners
