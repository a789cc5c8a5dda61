#include "ooe/common/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ooe {
namespace {

TEST(Camera, IntrinsicsFromFovGiveNonSquarePixels) {
  const PinholeCamera cam = PinholeCamera::fromConfig(CameraConfig{});
  EXPECT_NEAR(cam.fx(), 160.0 / std::tan(40.0 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(cam.fy(), 100.0 / std::tan(25.0 * M_PI / 180.0), 1e-9);
  EXPECT_GT(std::abs(cam.fx() - cam.fy()), 10.0);  // 80x50 deg on 16:10 is not square.
  EXPECT_DOUBLE_EQ(cam.cx(), 160.0);
  EXPECT_DOUBLE_EQ(cam.cy(), 100.0);
}

TEST(Camera, ImageCornersSpanTheFieldOfView) {
  const PinholeCamera cam = PinholeCamera::fromConfig(CameraConfig{});
  const Eigen::Vector3d left = cam.backProject(Eigen::Vector2d(0.0, 100.0), 1.0);
  const Eigen::Vector3d top = cam.backProject(Eigen::Vector2d(160.0, 0.0), 1.0);
  EXPECT_NEAR(std::atan2(-left.x(), 1.0) * 180 / M_PI, 40.0, 1e-9);
  EXPECT_NEAR(std::atan2(-top.y(), 1.0) * 180 / M_PI, 25.0, 1e-9);
}

TEST(Camera, ProjectInvertsBackProject) {
  const PinholeCamera cam = PinholeCamera::fromConfig(CameraConfig{});
  for (int row = 0; row < cam.height(); row += 17) {
    for (int col = 0; col < cam.width(); col += 13) {
      const Eigen::Vector3d p = cam.backProjectPixel(col, row, 2.5);
      Eigen::Vector2d uv;
      ASSERT_TRUE(cam.project(p, &uv));
      EXPECT_NEAR(uv.x(), col + 0.5, 1e-9);
      EXPECT_NEAR(uv.y(), row + 0.5, 1e-9);
    }
  }
  Eigen::Vector2d uv;
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0, 0, -1), &uv));
}

TEST(Camera, InvalidConfigNamesTheField) {
  CameraConfig c;
  c.range_m = -1;
  std::string why;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("range_m"), std::string::npos);
  EXPECT_TRUE(CameraConfig{}.isValid(&why));
}

TEST(Camera, MountLooksAlongBodyX) {
  const Transformation T_B_C = CameraConfig{}.T_B_C();
  const Eigen::Vector3d z_B = T_B_C.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((z_B - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  const Eigen::Vector3d y_B = T_B_C.linear() * Eigen::Vector3d::UnitY();  // Image down.
  EXPECT_NEAR((y_B + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace ooe
