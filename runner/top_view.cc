#include "ooe/runner/top_view.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "ooe/common/status.h"
#include "ooe/sim/free_space.h"

namespace ooe::runner {

cv::Mat renderTopView(const scenarios::Scenario& s, const scenarios::LoadedWorld& world,
                      double m_per_px, TopView* view) {
  const AlignedBox b = s.bounds();
  AlignedBox region = world.world_mesh_W.triangles.empty() ? b : world.world_mesh_W.bounds();
  // The world as far as kTopViewReachM beyond the bounds: a ground plane of 100 x 100 m (Gazebo's
  // stand-in) or far stray geometry would shrink the scene to a speck.
  region.min = region.min.cwiseMax((b.min.array() - kTopViewReachM).matrix());
  region.max = region.max.cwiseMin((b.max.array() + kTopViewReachM).matrix());
  region.min = region.min.cwiseMin(b.min).array() - 0.5;
  region.max = region.max.cwiseMax(b.max).array() + 0.5;
  // The plan's corner on the voxel grid: each voxel centre then lies in the middle of its pixel.
  // Off the grid, centres can fall on pixel edges, where rounding maps two voxels to one pixel and
  // leaves its neighbour blank (white lines across the plan at some scales).
  region.min.x() = std::floor(region.min.x() / m_per_px) * m_per_px;
  region.min.y() = std::floor(region.min.y() / m_per_px) * m_per_px;
  const int W = static_cast<int>(std::ceil((region.max.x() - region.min.x()) / m_per_px));
  const int H = static_cast<int>(std::ceil((region.max.y() - region.min.y()) / m_per_px));
  if (W > 8192 || H > 8192)
    throw InputError("--m-per-px: the plan would be " + std::to_string(W) + " x " +
                     std::to_string(H) + " pixels (at most 8192 a side)");
  view->x0 = region.min.x();
  view->y1 = region.min.y() + H * m_per_px;
  view->m_per_px = m_per_px;
  // Heights from the world's solid voxels (sim/free_space.h), one voxel per pixel in x-y.
  AlignedBox vox = region;
  vox.max.y() = view->y1;
  vox.max.x() = region.min.x() + W * m_per_px;
  // A roof or ceiling over the bounds would hide the floor plan: solids from a quarter metre above
  // the bounds' top are left out.
  vox.max.z() = std::min(vox.max.z(), b.max.z() + 0.25);
  const sim::SolidGrid g = sim::voxelizeSolids(world.world_mesh_W, {}, vox, m_per_px);
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int z = 0; z < g.dims.z(); ++z)
    for (int y = 0; y < g.dims.y(); ++y)
      for (int x = 0; x < g.dims.x(); ++x) {
        const Eigen::Vector3i l(x, y, z);
        if (!g.solid[g.linear(l)]) continue;
        const Eigen::Vector3d c = g.center(l);
        const cv::Point p = view->px(c.x(), c.y());
        if (p.x < 0 || p.y < 0 || p.x >= W || p.y >= H) continue;
        // Higher voxels come later (z outermost): the last written is the column's top.
        const double t = std::clamp((c.z() + 0.25) / 2.75, 0.0, 1.0);
        const int v = static_cast<int>(std::lround(60 + 170 * t));
        img.at<cv::Vec3b>(p) = cv::Vec3b(v, v, v);
      }
  const auto rect = [&](const AlignedBox& box, const cv::Scalar& colour, int thickness) {
    cv::rectangle(img, view->px(box.min.x(), box.max.y()), view->px(box.max.x(), box.min.y()),
                  colour, thickness);
  };
  if (s.bounds_polygon_m.empty()) {
    rect(b, cv::Scalar(200, 90, 20), 2);  // Bounds, blue (BGR).
  } else {
    std::vector<cv::Point> poly;
    for (const auto& v : s.bounds_polygon_m) poly.push_back(view->px(v[0], v[1]));
    cv::polylines(img, poly, true, cv::Scalar(200, 90, 20), 2);
  }
  for (const auto& o : world.objects) {
    rect(o.mesh_W.bounds(), cv::Scalar(0, 140, 255), cv::FILLED);  // Orange.
    rect(o.gt_box_W, cv::Scalar(0, 0, 220), 1);                    // Red.
  }
  const cv::Point start = view->px(s.start_m[0], s.start_m[1]);
  const double yaw = s.start_yaw_deg * M_PI / 180.0;
  const int r = std::max(3, static_cast<int>(std::lround(0.25 / m_per_px)));
  cv::circle(img, start, r, cv::Scalar(40, 170, 40), cv::FILLED);
  cv::line(img, start,
           view->px(s.start_m[0] + 0.6 * std::cos(yaw), s.start_m[1] + 0.6 * std::sin(yaw)),
           cv::Scalar(40, 170, 40), 2);
  return img;
}

}  // namespace ooe::runner
