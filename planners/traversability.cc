#include "planners/traversability.h"

#include <algorithm>
#include <cmath>

namespace ooe::planners {

Traversability::Traversability(const PlannerConfig& config, const AlignedBox& bounds_W,
                               const Eigen::Vector3d& start_W)
    : bounds_(bounds_W),
      start_(start_W),
      radius_(config.collision_radius_m + config.esdf_margin_m),
      ceiling_(config.ceiling_m),
      floor_(config.floor_m),
      clearing_(config.clearing_radius_m),
      step_(config.check_step_m) {}

bool Traversability::isTraversable(const MapView& map, const Eigen::Vector3d& p) const {
  ++checks_;
  if (!bounds_.contains(p)) return false;
  if (p.z() > ceiling_ || p.z() < floor_) return false;
  double d = 0.0;
  if (map.distance(p, &d)) return d > radius_;
  return (p - start_).norm() <= clearing_;  // Unobserved: only inside the start-up clearing.
}

double Traversability::firstBlocked(const MapView& map, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b) const {
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    if (!isTraversable(map, a + f * (b - a))) return (i - 1) / static_cast<double>(n);
  }
  return 1.0;
}

bool Traversability::isSegmentTraversable(const MapView& map, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b) const {
  return firstBlocked(map, a, b) >= 1.0;
}

double segmentTime(const PlannerConfig& c, double length_m, double dyaw_rad) {
  const double v = c.v_max_m_s, a = c.a_max_m_s2;
  double t_move = 0.0;
  if (length_m >= v * v / a) {
    t_move = length_m / v + v / a;  // Accelerate to v, cruise, decelerate.
  } else {
    t_move = 2.0 * std::sqrt(length_m / a);  // Triangle profile.
  }
  const double t_yaw = std::abs(dyaw_rad) / c.yaw_rate_max_rad_s;
  return std::max(t_move, t_yaw);
}

}  // namespace ooe::planners
