#pragma once
// Analytic test geometry: axis-aligned boxes as triangle meshes, and exact ray casting against
// them.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::sim::testing {

// Closed box, 8 shared vertices, 12 triangles wound CCW seen from outside.
inline TriangleMesh makeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(static_cast<float>((i & 1) ? hi.x() : lo.x()),
                            static_cast<float>((i & 2) ? hi.y() : lo.y()),
                            static_cast<float>((i & 4) ? hi.z() : lo.z()));
  // Each face: 4 corners in cyclic order and its outward axis.
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  const Eigen::Vector3f outward[6] = {-Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitX(),
                                      -Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitY(),
                                      -Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ()};
  for (int f = 0; f < 6; ++f) {
    for (const auto& tri : {Eigen::Vector3i(faces[f][0], faces[f][1], faces[f][2]),
                            Eigen::Vector3i(faces[f][0], faces[f][2], faces[f][3])}) {
      const Eigen::Vector3f n =
          (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
      m.triangles.push_back(n.dot(outward[f]) > 0 ? tri : Eigen::Vector3i(tri[0], tri[2], tri[1]));
    }
  }
  return m;
}

inline void appendMesh(TriangleMesh* dst, const TriangleMesh& src) {
  const int offset = static_cast<int>(dst->vertices.size());
  dst->vertices.insert(dst->vertices.end(), src.vertices.begin(), src.vertices.end());
  for (const auto& t : src.triangles)
    dst->triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

// A single square facing -axis_normal... : quad in the plane through `center`, spanned by unit
// vectors a and b, wound CCW seen from the side `towards` points to.
inline TriangleMesh makeQuad(const Eigen::Vector3d& center, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, double half_a, double half_b,
                             const Eigen::Vector3d& towards) {
  TriangleMesh m;
  for (const auto& [sa, sb] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    m.vertices.push_back((center + sa * half_a * a + sb * half_b * b).cast<float>());
  const bool ccw = a.cross(b).dot(towards) > 0;
  m.triangles.push_back(ccw ? Eigen::Vector3i(0, 1, 2) : Eigen::Vector3i(0, 2, 1));
  m.triangles.push_back(ccw ? Eigen::Vector3i(0, 2, 3) : Eigen::Vector3i(0, 3, 2));
  return m;
}

// UV sphere: `rings` latitude bands x `segments` longitudes, CCW seen from outside, with vertex
// normals.
inline TriangleMesh makeSphere(const Eigen::Vector3d& c, double radius, int rings, int segments) {
  TriangleMesh m;
  for (int i = 0; i <= rings; ++i) {
    const double th = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * M_PI * j / segments;
      const Eigen::Vector3d n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                              std::cos(th));
      m.vertices.push_back((c + radius * n).cast<float>());
      m.normals.push_back(n.cast<float>());
    }
  }
  auto at = [segments](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      // Seen from outside, (i, j) -> (i + 1, j) -> (i + 1, j + 1) runs counter-clockwise.
      if (i > 0) m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      if (i < rings - 1) m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// Smallest t > 0 with o + t d on the sphere (|d| = any).
inline std::optional<double> raySphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                       const Eigen::Vector3d& c, double radius) {
  const Eigen::Vector3d oc = o - c;
  const double a = d.squaredNorm(), b = 2 * oc.dot(d), q = oc.squaredNorm() - radius * radius;
  const double disc = b * b - 4 * a * q;
  if (disc < 0) return std::nullopt;
  const double t = (-b - std::sqrt(disc)) / (2 * a);
  if (t <= 0) return std::nullopt;
  return t;
}

// Slab test: smallest t > 0 with origin + t dir on the box surface, seen from outside.
inline std::optional<double> rayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                    const AlignedBox& box) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < box.min[k] || o[k] > box.max[k]) return std::nullopt;
      continue;
    }
    double a = (box.min[k] - o[k]) / d[k], b = (box.max[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  if (t0 <= 0) return std::nullopt;  // Origin inside the box: culled faces give no hit.
  return t0;
}

}  // namespace ooe::sim::testing
