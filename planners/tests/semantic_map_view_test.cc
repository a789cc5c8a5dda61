// The planners on the real mapping::SemanticMap, through PlannerInput::map (the runner's path).
#include "ooe/planners/semantic_map_view.h"

#include <gtest/gtest.h>

#include "ooe/common/camera.h"
#include "ooe/common/frame.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"

namespace ooe::planners {
namespace {

// A wall 3 m ahead of a camera at the start, integrated a few times.
mapping::SemanticMap wallMap(const Eigen::Vector3d& start) {
  mapping::SemanticMap map(mapping::MapConfig{});
  CameraConfig cc;
  Frame f;
  f.camera = PinholeCamera::fromConfig(cc);
  f.depth_m = DepthImage(cc.width_px, cc.height_px, 3.0f);
  f.rgb = RgbImage(cc.width_px, cc.height_px);
  f.instance_ids = InstanceImage(cc.width_px, cc.height_px, kInstanceWorld);
  for (double yaw : {0.0, 1.5, 3.0, -1.5}) {
    f.T_W_C = poseFromXyzYaw(start, yaw) * cc.T_B_C();
    map.integrate(f);
  }
  return map;
}

TEST(SemanticMapView, ForwardsTheMapsQueries) {
  const Eigen::Vector3d start(5, 5, 1.2);
  const mapping::SemanticMap map = wallMap(start);
  const auto view = makeSemanticMapView(map);
  ASSERT_NE(view, nullptr);
  EXPECT_DOUBLE_EQ(view->voxelSize(), map.voxelSize());
  int free = 0;
  for (double x = 5.2; x < 7.5; x += 0.2) {
    const Eigen::Vector3d p(x, 5.0, 1.2);
    EXPECT_EQ(view->voxelClass(view->indexOf(p)), map.voxelClass(p));
    free += view->voxelClass(view->indexOf(p)) == VoxelClass::kFree;
    double a = 0, b = 0;
    EXPECT_EQ(view->distance(p, &a), map.distance(p, &b));
    EXPECT_EQ(a, b);
  }
  EXPECT_GT(free, 5);  // The space in front of the wall was observed free.
}

TEST(SemanticMapView, PlannersRunOnTheRealMap) {
  const Eigen::Vector3d start(5, 5, 1.2);
  const mapping::SemanticMap map = wallMap(start);
  PlannerContext c;
  c.bounds_W = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 10, 2.5)};
  c.start_W = start;
  for (const char* name : {"ours", "volumetric", "aeos"}) {
    auto p = makePlanner(name, c);
    PlannerInput in;
    in.map = &map;
    in.current = Viewpoint{start, 0.0};
    const PlanResult r = p->plan(in);
    ASSERT_EQ(r.status, PlanStatus::kOk) << name << ": " << r.message;
    ASSERT_EQ(r.segment.waypoints.size(), 2u);
    EXPECT_EQ(r.segment.waypoints.front().position, start);
    EXPECT_EQ(r.stats.action, "tree") << name;  // Free space was observed: the tree grows.
    EXPECT_GT(r.stats.best_gain_expl, 0.0) << name;
  }
}

}  // namespace
}  // namespace ooe::planners
