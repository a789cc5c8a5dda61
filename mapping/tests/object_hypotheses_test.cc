// Object hypotheses (object_hypotheses.h) and the label hygiene rules (MapConfig::label_in_region,
// wavefront_seed_pixels), on hand-made voxel sets and on analytic renders.

#include "ooe/mapping/object_hypotheses.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "ooe/mapping/semantic_map.h"
#include "ooe/mapping/tests/test_scenes.h"

namespace ooe::mapping {
namespace object_hypotheses_test {

using test::lookAt;
using test::paperCamera;
using test::render;
using test::Scene;

constexpr double kR = 0.2;

LabelledVoxel voxel(int x, int y, int z, bool frontier = false, int class_id = 0) {
  LabelledVoxel v;
  v.index = Eigen::Vector3i(x, y, z);
  v.center_W = (v.index.cast<double>().array() + 0.5).matrix() * kR;
  v.class_id = class_id;
  v.confidence = 0.8f;
  v.frontier = frontier;
  v.detections = 1;
  return v;
}

// A solid nx x ny x nz brick of surface voxels from (x, y, z).
void brick(std::vector<LabelledVoxel>* out, int x, int y, int z, int nx, int ny, int nz,
           int class_id = 0) {
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) out->push_back(voxel(x + i, y + j, z + k, false, class_id));
}

TEST(ObjectHypotheses, SurfaceClustersSplitByDistanceAndLocalizeAtNVox) {
  std::vector<LabelledVoxel> v;
  brick(&v, 0, 0, 0, 2, 2, 6);   // 24 voxels, centred at (0.2, 0.2, 0.6).
  brick(&v, 30, 0, 0, 2, 2, 2);  // 8 voxels, 5.6 m away.
  const ObjectHypotheses h = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 2u);
  EXPECT_EQ(h.hypotheses[0].surface_voxels, 24);
  EXPECT_EQ(h.hypotheses[0].box_voxels, 24);  // All in one person-sized box.
  EXPECT_TRUE(h.hypotheses[0].localized);
  EXPECT_TRUE((h.hypotheses[0].centroid_W - Eigen::Vector3d(0.2, 0.2, 0.6)).norm() < 1e-9);
  EXPECT_DOUBLE_EQ(h.hypotheses[0].extent_W.min.z(), 0.1);
  EXPECT_DOUBLE_EQ(h.hypotheses[0].extent_W.max.z(), 1.1);
  EXPECT_EQ(h.hypotheses[1].surface_voxels, 8);
  EXPECT_EQ(h.hypotheses[1].box_voxels, 8);
  EXPECT_FALSE(h.hypotheses[1].localized);
  EXPECT_TRUE(h.hypotheses[1].open());
  for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(h.of_voxel[i], i < 24 ? 0 : 1);
  // A gap of 1.0 m (centre to centre) still links; 1.2 m does not.
  std::vector<LabelledVoxel> pair{voxel(0, 0, 0), voxel(5, 0, 0), voxel(11, 0, 0)};
  const ObjectHypotheses p = buildHypotheses(pair, HypothesisConfig{});
  ASSERT_EQ(p.hypotheses.size(), 2u);
  EXPECT_EQ(p.hypotheses[0].surface_voxels, 2);
  EXPECT_EQ(p.hypotheses[1].surface_voxels, 1);
}

// 30 labels spread over a 3 m patch of wall (false labels behind a person) are one hypothesis
// but no person-sized box holds n_vox of them.
TEST(ObjectHypotheses, LabelsSpreadOverAWallAreNotLocalized) {
  std::vector<LabelledVoxel> wall;
  brick(&wall, 0, 0, 4, 1, 15, 2);
  const ObjectHypotheses h = buildHypotheses(wall, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 1u);
  EXPECT_EQ(h.hypotheses[0].surface_voxels, 30);
  EXPECT_GT(h.hypotheses[0].box_voxels, 0);
  EXPECT_LT(h.hypotheses[0].box_voxels, 20);
  EXPECT_FALSE(h.hypotheses[0].localized);
  // A person-sized column beside it: that part is enough.
  brick(&wall, 1, 0, 0, 2, 2, 5);
  const ObjectHypotheses p = buildHypotheses(wall, HypothesisConfig{});
  ASSERT_EQ(p.hypotheses.size(), 1u);
  EXPECT_TRUE(p.hypotheses[0].localized);
  HypothesisConfig wide;
  wide.localized_box_xy_m = 3.2;
  EXPECT_TRUE(buildHypotheses(wall, wide).hypotheses[0].localized);
}

