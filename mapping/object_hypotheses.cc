#include "ooe/mapping/object_hypotheses.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "ooe/common/config.h"

namespace ooe::mapping {

bool HypothesisConfig::isValid(std::string* why) const {
  if (!(cluster_distance_m > 0 && cluster_distance_m <= 10))
    return invalid(why, "cluster_distance_m", "must be in (0, 10] m");
  if (!(attribution_radius_m >= 0 && attribution_radius_m <= 10))
    return invalid(why, "attribution_radius_m", "must be in [0, 10] m");
  if (localized_min_voxels < 1) return invalid(why, "localized_min_voxels", "must be >= 1");
  if (!(localized_box_xy_m > 0 && localized_box_xy_m <= 100))
    return invalid(why, "localized_box_xy_m", "must be in (0, 100] m");
  if (!(localized_box_z_m > 0 && localized_box_z_m <= 100))
    return invalid(why, "localized_box_z_m", "must be in (0, 100] m");
  if (unconfirmed_after_detections < 0)
    return invalid(why, "unconfirmed_after_detections", "must be >= 0 (0: never)");
  return true;
}

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  // The smaller index becomes the root: roots are the groups' first members.
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent[b] = a;
  }
};

uint64_t cellKey(const Eigen::Vector3d& p, double inv_cell) {
  const auto c = [&](double x) {
    return static_cast<uint64_t>(static_cast<int64_t>(std::floor(x * inv_cell)) + (1 << 20)) &
           ((uint64_t{1} << 21) - 1);
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

// Single-linkage groups of voxels[members[i]] (one class) within `distance`: a label per member,
// the index of its group's first member.
std::vector<int> linkage(const std::vector<LabelledVoxel>& voxels, const std::vector<int>& members,
                         double distance) {
  const double inv_cell = 1.0 / distance;
  const double d2 = distance * distance;
  std::unordered_map<uint64_t, std::vector<int>> cells;
  for (int i = 0; i < static_cast<int>(members.size()); ++i)
    cells[cellKey(voxels[members[i]].center_W, inv_cell)].push_back(i);
  UnionFind uf(members.size());
  for (int i = 0; i < static_cast<int>(members.size()); ++i) {
    const Eigen::Vector3d& p = voxels[members[i]].center_W;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3d q = p + Eigen::Vector3d(dx, dy, dz) * distance;
          const auto it = cells.find(cellKey(q, inv_cell));
          if (it == cells.end()) continue;
          for (int j : it->second)
            if (j > i && (voxels[members[j]].center_W - p).squaredNorm() <= d2) uf.unite(i, j);
        }
  }
  std::vector<int> group(members.size());
  for (int i = 0; i < static_cast<int>(members.size()); ++i) group[i] = uf.find(i);
  return group;
}

void addVoxel(const LabelledVoxel& v, int index, ObjectHypothesis* h) {
  h->voxels.push_back(index);
  h->detections = std::max(h->detections, v.detections);
  if (v.first_s >= 0 && (h->first_detection_s < 0 || v.first_s < h->first_detection_s))
    h->first_detection_s = v.first_s;
  if (v.last_s >= 0) h->last_detection_s = std::max(h->last_detection_s, v.last_s);
}

// Extent and centroid of the given voxels.
void setShape(const std::vector<LabelledVoxel>& voxels, const std::vector<int>& which,
              ObjectHypothesis* h) {
  if (which.empty()) return;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  h->extent_W.min = h->extent_W.max = voxels[which[0]].center_W;
  for (int i : which) {
    const Eigen::Vector3d& c = voxels[i].center_W;
    sum += c;
    h->extent_W.min = h->extent_W.min.cwiseMin(c);
    h->extent_W.max = h->extent_W.max.cwiseMax(c);
  }
  h->centroid_W = sum / static_cast<double>(which.size());
}

// Most surface voxels of h within a box of the given size centred on one of them.
int densestBox(const std::vector<LabelledVoxel>& voxels, const ObjectHypothesis& h, double xy,
               double z) {
  int best = 0;
  const double hx = 0.5 * xy + 1e-9, hz = 0.5 * z + 1e-9;
  for (int i : h.voxels) {
    if (voxels[i].frontier) continue;
    const Eigen::Vector3d& c = voxels[i].center_W;
    int n = 0;
    for (int j : h.voxels) {
      if (voxels[j].frontier) continue;
      const Eigen::Vector3d d = (voxels[j].center_W - c).cwiseAbs();
      n += d.x() <= hx && d.y() <= hx && d.z() <= hz;
    }
    best = std::max(best, n);
  }
  return best;
}

bool indexLess(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  if (a.z() != b.z()) return a.z() < b.z();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.x() < b.x();
}

}  // namespace

