#pragma once
// Traversability against the ESDF (spec/planners.md "Shared vocabulary"): a point is traversable
// when it lies inside the exploration bounds, between floor_m and ceiling_m, and where observed has
// ESDF distance > collision_radius_m + esdf_margin_m. Unobserved space is not traversable, except
// within clearing_radius_m of the start position (needed at start-up). Segments are checked every
// check_step_m (5 cm).

#include <Eigen/Core>

#include "common/geometry.h"
#include "planners/config.h"
#include "planners/map_view.h"

namespace ooe::planners {

class Traversability {
 public:
  Traversability(const PlannerConfig& config, const AlignedBox& bounds_W,
                 const Eigen::Vector3d& start_W);

  bool isTraversable(const MapView& map, const Eigen::Vector3d& p_W) const;
  // Every check point after a_W (a is a tree node, already checked). When a itself is inside the
  // margin (the vehicle after a tracking error, or next to a wall the map grew), the segment may
  // first escape: points clear of the bare collision radius whose clearance does not decrease are
  // accepted until the first traversable point (within one margin radius; see the .cc).
  bool isSegmentTraversable(const MapView& map, const Eigen::Vector3d& a_W,
                            const Eigen::Vector3d& b_W) const;
  // Walks a -> b; returns the fraction in [0, 1] of the way at which the first blocked point lies
  // (1.0 when the whole segment is traversable). `a` itself is not checked.
  double firstBlocked(const MapView& map, const Eigen::Vector3d& a_W,
                      const Eigen::Vector3d& b_W) const;
  int checks() const { return checks_; }  // Point checks done so far (work measure).
  // ESDF clearance at p: trilinear between voxel centres where all 8 are observed, else the
  // voxel's value minus |p - centre| (conservative). *observed is false where p is unobserved.
  double clearance(const MapView& map, const Eigen::Vector3d& p_W, bool* observed) const;

 private:
  AlignedBox bounds_;
  Eigen::Vector3d start_;
  double radius_, bare_radius_, ceiling_, floor_, clearing_, step_;
  mutable int checks_ = 0;
};

// Flight time [s] of a straight segment of length d under v_max / a_max (trapezoidal velocity
// profile from rest to rest) with a yaw change of dyaw at yaw_rate_max, turned while flying: the
// segment takes as long as the slower of the two.
double segmentTime(const PlannerConfig& config, double length_m, double dyaw_rad);

}  // namespace ooe::planners