// A person in a room seen through its door: 3 surface labels on the jamb and 30 frontier labels
// at the unknown room's edge, in one person-sized box. The found test's count localizes it; with
// localized_min_surface_voxels it stays open, and the frontier labels stay its own.
TEST(ObjectHypotheses, FrontierLabelsAloneLocalizeOnlyWithoutASurfaceMinimum) {
  std::vector<LabelledVoxel> v;
  brick(&v, 0, 0, 4, 1, 1, 3);  // 3 surface voxels at x = 0.1, z 0.9 - 1.3.
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 5; ++j) {
      LabelledVoxel f = voxel(1, j - 2, 3 + k, true);  // x = 0.3, beside them.
      f.direction_W = Eigen::Vector3d(1, 0, 0);        // Seen along +x: toward the room.
      v.push_back(f);
    }
  const ObjectHypotheses paper = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(paper.hypotheses.size(), 1u);
  EXPECT_EQ(paper.hypotheses[0].surface_voxels, 3);
  EXPECT_EQ(paper.hypotheses[0].box_voxels, 33);
  EXPECT_TRUE(paper.hypotheses[0].localized);

  HypothesisConfig own;
  own.localized_min_surface_voxels = 10;
  const ObjectHypotheses open = buildHypotheses(v, own);
  ASSERT_EQ(open.hypotheses.size(), 1u);
  EXPECT_FALSE(open.hypotheses[0].localized);
  EXPECT_TRUE(open.hypotheses[0].open());
  EXPECT_EQ(open.hypotheses[0].surface_voxels, 3);
  EXPECT_EQ(open.hypotheses[0].frontier_voxels, 30);  // Ahead along their rays: its own.
  // Seven more surface labels of the body: localized again.
  brick(&v, 0, 1, 2, 1, 1, 7);
  EXPECT_TRUE(buildHypotheses(v, own).hypotheses[0].localized);
  std::string why;
  own.localized_min_surface_voxels = -1;
  EXPECT_FALSE(own.isValid(&why));
  EXPECT_NE(why.find("localized_min_surface_voxels"), std::string::npos);
}

TEST(ObjectHypotheses, ClassesNeverMerge) {
  std::vector<LabelledVoxel> v;
  brick(&v, 0, 0, 0, 1, 1, 3, 0);
  brick(&v, 1, 0, 0, 1, 1, 3, 1);  // Touching, another class.
  const ObjectHypotheses h = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 2u);
  EXPECT_EQ(h.hypotheses[0].class_id, 0);
  EXPECT_EQ(h.hypotheses[1].class_id, 1);
}

