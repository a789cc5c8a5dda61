#pragma once
// Traversability against the ESDF, the same for every planner: a point is traversable when it lies
// inside the exploration bounds, between floor_m and ceiling_m, and where observed has ESDF
// distance > collision_radius_m + esdf_margin_m. Unobserved space is not traversable, except
// within clearing_radius_m of the start position (needed at start-up). Nor is space closer than
// object_clearance_m to a voxel labelled as an object of interest (setKeepOut(): the planner knows
// its map only, never the ground truth; a person's arms and head are thinner than the map's
// voxels). Segments are checked every check_step_m (5 cm).

#include <Eigen/Core>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/planners/config.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/planner.h"

namespace ooe::planners {

class Traversability {
 public:
  Traversability(const PlannerConfig& config, const Region& bounds_W,
                 const Eigen::Vector3d& start_W);

  // With clearance_m: also the ESDF clearance() of p (0 where unobserved).
  bool isTraversable(const MapView& map, const Eigen::Vector3d& p_W,
                     double* clearance_m = nullptr) const;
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
  // Voxel centres of mapped objects of interest (labelled surface voxels); points closer than
  // object_clearance_m to any are not traversable, closer than object_clearance_m + extra_m[i] to
  // centre i where extra_m is given (one entry per centre, each >= 0; a planner that knows which
  // labels belong to an object it localized keeps more from those). Cheap when the set did not
  // change.
  void setKeepOut(std::vector<Eigen::Vector3d> centres_W, std::vector<double> extra_m = {});
  // Distance from p to the nearest keep-out centre, less that centre's extra clearance: below
  // object_clearance_m inside the keep-out; infinity when none is within object_clearance_m.
  double keepOutDistance(const Eigen::Vector3d& p_W) const;
  const std::vector<Eigen::Vector3d>& keepOut() const { return keep_out_; }
  const std::vector<double>& keepOutExtra() const { return ko_extra_; }  // Empty: none.
  bool hasKeepOut() const { return !keep_out_.empty(); }
  // What a search that found no goal clear of the keep-out keeps when it first releases it (and
  // only then releases all): the centres given an extra clearance (labels of objects the planner
  // localized: people, not the false label on a wall that boxes the vehicle in), at
  // object_clearance_m alone. Empty without extras.
  std::vector<Eigen::Vector3d> releasedKeepOut() const;
  // Whether p keeps object_clearance_m from every keep-out centre.
  bool clearOfObjects(const Eigen::Vector3d& p_W) const {
    return keep_out_.empty() || keepOutDistance(p_W) >= object_clearance_;
  }
  // The way the vehicle has flown, as a polyline: a point within radius_m of it is traversable
  // where observed with ESDF clearance over clearance_m, inside the bounds and height band and
  // clear of the keep-out, without the margin or the unknown probes (the vehicle was there; the
  // map, grown since, may read the passage it came through a few centimetres narrower than the
  // margin asks). Empty: none (the default).
  void setTrail(const std::vector<Eigen::Vector3d>& trail_W, double radius_m, double clearance_m);
  // Whether p lies within the trail's radius.
  bool onTrail(const Eigen::Vector3d& p_W) const;
  // ESDF clearance at p: trilinear between voxel centres where all 8 are observed, else the
  // voxel's value minus |p - centre| (conservative). *observed is false where p is unobserved.
  double clearance(const MapView& map, const Eigen::Vector3d& p_W, bool* observed) const;

 private:
  Region bounds_;
  Eigen::Vector3d start_;
  double radius_, bare_radius_, ceiling_, floor_, clearing_, step_;
  bool probe_below_;  // PlannerConfig::probe_unknown_below.
  mutable int checks_ = 0;
  // Keep-out centres, bucketed on a dense grid of cells of the largest clearance over the bounds:
  // each cell lists the centres within its 27-neighbourhood, so a query reads one cell.
  double object_clearance_ = 0;
  double ko_cell_ = 0;  // Cell edge: object_clearance_ + the largest extra.
  std::vector<Eigen::Vector3d> keep_out_;
  std::vector<double> ko_extra_;
  Eigen::Vector3d ko_origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i ko_dims_ = Eigen::Vector3i::Zero();
  std::vector<std::vector<int>> ko_cells_;
  // The trail, sampled every half radius and bucketed like the keep-out (cells of trail_radius_).
  double trail_radius_ = 0, trail_clearance_ = 0;
  std::vector<Eigen::Vector3d> trail_;
  Eigen::Vector3d trail_origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i trail_dims_ = Eigen::Vector3i::Zero();
  std::vector<std::vector<int>> trail_cells_;
};

// The way a vehicle has flown, from what its planner handed out and where it was at each step:
// the segment of the last step, up to its point nearest to where the vehicle is now (a braked
// segment ends early), then that position. A turn in place adds nothing.
class FlownTrail {
 public:
  // At the start of a planning step, where the vehicle is.
  void note(const Eigen::Vector3d& p_W);
  // At the end of the step, the segment handed out (its first waypoint the vehicle's position).
  void setSegment(const std::vector<Viewpoint>& waypoints);
  const std::vector<Eigen::Vector3d>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<Eigen::Vector3d> segment_;
};

// Flight time [s] of a straight segment of length d under v_max / a_max (trapezoidal velocity
// profile from rest to rest) with a yaw change of dyaw at yaw_rate_max, turned while flying: the
// segment takes as long as the slower of the two.
double segmentTime(const PlannerConfig& config, double length_m, double dyaw_rad);

}  // namespace ooe::planners
