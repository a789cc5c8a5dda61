#include "ooe/mapping/tests/test_scenes.h"

#include <algorithm>
#include <cmath>

namespace ooe::mapping::test {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double rayBox(const AlignedBox& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (o[i] < b.min[i] || o[i] > b.max[i]) return kInf;
      continue;
    }
    double ta = (b.min[i] - o[i]) / d[i], tb = (b.max[i] - o[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kInf;
  }
  return t0 > 0 ? t0 : kInf;
}
}  // namespace

double boxSignedDistance(const AlignedBox& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = b.center(), h = 0.5 * b.size();
  const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double Scene::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  double best = kInf;
  for (const Plane& pl : planes) {
    const double den = pl.normal.dot(d);
    if (std::abs(den) < 1e-12) continue;
    const double t = (pl.offset - pl.normal.dot(o)) / den;
    if (t > 0) best = std::min(best, t);
  }
  for (const Sphere& s : spheres) {
    const Eigen::Vector3d oc = o - s.center;
    const double b = oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius;
    const double disc = b * b - c;
    if (disc < 0) continue;
    const double sq = std::sqrt(disc);
    double t = -b - sq;
    if (t <= 0) t = -b + sq;
    if (t > 0) best = std::min(best, t);
  }
  for (const AlignedBox& bx : boxes) best = std::min(best, rayBox(bx, o, d));
  return best;
}

double Scene::signedDistance(const Eigen::Vector3d& p) const {
  double best = kInf;
  auto take = [&](double d) {
    if (std::abs(d) < std::abs(best)) best = d;
  };
  for (const Plane& pl : planes) take(pl.normal.dot(p) - pl.offset);
  for (const Sphere& s : spheres) take((p - s.center).norm() - s.radius);
  for (const AlignedBox& b : boxes) take(boxSignedDistance(b, p));
  return best;
}

PinholeCamera paperCamera(double range_m) {
  CameraConfig c;
  c.range_m = range_m;
  return PinholeCamera::fromConfig(c);
}

Frame render(const Scene& scene, const PinholeCamera& camera, const Transformation& T_W_C) {
  Frame f;
  f.camera = camera;
  f.T_W_C = T_W_C;
  f.depth_m = DepthImage(camera.width(), camera.height(), 0.f);
  const Eigen::Vector3d o = T_W_C.translation();
  for (int row = 0; row < camera.height(); ++row) {
    for (int col = 0; col < camera.width(); ++col) {
      const Eigen::Vector3d d_C = camera.rayDirection(Eigen::Vector2d(col + 0.5, row + 0.5));
      const double t = scene.intersect(o, T_W_C.linear() * d_C);
      if (!std::isfinite(t)) continue;
      const double z = t * d_C.z();
      if (z < camera.nearM() || z > camera.rangeM()) continue;
      f.depth_m.at(col, row) = static_cast<float>(z);
    }
  }
  return f;
}

Transformation lookAt(const Eigen::Vector3d& p_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d z = (target_W - p_W).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(z.dot(up)) > 0.99) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = z.cross(up).normalized();  // Image right.
  const Eigen::Vector3d y = z.cross(x);                // Image down.
  Transformation T = Transformation::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = p_W;
  return T;
}

}  // namespace ooe::mapping::test
