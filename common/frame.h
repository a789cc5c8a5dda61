#pragma once
// One camera frame: what the simulator renders (or a real RGB-D camera delivers) and what the
// detectors and the map consume. Lives in common/ so detection/ and mapping/ never include sim/.

#include "ooe/common/camera.h"
#include "ooe/common/geometry.h"
#include "ooe/common/image.h"

namespace ooe {

inline constexpr uint16_t kInstanceBackground = 0;
inline constexpr uint16_t kInstanceWorld = 1;
// Instance id of object k (0-based index into the scenario's objects).
inline constexpr uint16_t instanceIdOfObject(int k) { return static_cast<uint16_t>(k + 2); }
inline constexpr int objectOfInstanceId(uint16_t id) { return static_cast<int>(id) - 2; }

struct Frame {
  RgbImage rgb;
  DepthImage depth_m;          // Metres along the optical axis; 0 = no return (beyond range).
  InstanceImage instance_ids;  // Ground truth, used only by the ground-truth detector.
  Transformation T_W_C = Transformation::Identity();  // Camera pose at capture.
  PinholeCamera camera;
  double time_s = 0.0;  // Simulated time of capture.
};

}  // namespace ooe