TEST(ObjectHypotheses, FrontierLabelsGoToTheObjectTheirRayPointsAt) {
  std::vector<LabelledVoxel> v;
  brick(&v, 20, 0, 0, 2, 2, 6);  // Object A around (4.2, 0.2, 0.6): localized.
  // Frontier labels at x = 1.1 seen from (-1, 0.2, 0.6): their rays run along +x through A.
  for (int j = -1; j <= 1; ++j) {
    LabelledVoxel f = voxel(5, j, 3, true);
    f.direction_W = f.center_W - Eigen::Vector3d(-1, 0.2, 0.6);
    v.push_back(f);
  }
  // Two frontier labels pointing along +y, away from A: an object not yet mapped.
  for (int i = 0; i < 2; ++i) {
    LabelledVoxel f = voxel(5 + i, 10, 3, true);
    f.direction_W = Eigen::Vector3d(0, 1, 0);
    v.push_back(f);
  }
  // A frontier label pointing at A from behind it (A lies 3 m behind the voxel): not attributed.
  LabelledVoxel behind = voxel(35, 1, 3, true);
  behind.direction_W = Eigen::Vector3d(1, 0, 0);
  v.push_back(behind);
  const ObjectHypotheses h = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 3u);
  EXPECT_EQ(h.hypotheses[0].surface_voxels, 24);
  EXPECT_EQ(h.hypotheses[0].frontier_voxels, 3);
  EXPECT_TRUE(h.hypotheses[0].localized);
  // The frontier-only hypotheses, by smallest index (z, then y, then x): the one behind A (y = 1),
  // then the pair (y = 10, linked).
  EXPECT_EQ(h.hypotheses[1].frontier_voxels, 1);
  EXPECT_EQ(h.hypotheses[2].surface_voxels, 0);
  EXPECT_EQ(h.hypotheses[2].frontier_voxels, 2);
  EXPECT_TRUE(h.hypotheses[2].open());
  EXPECT_EQ(h.of_voxel[24], 0);
  EXPECT_EQ(h.of_voxel[27], 2);
  EXPECT_EQ(h.of_voxel[29], 1);
  // Without a direction (a voxel of an old map) a frontier label points nowhere.
  v[24].direction_W.setZero();
  EXPECT_EQ(buildHypotheses(v, HypothesisConfig{}).hypotheses[0].frontier_voxels, 2);
}

// A person localized at x = 4.2 seen from x = 0: the labels its detections left on the wall behind
// it (x = 6) lie 1.8 m away, a cluster of their own, but their rays pass through the person.
TEST(ObjectHypotheses, LabelsBehindALocalizedObjectAreItsShadow) {
  std::vector<LabelledVoxel> v;
  brick(&v, 20, 0, 0, 2, 2, 6);  // The person, centroid (4.2, 0.2, 0.6).
  const Eigen::Vector3d camera(0.0, 0.2, 0.6);
  for (int j = -1; j <= 2; ++j) {
    LabelledVoxel w = voxel(30, j, 3);
    w.direction_W = w.center_W - camera;
    v.push_back(w);
  }
  // A patch beside, seen from elsewhere: its own hypothesis.
  for (int j = 8; j <= 9; ++j) {
    LabelledVoxel w = voxel(30, j, 3);
    w.direction_W = Eigen::Vector3d(1, 0, 0);
    v.push_back(w);
  }
  const ObjectHypotheses h = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 2u);
  EXPECT_TRUE(h.hypotheses[0].localized);
  EXPECT_EQ(h.hypotheses[0].surface_voxels, 24);
  EXPECT_EQ(h.hypotheses[0].shadow_voxels, 4);
  EXPECT_EQ(h.hypotheses[1].surface_voxels, 2);
  EXPECT_FALSE(h.hypotheses[1].localized);
  for (int i = 24; i < 28; ++i) EXPECT_EQ(h.of_voxel[i], 0);
  // Without the person the wall labels are one hypothesis with the patch beside (1.2 m apart:
  // two).
  std::vector<LabelledVoxel> wall(v.begin() + 24, v.end());
  EXPECT_EQ(buildHypotheses(wall, HypothesisConfig{}).hypotheses.size(), 2u);
}

// Labels moved along their ray (Fig. 2) from the frontier at 4 m to a wall 10 m away, past the
// person: each keeps the direction it was given at 4 m, so center - direction lies 6 m along the
// ray, beyond the person; the stored ray start x(t_det) still puts the person on the ray.
TEST(ObjectHypotheses, MovedLabelsBehindALocalizedObjectAreItsShadowByTheirStoredRayStart) {
  std::vector<LabelledVoxel> v;
  brick(&v, 20, 0, 0, 2, 2, 6);  // The person, centroid (4.2, 0.2, 0.6).
  const Eigen::Vector3d camera(0.0, 0.2, 0.6);
  for (int j = -1; j <= 2; ++j) {
    LabelledVoxel w = voxel(50, j, 3);  // On the wall at x = 10.1.
    w.direction_W = 4.0 * (w.center_W - camera).normalized();
    w.origin_W = camera;
    v.push_back(w);
  }
  const ObjectHypotheses h = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 1u);
  EXPECT_EQ(h.hypotheses[0].shadow_voxels, 4);
  // Read from center - direction (x = 6.1, past the person) the rays miss it: a hypothesis.
  for (size_t i = 24; i < v.size(); ++i) v[i].origin_W.reset();
  const ObjectHypotheses unknown_start = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(unknown_start.hypotheses.size(), 2u);
  EXPECT_EQ(unknown_start.hypotheses[0].shadow_voxels, 0);
}

