// Geometry the map has not resolved, on real renders (sim -> mapping -> planners): the top of a
// box lower than the flight ceiling plus the collision radius, flown towards at the ceiling. Its
// front face is mapped; its top, seen only edge-on, stays unknown behind the front edge and out of
// the ESDF, which then reads more than the vehicle's clearance straight above it
// (PlannerConfig::probe_unknown_below). And a wall the map carves: one voxel thick, its faces on
// voxel centres, passed along in the plane of a face (MapConfig::border_ray_max_offset_m).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/semantic_map_view.h"
#include "ooe/planners/traversability.h"
#include "ooe/scenarios/scenario.h"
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

// The paper maze's wall at x = 5 m (faces at 4.9 and 5.1 m, both on voxel centres), passed along
// its end at 2.0 m with the camera 0 - 0.4 m off the plane of its face (the poses of a trial that
// then flew to a goal 0.38 m from the face and touched it). Voxels beside the image read the
// nearest border pixel, whose ray grazes the face on the voxel's free half and sees past the wall:
// most of the wall's observed voxels read free. Updated only from border rays passing within
// 0.02 m of their centre, none do; and where the wall was mapped before, border rays that may not
// clear a voxel that reads occupied (MapConfig::border_keeps_occupied) leave all of it.
TEST(UnseenGeometry, APassAlongAWallsEndCarvesItFromBorderPixelsOnly) {
  const scenarios::Scenario s =
      scenarios::loadScenario(std::string(OOE_SOURCE_DIR) + "/scenarios/paper_maze.yaml");
  const scenarios::LoadedWorld world = scenarios::loadWorld(s);
  sim::Renderer renderer(sim::makeScene(world.world_mesh_W, world.world_color, {}), s.camera,
                         s.renderer);
  // x, y, z, yaw of the body at 10 Hz.
  const double poses[][4] = {{5.0660, 16.4268, 1.9684, -2.3122}, {4.9746, 16.3914, 1.9746, -2.2913},
                             {4.8918, 16.3593, 1.9801, -2.2703}, {4.8183, 16.3308, 1.9850, -2.2494},
                             {4.7540, 16.3060, 1.9893, -2.2284}, {4.6991, 16.2847, 1.9930, -2.2075},
                             {4.6535, 16.2670, 1.9960, -2.1865}, {4.6172, 16.2530, 1.9985, -2.1656},
                             {4.5902, 16.2425, 2.0003, -2.1447}, {4.5726, 16.2356, 2.0015, -2.1237},
                             {4.5642, 16.2324, 2.0020, -2.1028}, {4.5618, 16.2314, 2.0016, -2.1090},
                             {4.5520, 16.2274, 1.9990, -2.1334}};
  const auto wallVoxels = [&](double max_offset_m, int* observed, bool keep_occupied = false,
                              bool seen_before = false) {
    mapping::MapConfig config = s.mapper;
    config.border_ray_max_offset_m = max_offset_m;
    config.border_keeps_occupied = keep_occupied;
    mapping::SemanticMap map(config);
    if (seen_before) {
      // The wall's face seen square from the corridor beside it first, 1.9 m away.
      for (const double y : {13.0, 14.0})
        map.integrate(renderer.render(poseFromXyzYaw(3.0, y, 1.5, 0.0) * s.camera.T_B_C()));
    }
    for (const auto& p : poses)
      map.integrate(renderer.render(poseFromXyzYaw(p[0], p[1], p[2], p[3]) * s.camera.T_B_C()));
    int free = 0;
    *observed = 0;
    for (const double x : {4.9, 5.1})
      for (double y = 12.7; y < 15.0; y += 0.2)
        for (double z = 0.3; z < 2.2; z += 0.2) {
          const Eigen::Vector3d p(x, y, z);
          const mapping::VoxelClass c = map.voxelClass(p);
          if (c == mapping::VoxelClass::kUnknown) continue;
          ++*observed;
          free += c == mapping::VoxelClass::kFree;
        }
    return free;
  };
  int observed = 0;
  EXPECT_GT(wallVoxels(0.0, &observed), observed / 2);
  EXPECT_GT(observed, 60);
  EXPECT_EQ(wallVoxels(0.02, &observed), 0);
  EXPECT_GT(observed, 40) << "the wall is still seen";
  // The wall mapped before the pass: the border rays still carve a quarter of it, unless they may
  // not clear what reads occupied.
  EXPECT_GT(wallVoxels(0.0, &observed, false, true), observed / 5);
  EXPECT_GT(observed, 150);
  EXPECT_EQ(wallVoxels(0.0, &observed, true, true), 0);
  EXPECT_GT(observed, 150);
}

}  // namespace
}  // namespace ooe::runner
