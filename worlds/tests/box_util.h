#pragma once
// Box relations the generators' tests check their solids with.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds::testutil {

// Clear distance from p along the unit direction d to the nearest box (slab test) [m].
inline double sightline(const std::vector<AlignedBox>& boxes, const Eigen::Vector3d& p,
                        const Eigen::Vector3d& d) {
  double best = 1e9;
  for (const AlignedBox& b : boxes) {
    double t0 = 0.0, t1 = 1e9;
    for (int k = 0; k < 3; ++k) {
      if (std::fabs(d[k]) < 1e-12) {
        if (p[k] < b.min[k] || p[k] > b.max[k]) t0 = 1e9;
        continue;
      }
      const double a = (b.min[k] - p[k]) / d[k], c = (b.max[k] - p[k]) / d[k];
      t0 = std::max(t0, std::min(a, c));
      t1 = std::min(t1, std::max(a, c));
    }
    if (t0 <= t1) best = std::min(best, t0);
  }
  return best;
}

// Volume shared by two boxes (0 when they only touch).
inline double overlapVolume(const AlignedBox& a, const AlignedBox& b) {
  double v = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::max(a.min[k], b.min[k]), hi = std::min(a.max[k], b.max[k]);
    if (hi <= lo) return 0.0;
    v *= hi - lo;
  }
  return v;
}

// No two of the boxes share volume (they may touch).
inline void expectNoOverlaps(const std::vector<AlignedBox>& boxes) {
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      ASSERT_LT(overlapVolume(boxes[i], boxes[j]), 1e-12) << i << " " << j;
    }
  }
}

// p inside the box, not on its boundary.
inline bool strictlyInside(const AlignedBox& b, const Eigen::Vector3d& p) {
  return (p.array() > b.min.array()).all() && (p.array() < b.max.array()).all();
}

// Every face of `mesh` has a solid of `solids` right behind it (its centre and near each corner)
// and none right in front (it is exposed and wound outward), except the floor's top (a face at
// z = 0 facing up, when floor is set), which lies under everything standing on it.
inline void expectFacesExposedAndOutward(const sim::TriangleMesh& mesh,
                                         const std::vector<AlignedBox>& solids, bool floor) {
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d p0 = mesh.vertices[mesh.triangles[t][0]].cast<double>();
    const Eigen::Vector3d p1 = mesh.vertices[mesh.triangles[t][1]].cast<double>();
    const Eigen::Vector3d p2 = mesh.vertices[mesh.triangles[t][2]].cast<double>();
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0).normalized();
    const bool floor_top = floor && n.z() > 0.5 && std::fabs(p0.z()) < 1e-6;
    const Eigen::Vector3d mid = (p0 + p1 + p2) / 3.0;
    for (const Eigen::Vector3d& q :
         {mid, (0.9 * p0 + 0.05 * p1 + 0.05 * p2).eval(), (0.05 * p0 + 0.9 * p1 + 0.05 * p2).eval(),
          (0.05 * p0 + 0.05 * p1 + 0.9 * p2).eval()}) {
      bool out = false, in = false;
      for (const AlignedBox& s : solids) {
        out = out || strictlyInside(s, q + 1e-3 * n);
        in = in || strictlyInside(s, q - 1e-3 * n);
      }
      if (!floor_top) {
        ASSERT_FALSE(out) << "triangle " << t << " faces into a solid";
      }
      ASSERT_TRUE(in) << "triangle " << t << " has no solid behind it (floor " << floor << ")";
    }
  }
}

}  // namespace ooe::worlds::testutil
