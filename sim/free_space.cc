#include "ooe/sim/free_space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace ooe::sim {

bool triangleBoxOverlap(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                        const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c) {
  const std::array<Eigen::Vector3d, 3> v = {a - center, b - center, c - center};
  const std::array<Eigen::Vector3d, 3> e = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  // 1. The box's face normals: the triangle's bounds against the box.
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({v[0][k], v[1][k], v[2][k]});
    const double hi = std::max({v[0][k], v[1][k], v[2][k]});
    if (lo > half[k] || hi < -half[k]) return false;
  }
  // 2. The triangle's plane.
  const Eigen::Vector3d n = e[0].cross(e[1]);
  const double r_plane = half.dot(n.cwiseAbs());
  if (std::abs(n.dot(v[0])) > r_plane) return false;
  // 3. The 9 cross products of box axes and triangle edges.
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k).cross(e[i]);
      if (axis.squaredNorm() < 1e-24) continue;
      const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
      const double r = half.dot(axis.cwiseAbs());
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  }
  return true;
}

SolidGrid voxelizeSolids(const TriangleMesh& mesh_W, const std::vector<AlignedBox>& solid_boxes_W,
                         const AlignedBox& region_W, double voxel_size_m) {
  SolidGrid g;
  const double r = voxel_size_m;
  g.voxel_size_m = r;
  const auto indexOf = [&](const Eigen::Vector3d& p) -> Eigen::Vector3i {
    return (p / r).array().floor().cast<int>();
  };
  if (!((region_W.max.array() >= region_W.min.array()).all())) return g;
  const Eigen::Vector3i lo = indexOf(region_W.min - Eigen::Vector3d::Constant(0.5 * r)) +
                             Eigen::Vector3i::Ones();  // First centre >= min.
  const Eigen::Vector3i hi =
      indexOf(region_W.max - Eigen::Vector3d::Constant(0.5 * r));  // Last <= max.
  const Eigen::Vector3i dims = (hi - lo + Eigen::Vector3i::Ones()).cwiseMax(0);
  if ((dims.array() == 0).any()) return g;
  g.lo = lo;
  g.dims = dims;
  g.solid.assign(static_cast<size_t>(dims.x()) * dims.y() * dims.z(), 0);
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * r * (1.0 + 1e-6));
  for (const Eigen::Vector3i& t : mesh_W.triangles) {
    const Eigen::Vector3d a = mesh_W.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh_W.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh_W.vertices[t[2]].cast<double>();
    // One voxel of slack: a vertex on a voxel face touches the voxel below it too.
    const Eigen::Vector3i t_lo =
        (indexOf(a.cwiseMin(b).cwiseMin(c)) - lo - Eigen::Vector3i::Ones()).cwiseMax(0);
    const Eigen::Vector3i t_hi = (indexOf(a.cwiseMax(b).cwiseMax(c)) - lo + Eigen::Vector3i::Ones())
                                     .cwiseMin(dims - Eigen::Vector3i::Ones());
    for (int z = t_lo.z(); z <= t_hi.z(); ++z)
      for (int y = t_lo.y(); y <= t_hi.y(); ++y)
        for (int x = t_lo.x(); x <= t_hi.x(); ++x) {
          const Eigen::Vector3i l(x, y, z);
          uint8_t& s = g.solid[g.linear(l)];
          if (!s && triangleBoxOverlap(g.center(l), half, a, b, c)) s = 1;
        }
  }
  // Boxes: every voxel whose closed cube overlaps the closed box (within the same 1e-6 slack).
  for (const AlignedBox& b : solid_boxes_W) {
    const Eigen::Vector3d eps = Eigen::Vector3d::Constant(1e-6 * r);
    const Eigen::Vector3i b_lo = (indexOf(b.min - eps) - lo).cwiseMax(0);
    const Eigen::Vector3i b_hi =
        (indexOf(b.max + eps) - lo).cwiseMin(dims - Eigen::Vector3i::Ones());
    for (int z = b_lo.z(); z <= b_hi.z(); ++z)
      for (int y = b_lo.y(); y <= b_hi.y(); ++y)
        for (int x = b_lo.x(); x <= b_hi.x(); ++x) {
          const Eigen::Vector3i l(x, y, z);
          const Eigen::Vector3d c = g.center(l);
          if (((c - b.min).array() >= -0.5 * r - eps.array()).all() &&
              ((b.max - c).array() >= -0.5 * r - eps.array()).all())
            g.solid[g.linear(l)] = 1;
        }
  }
  return g;
}

std::vector<Eigen::Vector3i> explorableFreeVoxels(const TriangleMesh& mesh_W,
                                                  const std::vector<AlignedBox>& solid_boxes_W,
                                                  const Region& bounds_W, double ceiling_m,
                                                  double voxel_size_m,
                                                  const Eigen::Vector3d& start_W) {
  const double r = voxel_size_m;
  const auto indexOf = [&](const Eigen::Vector3d& p) -> Eigen::Vector3i {
    return (p / r).array().floor().cast<int>();
  };
  // Voxels whose centres lie in the bounds, up to the ceiling (and, for a prism, in its polygon).
  AlignedBox box = bounds_W.box;
  box.max.z() = std::min(box.max.z(), ceiling_m);
  const SolidGrid g = voxelizeSolids(mesh_W, solid_boxes_W, box, r);
  if (g.solid.empty()) return {};
  const Eigen::Vector3i lo = g.lo;
  const auto lin = [&](const Eigen::Vector3i& l) { return g.linear(l); };
  const auto inside = [&](const Eigen::Vector3i& l) {
    if (!g.inside(l)) return false;
    if (bounds_W.isBox()) return true;
    const Eigen::Vector3d c = g.center(l);
    return pointInPolygon(bounds_W.polygon_W, c.x(), c.y());
  };
  const std::vector<uint8_t>& solid = g.solid;
  // Flood fill (6-connected) from the start voxel, or a free 26-neighbour of it.
  std::vector<uint8_t> seen(solid.size(), 0);
  std::vector<Eigen::Vector3i> stack;
  const Eigen::Vector3i s0 = indexOf(start_W) - lo;
  for (int k = 0; k < 27 && stack.empty(); ++k) {
    const int order = (k + 13) % 27;  // The start voxel itself first.
    const Eigen::Vector3i q =
        s0 + Eigen::Vector3i(order % 3 - 1, (order / 3) % 3 - 1, order / 9 - 1);
    if (inside(q) && !solid[lin(q)]) {
      seen[lin(q)] = 1;
      stack.push_back(q);
    }
  }
  std::vector<Eigen::Vector3i> out;
  while (!stack.empty()) {
    const Eigen::Vector3i l = stack.back();
    stack.pop_back();
    out.push_back(l + lo);
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3i q = l;
      q[k / 2] += (k % 2) ? 1 : -1;
      if (!inside(q) || solid[lin(q)] || seen[lin(q)]) continue;
      seen[lin(q)] = 1;
      stack.push_back(q);
    }
  }
  std::sort(out.begin(), out.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::tie(a.z(), a.y(), a.x()) < std::tie(b.z(), b.y(), b.x());
  });
  return out;
}

}  // namespace ooe::sim
