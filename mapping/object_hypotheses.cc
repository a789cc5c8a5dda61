#include "ooe/mapping/object_hypotheses.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "ooe/common/config.h"

namespace ooe::mapping {

bool HypothesisConfig::isValid(std::string* why) const {
  if (!(cluster_distance_m > 0 && cluster_distance_m <= 10))
    return invalid(why, "cluster_distance_m", "must be in (0, 10] m");
  if (!(attribution_radius_m >= 0 && attribution_radius_m <= 10))
    return invalid(why, "attribution_radius_m", "must be in [0, 10] m");
  if (!(proximity_radius_m >= 0 && proximity_radius_m <= 10))
    return invalid(why, "proximity_radius_m", "must be in [0, 10] m");
  if (localized_min_voxels < 1) return invalid(why, "localized_min_voxels", "must be >= 1");
  if (localized_min_surface_voxels < 0)
    return invalid(why, "localized_min_surface_voxels", "must be >= 0");
  if (!(localized_box_xy_m > 0 && localized_box_xy_m <= 100))
    return invalid(why, "localized_box_xy_m", "must be in (0, 100] m");
  if (!(localized_box_z_m > 0 && localized_box_z_m <= 100))
    return invalid(why, "localized_box_z_m", "must be in (0, 100] m");
  if (unconfirmed_after_detections < 0)
    return invalid(why, "unconfirmed_after_detections", "must be >= 0 (0: never)");
  if (confirmed_min_detections < 1) return invalid(why, "confirmed_min_detections", "must be >= 1");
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

// Most labels within a box of the given size centred on one of h's surface voxels: h's surface
// voxels and the frontier labels of its class (`frontier`), as the paper's found test counts every
// labelled voxel in the box.
int densestBox(const std::vector<LabelledVoxel>& voxels, const ObjectHypothesis& h,
               const std::vector<int>& frontier, double xy, double z) {
  const double hx = 0.5 * xy + 1e-9, hz = 0.5 * z + 1e-9;
  // The frontier labels near h at all.
  std::vector<int> near;
  const Eigen::Vector3d margin(hx, hx, hz);
  for (int j : frontier) {
    const Eigen::Vector3d& c = voxels[j].center_W;
    if ((c.array() >= (h.extent_W.min - margin).array()).all() &&
        (c.array() <= (h.extent_W.max + margin).array()).all())
      near.push_back(j);
  }
  int best = 0;
  for (int i : h.voxels) {
    if (voxels[i].frontier) continue;
    const Eigen::Vector3d& c = voxels[i].center_W;
    const auto inside = [&](int j) {
      const Eigen::Vector3d d = (voxels[j].center_W - c).cwiseAbs();
      return d.x() <= hx && d.y() <= hx && d.z() <= hz;
    };
    int n = 0;
    for (int j : h.voxels) n += !voxels[j].frontier && inside(j);
    for (int j : near) n += inside(j);
    best = std::max(best, n);
  }
  return best;
}

bool indexLess(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  if (a.z() != b.z()) return a.z() < b.z();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.x() < b.x();
}

// The detection ray of a label: from x(t_det) along its direction (x(t_det) = c - direction
// where the label was never moved); false without one.
bool detectionRay(const LabelledVoxel& v, Eigen::Vector3d* origin, Eigen::Vector3d* dir) {
  const double len = v.direction_W.norm();
  if (!(len > 1e-9)) return false;
  *dir = v.direction_W / len;
  *origin = v.origin_W.value_or(v.center_W - v.direction_W);
  return true;
}

// Index of the hypothesis in `candidates` nearest along the ray (origin o, unit d, from t >= t_min)
// whose centroid lies within radius of it; -1 for none.
int alongRay(const std::vector<ObjectHypothesis>& hyps, const std::vector<int>& candidates,
             const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double radius) {
  int best = -1;
  double best_t = 0;
  for (int h : candidates) {
    const Eigen::Vector3d v = hyps[h].centroid_W - o;
    const double t = v.dot(d);
    if (t < t_min) continue;
    if ((v - t * d).squaredNorm() > radius * radius) continue;
    if (best < 0 || t < best_t) {
      best = h;
      best_t = t;
    }
  }
  return best;
}

// Groups voxels[members] into new hypotheses of one class (surface or frontier-only) appended to
// *hyps, recording them in *of_voxel.
void addGroups(const std::vector<LabelledVoxel>& voxels, const std::vector<int>& members,
               int class_id, bool frontier, double distance, std::vector<ObjectHypothesis>* hyps,
               std::vector<int>* of_voxel) {
  const size_t first = hyps->size();
  const std::vector<int> group = linkage(voxels, members, distance);
  std::vector<int> hyp_of_group(members.size(), -1);
  for (size_t k = 0; k < members.size(); ++k) {
    int& h = hyp_of_group[group[k]];
    if (h < 0) {
      h = static_cast<int>(hyps->size());
      hyps->emplace_back();
      hyps->back().class_id = class_id;
    }
    ObjectHypothesis& hyp = (*hyps)[h];
    addVoxel(voxels[members[k]], members[k], &hyp);
    ++(frontier ? hyp.frontier_voxels : hyp.surface_voxels);
    (*of_voxel)[members[k]] = h;
  }
  for (size_t h = first; h < hyps->size(); ++h) setShape(voxels, (*hyps)[h].voxels, &(*hyps)[h]);
}

}  // namespace

int densestSurfaceBox(const std::vector<LabelledVoxel>& voxels, const ObjectHypothesis& h,
                      double xy_m, double z_m) {
  return densestBox(voxels, h, {}, xy_m, z_m);
}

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
  const double r = config.attribution_radius_m;
  std::vector<int> frontier;  // Of the class at hand.
  const auto localizedNow = [&](ObjectHypothesis& h) {
    h.box_voxels =
        densestBox(voxels, h, frontier, config.localized_box_xy_m, config.localized_box_z_m);
    return h.box_voxels >= config.localized_min_voxels &&
           h.surface_voxels >= config.localized_min_surface_voxels;
  };

