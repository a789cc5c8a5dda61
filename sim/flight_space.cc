#include "ooe/sim/flight_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "ooe/common/config.h"

namespace ooe::sim {

namespace {

// A squared distance that stands for "no solid on this line" (finite, so the envelope below stays
// well defined; any real one is below 3 x 1e4^2 voxels^2).
constexpr double kFar = 1e30;

// 1-D squared distance transform of f (Felzenszwalb & Huttenlocher 2012): the lower envelope of
// the parabolas (q - p)^2 + f[p], d[q] = min_p (q - p)^2 + f[p].
void distanceTransform1d(const std::vector<double>& f, std::vector<double>* d, std::vector<int>* v,
                         std::vector<double>* z) {
  const int n = static_cast<int>(f.size());
  if (n == 0) return;
  const auto cut = [&](int q, int p) {
    return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
           (2.0 * (q - p));
  };
  int k = 0;
  (*v)[0] = 0;
  (*z)[0] = -std::numeric_limits<double>::infinity();
  (*z)[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = cut(q, (*v)[k]);
    while (s <= (*z)[k]) {
      --k;
      s = cut(q, (*v)[k]);
    }
    ++k;
    (*v)[k] = q;
    (*z)[k] = s;
    (*z)[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while ((*z)[k + 1] < q) ++k;
    const double dq = q - (*v)[k];
    (*d)[q] = std::min(kFar, dq * dq + f[(*v)[k]]);
  }
}

double boxDistance(const AlignedBox& b, const Eigen::Vector3d& p) {
  return (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0).norm();
}

}  // namespace

bool FlightSpaceConfig::isValid(std::string* why) const {
  if (!(voxel_size_m >= 0.02 && voxel_size_m <= 1))
    return invalid(why, "voxel_size_m", "must be in [0.02, 1] m");
  if (!(world_clearance_m >= 0 && world_clearance_m <= 10))
    return invalid(why, "world_clearance_m", "must be in [0, 10] m");
  if (!(object_clearance_m >= 0 && object_clearance_m <= 10))
    return invalid(why, "object_clearance_m", "must be in [0, 10] m");
  if (!(std::isfinite(floor_m) && std::isfinite(ceiling_m) && floor_m <= ceiling_m))
    return invalid(why, "ceiling_m", "must be finite and >= floor_m");
  if (!(start_join_m >= 0 && start_join_m <= 10))
    return invalid(why, "start_join_m", "must be in [0, 10] m");
  return true;
}

FlightSpace::FlightSpace(const TriangleMesh& world_W, const Region& bounds_W,
                         const FlightSpaceConfig& config)
    : config_(config), bounds_W_(bounds_W) {
  std::string why;
  if (!config.isValid(&why)) throw std::invalid_argument("flight space: " + why);
  // A wall just outside the bounds still limits the flight space inside them.
  const double margin =
      std::max(config.world_clearance_m, config.object_clearance_m) + 2 * config.voxel_size_m;
  AlignedBox region = bounds_W.box;
  region.min.array() -= margin;
  region.max.array() += margin;
  grid_ = voxelizeSolids(world_W, {}, region, config.voxel_size_m);
  const Eigen::Vector3i n = grid_.dims;
  const size_t total = grid_.solid.size();
  std::vector<double> d2(total);
  for (size_t i = 0; i < total; ++i) d2[i] = grid_.solid[i] ? 0.0 : kFar;
  // Separable: x, then y, then z (squared distances in voxels).
  const int longest = n.maxCoeff();
  std::vector<double> f(longest), out(longest), z(longest + 1);
  std::vector<int> v(longest);
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    f.resize(n[axis]);
    for (int i = 0; i < n[a1]; ++i) {
      for (int j = 0; j < n[a2]; ++j) {
        Eigen::Vector3i l;
        l[a1] = i;
        l[a2] = j;
        for (int q = 0; q < n[axis]; ++q) {
          l[axis] = q;
          f[q] = d2[grid_.linear(l)];
        }
        distanceTransform1d(f, &out, &v, &z);
        for (int q = 0; q < n[axis]; ++q) {
          l[axis] = q;
          d2[grid_.linear(l)] = out[q];
        }
      }
    }
  }
  const double r = config.voxel_size_m;
  world_dist_m_.resize(total);  // float: max() below becomes inf, still 'far'.
  in_band_.assign(total, 0);
  flyable_.assign(total, 0);
  for (int zi = 0; zi < n.z(); ++zi) {
    for (int yi = 0; yi < n.y(); ++yi) {
      for (int xi = 0; xi < n.x(); ++xi) {
        const Eigen::Vector3i l(xi, yi, zi);
        const size_t i = grid_.linear(l);
        const double dist = grid_.solid[i]  ? 0.0
                            : d2[i] >= kFar ? std::numeric_limits<double>::max()
                                            : std::sqrt(d2[i]) * r;
        world_dist_m_[i] = static_cast<float>(dist);
        in_band_[i] = inBand(grid_.center(l));
        flyable_[i] = in_band_[i] && dist >= config.world_clearance_m;
      }
    }
  }
}

double FlightSpace::voxelVolume() const { return std::pow(config_.voxel_size_m, 3); }

Eigen::Vector3i FlightSpace::localIndex(const Eigen::Vector3d& p_W) const {
  return (p_W / config_.voxel_size_m).array().floor().cast<int>().matrix() - grid_.lo;
}

std::optional<Eigen::Vector3i> FlightSpace::entry(const Eigen::Vector3d& start_W,
                                                  const std::vector<uint8_t>& may) const {
  const Eigen::Vector3i s = localIndex(start_W);
  if (grid_.inside(s) && may[grid_.linear(s)]) return s;
  std::optional<Eigen::Vector3i> best;
  double best_d = config_.start_join_m;
  const AlignedBox zone{start_W.array() - config_.start_join_m,
                        start_W.array() + config_.start_join_m};
  forEachVoxelIn(zone, [&](const Eigen::Vector3i& l) {
    const double d = (grid_.center(l) - start_W).norm();
    if (may[grid_.linear(l)] && d <= best_d) best = l, best_d = d;
  });
  return best;
}

bool FlightSpace::inBand(const Eigen::Vector3d& p_W) const {
  return bounds_W_.contains(p_W) && p_W.z() >= config_.floor_m && p_W.z() <= config_.ceiling_m;
}

bool FlightSpace::flyable(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3i l = localIndex(p_W);
  return grid_.inside(l) && flyable_[grid_.linear(l)];
}

double FlightSpace::worldDistance(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3i l = localIndex(p_W);
  return grid_.inside(l) ? world_dist_m_[grid_.linear(l)] : 0.0;
}

bool FlightSpace::intersectsWorld(const AlignedBox& box_W) const {
  // Solid voxel centres more than a voxel inside the box: a person standing on the floor or
  // touching a wall (whose surface marks the voxels on both sides) does not count.
  const double h = config_.voxel_size_m;
  AlignedBox inner = box_W;
  inner.min.array() += h;
  inner.max.array() -= h;
  if (!((inner.max.array() >= inner.min.array()).all())) return false;
  bool hit = false;
  forEachVoxelIn(inner, [&](const Eigen::Vector3i& l) {
    hit = hit || (grid_.solid[grid_.linear(l)] && inner.contains(grid_.center(l)));
  });
  return hit;
}

std::vector<uint8_t> FlightSpace::reachable(const Eigen::Vector3d& start_W,
                                            const std::vector<AlignedBox>& objects_W) const {
  return reachableFrom(start_W, objects_W, flyable_);
}

std::vector<uint8_t> FlightSpace::reachable(const Eigen::Vector3d& start_W,
                                            const std::vector<AlignedBox>& objects_W,
                                            double world_clearance_m) const {
  std::vector<uint8_t> flyable(flyable_.size());
  for (size_t i = 0; i < flyable.size(); ++i)
    flyable[i] = in_band_[i] && world_dist_m_[i] >= world_clearance_m;
  return reachableFrom(start_W, objects_W, flyable);
}

std::vector<FlightSpace::NarrowRegion> FlightSpace::regionsPastNarrowPassages(
    const Eigen::Vector3d& start_W, const std::vector<AlignedBox>& objects_W,
    double bare_clearance_m) const {
  const std::vector<uint8_t> need = reachable(start_W, objects_W);
  std::vector<uint8_t> only = reachable(start_W, objects_W, bare_clearance_m);
  // Flyable at the config's clearance, yet reached only with the bare one.
  for (size_t i = 0; i < only.size(); ++i) only[i] = only[i] && flyable_[i] && !need[i];
  std::vector<NarrowRegion> out;
  // Connected components; the widest way to the most open voxel of the largest shows its gap.
  std::vector<uint8_t> done(only.size(), 0);
  size_t largest = 0, largest_deepest = 0;  // Index in out, and its most open voxel.
  for (size_t i0 = 0; i0 < only.size(); ++i0) {
    if (!only[i0] || done[i0]) continue;
    size_t count = 0, deepest = i0;
    std::vector<size_t> stack = {i0};
    done[i0] = 1;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      ++count;
      if (world_dist_m_[i] > world_dist_m_[deepest]) deepest = i;
      forEachNeighbour(grid_.delinear(i), [&](const Eigen::Vector3i& q) {
        const size_t j = grid_.linear(q);
        if (only[j] && !done[j]) done[j] = 1, stack.push_back(j);
      });
    }
    NarrowRegion r;
    r.volume_m3 = static_cast<double>(count) * voxelVolume();
    if (out.empty() || r.volume_m3 > out[largest].volume_m3)
      largest = out.size(), largest_deepest = deepest;
    out.push_back(r);
  }
  if (out.empty()) return out;
  // The widest way into the largest region's most open voxel (a room's middle, not its door).
  const Eigen::Vector3d c = grid_.center(grid_.delinear(largest_deepest));
  const double h = 0.5 * config_.voxel_size_m;
  out[largest].way = widestWay(start_W, objects_W, AlignedBox{c.array() - h, c.array() + h}, 0);
  // Largest first; the first of equals stays first, so the one with the way leads.
  std::stable_sort(out.begin(), out.end(), [](const NarrowRegion& a, const NarrowRegion& b) {
    return a.volume_m3 > b.volume_m3;
  });
  return out;
}