// Frontier labels just beside a localized person (surface labels that close would be in its
// cluster already), their rays passing beside its centroid: its own by proximity
// (proximity_radius_m), a frontier-only hypothesis without it.
TEST(ObjectHypotheses, LabelsBesideALocalizedObjectAreItsOwn) {
  std::vector<LabelledVoxel> v;
  brick(&v, 20, 0, 1, 2, 2, 6);  // The person, z from 0.2 m.
  for (int i = 23; i <= 25; ++i) {
    LabelledVoxel w = voxel(i, 3, 0, /*frontier=*/true);  // 0.6-1.0 m beside it.
    w.direction_W = Eigen::Vector3d(0, 0, -1);
    v.push_back(w);
  }
  HypothesisConfig config;
  config.attribution_radius_m = 0.3;  // Their rays pass 0.7-1 m from its centroid: not by ray.
  const ObjectHypotheses h = buildHypotheses(v, config);
  ASSERT_EQ(h.hypotheses.size(), 1u);
  EXPECT_EQ(h.hypotheses[0].frontier_voxels, 3);
  config.proximity_radius_m = 0;
  const ObjectHypotheses off = buildHypotheses(v, config);
  ASSERT_EQ(off.hypotheses.size(), 2u);
  EXPECT_EQ(off.hypotheses[1].frontier_voxels, 3);
  EXPECT_TRUE(off.hypotheses[1].open());
}

TEST(ObjectHypotheses, NearestObjectAlongTheRayWins) {
  std::vector<LabelledVoxel> v;
  brick(&v, 30, 0, 0, 1, 1, 3);  // Far, on the ray.
  brick(&v, 15, 0, 0, 1, 1, 3);  // Near, on the ray.
  LabelledVoxel f = voxel(5, 0, 1, true);
  f.direction_W = Eigen::Vector3d(1, 0, 0);
  v.push_back(f);
  const ObjectHypotheses h = buildHypotheses(v, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 2u);
  // Numbered by smallest voxel index: the near brick (x = 15) first.
  EXPECT_NEAR(h.hypotheses[0].centroid_W.x(), 3.1, 1e-9);
  EXPECT_EQ(h.hypotheses[0].frontier_voxels, 1);
  EXPECT_EQ(h.hypotheses[1].frontier_voxels, 0);
}

