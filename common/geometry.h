#pragma once
// Poses and frames. Names carry frames as in voxblox: T_W_C maps points from camera C to world W
// (p_W = T_W_C * p_C). World W: Z up, metres (ROS REP 103). Body B: x forward, y left, z up.
// Camera C: optical frame, x right, y down, z forward (OpenCV / ROS optical convention).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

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

// Whether (x, y) lies inside a simple polygon (even-odd rule; points on an edge may go either way).
bool pointInPolygon(const std::vector<Eigen::Vector2d>& polygon, double x, double y);
// The signed area of a polygon (> 0 for counter-clockwise vertices) [m^2].
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);
// Whether no two edges of the polygon cross or touch, but neighbours at their shared vertex.
bool isSimplePolygon(const std::vector<Eigen::Vector2d>& polygon);

// A region of the world: `box`, or the prism of a simple polygon in x-y (counter-clockwise
// vertices) over box's z range, box then bounding it. Exploration bounds are one: a building that
// is not a box keeps the outdoors out of the search.
struct Region {
  AlignedBox box;                          // The region, or the polygon's bounding box.
  std::vector<Eigen::Vector2d> polygon_W;  // Empty: the region is the box.

  Region() = default;
  Region(const AlignedBox& b) : box(b) {}  // NOLINT(google-explicit-constructor): a box is one.
  // The prism of `polygon` over [z_min, z_max]; box becomes its bounding box.
  Region(std::vector<Eigen::Vector2d> polygon, double z_min, double z_max);

  bool isBox() const { return polygon_W.empty(); }
  bool contains(const Eigen::Vector3d& p) const {
    return box.contains(p) && (polygon_W.empty() || pointInPolygon(polygon_W, p.x(), p.y()));
  }
  bool containsXy(double x, double y) const {
    return x >= box.min.x() && x <= box.max.x() && y >= box.min.y() && y <= box.max.y() &&
           (polygon_W.empty() || pointInPolygon(polygon_W, x, y));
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
