#include "ooe/sim/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ooe/common/frame.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/sim/depth_noise.h"
#include "ooe/sim/tests/test_meshes.h"

namespace ooe::sim {
namespace {

using testing::makeBox;
using testing::rayBox;

// A room: floor slab, three walls (world, id 1) and two object boxes (ids 2, 3).
struct BoxScene {
  std::vector<AlignedBox> world_boxes;
  std::vector<AlignedBox> object_boxes;
  Scene scene;
};

BoxScene makeBoxScene() {
  BoxScene s;
  s.world_boxes = {{{-5, -5, -0.2}, {5, 5, 0}},          // Floor, top at z = 0.
                   {{3, -5, 0}, {3.2, 5, 2.5}},          // Wall ahead (x = 3).
                   {{-5, 2, 0}, {3, 2.2, 2.5}},          // Left wall (y = 2).
                   {{0.5, -1.6, 0}, {1.1, -1.0, 1.8}}};  // A pillar on the right.
  s.object_boxes = {{{1.8, -0.3, 0}, {2.3, 0.2, 1.7}}, {{1.2, 0.9, 0.4}, {1.6, 1.3, 0.9}}};
  SceneMesh world;
  world.instance_id = kInstanceWorld;
  world.color = Rgb8{190, 190, 185};
  for (const auto& b : s.world_boxes) testing::appendMesh(&world.mesh_W, makeBox(b.min, b.max));
  s.scene.meshes.push_back(world);
  const Rgb8 colors[2] = {{255, 115, 0}, {0, 90, 255}};
  for (size_t k = 0; k < s.object_boxes.size(); ++k)
    s.scene.meshes.push_back({makeBox(s.object_boxes[k].min, s.object_boxes[k].max),
                              instanceIdOfObject(static_cast<int>(k)), colors[k]});
  return s;
}

// Body pose (x, y, z, yaw) to camera pose with the default forward camera, optionally pitched and
// rolled about the optical axis to exercise a general T_W_C.
Transformation cameraPose(double x, double y, double z, double yaw, double pitch_down_deg = 0,
                          double roll_deg = 0) {
  CameraConfig c;
  c.pitch_down_deg = pitch_down_deg;
  Transformation T = poseFromXyzYaw(x, y, z, yaw) * c.T_B_C();
  T.linear() =
      T.linear() *
      Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

struct Hit {
  int box = -1;  // Index into world boxes then object boxes; -1 none.
  double z = 0;  // Depth along the optical axis.
};

Hit castPixel(const BoxScene& s, const PinholeCamera& cam, const Transformation& T_W_C, int col,
              int row) {
  const Eigen::Vector3d d_C = cam.backProjectPixel(col, row, 1.0);  // z component 1: t = depth.
  const Eigen::Vector3d o = T_W_C.translation(), d = T_W_C.linear() * d_C;
  Hit best;
  double best_t = 1e300;
  const int nw = static_cast<int>(s.world_boxes.size());
  for (int i = 0; i < nw + static_cast<int>(s.object_boxes.size()); ++i) {
    const AlignedBox& b = i < nw ? s.world_boxes[i] : s.object_boxes[i - nw];
    if (const auto t = rayBox(o, d, b); t && *t < best_t) {
      best_t = *t;
      best.box = i;
    }
  }
  if (best.box >= 0) best.z = best_t;
  return best;
}

void expectDepthMatchesAnalytic(const BoxScene& s, const CameraConfig& cc,
                                const Transformation& T_W_C, Renderer* renderer) {
  const Frame f = renderer->render(T_W_C);
  const PinholeCamera& cam = f.camera;
  const int W = cam.width(), H = cam.height();
  std::vector<Hit> hits(static_cast<size_t>(W) * H);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) hits[r * W + c] = castPixel(s, cam, T_W_C, c, r);
  int checked = 0, with_return = 0;
  double max_err = 0;
  for (int r = 2; r < H - 2; ++r) {
    for (int c = 2; c < W - 2; ++c) {
      const Hit& h = hits[r * W + c];
      bool interior = true;  // Same surface within 2 px: away from every silhouette edge.
      for (int dr = -2; dr <= 2 && interior; ++dr)
        for (int dc = -2; dc <= 2 && interior; ++dc)
          interior = hits[(r + dr) * W + c + dc].box == h.box;
      if (!interior) continue;
      if (h.box >= 0 && std::abs(h.z - cc.range_m) < 0.01) continue;  // Range boundary.
      ++checked;
      const float z = f.depth_m.at(c, r);
      if (h.box < 0 || h.z > cc.range_m || h.z < cc.near_m) {
        ASSERT_EQ(z, 0.f) << "pixel " << c << "," << r << " should have no return";
      } else {
        ++with_return;
        const double err = std::abs(z - h.z);
        max_err = std::max(max_err, err);
        ASSERT_LT(err, 0.005) << "pixel " << c << "," << r << " analytic " << h.z;
      }
    }
  }
  EXPECT_GT(checked, W * H / 2);
  EXPECT_GT(with_return, W * H / 4);
  EXPECT_LT(max_err, 0.005);
}

// The sensor model (common/camera.h): colour and ids reach the end of the world, depth stops at
// range_m. A straight corridor 12 m long, a person-sized box at x = 7.5 m: every pixel's id is the
// analytic ray-box hit at any distance; pixels farther than range_m have no depth, the far box's
// pixels are drawn in its colour. With visible_range_m = 5.5 the box (5.9 m deep) is cut off.
struct Corridor {
  BoxScene s;
  Transformation T_W_C;
};

Corridor makeCorridor() {
  Corridor c;
  BoxScene& s = c.s;
  s.world_boxes = {{{0, -1.35, -0.2}, {12, 1.35, 0}},     // Floor.
                   {{0, 1.15, 0}, {12, 1.35, 2.5}},       // Left wall.
                   {{0, -1.35, 0}, {12, -1.15, 2.5}},     // Right wall.
                   {{12, -1.35, 0}, {12.2, 1.35, 2.5}}};  // End wall.
  s.object_boxes = {{{7.25, -0.25, 0}, {7.75, 0.25, 1.75}}};
  SceneMesh world;
  world.instance_id = kInstanceWorld;
  world.color = Rgb8{190, 190, 185};
  for (const auto& b : s.world_boxes) testing::appendMesh(&world.mesh_W, makeBox(b.min, b.max));
  s.scene.meshes.push_back(world);
  s.scene.meshes.push_back({makeBox(s.object_boxes[0].min, s.object_boxes[0].max),
                            instanceIdOfObject(0), Rgb8{255, 115, 0}});
  c.T_W_C = cameraPose(1.25, 0, 1.2, 0);
  return c;
}

TEST(Renderer, ColourAndIdsSeePastTheDepthRange) {
  const Corridor c = makeCorridor();
  const CameraConfig cc;  // range_m 4, visible_range_m 0: to the end of the world.
  Renderer renderer(c.s.scene, cc, RendererConfig{});
  const Frame f = renderer.render(c.T_W_C);
  EXPECT_GT(renderer.lastStats().far_plane_m, 10.9);  // End-wall corner, 11.0 m away.
  const PinholeCamera& cam = f.camera;
  const int W = cam.width(), H = cam.height();
  int object_px = 0, far_world_px = 0, checked = 0;
  for (int r = 2; r < H - 2; ++r) {
    for (int col = 2; col < W - 2; ++col) {
      const Hit h = castPixel(c.s, cam, c.T_W_C, col, r);
      bool interior = true;
      for (int dr = -2; dr <= 2 && interior; ++dr)
        for (int dc = -2; dc <= 2 && interior; ++dc)
          interior = castPixel(c.s, cam, c.T_W_C, col + dc, r + dr).box == h.box;
      if (!interior) continue;
      ++checked;
      const uint16_t id = f.instance_ids.at(col, r);
      const uint16_t want = h.box < 0   ? kInstanceBackground
                            : h.box < 4 ? kInstanceWorld
                                        : instanceIdOfObject(h.box - 4);
      ASSERT_EQ(id, want) << "pixel " << col << "," << r << " hit at z = " << h.z;
      if (h.box >= 0 && h.z > cc.range_m + 0.01) {
        ASSERT_EQ(f.depth_m.at(col, r), 0.f) << "beyond range: no return";
        const Rgb8 p = f.rgb.at(col, r);
        ASSERT_GT(p.r + p.g + p.b, 100) << "beyond range but visible: drawn, not black";
        if (h.box == 4) {
          ++object_px;
          EXPECT_GT(p.r, p.b + 60);  // Orange.
        } else {
          ++far_world_px;
        }
      } else if (h.box >= 0 && h.z < cc.range_m - 0.01) {
        ASSERT_NEAR(f.depth_m.at(col, r), h.z, 0.005);
      }
    }
  }
  EXPECT_GT(checked, W * H / 2);
  EXPECT_GT(object_px, 200);  // ~0.5 x 1.75 m at 6.25 m depth: 15 x 60 px.
  EXPECT_GT(far_world_px, 1000);

  CameraConfig cut = cc;
  cut.visible_range_m = 5.5;
  Renderer short_sight(c.s.scene, cut, RendererConfig{});
  const Frame g = short_sight.render(c.T_W_C);
  EXPECT_DOUBLE_EQ(short_sight.lastStats().far_plane_m, 5.5);
  for (uint16_t id : g.instance_ids.pixels()) ASSERT_NE(id, instanceIdOfObject(0));
  // Depth does not depend on how far colour reaches (up to the float rounding of another far
  // plane).
  for (int r = 0; r < H; ++r)
    for (int col = 0; col < W; ++col) {
      ASSERT_EQ(g.depth_m.at(col, r) > 0, f.depth_m.at(col, r) > 0);
      ASSERT_NEAR(g.depth_m.at(col, r), f.depth_m.at(col, r), 1e-4);
    }
}

// RenderChannels::distant_world = false (ids only) draws the world beyond the depth range only in
// the image rectangles of distant objects: object pixels and every pixel with depth match the full
// render (depth to float rounding), other pixels differ only where the full render has world
// beyond the depth range. Poses down the corridor (person beyond range, in range, out of view).
TEST(Renderer, DistantWorldOffKeepsObjectsAndDepth) {
  const Corridor c = makeCorridor();
  Renderer renderer(c.s.scene, CameraConfig{}, RendererConfig{});
  const RenderChannels full{.rgb = false}, fast{.rgb = false, .distant_world = false};
  int far_passes = 0, fewer_world = 0;
  for (const auto& T : {c.T_W_C, cameraPose(1.25, 0.5, 1.5, 0.15), cameraPose(4.5, 0, 1.2, 0),
                        cameraPose(6.0, -0.6, 1.0, 0.2, 10), cameraPose(9.0, 0, 1.2, M_PI),
                        cameraPose(2.0, 0.8, 1.8, -0.6, 0, 20)}) {
    const Frame a = renderer.render(T, full);
    const Frame b = renderer.render(T, fast);
    far_passes += renderer.lastStats().far_pass_pixels > 0;
    const int W = a.instance_ids.width(), H = a.instance_ids.height();
    int diff = 0;
    for (int r = 0; r < H; ++r)
      for (int col = 0; col < W; ++col) {
        const uint16_t ia = a.instance_ids.at(col, r), ib = b.instance_ids.at(col, r);
        const float da = a.depth_m.at(col, r), db = b.depth_m.at(col, r);
        ASSERT_EQ(da > 0, db > 0) << col << "," << r;
        ASSERT_NEAR(da, db, 1e-4);
        if (ia >= instanceIdOfObject(0) || ib >= instanceIdOfObject(0)) {
          ASSERT_EQ(ia, ib) << col << "," << r;
        }
        if (ia != ib) {
          ASSERT_EQ(ia, kInstanceWorld);
          ASSERT_EQ(ib, kInstanceBackground);
          ASSERT_EQ(da, 0.f) << "only world beyond the depth range is left out";
          ++diff;
        }
      }
    fewer_world += diff > 0;
  }
  EXPECT_GE(far_passes, 2);   // The person was beyond range and in view.
  EXPECT_GE(fewer_world, 3);  // The far end of the corridor was left out.
}

TEST(Renderer, DepthMatchesAnalyticRayBoxIntersection) {
  const BoxScene s = makeBoxScene();
  CameraConfig cc;
  Renderer renderer(s.scene, cc, RendererConfig{});
  const std::vector<Transformation> poses = {
      cameraPose(0, 0, 1.2, 0),                 // Facing the wall and objects.
      cameraPose(-0.5, -0.8, 1.0, 0.6, 20),     // Yawed and pitched down at the floor.
      cameraPose(0.3, 0.2, 1.5, -0.4, 35, 15),  // Rolled about the optical axis.
      cameraPose(-1.0, 1.0, 0.8, -1.2),         // Looking across the room past range.
  };
  for (const auto& T : poses) expectDepthMatchesAnalytic(s, cc, T, &renderer);
}

TEST(Renderer, DepthMatchesAnalyticAt640x400) {
  const BoxScene s = makeBoxScene();
  CameraConfig cc;
  cc.width_px = 640;
  cc.height_px = 400;
  Renderer renderer(s.scene, cc, RendererConfig{});
  expectDepthMatchesAnalytic(s, cc, cameraPose(-0.5, -0.8, 1.0, 0.6, 20), &renderer);
}

// Projection of the 8 corners of a box: its pixel bounds (pixels whose centres fall inside).
void projectedPixelBounds(const PinholeCamera& cam, const Transformation& T_W_C,
                          const AlignedBox& b, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  *lo = Eigen::Vector2d::Constant(1e9);
  *hi = Eigen::Vector2d::Constant(-1e9);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = b.corner(i);
    Eigen::Vector2d uv;
    ASSERT_TRUE(cam.project(T_W_C.inverse() * p, &uv));
    *lo = lo->cwiseMin(uv);
    *hi = hi->cwiseMax(uv);
  }
  // Pixel col covered iff lo <= col + 0.5 < hi.
  *lo = (lo->array() - 0.5).ceil().matrix();
  *hi = ((hi->array() - 0.5).ceil() - 1).matrix();
}

TEST(Renderer, InstanceBoundingBoxesMatchProjectedMeshBounds) {
  BoxScene s = makeBoxScene();
  CameraConfig cc;
  Renderer renderer(s.scene, cc, RendererConfig{});
  const Transformation T = cameraPose(-1.0, 0, 1.0, 0.15);
  const Frame f = renderer.render(T);
  for (int k = 0; k < 2; ++k) {
    const uint16_t id = instanceIdOfObject(k);
    int c0 = 1 << 20, r0 = 1 << 20, c1 = -1, r1 = -1;
    for (int r = 0; r < f.camera.height(); ++r)
      for (int c = 0; c < f.camera.width(); ++c)
        if (f.instance_ids.at(c, r) == id) {
          c0 = std::min(c0, c);
          c1 = std::max(c1, c);
          r0 = std::min(r0, r);
          r1 = std::max(r1, r);
        }
    Eigen::Vector2d lo, hi;
    projectedPixelBounds(f.camera, T, s.object_boxes[k], &lo, &hi);
    ASSERT_GE(lo.x(), 0);
    ASSERT_LT(hi.x(), f.camera.width());  // Fully in view.
    ASSERT_GE(lo.y(), 0);
    ASSERT_LT(hi.y(), f.camera.height());
    EXPECT_NEAR(c0, lo.x(), 2) << "object " << k;
    EXPECT_NEAR(c1, hi.x(), 2) << "object " << k;
    EXPECT_NEAR(r0, lo.y(), 2) << "object " << k;
    EXPECT_NEAR(r1, hi.y(), 2) << "object " << k;
  }
  // Ids are flat: only 0, 1 and the object ids occur.
  for (uint16_t id : f.instance_ids.pixels()) EXPECT_LE(id, instanceIdOfObject(1));
}

TEST(Renderer, OccludedObjectHasFewerPixels) {
  // Two identical boxes at the same distance, symmetric about the optical axis; a wall segment in
  // front of the second one hides part of it.
  Scene scene;
  const AlignedBox a{{2.0, 0.4, 0.5}, {2.4, 0.8, 1.5}}, b{{2.0, -0.8, 0.5}, {2.4, -0.4, 1.5}};
  scene.meshes.push_back({makeBox({1.0, -0.55, 0.0}, {1.1, -0.25, 1.2}), kInstanceWorld, {}});
  scene.meshes.push_back({makeBox(a.min, a.max), instanceIdOfObject(0), {255, 0, 0}});
  scene.meshes.push_back({makeBox(b.min, b.max), instanceIdOfObject(1), {0, 255, 0}});
  Renderer renderer(scene, CameraConfig{}, RendererConfig{});
  const Frame f = renderer.render(cameraPose(-0.1, 0, 1.0, 0));
  int na = 0, nb = 0, nw = 0;
  for (uint16_t id : f.instance_ids.pixels()) {
    na += id == instanceIdOfObject(0);
    nb += id == instanceIdOfObject(1);
    nw += id == kInstanceWorld;
  }
  EXPECT_GT(na, 500);
  EXPECT_GT(nw, 100);
  EXPECT_LT(nb, na * 0.8);
  EXPECT_GT(nb, 0);
}

// A square facing the camera projects to an axis-aligned rectangle; the covered pixels are exactly
// those whose centres (col + 0.5, row + 0.5) lie inside it, which pins down fx, fy, cx, cy and the
// pixel-centre convention of the GL projection against PinholeCamera.
TEST(Renderer, ProjectionMatchesPinholeCameraExactly) {
  CameraConfig cc;  // 80 x 50 deg at 320 x 200: fx != fy.
  const PinholeCamera cam = PinholeCamera::fromConfig(cc);
  ASSERT_GT(std::abs(cam.fx() - cam.fy()), 1.0);
  const Transformation T_W_C = cameraPose(0.0, 0.0, 1.0, 0.3);
  struct Target {
    double u0, v0, u1, v1, z;
  };
  // Rectangles in pixel coordinates with edges at fractional parts 0.2 .. 0.8 (no ties).
  const std::vector<Target> targets = {{20.3, 15.7, 41.6, 30.4, 1.7},
                                       {250.75, 140.35, 301.25, 190.6, 3.1},
                                       {150.4, 95.3, 170.6, 105.7, 0.6}};
  Scene scene;
  for (size_t k = 0; k < targets.size(); ++k) {
    const Target& t = targets[k];
    const Eigen::Vector3d p00 = cam.backProject({t.u0, t.v0}, t.z);
    const Eigen::Vector3d p11 = cam.backProject({t.u1, t.v1}, t.z);
    const Eigen::Vector3d c_W = T_W_C * (0.5 * (p00 + p11));
    const Eigen::Vector3d a_W = T_W_C.linear() * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d b_W = T_W_C.linear() * Eigen::Vector3d::UnitY();
    scene.meshes.push_back({testing::makeQuad(c_W, a_W, b_W, 0.5 * (p11.x() - p00.x()),
                                              0.5 * (p11.y() - p00.y()), T_W_C.translation() - c_W),
                            instanceIdOfObject(static_cast<int>(k)),
                            {200, 200, 200}});
  }
  Renderer renderer(scene, cc, RendererConfig{});
  const Frame f = renderer.render(T_W_C);
  for (size_t k = 0; k < targets.size(); ++k) {
    const Target& t = targets[k];
    const uint16_t id = instanceIdOfObject(static_cast<int>(k));
    int mismatches = 0;
    double sum_u = 0, sum_v = 0;
    int n = 0;
    for (int r = 0; r < cam.height(); ++r) {
      for (int c = 0; c < cam.width(); ++c) {
        const bool inside = c + 0.5 >= t.u0 && c + 0.5 < t.u1 && r + 0.5 >= t.v0 && r + 0.5 < t.v1;
        const bool rendered = f.instance_ids.at(c, r) == id;
        mismatches += inside != rendered;
        if (rendered) {
          // The pixel's rendered 3D point, projected back with K, lands on the pixel centre.
          const Eigen::Vector3d p_W = T_W_C * cam.backProjectPixel(c, r, f.depth_m.at(c, r));
          Eigen::Vector2d uv;
          ASSERT_TRUE(cam.project(T_W_C.inverse() * p_W, &uv));
          EXPECT_NEAR(uv.x(), c + 0.5, 0.5);
          EXPECT_NEAR(uv.y(), r + 0.5, 0.5);
          EXPECT_NEAR(f.depth_m.at(c, r), t.z, 0.002);
          sum_u += c + 0.5;
          sum_v += r + 0.5;
          ++n;
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << "target " << k;
    ASSERT_GT(n, 0);
    EXPECT_NEAR(sum_u / n, 0.5 * (t.u0 + t.u1), 0.5);
    EXPECT_NEAR(sum_v / n, 0.5 * (t.v0 + t.v1), 0.5);
  }
}

TEST(Renderer, ShadingKeepsObjectColourHueAndBackgroundIsEmpty) {
  const BoxScene s = makeBoxScene();
  Renderer renderer(s.scene, CameraConfig{}, RendererConfig{});
  const Frame f = renderer.render(cameraPose(0, 0, 1.2, 0.2, 10));
  int orange = 0;
  for (int r = 0; r < f.camera.height(); ++r) {
    for (int c = 0; c < f.camera.width(); ++c) {
      const Rgb8 p = f.rgb.at(c, r);
      const uint16_t id = f.instance_ids.at(c, r);
      if (id == kInstanceBackground) {
        EXPECT_EQ(p, (Rgb8{0, 0, 0}));
        EXPECT_EQ(f.depth_m.at(c, r), 0.f);
      }
      if (id == instanceIdOfObject(0)) {
        ++orange;
        EXPECT_EQ(p.b, 0);    // Base colour (255, 115, 0) scaled.
        EXPECT_GE(p.r, 127);  // Ambient 0.5 at least.
        EXPECT_NEAR(p.g / static_cast<double>(p.r), 115.0 / 255.0, 0.02);
      }
    }
  }
  EXPECT_GT(orange, 100);
}

TEST(Renderer, BackFacesAreCulled) {
  // Inside a box (camera at its centre) only back faces face the camera: nothing is drawn.
  Scene scene;
  scene.meshes.push_back({makeBox({-1, -1, -1}, {1, 1, 1}), kInstanceWorld, {100, 100, 100}});
  Renderer renderer(scene, CameraConfig{}, RendererConfig{});
  const Frame inside = renderer.render(cameraPose(0, 0, 0, 0.3));
  for (uint16_t id : inside.instance_ids.pixels()) ASSERT_EQ(id, kInstanceBackground);
  const Frame outside = renderer.render(cameraPose(-3, 0, 0, 0));
  int n = 0;
  for (uint16_t id : outside.instance_ids.pixels()) n += id == kInstanceWorld;
  EXPECT_GT(n, 1000);
}

TEST(Renderer, FrustumCullingDoesNotChangeTheImage) {
  const BoxScene s = makeBoxScene();
  RendererConfig no_cull;
  no_cull.cull_objects_outside_view = false;
  Renderer culled(s.scene, CameraConfig{}, RendererConfig{});
  Renderer full(s.scene, CameraConfig{}, no_cull);
  for (const auto& T : {cameraPose(0, 0, 1.2, 0), cameraPose(0, 0, 1.2, M_PI),
                        cameraPose(0.3, 0.2, 1.5, -0.4, 35, 15)}) {
    const Frame a = culled.render(T), b = full.render(T);
    EXPECT_EQ(a.rgb, b.rgb);
    EXPECT_EQ(a.depth_m, b.depth_m);
    EXPECT_EQ(a.instance_ids, b.instance_ids);
    EXPECT_LE(culled.lastStats().meshes_drawn, full.lastStats().meshes_drawn);
    // Without RGB too (the id-only shader program).
    const RenderChannels ids_only{.rgb = false};
    const Frame c = culled.render(T, ids_only), d = full.render(T, ids_only);
    EXPECT_EQ(c.depth_m, d.depth_m);
    EXPECT_EQ(c.instance_ids, d.instance_ids);
    EXPECT_EQ(c.instance_ids, b.instance_ids);
  }
  const Frame away = culled.render(cameraPose(0, 0, 1.2, M_PI));  // Facing away from both objects.
  EXPECT_LT(culled.lastStats().meshes_drawn, full.lastStats().meshes_drawn);  // World columns.
  int world = 0, background = 0, beyond_range = 0;
  for (int r = 0; r < away.instance_ids.height(); ++r)
    for (int col = 0; col < away.instance_ids.width(); ++col) {
      const uint16_t id = away.instance_ids.at(col, r);
      world += id == kInstanceWorld;
      background += id == kInstanceBackground;
      beyond_range += id == kInstanceWorld && away.depth_m.at(col, r) == 0.f;
    }
  EXPECT_EQ(world + background, away.instance_ids.width() * away.instance_ids.height());
  EXPECT_GT(background, 1000);   // Sky above the floor's edge.
  EXPECT_GT(beyond_range, 100);  // Floor farther than range_m: drawn (id 1), no depth.
}

// Occlusion queries skip hidden objects without changing a byte: poses all over the box scene
// (objects behind the pillar and the walls, in view, and a camera almost touching an object, whose
// box then reaches the near plane and is drawn unqueried).
TEST(Renderer, OcclusionQueriesDoNotChangeTheImage) {
  const BoxScene s = makeBoxScene();
  RendererConfig no_queries;
  no_queries.occlusion_queries = false;
  Renderer queried(s.scene, CameraConfig{}, RendererConfig{});
  Renderer plain(s.scene, CameraConfig{}, no_queries);
  int occluded = 0, drawn_objects = 0, poses = 0;
  std::vector<Transformation> Ts;
  for (double x : {-2.0, -0.5, 0.4, 1.5})
    for (double y : {-3.0, -2.2, -0.9, 0.6, 1.6})
      for (int yaw = 0; yaw < 8; ++yaw) Ts.push_back(cameraPose(x, y, 1.0, yaw * M_PI / 4));
  Ts.push_back(cameraPose(1.7, -0.05, 1.0, 0.0));   // 10 cm in front of object 0.
  Ts.push_back(cameraPose(1.55, -0.05, 0.5, 0.3));  // Object 0 fills the view.
  for (const Transformation& T : Ts) {
    const Frame a = queried.render(T), b = plain.render(T);
    ASSERT_EQ(a.rgb, b.rgb) << "pose " << poses;
    ASSERT_EQ(a.depth_m, b.depth_m) << "pose " << poses;
    ASSERT_EQ(a.instance_ids, b.instance_ids) << "pose " << poses;
    const Frame c = queried.render(T, RenderChannels{.rgb = false});
    ASSERT_EQ(c.instance_ids, b.instance_ids) << "pose " << poses;
    occluded += queried.lastStats().objects_occluded;
    drawn_objects += queried.lastStats().meshes_drawn - 1;
    EXPECT_EQ(plain.lastStats().objects_occluded, 0);
    ++poses;
  }
  EXPECT_GT(occluded, 5);        // Hidden objects were skipped (10 here)...
  EXPECT_GT(drawn_objects, 10);  // ...and visible ones drawn.
}

TEST(Renderer, ObjectLevelOfDetailKeepsDepthWithinACellOfTheTrueSphere) {
  // A finely tessellated sphere object 2 m ahead: with object_lod_cell_m the renderer draws a
  // clustered copy; its depth stays within a cell diagonal of the analytic sphere, the object's
  // pixels barely change, and far fewer triangles are drawn.
  const Eigen::Vector3d c(2.0, 0.0, 1.2);
  const double radius = 0.5;
  Scene scene;
  scene.meshes.push_back({makeBox({-5, -5, -0.2}, {5, 5, 0}), kInstanceWorld, {90, 90, 90}});
  scene.meshes.push_back(
      {testing::makeSphere(c, radius, 192, 384), instanceIdOfObject(0), {200, 50, 50}});
  RendererConfig full_config, lod_config;
  full_config.object_lod_cell_m = 0;
  lod_config.object_lod_cell_m = 0.02;
  Renderer full(scene, CameraConfig{}, full_config), lod(scene, CameraConfig{}, lod_config);
  const Transformation T = cameraPose(0, 0, 1.2, 0);
  const Frame a = full.render(T), b = lod.render(T);
  EXPECT_LT(lod.lastStats().triangles_drawn * 3, full.lastStats().triangles_drawn);
  const PinholeCamera& cam = a.camera;
  int pixels_a = 0, pixels_b = 0, checked = 0;
  double worst_a = 0, worst_b = 0;
  for (int r = 0; r < cam.height(); ++r)
    for (int col = 0; col < cam.width(); ++col) {
      pixels_a += a.instance_ids.at(col, r) == instanceIdOfObject(0);
      pixels_b += b.instance_ids.at(col, r) == instanceIdOfObject(0);
      const Eigen::Vector3d d = T.linear() * cam.backProjectPixel(col, r, 1.0);
      const auto t = testing::raySphere(T.translation(), d, c, radius);
      // Away from the silhouette (where the true ray grazes the sphere).
      if (!t || !testing::raySphere(T.translation(), d, c, radius - 0.05)) continue;
      ++checked;
      worst_a = std::max(worst_a, std::abs(a.depth_m.at(col, r) - *t));
      worst_b = std::max(worst_b, std::abs(b.depth_m.at(col, r) - *t));
    }
  std::printf("sphere: %d px checked, worst depth error full %.4f m, lod %.4f m; pixels %d / %d\n",
              checked, worst_a, worst_b, pixels_a, pixels_b);
  EXPECT_GT(checked, 2000);
  EXPECT_LT(worst_a, 0.002);
  EXPECT_LT(worst_b, 0.02 * std::sqrt(3.0));
  EXPECT_NEAR(pixels_b, pixels_a, 0.03 * pixels_a);
  // The world is never clustered: the floor renders identically.
  for (int r = cam.height() - 10; r < cam.height(); ++r)
    for (int col = 0; col < 20; ++col) EXPECT_EQ(a.depth_m.at(col, r), b.depth_m.at(col, r));
}

TEST(Renderer, SamePoseRendersByteIdenticalImages) {
  const BoxScene s = makeBoxScene();
  Renderer renderer(s.scene, CameraConfig{}, RendererConfig{});
  const Transformation T = cameraPose(0.3, 0.2, 1.5, -0.4, 35, 15);
  const Frame a = renderer.render(T);
  renderer.render(cameraPose(0, 0, 1.2, 1.0));  // Something else in between.
  const Frame b = renderer.render(T);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_EQ(a.instance_ids, b.instance_ids);
  // A second renderer (context) of the same scene gives the same bytes.
  Renderer other(s.scene, CameraConfig{}, RendererConfig{});
  const Frame c = other.render(T);
  EXPECT_EQ(a.rgb, c.rgb);
  EXPECT_EQ(a.depth_m, c.depth_m);
  EXPECT_EQ(a.instance_ids, c.instance_ids);
  EXPECT_TRUE(c.T_W_C.isApprox(T));
}

// Without RGB (a detector that reads only ids) depth and ids are the same bytes, the colour
// image is empty, and switching back restores it.
TEST(Renderer, RenderWithoutRgbGivesTheSameDepthAndIds) {
  const BoxScene s = makeBoxScene();
  Renderer renderer(s.scene, CameraConfig{}, RendererConfig{});
  const Transformation T = cameraPose(0.3, 0.2, 1.5, -0.4, 35, 15);
  const Frame full = renderer.render(T);
  Frame f = full;
  renderer.render(T, &f, RenderChannels{.rgb = false});
  EXPECT_TRUE(f.rgb.empty());
  EXPECT_EQ(f.depth_m, full.depth_m);
  EXPECT_EQ(f.instance_ids, full.instance_ids);
  int object_pixels = 0;
  for (uint16_t id : f.instance_ids.pixels()) object_pixels += id >= instanceIdOfObject(0);
  EXPECT_GT(object_pixels, 100);
  const Frame depth_only = renderer.render(T, RenderChannels{.rgb = false, .instance_ids = false});
  EXPECT_TRUE(depth_only.instance_ids.empty());
  EXPECT_EQ(depth_only.depth_m, full.depth_m);
  renderer.render(T, &f);
  EXPECT_EQ(f.rgb, full.rgb);
  EXPECT_EQ(f.instance_ids, full.instance_ids);
}

TEST(Renderer, InvalidConfigIsAnInputError) {
  CameraConfig bad;
  bad.range_m = -1;
  EXPECT_THROW(Renderer(Scene{}, bad, RendererConfig{}), InputError);
  Scene scene;
  SceneMesh m;
  m.mesh_W.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.mesh_W.triangles = {{0, 1, 5}};
  scene.meshes.push_back(m);
  EXPECT_THROW(Renderer(scene, CameraConfig{}, RendererConfig{}), InputError);
}

TEST(Renderer, DepthNoiseOnRenderedFrameIsSeeded) {
  const BoxScene s = makeBoxScene();
  Renderer renderer(s.scene, CameraConfig{}, RendererConfig{});
  const Frame clean = renderer.render(cameraPose(0, 0, 1.2, 0));
  DepthNoiseConfig nc;
  nc.enabled = true;
  nc.dropout_probability = 0.05;
  DepthImage a = clean.depth_m, b = clean.depth_m;
  Rng ra = makeRng(7, "depth_noise"), rb = makeRng(7, "depth_noise");
  applyDepthNoise(nc, ra, &a);
  applyDepthNoise(nc, rb, &b);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, clean.depth_m);
}

}  // namespace
}  // namespace ooe::sim
