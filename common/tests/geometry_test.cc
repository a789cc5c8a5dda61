#include "common/geometry.h"

#include <gtest/gtest.h>

namespace ooe {
namespace {

TEST(Geometry, YawRoundTrip) {
  for (double yaw = -3.1; yaw < 3.1; yaw += 0.37) {
    EXPECT_NEAR(yawOf(poseFromXyzYaw(1, 2, 3, yaw)), yaw, 1e-12);
  }
}

TEST(Geometry, WrapAngleIntoHalfOpenRange) {
  EXPECT_NEAR(wrapAngle(3 * M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(2 * M_PI + 0.25), 0.25, 1e-12);
}

TEST(Geometry, BoxContains) {
  AlignedBox b{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 2)};
  EXPECT_TRUE(b.contains(Eigen::Vector3d(0.5, 0.5, 1.9)));
  EXPECT_FALSE(b.contains(Eigen::Vector3d(0.5, 1.5, 1.0)));
}

}  // namespace
}  // namespace ooe
