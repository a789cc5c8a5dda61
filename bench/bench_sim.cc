// Simulator speed: per-frame render + read-back of RGB, depth and ids (OSMesa / llvmpipe) at
// 320x200 and 640x400 on the default maze with 4 human figures (scenarios/paper_maze.yaml), with
// and without skipping objects outside the view; plus trajectory generation and collision queries.
//
//   bench_sim [--threads N] [--scenario FILE] [--frames N] [--json FILE]
// --threads sets LP_NUM_THREADS (llvmpipe reads it once per process: run once per value).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ooe/bench/harness.h"
#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/common/rng.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/collision.h"
#include "ooe/sim/renderer.h"
#include "ooe/sim/trajectory.h"

namespace {

using namespace ooe;

sim::Scene sceneOf(const scenarios::LoadedWorld& world) {
  sim::Scene scene;
  scene.meshes.push_back({world.world_mesh_W, kInstanceWorld, world.world_color});
  for (size_t k = 0; k < world.objects.size(); ++k)
    scene.meshes.push_back(
        {world.objects[k].mesh_W, instanceIdOfObject(static_cast<int>(k)), world.objects[k].color});
  return scene;
}

// Camera poses a flight would see: every cell centre of the maze at 1.2 m, yaw turning by a
// golden-angle step, and 8 views of each person from 2 m (worst case: a figure fills the view).
std::vector<Transformation> benchPoses(const scenarios::Scenario& s,
                                       const scenarios::LoadedWorld& world,
                                       std::vector<Transformation>* person_views) {
  std::vector<Transformation> poses;
  const double cell = s.world.maze.cell_m;
  int i = 0;
  for (int r = 0; r < s.world.maze.rows; ++r)
    for (int c = 0; c < s.world.maze.cols; ++c, ++i)
      poses.push_back(poseFromXyzYaw((c + 0.5) * cell, (r + 0.5) * cell, 1.2, i * 2.39996) *
                      s.camera.T_B_C());
  for (const auto& o : world.objects) {
    const Eigen::Vector3d centre = o.gt_box_W.center();
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      const Eigen::Vector3d p(centre.x() + 2.0 * std::cos(a), centre.y() + 2.0 * std::sin(a), 1.2);
      person_views->push_back(poseFromXyzYaw(p, a + M_PI) * s.camera.T_B_C());
    }
  }
  return poses;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0;
  int frames = 400;
  std::string scenario_path = std::string(OOE_SOURCE_DIR) + "/scenarios/paper_maze.yaml";
  std::string json = "bench_sim.json";
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--threads")) threads = std::atoi(argv[a + 1]);
    if (!std::strcmp(argv[a], "--scenario")) scenario_path = argv[a + 1];
    if (!std::strcmp(argv[a], "--frames")) frames = std::atoi(argv[a + 1]);
    if (!std::strcmp(argv[a], "--json")) json = argv[a + 1];
  }
  const scenarios::Scenario scenario = scenarios::loadScenario(scenario_path);
  const scenarios::LoadedWorld world = scenarios::loadWorld(scenario);
  const sim::Scene scene = sceneOf(world);
  std::vector<Transformation> person_views;
  const std::vector<Transformation> poses = benchPoses(scenario, world, &person_views);

  ooe::bench::Suite suite("sim");
  size_t object_triangles = 0;
  for (const auto& o : world.objects) object_triangles += o.mesh_W.numTriangles();
  suite.note("scenario", scenario_path);
  suite.note("world_triangles", std::to_string(world.world_mesh_W.numTriangles()));
  suite.note("objects", std::to_string(world.objects.size()));
  suite.note("object_triangles_total", std::to_string(object_triangles));
  suite.note("lp_num_threads", std::to_string(threads));

  const bench::Options frame_options{
      .warmup = 20, .repetitions = frames, .items_per_call = 1.0, .unit = "frame"};
  for (const auto& [w, h] : {std::pair{320, 200}, std::pair{640, 400}}) {
    for (const bool cull : {true, false}) {
      CameraConfig camera = scenario.camera;
      camera.width_px = w;
      camera.height_px = h;
      sim::RendererConfig rc = scenario.renderer;
      rc.llvmpipe_threads = threads;
      rc.cull_objects_outside_view = cull;
      sim::Renderer renderer(scene, camera, rc);
      Frame frame;
      const std::string tag = std::to_string(w) + "x" + std::to_string(h) + (cull ? "" : "_nocull");
      // One case: render the views in turn with the given channels; returns the mean number of
      // triangles drawn.
      const auto views = [&](const std::string& name, const std::vector<Transformation>& Ts,
                             sim::RenderChannels channels) {
        size_t next = 0;
        int64_t triangles = 0, calls = 0;
        suite.run(
            name,
            [&] {
              renderer.render(Ts[next++ % Ts.size()], &frame, channels);
              triangles += renderer.lastStats().triangles_drawn;
              ++calls;
              bench::doNotOptimize(frame.depth_m.data()[0]);
            },
            frame_options);
        return calls > 0 ? triangles / calls : 0;
      };
      const int64_t tour_triangles = views("rgbd_ids_" + tag + "_maze_tour", poses, {});
      suite.note("mean_triangles_drawn_" + tag + "_maze_tour", std::to_string(tour_triangles));
      views("rgbd_ids_" + tag + "_person_views", person_views, {});
      if (!cull) continue;
      // Depth + ids only (what a trial with the ground-truth detector renders).
      const sim::RenderChannels ids_only{.rgb = false, .instance_ids = true};
      views("depth_ids_" + tag + "_maze_tour", poses, ids_only);
      views("depth_ids_" + tag + "_person_views", person_views, ids_only);
      if (w != 320) continue;
      // The distant world only where an object may be seen (what a trial with the ground-truth
      // detector renders), and colour and ids cut at the depth range (how ooe rendered before they
      // saw farther than depth).
      const sim::RenderChannels near_world{
          .rgb = false, .instance_ids = true, .distant_world = false};
      int64_t far_px = 0, far_calls = 0;
      const std::vector<const std::vector<Transformation>*> pose_sets = {&poses, &person_views};
      for (const std::vector<Transformation>* Ts : pose_sets) {
        for (const auto& T : *Ts) {
          renderer.render(T, &frame, near_world);
          far_px += renderer.lastStats().far_pass_pixels;
          ++far_calls;
        }
      }
      suite.note("mean_far_pass_pixels_320x200",
                 std::to_string(far_px / std::max<int64_t>(1, far_calls)));
      views("depth_ids_" + tag + "_distant_off_maze_tour", poses, near_world);
      views("depth_ids_" + tag + "_distant_off_person_views", person_views, near_world);
      CameraConfig cut = camera;
      cut.visible_range_m = 1.05 * camera.range_m;
      sim::Renderer cut_renderer(scene, cut, rc);
      const std::vector<std::pair<std::string, const std::vector<Transformation>*>> named = {
          {"maze_tour", &poses}, {"person_views", &person_views}};
      for (const auto& [name, poses_ptr] : named) {
        const std::vector<Transformation>* Ts = poses_ptr;  // clang 14: no binding captures
        size_t next = 0;
        suite.run(
            "depth_ids_" + tag + "_depth_range_only_" + name,
            [&] {
              cut_renderer.render((*Ts)[next++ % Ts->size()], &frame, ids_only);
              bench::doNotOptimize(frame.depth_m.data()[0]);
            },
            frame_options);
        next = 0;
        suite.run(
            "rgbd_ids_" + tag + "_depth_range_only_" + name,
            [&] {
              cut_renderer.render((*Ts)[next++ % Ts->size()], &frame, {});
              bench::doNotOptimize(frame.depth_m.data()[0]);
            },
            frame_options);
      }
    }
  }
  // Fixed per-frame cost (clears, read-back, depth conversion): a scene of one triangle behind the
  // camera, so nothing is rasterised.
  {
    sim::Scene empty;
    sim::SceneMesh tri;
    tri.mesh_W.vertices = {Eigen::Vector3f(0, 0, -5), Eigen::Vector3f(1, 0, -5),
                           Eigen::Vector3f(0, 1, -5)};
    tri.mesh_W.triangles = {Eigen::Vector3i(0, 1, 2)};
    empty.meshes.push_back(tri);
    sim::RendererConfig rc = scenario.renderer;
    rc.llvmpipe_threads = threads;
    sim::Renderer renderer(empty, scenario.camera, rc);
    Frame frame;
    const Transformation up = poseFromXyzYaw(0, 0, 1.2, 0) * scenario.camera.T_B_C();
    suite.run(
        "depth_ids_320x200_nothing_drawn",
        [&] {
          renderer.render(up, &frame, sim::RenderChannels{.rgb = false, .instance_ids = true});
          bench::doNotOptimize(frame.depth_m.data()[0]);
        },
        frame_options);
    suite.run(
        "rgbd_ids_320x200_nothing_drawn",
        [&] {
          renderer.render(up, &frame);
          bench::doNotOptimize(frame.depth_m.data()[0]);
        },
        frame_options);
  }
  suite.compare("cull_speedup_320x200_tour", "rgbd_ids_320x200_maze_tour",
                "rgbd_ids_320x200_nocull_maze_tour");
  suite.compare("no_rgb_speedup_320x200_tour", "depth_ids_320x200_maze_tour",
                "rgbd_ids_320x200_maze_tour");
  suite.compare("no_rgb_speedup_320x200_person_views", "depth_ids_320x200_person_views",
                "rgbd_ids_320x200_person_views");
  // Seeing to the end of the world against colour cut at the depth range (the earlier renderer).
  suite.compare("far_sight_cost_rgbd_320x200_tour", "rgbd_ids_320x200_depth_range_only_maze_tour",
                "rgbd_ids_320x200_maze_tour");
  suite.compare("far_sight_cost_ids_320x200_tour", "depth_ids_320x200_depth_range_only_maze_tour",
                "depth_ids_320x200_maze_tour");
  suite.compare("far_sight_cost_ids_320x200_person_views",
                "depth_ids_320x200_depth_range_only_person_views",
                "depth_ids_320x200_person_views");
  suite.compare("distant_off_speedup_320x200_tour", "depth_ids_320x200_distant_off_maze_tour",
                "depth_ids_320x200_maze_tour");
  suite.compare("distant_off_speedup_320x200_person_views",
                "depth_ids_320x200_distant_off_person_views", "depth_ids_320x200_person_views");
  suite.compare("distant_off_vs_depth_range_only_320x200_tour",
                "depth_ids_320x200_depth_range_only_maze_tour",
                "depth_ids_320x200_distant_off_maze_tour");

  // Trajectories: a 4-waypoint path (the planners' typical branch) for both generators.
  Rng rng = makeRng(1, "bench_sim");
  std::vector<std::vector<sim::Waypoint>> paths;
  for (int p = 0; p < 16; ++p) {
    std::vector<sim::Waypoint> path;
    for (int k = 0; k < 4; ++k)
      path.push_back({Eigen::Vector3d(uniform(rng, 1, 19), uniform(rng, 1, 19), 1.2),
                      uniform(rng, -M_PI, M_PI)});
    paths.push_back(path);
  }
  int fallbacks = 0;
  for (const char* gen : {"trapezoidal", "min_snap"}) {
    sim::VehicleConfig vc = scenario.vehicle;
    vc.trajectory = gen;
    size_t next = 0;
    suite.run(
        std::string("trajectory_") + gen + "_4_waypoints",
        [&] {
          bench::doNotOptimize(sim::makeTrajectory(vc, paths[next++ % paths.size()], &fallbacks));
        },
        {.warmup = 2, .repetitions = 32, .items_per_call = 1.0, .unit = "path"});
  }
  suite.note("min_snap_fallbacks", std::to_string(fallbacks));

  const sim::CollisionWorld collision(world.world_mesh_W, scenario.vehicle.collision_radius_m);
  size_t next = 0;
  suite.run("collision_sweep_0.01s_step",
            [&] {
              const Eigen::Vector3d p = poses[next++ % poses.size()].translation();
              bench::doNotOptimize(collision.sweep(p, p + Eigen::Vector3d(0.01, 0.005, 0)));
            },
            {.warmup = 10, .repetitions = 2000, .items_per_call = 1.0, .unit = "query"});
  suite.note("peak_rss_mib", std::to_string(bench::peakRssMiB()));
  suite.print();
  suite.writeJson(json);
  return 0;
}
