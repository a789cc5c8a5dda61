#include "ooe/common/geometry.h"

#include <cmath>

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

}  // namespace ooe
