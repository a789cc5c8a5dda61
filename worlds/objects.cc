#include "ooe/worlds/objects.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>

#include "ooe/common/status.h"

namespace ooe::worlds {

namespace {

struct Cache {
  std::mutex mutex;
  std::map<std::string, std::pair<sim::TriangleMesh, bool>> meshes;  // path -> (mesh, fallback).
};

Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

sim::TriangleMesh boxHumanoid() {
  sim::TriangleMesh m;
  const auto box = [&m](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    sim::appendBox(AlignedBox{lo, hi}, &m);
  };
  // Normalised to height 1 (proportions of a standing adult), facing +x.
  box({-0.06, -0.14, 0.0}, {0.06, -0.03, 0.47});   // Left leg.
  box({-0.06, 0.03, 0.0}, {0.06, 0.14, 0.47});     // Right leg.
  box({-0.09, -0.17, 0.47}, {0.09, 0.17, 0.82});   // Torso.
  box({-0.05, -0.25, 0.45}, {0.05, -0.17, 0.80});  // Left arm.
  box({-0.05, 0.17, 0.45}, {0.05, 0.25, 0.80});    // Right arm.
  box({-0.05, -0.04, 0.82}, {0.05, 0.04, 0.86});   // Neck.
  box({-0.07, -0.065, 0.86}, {0.07, 0.065, 1.0});  // Head.
  return m;
}

sim::TriangleMesh defaultPersonMesh(const std::string& path) {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  auto it = c.meshes.find(path);
  if (it != c.meshes.end()) return it->second.first;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    std::fprintf(stderr,
                 "ooe: note: %s not found (Debian package assimp-testmodels); people use a simple "
                 "humanoid made of boxes\n",
                 path.c_str());
    sim::TriangleMesh m = boxHumanoid();
    c.meshes.emplace(path, std::make_pair(m, true));
    return m;
  }
  sim::MeshImportOptions options;
  options.up_axis = "y";  // assimp returns Collada scenes Y up.
  sim::TriangleMesh m = loadMesh(path, options);
  // human.zae faces +z (Collada, Y up), which is -y after the Y-up conversion: turn it to face +x.
  m = standMesh(std::move(m), 1.0, Eigen::Vector3d::Zero(), M_PI / 2);
  c.meshes.emplace(path, std::make_pair(m, false));
  return m;
}

bool defaultPersonIsFallback(const std::string& path) {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  auto it = c.meshes.find(path);
  return it != c.meshes.end() && it->second.second;
}

Transformation standTransform(const sim::TriangleMesh& mesh, double height_m,
                              const Eigen::Vector3d& foot_W, double yaw_rad, double* scale_M) {
  const AlignedBox b = mesh.bounds();
  const double h = b.size().z();
  if (!(h > 0)) throw InputError("mesh has zero height; cannot scale it to height_m");
  const double k = height_m / h;
  // Foot point of the source: centre of x, y extents, lowest z.
  const Eigen::Vector3d foot_src(b.center().x(), b.center().y(), b.min.z());
  // p_W = foot_W + k * Rz(yaw) * (p - foot_src).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Transformation T = Transformation::Identity();
  T.linear() = R;
  T.translation() = foot_W - k * R * foot_src;
  *scale_M = k;
  return T;
}

sim::TriangleMesh standMesh(sim::TriangleMesh mesh, double height_m, const Eigen::Vector3d& foot_W,
                            double yaw_rad) {
  double k = 1.0;
  Transformation T = standTransform(mesh, height_m, foot_W, yaw_rad, &k);
  T.linear() *= k;  // Uniform scale keeps the winding.
  mesh.transform(T);
  return mesh;
}

double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return (p - (a + v * ab)).norm();
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return (p - (a + w * ac)).norm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + w * (c - b))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return (p - (a + ab * v + ac * w)).norm();
}

bool insideMesh(const sim::TriangleMesh& mesh, const Eigen::Vector3d& p) {
  int back = 0;
  for (int dir = 0; dir < 6; ++dir) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[dir / 2] = dir % 2 == 0 ? 1.0 : -1.0;
    double best_t = std::numeric_limits<double>::infinity();
    bool best_back = false;
    for (const auto& tri : mesh.triangles) {
      // Moller-Trumbore ray-triangle intersection.
      const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
      const Eigen::Vector3d e1 = mesh.vertices[tri[1]].cast<double>() - a;
      const Eigen::Vector3d e2 = mesh.vertices[tri[2]].cast<double>() - a;
      const Eigen::Vector3d h = d.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-12) continue;
      const Eigen::Vector3d s = p - a;
      const double u = s.dot(h) / det;
      if (u < 0 || u > 1) continue;
      const Eigen::Vector3d q = s.cross(e1);
      const double v = d.dot(q) / det;
      if (v < 0 || u + v > 1) continue;
      const double t = e2.dot(q) / det;
      if (t <= 1e-9 || t >= best_t) continue;
      best_t = t;
      best_back = e1.cross(e2).dot(d) > 0;  // The normal points along the ray: seen from behind.
    }
    if (std::isfinite(best_t) && best_back) ++back;
  }
  return back >= 4;
}

namespace {
inline float min3(float a, float b, float c) {
  const float m = a < b ? a : b;
  return m < c ? m : c;
}
inline float max3(float a, float b, float c) {
  const float m = a > b ? a : b;
  return m > c ? m : c;
}
}  // namespace

double distanceToMesh(const sim::TriangleMesh& mesh, const Eigen::Vector3d& p) {
  // A triangle whose bounding box lies no nearer than the best distance so far cannot be nearer
  // itself: it is skipped before the exact test (the same minimum, a fraction of the work).
  // The margin on the squares covers their rounding: a skipped triangle is farther than `best`.
  double best = std::numeric_limits<double>::infinity(), best2 = best;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices[t[0]];
    const Eigen::Vector3f& b = mesh.vertices[t[1]];
    const Eigen::Vector3f& c = mesh.vertices[t[2]];
    // Squared distance to the triangle's box, on plain scalars (the hot loop).
    const float *pa = a.data(), *pb = b.data(), *pc = c.data();
    const double* pp = p.data();
    double gap2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const float lo = min3(pa[k], pb[k], pc[k]), hi = max3(pa[k], pb[k], pc[k]);
      const double below = lo - pp[k], above = pp[k] - hi;
      const double g = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
      gap2 += g * g;
    }
    if (gap2 > best2 * (1.0 + 1e-9)) continue;
    const double d = pointTriangleDistance(p, a.cast<double>(), b.cast<double>(), c.cast<double>());
    if (d < best) {
      best = d;
      best2 = d * d;
    }
  }
  return best;
}

}  // namespace ooe::worlds
