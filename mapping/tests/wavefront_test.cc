// Wavefront Raycast (Algorithm 1, eq. 1-2) and the map-growth label update (Fig. 2).

#include <gtest/gtest.h>

#include <cmath>

#include "ooe/mapping/semantic_map.h"
#include "ooe/mapping/tests/test_scenes.h"

namespace ooe::mapping {
namespace {

using test::lookAt;
using test::paperCamera;
using test::render;
using test::Scene;

// Tight bbox of a box's 8 corners in the image, grown by pad_px on each side.
Detection bboxOf(const AlignedBox& b, const PinholeCamera& cam, const Transformation& T_W_C,
                 double pad_px, double confidence = 0.9, int class_id = 0) {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = b.corner(k);
    Eigen::Vector2d uv;
    EXPECT_TRUE(cam.project(T_W_C.inverse() * p, &uv));
    u0 = std::min(u0, uv.x()), v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x()), v1 = std::max(v1, uv.y());
  }
  Detection d;
  d.x = std::max(0.0, u0 - pad_px);
  d.y = std::max(0.0, v0 - pad_px);
  d.w = std::min<double>(cam.width(), u1 + pad_px) - d.x;
  d.h = std::min<double>(cam.height(), v1 + pad_px) - d.y;
  d.class_id = class_id;
  d.confidence = confidence;
  return d;
}

AlignedBox grown(const AlignedBox& b, double m) {
  return {b.min - Eigen::Vector3d::Constant(m), b.max + Eigen::Vector3d::Constant(m)};
}

struct BoxOnFloor {
  Scene scene;
  AlignedBox box{Eigen::Vector3d(2.05, -0.43, 0.03), Eigen::Vector3d(2.65, 0.37, 1.03)};
  Eigen::Vector3d cam{0.02, -0.03, 0.55};
  BoxOnFloor() {
    scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});  // Floor z = 0.03.
    scene.boxes.push_back(box);
  }
  Transformation pose() const { return lookAt(cam, Eigen::Vector3d(2.05, -0.03, 0.55)); }
  void build(SemanticMap* map) const {
    for (int k = -2; k <= 2; ++k) {
      const Eigen::Vector3d c = cam + Eigen::Vector3d(0, 0.1 * k, 0.05 * k);
      map->integrate(render(scene, paperCamera(), lookAt(c, Eigen::Vector3d(2.05, -0.03, 0.55))));
    }
  }
};

TEST(Wavefront, BoxOnFloorLabelsTheFaceNotTheFloor) {
  BoxOnFloor s;
  MapConfig config;  // gradient_test = similar.
  SemanticMap map(config);
  s.build(&map);
  const PinholeCamera cam = paperCamera();
  // A loose bbox (15 px margin): floor voxels in front of the box project inside it, so only the
  // gradient gate (eq. 2) keeps the wavefront off the floor.
  const Detection det = bboxOf(s.box, cam, s.pose(), 15.0);
  // Eq. (2) reads the ESDF: a label() with detections brings a queued ESDF up to date, one
  // without detections leaves it queued.
  ASSERT_TRUE(map.esdfPending());
  map.label({}, cam, s.pose(), s.cam);
  EXPECT_TRUE(map.esdfPending());
  const LabelStats st = map.label({det}, cam, s.pose(), s.cam);
  EXPECT_FALSE(map.esdfPending());
  EXPECT_EQ(st.detections_used, 1);
  // Front-face surface voxels (x centre 2.1) of the box.
  int face = 0;
  for (double y = -0.3; y < 0.3; y += 0.2)
    for (double z = 0.1; z < 1.0; z += 0.2)
      if (map.isSurface(map.indexOf(Eigen::Vector3d(2.1, y, z)))) ++face;
  ASSERT_GT(face, 10);
  int on_face = 0, near_box = 0, elsewhere = 0;
  for (const LabelledVoxel& lv : map.labelledVoxels()) {
    EXPECT_FALSE(lv.frontier);
    EXPECT_EQ(lv.class_id, 0);
    if (s.box.contains(lv.center_W))
      ++on_face;
    else if (grown(s.box, map.voxelSize()).contains(lv.center_W))
      ++near_box;  // Junction row.
    else
      ++elsewhere;
  }
  EXPECT_GE(on_face, face * 8 / 10);
  EXPECT_EQ(elsewhere, 0) << "labels leaked onto the floor";
  EXPECT_GE(map.countLabelled(grown(s.box, 0.2), 0), 20);  // The paper's found test (n_vox = 20).
  EXPECT_EQ(map.countLabelled(grown(s.box, 0.2), 1), 0);
  (void)near_box;
}

