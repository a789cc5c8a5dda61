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

// An L: the unit square's 2 x 2 with the top-right quarter cut out, counter-clockwise.
const std::vector<Eigen::Vector2d> kL = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

TEST(Polygon, PointInAnLAndItsArea) {
  EXPECT_TRUE(pointInPolygon(kL, 0.5, 0.5));
  EXPECT_TRUE(pointInPolygon(kL, 1.5, 0.5));
  EXPECT_TRUE(pointInPolygon(kL, 0.5, 1.5));
  EXPECT_FALSE(pointInPolygon(kL, 1.5, 1.5));  // The cut-out quarter.
  EXPECT_FALSE(pointInPolygon(kL, -0.1, 0.5));
  EXPECT_FALSE(pointInPolygon(kL, 2.1, 0.5));
  EXPECT_DOUBLE_EQ(polygonArea(kL), 3.0);
  std::vector<Eigen::Vector2d> cw(kL.rbegin(), kL.rend());
  EXPECT_DOUBLE_EQ(polygonArea(cw), -3.0);
}

TEST(Polygon, SimpleMeansNoEdgesCrossOrTouch) {
  EXPECT_TRUE(isSimplePolygon(kL));
  EXPECT_TRUE(isSimplePolygon({{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_FALSE(isSimplePolygon({{0, 0}, {1, 0}}));                  // Too few.
  EXPECT_FALSE(isSimplePolygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));  // A bow tie.
  EXPECT_FALSE(isSimplePolygon({{0, 0}, {2, 0}, {1, 0}, {1, 1}}));  // Folds back on an edge.
  EXPECT_FALSE(isSimplePolygon({{0, 0}, {0, 0}, {1, 0}, {0, 1}}));  // A zero-length edge.
  // A vertex touching another edge.
  EXPECT_FALSE(isSimplePolygon({{0, 0}, {4, 0}, {4, 2}, {2, 0}, {0, 2}}));
}

TEST(Polygon, RegionIsTheBoxOrThePrism) {
  const Region box(AlignedBox{{0, 0, 0}, {2, 2, 1}});
  EXPECT_TRUE(box.isBox());
  EXPECT_TRUE(box.contains({1.5, 1.5, 0.5}));
  const Region prism(kL, 0, 1);
  EXPECT_FALSE(prism.isBox());
  EXPECT_EQ(prism.box.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(prism.box.max, Eigen::Vector3d(2, 2, 1));
  EXPECT_FALSE(prism.contains({1.5, 1.5, 0.5}));
  EXPECT_TRUE(prism.contains({0.5, 1.5, 0.5}));
  EXPECT_FALSE(prism.contains({0.5, 1.5, 1.5}));  // Above its z range.
  EXPECT_FALSE(prism.containsXy(1.5, 1.5));
}

}  // namespace
}  // namespace ooe
