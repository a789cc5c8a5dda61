// The floor plan of `ooe render --top` against the small maze's known geometry: wall tops light,
// the floor dark, people orange at their foot points, the start green, the bounds blue.
#include "ooe/runner/top_view.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ooe/common/status.h"
#include "ooe/runner/tests/test_scenes.h"

namespace ooe::runner::top_view_test {
namespace {

const std::string kScenario = std::string(OOE_SOURCE_DIR) + "/scenarios/small_maze.yaml";

// The world with Gazebo's stand-in ground: a 100 x 100 m plane 5 cm under the floor.
scenarios::LoadedWorld withGroundPlane(scenarios::LoadedWorld w) {
  sim::TriangleMesh plane;
  plane.vertices = {{-50, -50, -0.05f}, {50, -50, -0.05f}, {50, 50, -0.05f}, {-50, 50, -0.05f}};
  plane.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)};
  w.world_mesh_W.append(plane);
  return w;
}

TEST(TopView, ShowsWallsFloorPeopleStartAndBoundsWhereTheyAre) {
  const scenarios::Scenario s = scenarios::loadScenario(kScenario);
  const scenarios::LoadedWorld w = scenarios::loadWorld(s);
  TopView v;
  const cv::Mat img = renderTopView(s, w, 0.05, &v);
  // The world (7.5 x 7.5 m, walls a little beyond) and 0.5 m around it.
  const AlignedBox e = w.world_mesh_W.bounds();
  EXPECT_NEAR(img.cols * 0.05, e.max.x() - e.min.x() + 1.0, 0.051);
  EXPECT_NEAR(img.rows * 0.05, e.max.y() - e.min.y() + 1.0, 0.051);
  // The corner on the voxel grid, at most a pixel out.
  EXPECT_LE(v.x0, e.min.x() - 0.5 + 1e-9);
  EXPECT_GT(v.x0, e.min.x() - 0.5 - 0.05);
  EXPECT_NEAR(v.x0 / 0.05, std::round(v.x0 / 0.05), 1e-9);
  const auto at = [&](double x, double y) { return img.at<cv::Vec3b>(v.px(x, y)); };
  const auto gray = [](const cv::Vec3b& p) { return p[0] == p[1] && p[1] == p[2]; };
  // An interior wall's top (2.5 m): light; away from the bounds' outline.
  int walls = 0;
  for (const AlignedBox& b : w.wall_boxes_W) {
    const Eigen::Vector3d c = 0.5 * (b.min + b.max);
    if (c.x() < 0.5 || c.y() < 0.5 || c.x() > 7.0 || c.y() > 7.0) continue;
    const cv::Vec3b p = at(c.x(), c.y());
    EXPECT_TRUE(gray(p) && p[0] > 200) << "wall at " << c.transpose() << ": " << p;
    ++walls;
  }
  EXPECT_GT(walls, 0);
  // The floor in a cell without a person: dark.
  const cv::Vec3b floor = at(3.75, 1.25);
  EXPECT_TRUE(gray(floor) && floor[0] < 100) << floor;
  // People at their foot points (orange), the start (green), the bounds' edge (blue).
  for (const auto& o : s.objects)
    EXPECT_EQ(at(o.position_m[0], o.position_m[1]), cv::Vec3b(0, 140, 255)) << o.id;
  EXPECT_EQ(at(s.start_m[0], s.start_m[1]), cv::Vec3b(40, 170, 40));
  const cv::Point edge = v.px(0.0, 3.75);
  bool blue = false;
  for (int dx = -1; dx <= 1; ++dx)
    blue = blue || img.at<cv::Vec3b>(edge + cv::Point(dx, 0)) == cv::Vec3b(200, 90, 20);
  EXPECT_TRUE(blue);
  // Too fine for the plan's size limit.
  EXPECT_THROW(renderTopView(s, w, 0.0005, &v), InputError);
}

// A world far larger than the bounds (a 100 x 100 m ground plane under a 10 m corridor) is drawn
// up to 2 m beyond them: the plan is the bounds, 2 m and 0.5 m around, not the plane.
TEST(TopView, AGroundPlaneFarBeyondTheBoundsIsCutTwoMetresOut) {
  const scenarios::Scenario s = testutil::corridorScenario();
  const scenarios::LoadedWorld w = withGroundPlane(scenarios::loadWorld(s));
  TopView v;
  const cv::Mat img = renderTopView(s, w, 0.05, &v);
  EXPECT_NEAR(img.cols * 0.05, 10 + 2 * (kTopViewReachM + 0.5), 0.051);
  EXPECT_NEAR(img.rows * 0.05, 2.5 + 2 * (kTopViewReachM + 0.5), 0.051);
  EXPECT_NEAR(v.x0, -kTopViewReachM - 0.5, 1e-9);
}

// The plane is drawn at every pixel over the bounds at any scale: no blank line where voxel
// centres would fall on pixel edges (at 0.04 m a pixel, a plan corner at -2.5 m off the voxel grid
// drew one white line in about every 40 columns and rows).
TEST(TopView, EveryPixelOverAGroundPlaneIsDrawn) {
  const scenarios::Scenario s = testutil::corridorScenario();
  const scenarios::LoadedWorld w = withGroundPlane(scenarios::loadWorld(s));
  for (const double m_per_px : {0.04, 0.05, 0.03, 0.1}) {
    TopView v;
    const cv::Mat img = renderTopView(s, w, m_per_px, &v);
    int blank = 0, pixels = 0;
    for (double y = s.bounds_min_m[1] + 0.1; y < s.bounds_max_m[1] - 0.1; y += 0.5 * m_per_px) {
      for (double x = s.bounds_min_m[0] + 0.1; x < s.bounds_max_m[0] - 0.1; x += 0.5 * m_per_px) {
        ++pixels;
        blank += img.at<cv::Vec3b>(v.px(x, y)) == cv::Vec3b(255, 255, 255);
      }
    }
    EXPECT_GT(pixels, 1000);
    EXPECT_EQ(blank, 0) << m_per_px << " m per pixel";
  }
}

}  // namespace
}  // namespace ooe::runner::top_view_test