TEST(Wavefront, PaperInequalityAsWrittenCannotSpreadOverAFlatFace) {
  // The literal eq. (2) (g_c . g_w < g_TH) rejects every neighbour with a similar normal: on the
  // box's flat face the wavefront stops at v_center, and what it adds is off the face.
  BoxOnFloor s;
  MapConfig config;
  config.gradient_test = "as_written";
  SemanticMap map(config);
  s.build(&map);
  const PinholeCamera cam = paperCamera();
  map.label({bboxOf(s.box, cam, s.pose(), 15.0)}, cam, s.pose(), s.cam);
  int on_face = 0;
  for (const LabelledVoxel& lv : map.labelledVoxels())
    on_face += lv.center_W.x() < 2.2 && lv.center_W.x() > 2.0 && std::abs(lv.center_W.y()) < 0.3 &&
               lv.center_W.z() > 0.3 && lv.center_W.z() < 0.9;
  // Only v_center itself. What it adds lies off the face (the box's edges, the floor around, where
  // normals differ); how much depends on the map there, not on the inequality.
  EXPECT_LE(on_face, 1);
}

TEST(Wavefront, ConcaveObjectStillLabelled) {
  // A U-shaped (cup-like) object open towards the camera: the bbox centre ray enters the cavity and
  // hits its inner back wall.
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});
  const AlignedBox back{Eigen::Vector3d(3.05, -0.63, 0.03), Eigen::Vector3d(3.25, 0.57, 1.63)};
  const AlignedBox left{Eigen::Vector3d(2.45, -0.63, 0.03), Eigen::Vector3d(3.25, -0.43, 1.63)};
  const AlignedBox right{Eigen::Vector3d(2.45, 0.37, 0.03), Eigen::Vector3d(3.25, 0.57, 1.63)};
  scene.boxes = {back, left, right};
  const AlignedBox whole{left.min, back.max};
  const Eigen::Vector3d cam(0.01, -0.03, 0.83);
  SemanticMap map(MapConfig{});
  const Eigen::Vector3d target(3.05, -0.03, 0.83);
  for (int k = -2; k <= 2; ++k)
    map.integrate(
        render(scene, paperCamera(), lookAt(cam + Eigen::Vector3d(0, 0.05 * k, 0), target)));
  const Transformation T = lookAt(cam, target);
  map.label({bboxOf(whole, paperCamera(), T, 3.0)}, paperCamera(), T, cam);
  const auto labelled = map.labelledVoxels();
  EXPECT_GE(map.countLabelled(grown(whole, 0.2), 0), 20);
  // Within two voxels of the object: the negative TSDF band behind the back wall (truncation) makes
  // occupied voxels just behind it whose edges seen past the arms are surface voxels too.
  for (const LabelledVoxel& lv : labelled)
    EXPECT_TRUE(grown(whole, 0.4).contains(lv.center_W)) << lv.center_W.transpose();
}

TEST(Wavefront, ConfidenceFollowsAlphaUpdateAndOneLabelPerVoxel) {
  BoxOnFloor s;
  SemanticMap map(MapConfig{});
  s.build(&map);
  const PinholeCamera cam = paperCamera();
  const Detection d1 = bboxOf(s.box, cam, s.pose(), 0.0, 0.9);
  map.label({d1}, cam, s.pose(), s.cam);
  const auto first = map.labelledVoxels();
  ASSERT_GT(first.size(), 10u);
  for (const auto& lv : first) EXPECT_FLOAT_EQ(lv.confidence, 0.9f);
  Detection d2 = d1;
  d2.confidence = 0.5;
  map.label({d2}, cam, s.pose(), s.cam);
  const float expected = 0.9f + 0.4f * (0.5f - 0.9f);
  for (const auto& lv : map.labelledVoxels()) {
    VoxelLabel l;
    ASSERT_TRUE(map.voxelLabel(lv.index, &l));
    EXPECT_FLOAT_EQ(l.confidence, expected);
    EXPECT_NEAR((l.direction_W - (lv.center_W - s.cam)).norm(), 0.0, 1e-5);
  }
  // Another class, weaker: left unchanged; stronger: replaces.
  Detection d3 = d1;
  d3.class_id = 1;
  d3.confidence = 0.6;
  map.label({d3}, cam, s.pose(), s.cam);
  EXPECT_EQ(map.countLabelled(grown(s.box, 0.2), 1), 0);
  d3.confidence = 0.95;
  map.label({d3}, cam, s.pose(), s.cam);
  EXPECT_EQ(map.countLabelled(grown(s.box, 0.2), 0), 0);
  EXPECT_EQ(map.countLabelled(grown(s.box, 0.2), 1), static_cast<int>(first.size()));
  for (const auto& lv : map.labelledVoxels()) EXPECT_FLOAT_EQ(lv.confidence, 0.95f);
}

