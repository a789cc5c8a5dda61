#pragma once
// Pinhole camera model shared by the simulator, the detectors, the map and the planners.
//
// Pixel convention: pixel (col i, row j) covers [i, i+1) x [j, j+1) in continuous image
// coordinates, so its centre is (i + 0.5, j + 0.5) and cx = width / 2, cy = height / 2 for a
// centred principal point (the OpenGL convention; OpenCV's integer-centred cx is cx_opencv = cx -
// 0.5). Row 0 is the top of the image. Points are in the optical frame C (x right, y down, z
// forward).

#include <Eigen/Core>
#include <string>

#include "ooe/common/geometry.h"

namespace ooe {

// Sensor model (what each image channel of the simulated RGB-D camera sees):
//  - depth: surfaces between near_m and range_m along the optical axis (Table I's 4 m, the depth
//    sensor's range); nearer or farther pixels read 0 (no return), as a stereo or ToF sensor's do.
//  - colour and instance ids: every surface in front of the camera up to visible_range_m; the
//    default 0 reaches the end of the world (the renderer sets its far plane beyond the farthest
//    corner of the scene from each pose), as an RGB camera sees a person down a long corridor.
//    What a detector makes of far pixels is its own model (detection/config.h).
//  - occlusion is exact for every channel (one depth-tested rasterisation).
struct CameraConfig {
  double h_fov_deg = 80.0;       // Horizontal field of view (paper Table I).
  double v_fov_deg = 50.0;       // Vertical field of view (paper Table I).
  int width_px = 320;            // Image width.
  int height_px = 200;           // Image height.
  double range_m = 4.0;          // Maximum depth; farther surfaces give no return (Table I, d_max).
  double visible_range_m = 0.0;  // Colour and ids see this far [m]; 0: to the end of the world.
  double near_m = 0.1;           // Near clip plane; closer surfaces give no return.
  double rate_hz = 10.0;         // Frame rate on simulated time.
  // Body-to-camera mounting: camera looks along body +x, offset and tilted as below.
  double offset_x_m = 0.1;      // Camera position in body frame, x (forward).
  double offset_y_m = 0.0;      // Camera position in body frame, y (left).
  double offset_z_m = 0.0;      // Camera position in body frame, z (up).
  double pitch_down_deg = 0.0;  // Downward tilt of the optical axis about body y.

  bool isValid(std::string* why) const;
  // T_B_C: camera pose in the body frame.
  Transformation T_B_C() const;

  template <class V>
  void visit(V& v) {
    v("h_fov_deg", h_fov_deg, "horizontal field of view [deg]");
    v("v_fov_deg", v_fov_deg, "vertical field of view [deg]");
    v("width_px", width_px, "image width [px]");
    v("height_px", height_px, "image height [px]");
    v("range_m", range_m, "max depth; farther gives no return [m]");
    v("visible_range_m", visible_range_m,
      "colour and instance ids see this far [m]; 0 = to the end of the world");
    v("near_m", near_m, "near clip plane [m]");
    v("rate_hz", rate_hz, "frame rate on simulated time [Hz]");
    v("offset_x_m", offset_x_m, "camera position in body frame, forward [m]");
    v("offset_y_m", offset_y_m, "camera position in body frame, left [m]");
    v("offset_z_m", offset_z_m, "camera position in body frame, up [m]");
    v("pitch_down_deg", pitch_down_deg, "downward tilt of the optical axis [deg]");
  }
};

class PinholeCamera {
 public:
  PinholeCamera() = default;
  PinholeCamera(int width, int height, double fx, double fy, double cx, double cy, double near_m,
                double range_m);
  static PinholeCamera fromConfig(const CameraConfig& config);

  int width() const { return width_; }
  int height() const { return height_; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  double nearM() const { return near_m_; }
  double rangeM() const { return range_m_; }
  Eigen::Matrix3d K() const;

  // Eq. (1) of the paper: p = K * p_C, (u, v) = (p_x / p_z, p_y / p_z). False if p_C.z <= 0.
  bool project(const Eigen::Vector3d& p_C, Eigen::Vector2d* uv) const;
  // True when (u, v) lies inside the image.
  bool inImage(const Eigen::Vector2d& uv) const {
    return uv.x() >= 0 && uv.y() >= 0 && uv.x() < width_ && uv.y() < height_;
  }
  // Point at depth z (along the optical axis) through continuous image point (u, v).
  Eigen::Vector3d backProject(const Eigen::Vector2d& uv, double depth_z) const;
  // Unit-norm ray direction in C through (u, v).
  Eigen::Vector3d rayDirection(const Eigen::Vector2d& uv) const;
  // Point at depth z through the centre of pixel (col, row).
  Eigen::Vector3d backProjectPixel(int col, int row, double depth_z) const {
    return backProject(Eigen::Vector2d(col + 0.5, row + 0.5), depth_z);
  }

 private:
  int width_ = 0;
  int height_ = 0;
  double fx_ = 0, fy_ = 0, cx_ = 0, cy_ = 0;
  double near_m_ = 0.1, range_m_ = 4.0;
};

}  // namespace ooe
