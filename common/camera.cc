#include "ooe/common/camera.h"

#include <cmath>

#include "ooe/common/config.h"

namespace ooe {

bool CameraConfig::isValid(std::string* why) const {
  // Under 1 degree the focal length (pixels) outgrows the integer image arithmetic.
  if (!(h_fov_deg >= 1 && h_fov_deg < 179)) return invalid(why, "h_fov_deg", "must be in [1, 179)");
  if (!(v_fov_deg >= 1 && v_fov_deg < 179)) return invalid(why, "v_fov_deg", "must be in [1, 179)");
  if (width_px < 8 || width_px > 8192) return invalid(why, "width_px", "must be in [8, 8192]");
  if (height_px < 8 || height_px > 8192) return invalid(why, "height_px", "must be in [8, 8192]");
  // A depth sensor of 100 m is already a lidar; beyond it the far plane loses depth precision.
  if (!(range_m > 0 && range_m <= 100)) return invalid(why, "range_m", "must be in (0, 100] m");
  if (!(near_m > 0 && near_m < range_m)) return invalid(why, "near_m", "must be in (0, range_m)");
  if (!(visible_range_m == 0 || (visible_range_m >= range_m && visible_range_m <= 1e5)))
    return invalid(why, "visible_range_m",
                   "must be 0 (to the end of the world) or in [range_m, 1e5] m");
  if (!(rate_hz > 0)) return invalid(why, "rate_hz", "must be > 0");
  // The camera sits on the vehicle: within 10 m of its centre.
  if (!(std::abs(offset_x_m) <= 10)) return invalid(why, "offset_x_m", "must be in [-10, 10] m");
  if (!(std::abs(offset_y_m) <= 10)) return invalid(why, "offset_y_m", "must be in [-10, 10] m");
  if (!(std::abs(offset_z_m) <= 10)) return invalid(why, "offset_z_m", "must be in [-10, 10] m");
  if (!(std::abs(pitch_down_deg) <= 90))
    return invalid(why, "pitch_down_deg", "must be in [-90, 90]");
  return true;
}

Transformation CameraConfig::T_B_C() const {
  Transformation T = Transformation::Identity();
  const Eigen::Matrix3d R_pitch =
      Eigen::AngleAxisd(pitch_down_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.linear() = R_pitch * R_B_C_forward();
  T.translation() = Eigen::Vector3d(offset_x_m, offset_y_m, offset_z_m);
  return T;
}

PinholeCamera::PinholeCamera(int width, int height, double fx, double fy, double cx, double cy,
                             double near_m, double range_m)
    : width_(width),
      height_(height),
      fx_(fx),
      fy_(fy),
      cx_(cx),
      cy_(cy),
      near_m_(near_m),
      range_m_(range_m) {}

PinholeCamera PinholeCamera::fromConfig(const CameraConfig& c) {
  const double fx = 0.5 * c.width_px / std::tan(0.5 * c.h_fov_deg * M_PI / 180.0);
  const double fy = 0.5 * c.height_px / std::tan(0.5 * c.v_fov_deg * M_PI / 180.0);
  return PinholeCamera(c.width_px, c.height_px, fx, fy, 0.5 * c.width_px, 0.5 * c.height_px,
                       c.near_m, c.range_m);
}

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  K(0, 0) = fx_;
  K(1, 1) = fy_;
  K(0, 2) = cx_;
  K(1, 2) = cy_;
  return K;
}

bool PinholeCamera::project(const Eigen::Vector3d& p_C, Eigen::Vector2d* uv) const {
  if (p_C.z() <= 0) return false;
  uv->x() = fx_ * p_C.x() / p_C.z() + cx_;
  uv->y() = fy_ * p_C.y() / p_C.z() + cy_;
  return true;
}

Eigen::Vector3d PinholeCamera::backProject(const Eigen::Vector2d& uv, double z) const {
  return Eigen::Vector3d((uv.x() - cx_) / fx_ * z, (uv.y() - cy_) / fy_ * z, z);
}

Eigen::Vector3d PinholeCamera::rayDirection(const Eigen::Vector2d& uv) const {
  return backProject(uv, 1.0).normalized();
}

}  // namespace ooe