TEST(Wavefront, ObjectBeyondTheMapLabelsFrontierThenMovesOntoTheSurface) {
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});
  const AlignedBox object{Eigen::Vector3d(7.05, -0.53, 0.03), Eigen::Vector3d(7.65, 0.47, 2.03)};
  scene.boxes.push_back(object);
  MapConfig config;
  // No-return pixels carve free space to the 4 m range, so the map's frontier in the object's
  // direction lies at the range (without it, it lies next to the camera: nothing is known ahead).
  config.carve_no_return = true;
  SemanticMap map(config);
  const PinholeCamera cam = paperCamera();
  const Eigen::Vector3d start(0.01, -0.03, 1.03);
  const Eigen::Vector3d target(7.05, -0.03, 1.03);
  const Transformation T0 = lookAt(start, target);
  map.integrate(render(scene, cam, T0));
  // The object is 7 m away, beyond the 4 m range: nothing of it is mapped.
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(7.1, 0, 1)), VoxelClass::kUnknown);
  const Detection det = bboxOf(object, cam, T0, 0.0);
  const LabelStats st = map.label({det}, cam, T0, start);
  EXPECT_EQ(st.detections_used, 1);
  const auto frontier_labels = map.labelledVoxels();
  ASSERT_GE(frontier_labels.size(), 5u);
  std::vector<Eigen::Vector3d> directions;
  for (const LabelledVoxel& lv : frontier_labels) {
    EXPECT_TRUE(lv.frontier);
    EXPECT_TRUE(map.isMapFrontier(lv.index));
    Eigen::Vector2d uv;
    ASSERT_TRUE(cam.project(T0.inverse() * lv.center_W, &uv));
    EXPECT_TRUE(det.contains(uv.x(), uv.y()));  // Along the bbox's view cone.
    VoxelLabel l;
    ASSERT_TRUE(map.voxelLabel(lv.index, &l));
    directions.push_back(l.direction_W);
  }
  // Fly towards the object: the labelled frontier gets mapped; labels hop along their directions.
  for (int i = 1; i <= 12; ++i) {
    const Eigen::Vector3d p = start + Eigen::Vector3d(0.35 * i, 0, 0);
    map.integrate(render(scene, cam, lookAt(p, target)));
  }
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(7.1, -0.03, 1.0)), VoxelClass::kOccupied);
  int on_surface = 0;
  for (const LabelledVoxel& lv : map.labelledVoxels()) {
    if (lv.frontier) continue;
    if (!grown(object, 0.2).contains(lv.center_W)) continue;
    ++on_surface;
    EXPECT_TRUE(map.isSurface(lv.index));
    VoxelLabel l;
    ASSERT_TRUE(map.voxelLabel(lv.index, &l));
    // The direction is carried, not recomputed.
    bool kept = false;
    for (const auto& d : directions) kept |= (d - l.direction_W).norm() < 1e-6;
    EXPECT_TRUE(kept);
  }
  EXPECT_GT(on_surface, 0);
  // Never lost: every label still exists somewhere (surface or frontier), none on free voxels.
  for (const LabelledVoxel& lv : map.labelledVoxels())
    EXPECT_NE(map.voxelClass(lv.index), VoxelClass::kFree);
}

// Distance of p from the ray that starts at o with direction d.
double distanceFromRay(const Eigen::Vector3d& p, const Eigen::Vector3d& o,
                       const Eigen::Vector3d& d) {
  const Eigen::Vector3d u = d.normalized();
  const Eigen::Vector3d w = p - o;
  return (w - u * std::max(0.0, w.dot(u))).norm();
}

