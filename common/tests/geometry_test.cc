#include "ooe/common/geometry.h"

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

TEST(Geometry, BoxCornersAreTheEightCombinationsOfMinAndMax) {
  const AlignedBox b{Eigen::Vector3d(-1, 2, 3), Eigen::Vector3d(4, 5, 7)};
  EXPECT_EQ(b.corner(0), b.min);
  EXPECT_EQ(b.corner(7), b.max);
  EXPECT_EQ(b.corner(1), Eigen::Vector3d(4, 2, 3));
  EXPECT_EQ(b.corner(2), Eigen::Vector3d(-1, 5, 3));
  EXPECT_EQ(b.corner(4), Eigen::Vector3d(-1, 2, 7));
  EXPECT_EQ(b.corner(6), Eigen::Vector3d(-1, 5, 7));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 8; ++i) sum += b.corner(i);
  EXPECT_TRUE((sum / 8).isApprox(b.center()));
}

}  // namespace
}  // namespace ooe