TEST(ObjectHypotheses, TimesDetectionsAndUnconfirmed) {
  std::vector<LabelledVoxel> v;
  brick(&v, 0, 0, 0, 1, 2, 2);
  v[0].first_s = 12.5;
  v[0].last_s = 30;
  v[1].first_s = 10;
  v[1].last_s = 14;
  v[2].detections = 7;
  HypothesisConfig config;
  ObjectHypotheses h = buildHypotheses(v, config);
  ASSERT_EQ(h.hypotheses.size(), 1u);
  EXPECT_EQ(h.hypotheses[0].detections, 7);
  EXPECT_DOUBLE_EQ(h.hypotheses[0].first_detection_s, 10);
  EXPECT_DOUBLE_EQ(h.hypotheses[0].last_detection_s, 30);
  EXPECT_FALSE(h.hypotheses[0].unconfirmed);  // 0: never.
  config.unconfirmed_after_detections = 8;
  EXPECT_FALSE(buildHypotheses(v, config).hypotheses[0].unconfirmed);
  config.unconfirmed_after_detections = 7;
  EXPECT_TRUE(buildHypotheses(v, config).hypotheses[0].unconfirmed);
  EXPECT_FALSE(buildHypotheses(v, config).hypotheses[0].open());
  // Tentative below confirmed_min_detections.
  HypothesisConfig confirm;
  confirm.confirmed_min_detections = 8;
  EXPECT_TRUE(buildHypotheses(v, confirm).hypotheses[0].tentative);
  EXPECT_FALSE(buildHypotheses(v, confirm).hypotheses[0].open());
  confirm.confirmed_min_detections = 7;
  EXPECT_TRUE(buildHypotheses(v, confirm).hypotheses[0].open());
  // A localized hypothesis is never unconfirmed.
  config.localized_min_voxels = 4;
  EXPECT_FALSE(buildHypotheses(v, config).hypotheses[0].unconfirmed);
  // Times unknown (an old map): -1.
  for (auto& x : v) x.first_s = x.last_s = -1;
  EXPECT_EQ(buildHypotheses(v, HypothesisConfig{}).hypotheses[0].first_detection_s, -1);
}

TEST(ObjectHypotheses, IndependentOfTheOrderGiven) {
  std::vector<LabelledVoxel> v;
  brick(&v, 0, 0, 0, 2, 2, 5);
  brick(&v, 12, 3, 0, 1, 2, 4);
  for (int i = 0; i < 4; ++i) {
    LabelledVoxel f = voxel(40 + i, 0, 2, true);
    f.direction_W = Eigen::Vector3d(0, 0, 1);
    v.push_back(f);
  }
  const ObjectHypotheses a = buildHypotheses(v, HypothesisConfig{});
  std::vector<int> perm(v.size());
  for (size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int>(i);
  std::mt19937 gen(7);  // Shuffles the test input only.
  std::shuffle(perm.begin(), perm.end(), gen);
  std::vector<LabelledVoxel> shuffled;
  for (int i : perm) shuffled.push_back(v[i]);
  const ObjectHypotheses b = buildHypotheses(shuffled, HypothesisConfig{});
  ASSERT_EQ(a.hypotheses.size(), b.hypotheses.size());
  for (size_t k = 0; k < a.hypotheses.size(); ++k) {
    EXPECT_EQ(a.hypotheses[k].surface_voxels, b.hypotheses[k].surface_voxels);
    EXPECT_EQ(a.hypotheses[k].frontier_voxels, b.hypotheses[k].frontier_voxels);
    EXPECT_TRUE((a.hypotheses[k].centroid_W - b.hypotheses[k].centroid_W).norm() < 1e-9);
  }
  for (size_t i = 0; i < perm.size(); ++i) EXPECT_EQ(b.of_voxel[i], a.of_voxel[perm[i]]);
}

TEST(ObjectHypotheses, ConfigNamesTheBrokenField) {
  std::string why;
  HypothesisConfig c;
  EXPECT_TRUE(c.isValid(&why));
  c.cluster_distance_m = 0;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("cluster_distance_m"), std::string::npos);
  c = HypothesisConfig{};
  c.unconfirmed_after_detections = -1;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("unconfirmed_after_detections"), std::string::npos);
  MapConfig m;
  m.wavefront_seed_pixels = 0;
  EXPECT_FALSE(m.isValid(&why));
  EXPECT_NE(why.find("wavefront_seed_pixels"), std::string::npos);
}

// --- On analytic renders.

// Tight bbox of a box in the image.
Detection boxDetection(const AlignedBox& b, const PinholeCamera& cam, const Transformation& T_W_C) {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector2d uv;
    EXPECT_TRUE(cam.project(T_W_C.inverse() * b.corner(k), &uv));
    u0 = std::min(u0, uv.x()), v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x()), v1 = std::max(v1, uv.y());
  }
  Detection d;
  d.x = std::max(0.0, u0);
  d.y = std::max(0.0, v0);
  d.w = std::min<double>(cam.width(), u1) - d.x;
  d.h = std::min<double>(cam.height(), v1) - d.y;
  d.confidence = 0.9;
  return d;
}

