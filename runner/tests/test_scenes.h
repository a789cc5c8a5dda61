#pragma once
// Scenes the runner's tests share: the straight corridor, and a scenario's world rendered as a
// trial renders it with the detector context of its objects.

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ooe/common/frame.h"
#include "ooe/detection/detector.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/renderer.h"

namespace ooe::runner::testutil {

// A 1 x 4 cell maze: a straight 10 m x 2.5 m corridor (outer walls 0.2 m inside the footprint),
// the start at its west end, no objects; mission 30 s.
inline scenarios::Scenario corridorScenario() {
  scenarios::Scenario s;
  s.name = "corridor";
  s.source_path = "/virtual/corridor.yaml";
  s.world.maze.rows = 1;
  s.world.maze.cols = 4;
  s.bounds_max_m = {10, 2.5, 2.5};
  s.start_m = {1.25, 1.25, 1.2};
  s.mission_s = 30;
  return s;
}

// A person (the built-in figure unless a mesh is set) on the corridor's axis, 3.75 m ahead of
// the start.
inline scenarios::ObjectSpec corridorPerson(const std::string& id) {
  scenarios::ObjectSpec o;
  o.id = id;
  o.position_m = {5.0, 1.25, 0.0};
  return o;
}

// The scenario's world and objects in a renderer with the scenario's camera and renderer config,
// and the detector context of its objects (classes, class ids, mesh bounds).
struct SceneView {
  scenarios::Scenario sc;
  scenarios::LoadedWorld world;
  detection::DetectorContext ctx;
  std::unique_ptr<sim::Renderer> renderer;
  explicit SceneView(scenarios::Scenario scenario)
      : sc(std::move(scenario)), world(scenarios::loadWorld(sc)) {
    ctx.classes = sc.classes;
    std::vector<std::pair<sim::TriangleMesh, Rgb8>> objects;
    for (const auto& o : world.objects) {
      objects.emplace_back(o.mesh_W, o.color);
      ctx.object_class_ids.push_back(o.class_id);
      ctx.object_bounds_W.push_back(o.mesh_W.bounds());
    }
    renderer = std::make_unique<sim::Renderer>(
        sim::makeScene(world.world_mesh_W, world.world_color, objects), sc.camera, sc.renderer);
  }
  // The frame from body pose (x, y, z) [m], yaw [deg].
  Frame render(double x, double y, double z, double yaw_deg) {
    return renderer->render(poseFromXyzYaw(x, y, z, yaw_deg * M_PI / 180.0) * sc.camera.T_B_C());
  }
};

}  // namespace ooe::runner::testutil