void FlightSpace::clearKeepOut(const std::vector<AlignedBox>& objects_W,
                               std::vector<uint8_t>* may) const {
  const double c = config_.object_clearance_m;
  for (const AlignedBox& o : objects_W) {
    AlignedBox zone = o;
    zone.min.array() -= c + config_.voxel_size_m;
    zone.max.array() += c + config_.voxel_size_m;
    forEachVoxelIn(zone, [&](const Eigen::Vector3i& l) {
      if (boxDistance(o, grid_.center(l)) < c) (*may)[grid_.linear(l)] = 0;
    });
  }
}

std::vector<uint8_t> FlightSpace::reachableFrom(const Eigen::Vector3d& start_W,
                                                const std::vector<AlignedBox>& objects_W,
                                                const std::vector<uint8_t>& flyable) const {
  std::vector<uint8_t> blocked = flyable;  // 1: may enter.
  clearKeepOut(objects_W, &blocked);
  std::vector<uint8_t> seen(blocked.size(), 0);
  const std::optional<Eigen::Vector3i> e = entry(start_W, blocked);
  if (!e) return seen;
  const Eigen::Vector3i s = *e;
  std::vector<Eigen::Vector3i> stack = {s};
  seen[grid_.linear(s)] = 1;
  while (!stack.empty()) {
    const Eigen::Vector3i l = stack.back();
    stack.pop_back();
    forEachNeighbour(l, [&](const Eigen::Vector3i& q) {
      const size_t i = grid_.linear(q);
      if (!blocked[i] || seen[i]) return;
      seen[i] = 1;
      stack.push_back(q);
    });
  }
  return seen;
}