// Two posts 1.0 m apart (a gap of 0.6 m between them) 2 m ahead, a wall 3.5 m ahead: the box of
// both posts has its centre on the wall.
struct Gate {
  Scene scene;
  AlignedBox left{Eigen::Vector3d(2.0, -0.5, 0.0), Eigen::Vector3d(2.2, -0.3, 1.8)};
  AlignedBox right{Eigen::Vector3d(2.0, 0.3, 0.0), Eigen::Vector3d(2.2, 0.5, 1.8)};
  Eigen::Vector3d cam{0.0, 0.0, 0.9};
  Gate() {
    scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0});
    scene.planes.push_back({-Eigen::Vector3d::UnitX(), -3.5});  // Wall x = 3.5.
    scene.boxes.push_back(left);
    scene.boxes.push_back(right);
  }
  Transformation pose() const { return lookAt(cam, Eigen::Vector3d(2.0, 0.0, 0.9)); }
  AlignedBox both() const { return {left.min, right.max}; }
};

// Labelled voxels of `map` whose centre has x in [x0, x1].
int labelledWithX(const SemanticMap& map, double x0, double x1) {
  int n = 0;
  for (const LabelledVoxel& lv : map.labelledVoxels())
    n += lv.center_W.x() >= x0 && lv.center_W.x() <= x1;
  return n;
}

TEST(LabelHygiene, SeedPixelsFindTheBodyBesideACentreThatHitsTheWall) {
  Gate g;
  const PinholeCamera cam = paperCamera();
  const Detection det = boxDetection(g.both(), cam, g.pose());
  for (int seeds : {1, 9}) {
    MapConfig config;
    config.wavefront_seed_pixels = seeds;
    SemanticMap map(config);
    for (int k = -1; k <= 1; ++k)
      map.integrate(
          render(g.scene, cam,
                 lookAt(g.cam + Eigen::Vector3d(0, 0.05 * k, 0), Eigen::Vector3d(2.0, 0.0, 0.9))));
    ASSERT_EQ(map.voxelClass(Eigen::Vector3d(2.1, 0.0, 0.9)), VoxelClass::kFree);  // The gap.
    const LabelStats st = map.label({det}, cam, g.pose(), g.cam);
    ASSERT_EQ(st.detections_used, 1);
    const int on_wall = labelledWithX(map, 3.2, 3.8);
    const int on_posts = labelledWithX(map, 1.8, 2.4);
    if (seeds == 1) {  // The paper: the centre ray labels the wall in the gap.
      EXPECT_GT(on_wall, 0);
      EXPECT_EQ(on_posts, 0);
    } else {
      EXPECT_EQ(on_wall, 0);
      EXPECT_GT(on_posts, 3);
    }
  }
}

TEST(LabelHygiene, LabelsStayInsideTheLabelRegion) {
  // A box 1.5 m ahead, 2 m tall, seen from z = 1.0 (its face from z = 0.3 to 1.7 in the image);
  // the region ends at z = 1.3.
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0});
  const AlignedBox box{Eigen::Vector3d(1.5, -0.4, 0.0), Eigen::Vector3d(2.1, 0.4, 2.0)};
  scene.boxes.push_back(box);
  const PinholeCamera cam = paperCamera();
  const Eigen::Vector3d c(0.0, 0.0, 1.0);
  const Transformation T = lookAt(c, Eigen::Vector3d(1.5, 0.0, 1.0));
  const Region region(AlignedBox{Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 1.3)});
  for (bool in_region : {false, true}) {
    MapConfig config;
    config.label_in_region = in_region;
    SemanticMap map(config);
    map.setLabelRegion(region);
    map.integrate(render(scene, cam, T));
    Detection det = boxDetection(AlignedBox{box.min, Eigen::Vector3d(1.5, 0.4, 1.7)}, cam, T);
    const LabelStats st = map.label({det}, cam, T, c, 3.0);
    EXPECT_EQ(st.detections_used, 1) << st.detections_dropped << " " << st.voxels_labelled;
    int above = 0, inside = 0;
    for (const LabelledVoxel& lv : map.labelledVoxels()) {
      (region.contains(lv.center_W) ? inside : above)++;
      EXPECT_DOUBLE_EQ(lv.first_s, 3.0);
      EXPECT_EQ(lv.detections, 1);
    }
    EXPECT_GT(inside, 3) << "label_in_region " << in_region << ", " << above << " outside";
    if (in_region) {
      EXPECT_EQ(above, 0);
    } else {
      EXPECT_GT(above, 0);  // The paper labels the whole face.
    }
  }
}