  for (int class_id : classes) {
    std::vector<int> surface;
    frontier.clear();
    for (int i : order) {
      if (voxels[i].class_id != class_id) continue;
      (voxels[i].frontier ? frontier : surface).push_back(i);
    }
    // 1. Surface clusters; the localized ones stay as they are.
    std::vector<ObjectHypothesis> clusters;
    std::vector<int> cluster_of(voxels.size(), -1);
    addGroups(voxels, surface, class_id, false, config.cluster_distance_m, &clusters, &cluster_of);
    std::vector<int> localized;  // Indices into out.hypotheses.
    std::vector<int> rest;       // Surface voxels of clusters not localized.
    for (ObjectHypothesis& c : clusters) {
      if (!localizedNow(c)) {
        rest.insert(rest.end(), c.voxels.begin(), c.voxels.end());
        continue;
      }
      c.localized = true;
      localized.push_back(static_cast<int>(out.hypotheses.size()));
      for (int i : c.voxels) out.of_voxel[i] = static_cast<int>(out.hypotheses.size());
      out.hypotheses.push_back(std::move(c));
    }
    // 2. Labels whose detection ray passes through a localized object are that object's: its
    //    shadow on the wall behind, or frontier labels pointing at or past it.
    //    So are labels within proximity_radius_m of its own surface labels (on the floor at its
    //    feet, a shelf it leans on: seen in the same boxes).
    std::unordered_map<uint64_t, std::vector<std::pair<int, int>>> near_cells;  // (voxel, hyp)
    const double pr = config.proximity_radius_m;
    if (pr > 0)
      for (int h : localized)
        for (int i : out.hypotheses[h].voxels)
          near_cells[cellKey(voxels[i].center_W, 1.0 / pr)].emplace_back(i, h);
    const auto nearLocalized = [&](int i) {
      if (near_cells.empty()) return -1;
      const Eigen::Vector3d& p = voxels[i].center_W;
      int best = -1;
      double best_d2 = pr * pr;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const auto it =
                near_cells.find(cellKey(p + Eigen::Vector3d(dx, dy, dz) * pr, 1.0 / pr));
            if (it == near_cells.end()) continue;
            for (const auto& [j, h] : it->second) {
              const double d2 = (voxels[j].center_W - p).squaredNorm();
              if (d2 <= best_d2 && (best < 0 || d2 < best_d2 || h < best)) {
                best = h;
                best_d2 = d2;
              }
            }
          }
      return best;
    };
    const auto attributeToLocalized = [&](int i, bool is_frontier) {
      if (localized.empty()) return false;
      Eigen::Vector3d o, d;
      int h = nearLocalized(i);
      if (h < 0 && detectionRay(voxels[i], &o, &d))
        h = alongRay(out.hypotheses, localized, o, d, 0.0, r);
      if (h < 0) return false;
      addVoxel(voxels[i], i, &out.hypotheses[h]);
      ++(is_frontier ? out.hypotheses[h].frontier_voxels : out.hypotheses[h].shadow_voxels);
      out.of_voxel[i] = h;
      return true;
    };
    std::sort(rest.begin(), rest.end(),
              [&](int a, int b) { return indexLess(voxels[a].index, voxels[b].index); });
    std::vector<int> own_surface;
    for (int i : rest)
      if (!attributeToLocalized(i, false)) own_surface.push_back(i);
    // 3. The other surface labels, grouped again.
    const size_t first_open = out.hypotheses.size();
    addGroups(voxels, own_surface, class_id, false, config.cluster_distance_m, &out.hypotheses,
              &out.of_voxel);
    std::vector<int> open_surface;
    for (size_t h = first_open; h < out.hypotheses.size(); ++h) {
      out.hypotheses[h].localized = localizedNow(out.hypotheses[h]);
      open_surface.push_back(static_cast<int>(h));
    }
    // 4. Frontier labels: to a localized object as in 2., else to the nearest other surface
    //    hypothesis ahead of them along their ray, else grouped into frontier-only hypotheses.
    std::vector<int> unattributed;
    for (int i : frontier) {
      if (attributeToLocalized(i, true)) continue;
      Eigen::Vector3d o, d;
      const int h = detectionRay(voxels[i], &o, &d)
                        ? alongRay(out.hypotheses, open_surface, voxels[i].center_W, d, -r, r)
                        : -1;
      if (h < 0) {
        unattributed.push_back(i);
        continue;
      }
      addVoxel(voxels[i], i, &out.hypotheses[h]);
      ++out.hypotheses[h].frontier_voxels;
      out.of_voxel[i] = h;
    }
    addGroups(voxels, unattributed, class_id, true, config.cluster_distance_m, &out.hypotheses,
              &out.of_voxel);
  }

  for (ObjectHypothesis& h : out.hypotheses) {
    if (h.localized) continue;
    h.unconfirmed = config.unconfirmed_after_detections > 0 &&
                    h.detections >= config.unconfirmed_after_detections;
    h.tentative = h.detections < config.confirmed_min_detections;
  }
  return out;
}

}  // namespace ooe::mapping
