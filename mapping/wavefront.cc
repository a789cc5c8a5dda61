// Semantic layer: the Wavefront Raycast (paper Algorithm 1, eq. 1-2) and the map-growth update of
// labelled map-frontier voxels (Fig. 2).

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_set>

#include "ooe/mapping/map_impl.h"

namespace ooe::mapping {

namespace {

enum class Kind { kSurface, kFrontier };

// Label update of one voxel (one label per voxel; see semantic_map.h).
void applyLabel(SemanticVoxel* s, Block* b, int label, float conf_det, float alpha,
                const Eigen::Vector3d& x_W, const Eigen::Vector3d& dir, bool frontier, float t_s) {
  if (s->label == 0) {
    s->label = static_cast<uint16_t>(label);
    s->confidence = conf_det;
    s->detections = 0;
    s->first_s = t_s;
    b->markLabelled(static_cast<int>(s - b->semantic.data()));
  } else if (s->label == label) {
    s->confidence += alpha * (conf_det - s->confidence);
  } else if (conf_det > s->confidence) {
    s->label = static_cast<uint16_t>(label);
    s->confidence = conf_det;
    s->detections = 0;
    s->first_s = t_s;
  } else {
    return;  // A weaker detection of another class leaves the voxel as it is.
  }
  if (s->detections < UINT16_MAX) ++s->detections;
  s->last_s = t_s;
  s->direction[0] = static_cast<float>(dir.x());
  s->direction[1] = static_cast<float>(dir.y());
  s->direction[2] = static_cast<float>(dir.z());
  for (int k = 0; k < 3; ++k) s->origin[k] = static_cast<float>(x_W[k]);
  s->frontier = frontier ? 1 : 0;
}

// The pixels tried for v_center (MapConfig::wavefront_seed_pixels), as fractions of the box's
// width and height from its top-left corner: the centre first, then the vertical and horizontal
// centre lines outwards (a body's torso and legs, a post at either side of a gap).
constexpr double kSeedPattern[kMaxWavefrontSeedPixels][2] = {{0.5, 0.5}, {0.5, 0.3},  {0.5, 0.7},
                                                             {0.3, 0.5}, {0.7, 0.5},  {0.2, 0.5},
                                                             {0.8, 0.5}, {0.5, 0.15}, {0.5, 0.85}};

}  // namespace

LabelStats SemanticMap::label(const Detections& detections, const PinholeCamera& camera,
                              const Transformation& T_W_C, const Eigen::Vector3d& x_W, double t_s,
                              const DepthImage* depth_m) {
  Impl& m = *impl_;
  LabelStats stats;
  if (!detections.empty()) m.syncEsdf();  // Eq. (2) reads ESDF gradients.
  const Transformation T_C_W = T_W_C.inverse();
  const Eigen::Vector3d o = T_W_C.translation();
  const Neighbours& nb = neighbours();
  const bool similar = m.config.gradient_test == "similar";
  const double g_th = m.config.gradient_threshold;
  const float alpha = static_cast<float>(m.config.confidence_alpha);
  const float time_s = t_s >= 0 ? static_cast<float>(t_s) : kNoTime;
  const bool gate = m.config.wavefront_depth_gate && depth_m != nullptr &&
                    depth_m->width() == camera.width() && depth_m->height() == camera.height();
  for (const Detection& det : detections) {
    // 1. One ray through the bbox centre, walked from the camera: v_center is the first surface or
    //    map-frontier voxel within range (outside the label region, with label_in_region, the
    //    walk goes on). With wavefront_seed_pixels > 1 more pixels of the box are tried and the
    //    hit nearest the camera wins.
    Eigen::Vector3i v_center;
    bool found = false;
    Kind kind = Kind::kSurface;
    double best_t = std::numeric_limits<double>::infinity();
    for (int k = 0; k < m.config.wavefront_seed_pixels; ++k) {
      const Eigen::Vector2d uv(det.x + kSeedPattern[k][0] * det.w,
                               det.y + kSeedPattern[k][1] * det.h);
      const Eigen::Vector3d d_C = camera.rayDirection(uv);
      const Eigen::Vector3d d_W = T_W_C.linear() * d_C;
      const Eigen::Vector3d end = o + d_W * (camera.rangeM() + m.trunc);
      // The depth gate: how far along this ray its pixel saw free space.
      double seen_free_t = 0;
      if (gate && camera.inImage(uv) && d_C.z() > 0) {
        const float z = depth_m->at(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
        // 0 = no return: free up to the range. A NaN (a broken pixel) leaves the ray ungated.
        if (std::isfinite(z) && z >= 0)
          seen_free_t = (z > 0 ? z : camera.rangeM()) / d_C.z() - m.trunc;
      }
      traverseVoxels(o, end, m.inv_r, [&](const Eigen::Vector3i& v) {
        if (seen_free_t > 0 && (m.centerOf(v) - o).dot(d_W) < seen_free_t) return true;
        const VoxelClass c = m.classOf(v);
        if (c == VoxelClass::kFree) return true;
        if (!m.hasFreeNeighbour(v)) return true;
        if (!m.mayLabel(v)) return true;
        const double t = (m.centerOf(v) - o).squaredNorm();
        if (t < best_t) {
          best_t = t;
          v_center = v;
          kind = c == VoxelClass::kOccupied ? Kind::kSurface : Kind::kFrontier;
          found = true;
        }
        return false;
      });
    }
    if (!found) {
      ++stats.detections_dropped;
      continue;
    }
    ++stats.detections_used;
    Eigen::Vector3d g_center = Eigen::Vector3d::Zero();
    const bool has_g_center = kind == Kind::kSurface && m.gradientAt(v_center, &g_center);

    // 2. Breadth-first wavefront over 26-neighbours.
    std::unordered_set<uint64_t, KeyHash> visited;
    std::vector<Eigen::Vector3i> result;
    std::deque<Eigen::Vector3i> queue;
    queue.push_back(v_center);
    visited.insert(packIndex(v_center));
    while (!queue.empty() && static_cast<int>(result.size()) < m.config.wavefront_max_voxels) {
      const Eigen::Vector3i p = queue.front();
      queue.pop_front();
      result.push_back(p);
      for (int k = 0; k < 26; ++k) {
        const Eigen::Vector3i w = p + nb.offset[k];
        if (!visited.insert(packIndex(w)).second) continue;  // Marked visited when examined.
        if (!m.mayLabel(w)) continue;
        // Eq. (1): re-projection of the centre into the image must fall in the bbox.
        Eigen::Vector2d uv;
        if (!camera.project(T_C_W * m.centerOf(w), &uv)) continue;
        if (!det.contains(uv.x(), uv.y())) continue;
        if (kind == Kind::kSurface) {
          if (!m.isSurface(w)) continue;
          Eigen::Vector3d g_w;
          if (!has_g_center || !m.gradientAt(w, &g_w)) continue;
          // Eq. (2). "similar": g_c . g_w >= g_TH (the stated intent: no propagation through the
          // floor or the back side); "as_written": the paper's literal g_c . g_w < g_TH.
          const double dot = g_center.dot(g_w);
          if (similar ? !(dot >= g_th) : !(dot < g_th)) continue;
        } else {
          if (!m.isFrontier(w)) continue;
        }
        queue.push_back(w);
      }
    }

    // 3. Label the result, update confidences, store c_m - x(t_det).
    for (const Eigen::Vector3i& v : result) {
      SemanticVoxel* s = m.semanticW(v);
      Block* b = m.findW(m.blockOf(v));
      applyLabel(s, b, det.class_id + 1, static_cast<float>(det.confidence), alpha, x_W,
                 m.centerOf(v) - x_W, kind == Kind::kFrontier, time_s);
      ++stats.voxels_labelled;
    }
  }
  return stats;
}

void SemanticMap::Impl::updateLabelsAfterGrowth() {
  // Fig. 2. A labelled voxel's class and its neighbours' come from the TSDF: only labelled voxels
  // in blocks whose TSDF (or a neighbouring block's) changed in this scan can need an update.
  // Blocks in key order: deterministic.
  const auto touched = [&](const Block* b) {
    if (b->tsdf_scan == scan) return true;
    for (const Eigen::Vector3i& o : neighbours().offset) {
      const Block* nb = findW(b->index + o);
      if (nb != nullptr && nb->tsdf_scan == scan) return true;
    }
    return false;
  };
  std::vector<Eigen::Vector3i> labelled;
  for (uint64_t key : semantic_blocks) {
    const Block* b = blocks.at(key).get();
    if (b->num_labelled == 0 || !touched(b)) continue;
    b->forEachLabelled([&](int i) { labelled.push_back(voxelOf(b->index, i)); });
  }
  for (const Eigen::Vector3i& v : labelled) {
    Block* b = findW(blockOf(v));
    SemanticVoxel& s = b->semantic[linearOf(v)];
    if (s.label == 0) continue;
    const VoxelClass c = classOf(v);
    if (!s.frontier) {
      if (c == VoxelClass::kFree) {
        resetLabel(v);
        ++stats.labels_reset;
      }
      continue;
    }
    if (c == VoxelClass::kOccupied) {
      s.frontier = 0;  // The frontier turned into the mapped object's surface: keep the label.
      continue;
    }
    if (c == VoxelClass::kUnknown && hasFreeNeighbour(v)) continue;  // Still a frontier.
    // Project along the stored direction onto the first surface or map-frontier voxel.
    const SemanticVoxel src = s;
    resetLabel(v);
    ++stats.labels_reset;
    Eigen::Vector3d dir(src.direction[0], src.direction[1], src.direction[2]);
    const double len = dir.norm();
    if (!(len > 1e-9) || config.frontier_projection_max_m <= 0) continue;
    dir /= len;
    Eigen::Vector3d start = centerOf(v);
    if (config.frontier_projection_along_ray) {
      // From the ray's point nearest v's centre: the ray itself, not a line through the centre.
      const Eigen::Vector3d x(src.origin[0], src.origin[1], src.origin[2]);
      start = x + dir * (start - x).dot(dir);
    }
    const Eigen::Vector3d end = start + dir * config.frontier_projection_max_m;
    traverseVoxels(start, end, inv_r, [&](const Eigen::Vector3i& u) {
      if (u == v) return true;
      const VoxelClass cu = classOf(u);
      if (cu == VoxelClass::kFree || !hasFreeNeighbour(u)) return true;
      if (!mayLabel(u)) return true;
      SemanticVoxel* t = semanticW(u);
      if (t->label == 0) {
        *t = src;
        t->frontier = cu == VoxelClass::kUnknown ? 1 : 0;
        findW(blockOf(u))->markLabelled(linearOf(u));
        ++stats.labels_moved;
      }
      return false;
    });
  }
}

}  // namespace ooe::mapping
