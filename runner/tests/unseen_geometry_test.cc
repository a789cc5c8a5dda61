// Geometry the map has not resolved, on real renders (sim -> mapping -> planners): the top of a
// box lower than the flight ceiling plus the collision radius, flown towards at the ceiling. Its
// front face is mapped; its top, seen only edge-on, stays unknown behind the front edge and out of
// the ESDF, which then reads more than the vehicle's clearance straight above it
// (PlannerConfig::probe_unknown_below).
#include <gtest/gtest.h>

#include <vector>

#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/semantic_map_view.h"
#include "ooe/planners/traversability.h"
#include "ooe/sim/mesh.h"
#include "ooe/sim/renderer.h"

namespace ooe::runner {
namespace {

TEST(UnseenGeometry, NoFlightOverABoxTopTheMapHasNotSeen) {
  // A floor and a 2.0 m container 2 m deep (x) and 3 m wide (y): a yard's, under a 2.25 m
  // ceiling.
  sim::TriangleMesh world;
  sim::appendBox({Eigen::Vector3d(-1, -2, -0.1), Eigen::Vector3d(14, 7, 0)}, &world);
  const AlignedBox container{Eigen::Vector3d(5, 1, 0), Eigen::Vector3d(7, 4, 2.0)};
  sim::appendBox(container, &world);
  const CameraConfig camera;
  sim::Renderer renderer(sim::makeScene(world, Rgb8{180, 180, 180}, {}), camera,
                         sim::RendererConfig{});
  mapping::SemanticMap map{mapping::MapConfig{}};
  // Towards the container's face low down, then at the ceiling, looking along x, then a look
  // around.
  const double z = 2.17;
  for (double x = 1.0; x <= 3.0; x += 0.5)
    map.integrate(renderer.render(poseFromXyzYaw(x, 2.5, 1.0, 0.0) * camera.T_B_C()));
  for (double x = 1.0; x <= 4.2; x += 0.2)
    map.integrate(renderer.render(poseFromXyzYaw(x, 2.5, z, 0.0) * camera.T_B_C()));
  for (double yaw : {0.5, 1.0, -0.5, -1.0, 0.0})
    map.integrate(renderer.render(poseFromXyzYaw(4.2, 2.5, z, yaw) * camera.T_B_C()));
  map.updateEsdf();

  const auto view = planners::makeSemanticMapView(map);
  planners::PlannerConfig c;  // 0.4 m collision radius, 0.2 m ESDF margin, 2.25 m ceiling.
  const AlignedBox bounds{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(13, 6, 2.5)};
  const Eigen::Vector3d start(1, 2.5, z);
  // Above the middle of the top: the sphere of 0.4 m reaches 0.23 m into the box.
  const Eigen::Vector3d over(6.0, 2.5, z);
  // Without the probe below, the point is taken for free space.
  EXPECT_TRUE(planners::Traversability(c, bounds, start).isTraversable(*view, over));
  c.probe_unknown_below = true;
  const planners::Traversability t(c, bounds, start);

  ASSERT_LT(over.z() - c.collision_radius_m, container.max.z());
  // What made the point look clear: observed free (the rays passed over the top), farther than
  // the vehicle's clearance from every mapped surface, the top itself unknown below it.
  ASSERT_EQ(view->voxelClass(view->indexOf(over)), mapping::VoxelClass::kFree);
  bool observed = false;
  EXPECT_GT(t.clearance(*view, over, &observed), c.collision_radius_m + c.esdf_margin_m);
  ASSERT_TRUE(observed);
  ASSERT_EQ(view->voxelClass(view->indexOf(over - Eigen::Vector3d(0, 0, c.collision_radius_m))),
            mapping::VoxelClass::kUnknown);
  EXPECT_FALSE(t.isTraversable(*view, over));
  EXPECT_FALSE(t.isSegmentTraversable(*view, Eigen::Vector3d(3.5, 2.5, z), over));
  // The way there, where the camera saw the space below, stays open: at the ceiling and lower
  // down.
  EXPECT_TRUE(t.isTraversable(*view, Eigen::Vector3d(3.5, 2.5, z)));
  EXPECT_TRUE(t.isTraversable(*view, Eigen::Vector3d(3.5, 2.5, 1.0)));
  EXPECT_TRUE(
      t.isSegmentTraversable(*view, Eigen::Vector3d(2.5, 2.5, z), Eigen::Vector3d(3.5, 2.5, z)));
}

}  // namespace
}  // namespace ooe::runner