ObjectHypotheses buildHypotheses(const std::vector<LabelledVoxel>& voxels,
                                 const HypothesisConfig& config) {
  assert(config.isValid(nullptr));
  ObjectHypotheses out;
  out.of_voxel.assign(voxels.size(), -1);
  // Voxels in index order, so that the result does not depend on the order given.
  std::vector<int> order(voxels.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return indexLess(voxels[a].index, voxels[b].index); });
  std::vector<int> classes;
  for (const LabelledVoxel& v : voxels) classes.push_back(v.class_id);
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());

  for (int class_id : classes) {
    // 1. Surface hypotheses.
    std::vector<int> surface, frontier;
    for (int i : order) {
      if (voxels[i].class_id != class_id) continue;
      (voxels[i].frontier ? frontier : surface).push_back(i);
    }
    const size_t first_surface = out.hypotheses.size();
    {
      const std::vector<int> group = linkage(voxels, surface, config.cluster_distance_m);
      std::vector<int> hyp_of_group(surface.size(), -1);
      for (size_t k = 0; k < surface.size(); ++k) {
        int& h = hyp_of_group[group[k]];
        if (h < 0) {
          h = static_cast<int>(out.hypotheses.size());
          out.hypotheses.emplace_back();
          out.hypotheses.back().class_id = class_id;
        }
        ObjectHypothesis& hyp = out.hypotheses[h];
        addVoxel(voxels[surface[k]], surface[k], &hyp);
        ++hyp.surface_voxels;
        out.of_voxel[surface[k]] = h;
      }
      for (size_t h = first_surface; h < out.hypotheses.size(); ++h)
        setShape(voxels, out.hypotheses[h].voxels, &out.hypotheses[h]);
    }
    const size_t end_surface = out.hypotheses.size();

    // 2. Frontier voxels to the surface hypothesis their ray points at (nearest along the ray).
    std::vector<int> unattributed;
    const double r2 = config.attribution_radius_m * config.attribution_radius_m;
    for (int i : frontier) {
      const LabelledVoxel& f = voxels[i];
      const double len = f.direction_W.norm();
      int best = -1;
      double best_t = 0;
      if (len > 1e-9) {
        const Eigen::Vector3d d = f.direction_W / len;
        for (size_t h = first_surface; h < end_surface; ++h) {
          const Eigen::Vector3d v = out.hypotheses[h].centroid_W - f.center_W;
          const double t = v.dot(d);
          if (t < -config.attribution_radius_m) continue;  // Behind the voxel.
          if ((v - t * d).squaredNorm() > r2) continue;
          if (best < 0 || t < best_t) {
            best = static_cast<int>(h);
            best_t = t;
          }
        }
      }
      if (best < 0) {
        unattributed.push_back(i);
        continue;
      }
      addVoxel(f, i, &out.hypotheses[best]);
      ++out.hypotheses[best].frontier_voxels;
      out.of_voxel[i] = best;
    }

    // 3. Frontier-only hypotheses.
    const std::vector<int> group = linkage(voxels, unattributed, config.cluster_distance_m);
    std::vector<int> hyp_of_group(unattributed.size(), -1);
    for (size_t k = 0; k < unattributed.size(); ++k) {
      int& h = hyp_of_group[group[k]];
      if (h < 0) {
        h = static_cast<int>(out.hypotheses.size());
        out.hypotheses.emplace_back();
        out.hypotheses.back().class_id = class_id;
      }
      addVoxel(voxels[unattributed[k]], unattributed[k], &out.hypotheses[h]);
      ++out.hypotheses[h].frontier_voxels;
      out.of_voxel[unattributed[k]] = h;
    }
    for (size_t h = end_surface; h < out.hypotheses.size(); ++h)
      setShape(voxels, out.hypotheses[h].voxels, &out.hypotheses[h]);
  }

  for (ObjectHypothesis& h : out.hypotheses) {
    h.localized = h.surface_voxels >= config.localized_min_voxels &&
                  densestBox(voxels, h, config.localized_box_xy_m, config.localized_box_z_m) >=
                      config.localized_min_voxels;
    h.unconfirmed = !h.localized && config.unconfirmed_after_detections > 0 &&
                    h.detections >= config.unconfirmed_after_detections;
  }
  return out;
}

}  // namespace ooe::mapping
