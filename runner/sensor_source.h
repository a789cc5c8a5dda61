#pragma once
// Where a trial's camera frames come from. The loop asks only for the frame at a body pose and
// time, so another sensor (a different camera model, recorded frames) plugs in without touching it.

#include <cstdint>

#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/common/rng.h"
#include "ooe/detection/detector.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/depth_noise.h"
#include "ooe/sim/renderer.h"

namespace ooe::runner {

class SensorSource {
 public:
  virtual ~SensorSource() = default;
  // The frame seen from body pose T_W_B at simulated time t_s, into *frame (its buffers reused
  // when the sizes match).
  virtual void capture(const Transformation& T_W_B, double t_s, Frame* frame) = 0;
};

// The simulated RGB-D camera: the loaded world rendered at T_W_B * T_B_C (the scenario's camera
// mount) with the scenario's depth noise, drawn from the generator deriveSeed(seed, "depth_noise").
class SimulatedRgbdCamera final : public SensorSource {
 public:
  // Renders only the channels `detector` reads; with rgb, colour and ids of the whole view too
  // (what a detector that reads colour gets). Throws as sim::Renderer does (an invalid camera or
  // renderer config, no OSMesa context).
  SimulatedRgbdCamera(const scenarios::LoadedWorld& world, const scenarios::Scenario& scenario,
                      uint64_t seed, const detection::Detector& detector, bool rgb = false);

  void capture(const Transformation& T_W_B, double t_s, Frame* frame) override;

 private:
  sim::Renderer renderer_;
  sim::RenderChannels channels_;
  Transformation T_B_C_;
  sim::DepthNoiseConfig noise_;
  Rng rng_;
};

}  // namespace ooe::runner
