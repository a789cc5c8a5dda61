#pragma once
// Synthetic frames for the detection tests: instance ids, depth and RGB drawn by hand.

#include "common/camera.h"
#include "common/frame.h"

namespace ooe::detection::testing {

inline Frame blankFrame(int width = 320, int height = 200, float world_depth_m = 8.0f) {
  Frame f;
  CameraConfig c;
  c.width_px = width;
  c.height_px = height;
  f.camera = PinholeCamera::fromConfig(c);
  f.rgb = RgbImage(width, height, Rgb8{180, 180, 175});
  f.depth_m = DepthImage(width, height, world_depth_m);
  f.instance_ids = InstanceImage(width, height, kInstanceWorld);
  return f;
}

// Fills the pixel rectangle [col0, col0 + w) x [row0, row0 + h) with object k at depth d.
inline void fillRect(Frame* f, int k, int col0, int row0, int w, int h, float depth_m,
                     Rgb8 color = Rgb8{255, 115, 0}) {
  for (int r = row0; r < row0 + h; ++r)
    for (int c = col0; c < col0 + w; ++c) {
      f->instance_ids.at(c, r) = instanceIdOfObject(k);
      f->depth_m.at(c, r) = depth_m;
      f->rgb.at(c, r) = color;
    }
}

// Paints the world (id 1) at depth d over a rectangle: an occluder or a wall.
inline void fillWorld(Frame* f, int col0, int row0, int w, int h, float depth_m) {
  for (int r = row0; r < row0 + h; ++r)
    for (int c = col0; c < col0 + w; ++c) {
      f->instance_ids.at(c, r) = kInstanceWorld;
      f->depth_m.at(c, r) = depth_m;
      f->rgb.at(c, r) = Rgb8{120, 120, 118};
    }
}

}  // namespace ooe::detection::testing