// An object beyond the range at 35 degrees to the grid, approached in steps: the map's frontier
// moves a voxel or two per frame, and each growth moves the frontier labels once.
struct ObliqueApproach {
  Scene scene;
  AlignedBox object;
  Eigen::Vector3d start{0.01, -0.03, 1.03}, target;
  ObliqueApproach() {
    const Eigen::Vector3d axis(std::cos(35 * M_PI / 180), std::sin(35 * M_PI / 180), 0);
    target = start + 7.0 * axis;
    scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});
    object = {Eigen::Vector3d(target.x() - 0.3, target.y() - 0.3, 0.03),
              Eigen::Vector3d(target.x() + 0.3, target.y() + 0.3, 2.03)};
    scene.boxes.push_back(object);
  }
  // The labels after one detection from the start and a flight of `steps` 0.1 m steps.
  std::vector<LabelledVoxel> fly(bool along_ray, int steps) const {
    MapConfig config;
    config.carve_no_return = true;
    config.frontier_projection_along_ray = along_ray;
    SemanticMap map(config);
    const PinholeCamera cam = paperCamera();
    const Transformation T0 = lookAt(start, target);
    map.integrate(render(scene, cam, T0));
    EXPECT_EQ(map.label({bboxOf(object, cam, T0, 0.0)}, cam, T0, start).detections_used, 1);
    const Eigen::Vector3d axis = (target - start).normalized();
    for (int i = 1; i <= steps; ++i)
      map.integrate(render(scene, cam, lookAt(start + 0.1 * i * axis, target)));
    return map.labelledVoxels();
  }
};

TEST(Wavefront, FrontierLabelsMoveAlongTheirDetectionRay) {
  const ObliqueApproach a;
  const std::vector<LabelledVoxel> before = a.fly(true, 0);
  ASSERT_GE(before.size(), 5u);
  for (const LabelledVoxel& lv : before) {
    ASSERT_TRUE(lv.origin_W.has_value());
    EXPECT_LT((*lv.origin_W - a.start).norm(), 1e-5);  // x(t_det) is stored as it was.
  }
  // 30 steps of 0.1 m: the frontier labels are moved many times, voxel by voxel.
  for (bool along_ray : {true, false}) {
    const std::vector<LabelledVoxel> after = a.fly(along_ray, 30);
    ASSERT_GE(after.size(), 5u);
    double worst = 0;
    int on_object = 0;
    for (const LabelledVoxel& lv : after) {
      ASSERT_TRUE(lv.origin_W.has_value());
      EXPECT_LT((*lv.origin_W - a.start).norm(), 1e-5) << "the ray's start goes with the label";
      worst = std::max(worst, distanceFromRay(lv.center_W, *lv.origin_W, lv.direction_W));
      if (grown(a.object, 0.2).contains(lv.center_W)) ++on_object;
    }
    if (along_ray) {
      // Every label is where its ray passes (within half a voxel's diagonal, 0.17 m), and the
      // rays all end on the object.
      EXPECT_LT(worst, 0.18);
      EXPECT_EQ(on_object, static_cast<int>(after.size()));
    } else {
      // Moved from voxel centres, labels walk along the direction's largest axis (x), off the
      // ray and past the object (measured: 1.98 m off, none of 12 on it).
      EXPECT_GT(worst, 0.5);
      EXPECT_LT(on_object, static_cast<int>(after.size()) / 2);
    }
  }
}

TEST(Wavefront, LabelledSurfaceVoxelThatBecomesFreeIsReset) {
  BoxOnFloor s;
  MapConfig config;
  config.carve_no_return = true;  // Once the box is gone, the rays through it return nothing.
  SemanticMap map(config);
  s.build(&map);
  const PinholeCamera cam = paperCamera();
  map.label({bboxOf(s.box, cam, s.pose(), 0.0)}, cam, s.pose(), s.cam);
  const size_t labelled = map.labelledVoxels().size();
  ASSERT_GT(labelled, 10u);
  Scene floor_only;
  floor_only.planes = s.scene.planes;
  for (int i = 0; i < 20; ++i) map.integrate(render(floor_only, cam, s.pose()));
  // What stays labelled is the floor's own voxel row under the box (its centres 0.07 m above the
  // floor: occupied, truly), not the box's free space.
  for (const LabelledVoxel& lv : map.labelledVoxels()) {
    EXPECT_NE(map.voxelClass(lv.index), VoxelClass::kFree);
    EXPECT_LT(lv.center_W.z(), 0.2) << lv.center_W.transpose();
  }
  EXPECT_LE(map.labelledVoxels().size(), labelled / 2);
}

TEST(Wavefront, NothingToHitDropsTheDetection) {
  SemanticMap map(MapConfig{});  // Empty map: no free voxel anywhere, so no frontier either.
  Detection d;
  d.x = 100, d.y = 50, d.w = 40, d.h = 40;
  const LabelStats st =
      map.label({d}, paperCamera(), Transformation::Identity(), Eigen::Vector3d::Zero());
  EXPECT_EQ(st.detections_dropped, 1);
  EXPECT_TRUE(map.labelledVoxels().empty());
}

