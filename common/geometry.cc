#include "ooe/common/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ooe {

Transformation poseFromXyzYaw(const Eigen::Vector3d& p_W, double yaw_rad) {
  Transformation T = Transformation::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p_W;
  return T;
}

Transformation poseFromXyzYaw(double x, double y, double z, double yaw_rad) {
  return poseFromXyzYaw(Eigen::Vector3d(x, y, z), yaw_rad);
}

double yawOf(const Transformation& T) {
  const Eigen::Vector3d x = T.linear().col(0);
  return std::atan2(x.y(), x.x());
}

double wrapAngle(double a_rad) {
  a_rad = std::fmod(a_rad + M_PI, 2.0 * M_PI);
  if (a_rad < 0) a_rad += 2.0 * M_PI;
  return a_rad - M_PI;
}

Eigen::Matrix3d R_B_C_forward() {
  Eigen::Matrix3d R;
  // Columns: camera axes expressed in body frame.
  R.col(0) = Eigen::Vector3d(0, -1, 0);  // C x (right) = -B y
  R.col(1) = Eigen::Vector3d(0, 0, -1);  // C y (down) = -B z
  R.col(2) = Eigen::Vector3d(1, 0, 0);   // C z (forward) = B x
  return R;
}

bool pointInPolygon(const std::vector<Eigen::Vector2d>& polygon, double x, double y) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    // Edges crossing the horizontal line through y, counted left of x.
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double polygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    twice += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  }
  return 0.5 * twice;
}

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
bool onSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
// Closed segments ab and cd share a point.
bool segmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && onSegment(a, c, d)) || (d2 == 0 && onSegment(b, c, d)) ||
         (d3 == 0 && onSegment(c, a, b)) || (d4 == 0 && onSegment(d, a, b));
}
}  // namespace

bool isSimplePolygon(const std::vector<Eigen::Vector2d>& polygon) {
  const size_t n = polygon.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      const Eigen::Vector2d &a = polygon[i], &b = polygon[(i + 1) % n];
      const Eigen::Vector2d &c = polygon[j], &d = polygon[(j + 1) % n];
      if (neighbours) {
        // Only the shared vertex: a zero-length edge or folding back onto the neighbour is not.
        if (a == b || c == d) return false;
        const Eigen::Vector2d& far_a = j == i + 1 ? a : b;  // The vertex of i not shared.
        const Eigen::Vector2d& far_c = j == i + 1 ? d : c;  // The vertex of j not shared.
        const Eigen::Vector2d& shared = j == i + 1 ? b : a;
        if (cross(shared, far_a, far_c) == 0 && (far_a - shared).dot(far_c - shared) > 0) {
          return false;
        }
        continue;
      }
      if (segmentsMeet(a, b, c, d)) return false;
    }
  }
  return true;
}

Region::Region(std::vector<Eigen::Vector2d> polygon, double z_min, double z_max)
    : polygon_W(std::move(polygon)) {
  box.min = Eigen::Vector3d(std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(), z_min);
  box.max = Eigen::Vector3d(-std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), z_max);
  for (const auto& v : polygon_W) {
    box.min.head<2>() = box.min.head<2>().cwiseMin(v);
    box.max.head<2>() = box.max.head<2>().cwiseMax(v);
  }
}

}  // namespace ooe
