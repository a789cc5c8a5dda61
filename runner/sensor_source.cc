#include "ooe/runner/sensor_source.h"

#include <utility>
#include <vector>

namespace ooe::runner {
namespace {

sim::Scene sceneOf(const scenarios::LoadedWorld& world) {
  std::vector<std::pair<sim::TriangleMesh, Rgb8>> objects;
  for (const auto& o : world.objects) objects.emplace_back(o.mesh_W, o.color);
  return sim::makeScene(world.world_mesh_W, world.world_color, objects);
}

// Colour is rendered only for a detector that reads it (the map uses depth only), or when asked
// for (rgb: the whole view, as far as the eye sees). The distant world matters to a detector
// reading ids only where an object may be seen there.
sim::RenderChannels channelsFor(const detection::Detector& detector, bool rgb) {
  if (rgb) return {.rgb = true, .instance_ids = true, .distant_world = true};
  return {.rgb = detector.usesRgb(),
          .instance_ids = true,
          .distant_world = detector.usesRgb(),
          .distant_objects_max_m = detector.maxDistanceM()};
}

}  // namespace

SimulatedRgbdCamera::SimulatedRgbdCamera(const scenarios::LoadedWorld& world,
                                         const scenarios::Scenario& scenario, uint64_t seed,
                                         const detection::Detector& detector, bool rgb)
    : renderer_(sceneOf(world), scenario.camera, scenario.renderer),
      channels_(channelsFor(detector, rgb)),
      T_B_C_(scenario.camera.T_B_C()),
      noise_(scenario.depth_noise),
      rng_(makeRng(seed, "depth_noise")) {}

void SimulatedRgbdCamera::capture(const Transformation& T_W_B, double t_s, Frame* frame) {
  renderer_.render(T_W_B * T_B_C_, frame, channels_);
  frame->time_s = t_s;
  sim::applyDepthNoise(noise_, rng_, &frame->depth_m);
}

}  // namespace ooe::runner