// A person beyond the depth range, seen past a post: the centre ray passes 6 cm from the post's
// face, whose voxel (0.2 m) the ray crosses. Mapped from the side, that voxel is occupied; the
// paper's ray labels it, the depth-gated ray skips it (its pixel had no return: it saw past) and
// labels the frontier toward the person.
struct PersonPastAPost {
  Scene scene;
  AlignedBox person{Eigen::Vector3d(7.0, -0.2, 0.0), Eigen::Vector3d(7.6, 0.4, 1.8)};
  AlignedBox post{Eigen::Vector3d(2.0, 0.16, 0.0), Eigen::Vector3d(2.3, 0.5, 2.0)};
  Eigen::Vector3d cam{0.0, 0.1, 0.9};
  PersonPastAPost() {
    scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0});
    scene.boxes = {person, post};
  }
  Transformation pose() const { return lookAt(cam, Eigen::Vector3d(7.3, 0.1, 0.9)); }
  // Side views of the post's face, then the frame the detection comes from (integrated first,
  // as the runner does). Returns that frame.
  Frame build(SemanticMap* map) const {
    for (int k = -2; k <= 2; ++k)
      map->integrate(render(
          scene, paperCamera(),
          lookAt(Eigen::Vector3d(2.15 + 0.1 * k, -1.5, 0.9), Eigen::Vector3d(2.15, 0.3, 0.9))));
    const Frame f = render(scene, paperCamera(), pose());
    map->integrate(f);
    return f;
  }
};

TEST(Wavefront, DepthGateSkipsAVoxelItsPixelSawPast) {
  const PersonPastAPost s;
  const PinholeCamera cam = paperCamera();
  const Detection det = bboxOf(s.person, cam, s.pose(), 0.0);
  const Eigen::Vector2d centre(det.x + 0.5 * det.w, det.y + 0.5 * det.h);
  for (const bool gate : {false, true}) {
    SCOPED_TRACE(gate ? "gated" : "paper");
    MapConfig config;
    config.wavefront_depth_gate = gate;
    SemanticMap map(config);
    const Frame f = s.build(&map);
    // Preconditions: the centre pixel saw past the post (no return), and the ray crosses an
    // occupied voxel at the post.
    ASSERT_EQ(f.depth_m.at(static_cast<int>(centre.x()), static_cast<int>(centre.y())), 0.f);
    const Eigen::Vector3d d_W = s.pose().linear() * cam.rayDirection(centre);
    bool crosses_post = false;
    for (double t = 1.8; t < 2.6; t += 0.02) {
      const VoxelIndex v = map.indexOf(Eigen::Vector3d(s.cam + t * d_W));
      crosses_post |= map.voxelClass(v) == VoxelClass::kOccupied &&
                      grown(s.post, 0.1).contains(map.centerOf(v));
    }
    ASSERT_TRUE(crosses_post);
    map.label({det}, cam, s.pose(), s.cam, 1.0, &f.depth_m);
    const auto labelled = map.labelledVoxels();
    ASSERT_FALSE(labelled.empty());
    int on_post = 0, toward_person = 0;
    for (const LabelledVoxel& lv : labelled) {
      on_post += grown(s.post, 0.2).contains(lv.center_W);
      const Eigen::Vector3d to_person = s.person.center() - s.cam;
      const double cos_angle = lv.direction_W.normalized().dot(to_person.normalized());
      toward_person += lv.frontier && cos_angle > std::cos(10.0 * M_PI / 180) &&
                       (lv.center_W - s.cam).norm() > 3.5;
    }
    if (gate) {
      EXPECT_EQ(on_post, 0);
      EXPECT_EQ(toward_person, static_cast<int>(labelled.size()))
          << "frontier labels at the range, pointing at the person";
    } else {
      EXPECT_EQ(on_post, static_cast<int>(labelled.size())) << "the paper labels the post";
      EXPECT_EQ(toward_person, 0);
    }
  }
  // A NaN at the centre pixel (a broken depth reading) leaves that ray ungated: the paper's label.
  MapConfig config;
  config.wavefront_depth_gate = true;
  SemanticMap map(config);
  Frame f = s.build(&map);
  f.depth_m.at(static_cast<int>(centre.x()), static_cast<int>(centre.y())) = std::nanf("");
  map.label({det}, cam, s.pose(), s.cam, 1.0, &f.depth_m);
  ASSERT_FALSE(map.labelledVoxels().empty());
  for (const LabelledVoxel& lv : map.labelledVoxels())
    EXPECT_TRUE(grown(s.post, 0.2).contains(lv.center_W)) << lv.center_W.transpose();
}

}  // namespace
}  // namespace ooe::mapping
