#pragma once
// Synthetic frames for the detection tests: instance ids, depth and RGB drawn by hand.

#include <algorithm>
#include <cmath>

#include "ooe/common/camera.h"
#include "ooe/common/frame.h"
#include "ooe/common/rng.h"
#include "ooe/detection/ground_truth_detector.h"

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

// Lambert-like shading: the base colour scaled by a factor, plus seeded per-pixel noise.
inline Rgb8 shade(Rgb8 base, double factor, Rng& rng, double noise = 6.0) {
  auto ch = [&](uint8_t c) {
    const double v = c * factor + noise * standardNormal(rng);
    return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  };
  return Rgb8{ch(base.r), ch(base.g), ch(base.b)};
}

// A grey, noisy, vertically shaded world (walls and floor of a maze).
inline Frame backgroundFrame(uint64_t seed) {
  Frame f = blankFrame();
  Rng rng = makeRng(seed, "background");
  for (int r = 0; r < f.rgb.height(); ++r)
    for (int c = 0; c < f.rgb.width(); ++c)
      f.rgb.at(c, r) = shade(Rgb8{191, 191, 184}, 0.5 + 0.5 * r / f.rgb.height(), rng);
  return f;
}

// An orange humanoid (head, torso, arms, legs) standing in the frame: ellipses and rectangles,
// shaded by a horizontal "light" gradient across the body, written into rgb and instance ids.
inline void drawHumanoid(Frame* f, int cx, int top, int height, uint64_t seed, int k = 0,
                         float depth_m = 3.0f) {
  Rng rng = makeRng(seed, "humanoid");
  const Rgb8 orange{255, 115, 0};  // The scenario default colour (1.0, 0.45, 0.0).
  const double s = height / 100.0;
  auto inside = [&](double u, double v) {
    const double x = (u - cx) / s, y = (v - top) / s;  // Body units: 100 tall.
    const bool head = std::pow(x / 6.5, 2) + std::pow((y - 7) / 7.5, 2) <= 1;
    const bool torso = std::abs(x) <= 11 && y >= 15 && y <= 52;
    const bool arms = std::abs(x) >= 12 && std::abs(x) <= 16 && y >= 17 && y <= 50;
    const bool legs = std::abs(x) >= 1.5 && std::abs(x) <= 10 && y > 52 && y <= 100;
    return head || torso || arms || legs;
  };
  for (int r = 0; r < f->rgb.height(); ++r)
    for (int c = 0; c < f->rgb.width(); ++c) {
      if (!inside(c + 0.5, r + 0.5)) continue;
      const double lambert = 0.62 + 0.38 * std::cos(0.9 * (c + 0.5 - cx) / (16 * s));
      f->rgb.at(c, r) = shade(orange, lambert, rng);
      f->instance_ids.at(c, r) = instanceIdOfObject(k);
      f->depth_m.at(c, r) = depth_m;
    }
}

// The box of the one visible object, from the instance ids (no noise).
inline Detection truthBox(const Frame& f) {
  GroundTruthConfig c;
  c.noise = false;
  c.min_visible_px = 1;
  GroundTruthDetector gt(c, DetectorContext{});
  const Detections d = gt.detect(f);
  return d.empty() ? Detection{} : d[0];
}

}  // namespace ooe::detection::testing
