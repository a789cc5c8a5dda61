#pragma once
// Box relations the generators' tests check their solids with.

#include <algorithm>

#include "ooe/common/geometry.h"

namespace ooe::scenarios::testutil {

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

// p inside the box, not on its boundary.
inline bool strictlyInside(const AlignedBox& b, const Eigen::Vector3d& p) {
  return (p.array() > b.min.array()).all() && (p.array() < b.max.array()).all();
}

}  // namespace ooe::scenarios::testutil