FlightSpace::WidestWay FlightSpace::widestWay(const Eigen::Vector3d& start_W,
                                              const std::vector<AlignedBox>& objects_W,
                                              const AlignedBox& target_W, double within_m) const {
  // Voxels the way may use: in the bounds and height band (flyable_ without the world's
  // clearance), clear of the objects' keep-out, not solid.
  const size_t total = flyable_.size();
  std::vector<uint8_t> open(total, 0);
  for (size_t i = 0; i < total; ++i) open[i] = !grid_.solid[i] && in_band_[i];
  clearKeepOut(objects_W, &open);
  WidestWay out;
  // Entered where reachable() enters (a start near a wall joins the flight space nearby).
  std::vector<uint8_t> flyable_open(total);
  for (size_t i = 0; i < total; ++i) flyable_open[i] = open[i] && flyable_[i];
  std::optional<Eigen::Vector3i> e = entry(start_W, flyable_open);
  if (!e) e = entry(start_W, open);
  if (!e) return out;
  const Eigen::Vector3i s = *e;
  // Maximin search (a Dijkstra on the path's least distance): each voxel's best bottleneck and
  // the voxel where that bottleneck lies.
  std::vector<float> best(total, -1.0f);
  std::vector<int64_t> at(total, -1);
  using Item = std::pair<float, int64_t>;
  std::priority_queue<Item> queue;
  const int64_t si = static_cast<int64_t>(grid_.linear(s));
  best[si] = world_dist_m_[si];
  at[si] = si;
  queue.push({best[si], si});
  while (!queue.empty()) {
    // Plain copies: clang 14 cannot capture structured bindings in the lambda below.
    const float b = queue.top().first;
    const int64_t i = queue.top().second;
    queue.pop();
    if (b < best[i]) continue;
    const Eigen::Vector3i l = grid_.delinear(static_cast<size_t>(i));
    if (boxDistance(target_W, grid_.center(l)) <= within_m) {
      out.found = true;
      out.clearance_m = b;
      out.narrowest_W = grid_.center(grid_.delinear(static_cast<size_t>(at[i])));
      return out;
    }
    forEachNeighbour(l, [&](const Eigen::Vector3i& q) {
      const int64_t j = static_cast<int64_t>(grid_.linear(q));
      if (!open[j]) return;
      const float bj = std::min(b, world_dist_m_[j]);
      if (bj <= best[j]) return;
      best[j] = bj;
      at[j] = world_dist_m_[j] < b ? j : at[i];
      queue.push({bj, j});
    });
  }
  return out;
}

