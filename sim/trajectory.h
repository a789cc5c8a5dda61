#pragma once
// Flying a planned path: trajectories under the vehicle limits of paper Table I (v_max 1 m/s,
// a_max 1 m/s^2, yaw rate 1.6 rad/s), sampled at the controller rate on simulated time.
//
// Two generators behind one interface (VehicleConfig::trajectory):
//  - "trapezoidal": each path segment is flown on a straight line, rest to rest, with a trapezoidal
//    (or triangular) speed profile at exactly v_max / a_max; the yaw turns the short way at a
//    constant rate over the whole segment (<= yaw_rate_max; a long turn stretches the segment in
//    time, scaling the speed profile down). Multi-waypoint paths stop at every waypoint.
//  - "min_snap": as mav_trajectory_generation does for Schmid et al.'s planner: one piecewise
//    polynomial of degree 9 through all waypoints (x, y, z and unwrapped yaw), at rest at both
//    ends, passing intermediate waypoints without stopping (C^6 at the knots), minimising the
//    integral of squared snap. The segment-time allocation is optimised by Ceres (L-BFGS on
//    log-times of J_snap(T) + lambda * sum T); then all times are scaled by one factor so that the
//    peak speed, acceleration and yaw rate meet the limits (times 0.995). The result is checked
//    afterwards at >= 1 kHz (limits, end pose, finite values); if the check fails the path is
//    flown with the trapezoidal generator instead, and *fallbacks is incremented.
// Both trajectories start at path[0] and end exactly at path.back() at rest.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ooe/sim/config.h"

namespace ooe::sim {

struct Waypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // World frame [m].
  double yaw_rad = 0.0;                                // Heading about world z.
};

struct VehicleState {
  double time_s = 0.0;  // Trajectory time (from 0).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;  // Wrapped to [-pi, pi).
  double yaw_rate_rad_s = 0.0;
};

class Trajectory {
 public:
  virtual ~Trajectory();
  virtual double duration_s() const = 0;
  // State at time t_s (clamped to [0, duration]); t from 0.
  virtual VehicleState sample(double t_s) const = 0;
};

// Builds the trajectory of config.trajectory along path (path[0] = current pose). Consecutive
// duplicate waypoints are dropped; a single pose gives a zero-length trajectory. Throws
// ooe::InputError for an empty path, non-finite waypoints or an invalid config.
std::unique_ptr<Trajectory> makeTrajectory(const VehicleConfig& config,
                                           const std::vector<Waypoint>& path,
                                           int* fallbacks = nullptr);

// The trapezoidal generator alone (stops at each waypoint).
std::unique_ptr<Trajectory> makeTrapezoidalTrajectory(const VehicleConfig& config,
                                                      const std::vector<Waypoint>& path);
// The min-snap generator alone; nullptr when its post-optimisation check fails.
std::unique_ptr<Trajectory> makeMinSnapTrajectory(const VehicleConfig& config,
                                                  const std::vector<Waypoint>& path);

// Stops the vehicle from state `from` (position, velocity, yaw): a straight line along the
// velocity, decelerating at a_max to rest in |v| / a_max, the yaw held. Throws ooe::InputError for
// an invalid config or a non-finite state.
std::unique_ptr<Trajectory> makeBrakingTrajectory(const VehicleConfig& config,
                                                  const VehicleState& from);

// True when, sampled every dt_s and at the end, |v| <= v_max, |a| <= a_max and
// |yaw rate| <= yaw_rate_max (each times 1 + tolerance), all values finite, and the final state is
// path_end at rest (within 1e-6). Writes the first violation to *why.
bool checkTrajectory(const Trajectory& trajectory, const VehicleConfig& config,
                     const Waypoint& path_end, double dt_s, double tolerance, std::string* why);

// States at t = 0, dt, 2 dt, ..., and the end, dt = 1 / config.controller_rate_hz.
std::vector<VehicleState> sampleAtControllerRate(const Trajectory& trajectory,
                                                 const VehicleConfig& config);

}  // namespace ooe::sim
