#pragma once
// Poses and frames. Names carry frames as in voxblox: T_W_C maps points from camera C to world W
// (p_W = T_W_C * p_C). World W: Z up, metres (ROS REP 103). Body B: x forward, y left, z up.
// Camera C: optical frame, x right, y down, z forward (OpenCV / ROS optical convention).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ooe {

using Transformation = Eigen::Isometry3d;

// Axis-aligned box in world frame.
struct AlignedBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  Eigen::Vector3d size() const { return max - min; }
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  // Corner i in [0, 8): bit 0 picks max.x, bit 1 max.y, bit 2 max.z.
  Eigen::Vector3d corner(int i) const {
    return Eigen::Vector3d((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(),
                           (i & 4) ? max.z() : min.z());
  }
};

// A pose from position and yaw about world Z (roll = pitch = 0, as planners use).
Transformation poseFromXyzYaw(const Eigen::Vector3d& p_W, double yaw_rad);
Transformation poseFromXyzYaw(double x, double y, double z, double yaw_rad);

// Yaw of a pose's x axis projected on the world XY plane.
double yawOf(const Transformation& T);

// Wraps an angle to [-pi, pi).
double wrapAngle(double a_rad);

// Rotation from camera optical frame to body frame for a camera looking along body +x
// (C's z = B's x, C's x = -B's y, C's y = -B's z).
Eigen::Matrix3d R_B_C_forward();

}  // namespace ooe