bool FlightSpace::reachesNear(const std::vector<uint8_t>& reach, const AlignedBox& box_W,
                              double within_m) const {
  AlignedBox zone = box_W;
  zone.min.array() -= within_m;
  zone.max.array() += within_m;
  bool near = false;
  forEachVoxelIn(zone, [&](const Eigen::Vector3i& l) {
    near = near || (reach[grid_.linear(l)] && boxDistance(box_W, grid_.center(l)) <= within_m);
  });
  return near;
}

std::vector<double> FlightSpace::cutOffVolumes(const Eigen::Vector3d& start_W,
                                               const std::vector<AlignedBox>& objects_W) const {
  return cutOffVolumes(start_W, objects_W, reachable(start_W, objects_W));
}

std::vector<double> FlightSpace::cutOffVolumes(const Eigen::Vector3d& start_W,
                                               const std::vector<AlignedBox>& objects_W,
                                               const std::vector<uint8_t>& all) const {
  std::vector<double> out;
  for (size_t k = 0; k < objects_W.size(); ++k) {
    std::vector<AlignedBox> others = objects_W;
    others.erase(others.begin() + static_cast<long>(k));
    const std::vector<uint8_t> without = reachable(start_W, others);
    size_t cut = 0;
    for (int z = 0; z < grid_.dims.z(); ++z)
      for (int y = 0; y < grid_.dims.y(); ++y)
        for (int x = 0; x < grid_.dims.x(); ++x) {
          const Eigen::Vector3i l(x, y, z);
          const size_t i = grid_.linear(l);
          if (without[i] && !all[i] &&
              boxDistance(objects_W[k], grid_.center(l)) >= config_.object_clearance_m)
            ++cut;
        }
    out.push_back(static_cast<double>(cut) * voxelVolume());
  }
  return out;
}

}  // namespace ooe::sim