TEST(LabelHygiene, LabellingTimesAndDetectionsAreRecordedAndSaved) {
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0});
  const AlignedBox box{Eigen::Vector3d(1.5, -0.4, 0.0), Eigen::Vector3d(2.1, 0.4, 1.6)};
  scene.boxes.push_back(box);
  const PinholeCamera cam = paperCamera();
  const Eigen::Vector3d c(0.0, 0.0, 0.8);
  const Transformation T = lookAt(c, Eigen::Vector3d(1.5, 0.0, 0.8));
  SemanticMap map(MapConfig{});
  map.integrate(render(scene, cam, T));
  const Detection det = boxDetection(box, cam, T);
  map.label({det}, cam, T, c, 2.5);
  map.label({det}, cam, T, c, 4.0);
  const auto labels = map.labelledVoxels();
  ASSERT_GT(labels.size(), 5u);
  for (const LabelledVoxel& lv : labels) {
    EXPECT_EQ(lv.detections, 2);
    EXPECT_DOUBLE_EQ(lv.first_s, 2.5);
    EXPECT_DOUBLE_EQ(lv.last_s, 4.0);
  }
  const std::string path = ::testing::TempDir() + "/object_hypotheses_times.map";
  ASSERT_TRUE(map.save(path).ok());
  const auto loaded = SemanticMap::loadLabelledVoxels(path);
  ASSERT_EQ(loaded.size(), labels.size());
  for (size_t i = 0; i < loaded.size(); ++i) {
    EXPECT_EQ(loaded[i].detections, 2);
    EXPECT_DOUBLE_EQ(loaded[i].first_s, 2.5);
    EXPECT_DOUBLE_EQ(loaded[i].last_s, 4.0);
    EXPECT_TRUE((loaded[i].direction_W - labels[i].direction_W).norm() < 1e-6);
  }
  // The face is one hypothesis, localized from the map alone once it holds n_vox voxels.
  const ObjectHypotheses h = buildHypotheses(loaded, HypothesisConfig{});
  ASSERT_EQ(h.hypotheses.size(), 1u);
  EXPECT_EQ(h.hypotheses[0].surface_voxels, static_cast<int>(loaded.size()));
  EXPECT_EQ(h.hypotheses[0].localized, loaded.size() >= 20u);
  EXPECT_DOUBLE_EQ(h.hypotheses[0].first_detection_s, 2.5);
  std::remove(path.c_str());
}

// A version 1 checkpoint (before times and counts were stored) loads with none.
TEST(LabelHygiene, OldCheckpointsLoadWithoutTimes) {
  const std::string v1 = std::string(OOE_SOURCE_DIR) + "/mapping/tests/data/checkpoint_v1.map";
  const auto labels = SemanticMap::loadLabelledVoxels(v1);
  ASSERT_FALSE(labels.empty());
  for (const LabelledVoxel& lv : labels) {
    EXPECT_EQ(lv.detections, 0);
    EXPECT_EQ(lv.first_s, -1);
    EXPECT_EQ(lv.last_s, -1);
  }
  const ObjectHypotheses h = buildHypotheses(labels, HypothesisConfig{});
  EXPECT_FALSE(h.hypotheses.empty());
  for (const ObjectHypothesis& x : h.hypotheses) EXPECT_EQ(x.first_detection_s, -1);
}

}  // namespace object_hypotheses_test
}  // namespace ooe::mapping
