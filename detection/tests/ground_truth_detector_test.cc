#include "ooe/detection/ground_truth_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ooe/common/status.h"
#include "ooe/detection/tests/test_frames.h"

namespace ooe::detection {
namespace {

using testing::blankFrame;
using testing::fillRect;
using testing::fillWorld;

DetectorContext twoClassContext(uint64_t seed = 7) {
  DetectorContext ctx;
  ctx.classes = {"person", "dog"};
  ctx.object_class_ids = {0, 1, 0};
  ctx.seed = seed;
  return ctx;
}

GroundTruthConfig noiseOff() {
  GroundTruthConfig c;
  c.noise = false;
  return c;
}

// An L-shaped object 0 and a rectangle object 1: boxes are known analytically.
Frame twoObjectFrame() {
  Frame f = blankFrame();
  fillRect(&f, 0, 40, 30, 10, 60, 2.0f);    // Vertical bar: cols 40-49, rows 30-89.
  fillRect(&f, 0, 50, 80, 25, 10, 2.2f);    // Foot: cols 50-74, rows 80-89.
  fillRect(&f, 1, 200, 100, 30, 20, 3.0f);  // cols 200-229, rows 100-119.
  return f;
}

TEST(GroundTruth, NoiseOffBoxesEqualIdImageBoxes) {
  GroundTruthDetector det(noiseOff(), twoClassContext());
  const Detections d = det.detect(twoObjectFrame());
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].object_index, 0);
  EXPECT_EQ(d[0].x, 40);
  EXPECT_EQ(d[0].y, 30);
  EXPECT_EQ(d[0].w, 35);
  EXPECT_EQ(d[0].h, 60);
  EXPECT_EQ(d[0].class_name, "person");
  EXPECT_EQ(d[1].object_index, 1);
  EXPECT_EQ(d[1].x, 200);
  EXPECT_EQ(d[1].y, 100);
  EXPECT_EQ(d[1].w, 30);
  EXPECT_EQ(d[1].h, 20);
  EXPECT_EQ(d[1].class_id, 1);
  EXPECT_EQ(d[1].class_name, "dog");
  for (const auto& x : d) {
    EXPECT_GT(x.confidence, 0.0);
    EXPECT_LE(x.confidence, 1.0);
  }
}

TEST(GroundTruth, ObservationMeasuresPixelsAndDistance) {
  const auto obs = observeObjects(twoObjectFrame());
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_EQ(obs[0].pixels, 600 + 250);
  EXPECT_NEAR(obs[0].distance_m, (600 * 2.0 + 250 * 2.2) / 850, 1e-5);
  EXPECT_NEAR(obs[0].min_depth_m, 2.0, 1e-6);
  EXPECT_EQ(obs[0].occluder_pixels, 0);
  EXPECT_DOUBLE_EQ(obs[0].visible_fraction, 1.0);
  EXPECT_EQ(obs[1].pixels, 600);
}

TEST(GroundTruth, ObjectsBelowPixelMinimumAreNotReported) {
  GroundTruthConfig c = noiseOff();
  c.min_visible_px = 40;
  Frame f = blankFrame();
  fillRect(&f, 0, 10, 10, 13, 3, 2.0f);  // 39 px: below.
  fillRect(&f, 1, 100, 10, 8, 5, 2.0f);  // 40 px: exactly the minimum.
  GroundTruthDetector det(c, twoClassContext());
  const Detections d = det.detect(f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].object_index, 1);
}

TEST(GroundTruth, ObjectsBeyondMaxDistanceAreNotReported) {
  GroundTruthConfig c = noiseOff();
  c.max_distance_m = 4.0;
  Frame f = blankFrame();
  fillRect(&f, 0, 10, 10, 20, 20, 3.9f);
  fillRect(&f, 1, 100, 10, 20, 20, 4.1f);
  GroundTruthDetector det(c, twoClassContext());
  const Detections d = det.detect(f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].object_index, 0);
}

// Colour and ids see past the depth range (common/camera.h): an object whose pixels have no depth
// return is measured by its world box (optical frame = world here, box centre at z = 7 m), and
// max_distance_m alone decides whether it is reported. Without its box, it is at least the range.
TEST(GroundTruth, ObjectsBeyondTheDepthRangeAreMeasuredByTheirBox) {
  Frame f = blankFrame(320, 200, 0.0f);  // The world too lies beyond the depth range.
  fillRect(&f, 0, 150, 60, 10, 40, 0.0f);
  const AlignedBox box{{-0.25, -0.9, 6.75}, {0.25, 0.9, 7.25}};
  const auto obs = observeObjects(f, {box});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_NEAR(obs[0].distance_m, 7.0, 1e-9);
  EXPECT_NEAR(observeObjects(f)[0].distance_m, f.camera.rangeM(), 1e-9);
  DetectorContext ctx = twoClassContext();
  ctx.object_bounds_W = {box};
  GroundTruthConfig c = noiseOff();
  c.max_distance_m = 10.0;
  EXPECT_EQ(GroundTruthDetector(c, ctx).detect(f).size(), 1u);
  c.max_distance_m = 6.0;
  EXPECT_TRUE(GroundTruthDetector(c, ctx).detect(f).empty());
  // A nearer wall pixel inside its box counts as an occluder: every return is nearer.
  fillWorld(&f, 150, 80, 10, 5, 3.0f);
  EXPECT_EQ(observeObjects(f, {box})[0].occluder_pixels, 50);
}

TEST(GroundTruth, OccludersInsideTheBoxLowerTheVisibleFraction) {
  Frame f = blankFrame();
  fillRect(&f, 0, 100, 50, 20, 80, 3.0f);  // 1600 px.
  fillWorld(&f, 100, 90, 20, 10, 1.5f);    // A nearer bar across it: 200 px hidden.
  fillWorld(&f, 0, 0, 5, 5, 1.0f);         // Nearer, but outside the box: irrelevant.
  const auto obs = observeObjects(f);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].pixels, 1400);
  EXPECT_EQ(obs[0].occluder_pixels, 200);
  EXPECT_DOUBLE_EQ(obs[0].visible_fraction, 1400.0 / 1600.0);
  // The same bar behind the object does not occlude it (its pixels become the object's).
}

TEST(GroundTruth, ExpectedExtentFromWorldBoundsCatchesAHiddenLowerBody) {
  // Camera at the world origin looking along world z (T_W_C = identity); a 0.5 x 1.8 m object 3 m
  // away, centred on the optical axis. Only its upper half is drawn in the id image.
  Frame f = blankFrame();
  const PinholeCamera& cam = f.camera;
  AlignedBox box;
  box.min = Eigen::Vector3d(-0.25, -0.9, 2.9);
  box.max = Eigen::Vector3d(0.25, 0.9, 3.1);
  // Rows spanned by the front face at z = 2.9 (the nearer face projects larger: the expected box).
  const double v_top = cam.fy() * -0.9 / 2.9 + cam.cy();
  const double v_bottom = cam.fy() * 0.9 / 2.9 + cam.cy();
  const double h_expected = v_bottom - v_top;
  const int row0 = static_cast<int>(std::ceil(v_top));
  const int rows = static_cast<int>(std::floor(cam.cy())) - row0;  // Down to the image centre.
  fillRect(&f, 0, 150, row0, 20, rows, 3.0f);
  const auto with = observeObjects(f, {box});
  const auto without = observeObjects(f);
  ASSERT_EQ(with.size(), 1u);
  EXPECT_DOUBLE_EQ(without[0].visible_fraction, 1.0);
  EXPECT_NEAR(with[0].visible_fraction, rows / h_expected, 1e-9);
  EXPECT_NEAR(with[0].visible_fraction, 0.5, 0.02);
}

TEST(GroundTruth, MissProbabilityFollowsDistanceAndOcclusion) {
  GroundTruthConfig c;
  c.near_distance_m = 1.0;
  c.far_distance_m = 6.0;
  c.miss_probability_near = 0.1;
  c.miss_probability_far = 0.6;
  c.occlusion_miss_gain = 0.5;
  GroundTruthDetector det(c, twoClassContext());
  EXPECT_NEAR(det.missProbability(0.5, 1.0), 0.1, 1e-12);
  EXPECT_NEAR(det.missProbability(1.0, 1.0), 0.1, 1e-12);
  EXPECT_NEAR(det.missProbability(3.5, 1.0), 0.35, 1e-12);
  EXPECT_NEAR(det.missProbability(6.0, 1.0), 0.6, 1e-12);
  // Half hidden: 1 - 0.9 * (1 - 0.25).
  EXPECT_NEAR(det.missProbability(1.0, 0.5), 1 - 0.9 * 0.75, 1e-12);
  // Confidence falls with distance and hidden fraction.
  EXPECT_GT(det.confidence(1.0, 1.0), det.confidence(4.0, 1.0));
  EXPECT_GT(det.confidence(1.0, 1.0), det.confidence(1.0, 0.3));
  EXPECT_NEAR(det.confidence(1.0, 1.0), c.confidence_max, 1e-12);
}

// Seeded miss rate over N frames: within 3 sigma of the configured probability.
void expectMissRate(double p, double distance_m, GroundTruthConfig c) {
  c.jitter_center_px = 0;
  c.jitter_size_frac = 0;
  c.false_positives_per_frame = 0;
  Frame f = blankFrame();
  fillRect(&f, 0, 100, 50, 20, 60, static_cast<float>(distance_m));
  GroundTruthDetector det(c, twoClassContext(1234));
  const int n = 4000;
  int misses = 0;
  for (int i = 0; i < n; ++i) {
    const Detections d = det.detect(f);
    ASSERT_LE(d.size(), 1u);
    if (d.empty())
      ++misses;
    else
      EXPECT_EQ(d[0].x, 100);  // Jitter off: the exact box.
  }
  const double sigma = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(misses, n * p, 3 * sigma) << "p = " << p;
}

TEST(GroundTruth, SeededMissRateMatchesConstantProbability) {
  GroundTruthConfig c;
  c.miss_probability_near = c.miss_probability_far = 0.2;
  c.occlusion_miss_gain = 0;
  expectMissRate(0.2, 2.0, c);
}

TEST(GroundTruth, SeededMissRateMatchesDistanceModel) {
  GroundTruthConfig c;
  c.near_distance_m = 1.0;
  c.far_distance_m = 5.0;
  c.miss_probability_near = 0.05;
  c.miss_probability_far = 0.45;
  expectMissRate(0.25, 3.0, c);  // Half way: 0.05 + 0.5 * 0.4.
}

TEST(GroundTruth, SameSeedSameBoxesOtherSeedOtherBoxes) {
  GroundTruthConfig c;
  c.false_positives_per_frame = 0.3;
  auto run = [&](uint64_t seed) {
    GroundTruthDetector det(c, twoClassContext(seed));
    std::vector<Detections> all;
    const Frame f = twoObjectFrame();
    for (int i = 0; i < 50; ++i) all.push_back(det.detect(f));
    return all;
  };
  auto same = [](const std::vector<Detections>& a, const std::vector<Detections>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].size() != b[i].size()) return false;
      for (size_t j = 0; j < a[i].size(); ++j) {
        const Detection &p = a[i][j], &q = b[i][j];
        if (p.x != q.x || p.y != q.y || p.w != q.w || p.h != q.h || p.class_id != q.class_id ||
            p.confidence != q.confidence || p.object_index != q.object_index)
          return false;
      }
    }
    return true;
  };
  EXPECT_TRUE(same(run(5), run(5)));
  EXPECT_FALSE(same(run(5), run(6)));
}

TEST(GroundTruth, JitterHasTheConfiguredSigma) {
  GroundTruthConfig c;
  c.miss_probability_near = c.miss_probability_far = 0;
  c.occlusion_miss_gain = 0;
  c.false_positives_per_frame = 0;
  c.jitter_center_px = 3.0;
  c.jitter_size_frac = 0.1;
  Frame f = blankFrame();
  fillRect(&f, 0, 100, 50, 40, 80, 2.0f);  // Centre (120, 90), far from the image border.
  GroundTruthDetector det(c, twoClassContext(99));
  const int n = 2000;
  double su = 0, suu = 0, sw = 0, sww = 0;
  for (int i = 0; i < n; ++i) {
    const Detections d = det.detect(f);
    ASSERT_EQ(d.size(), 1u);
    const double du = d[0].centerU() - 120.0, dw = d[0].w / 40.0 - 1.0;
    su += du;
    suu += du * du;
    sw += dw;
    sww += dw * dw;
  }
  EXPECT_NEAR(su / n, 0.0, 4 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(suu / n), 3.0, 0.3);
  EXPECT_NEAR(sw / n, 0.0, 4 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sww / n), 0.1, 0.01);
}

TEST(GroundTruth, FalsePositivesArriveAtTheConfiguredRateOnBackground) {
  GroundTruthConfig c;
  c.miss_probability_near = c.miss_probability_far = 0;
  c.false_positives_per_frame = 0.5;
  c.false_positive_class = "dog";
  const Frame f = twoObjectFrame();
  GroundTruthDetector det(c, twoClassContext(3));
  const int n = 4000;
  int fps = 0;
  for (int i = 0; i < n; ++i) {
    for (const Detection& d : det.detect(f)) {
      if (d.object_index >= 0) continue;
      ++fps;
      EXPECT_EQ(d.class_name, "dog");
      EXPECT_GE(d.w, c.false_positive_min_px);
      EXPECT_LE(d.w, c.false_positive_max_px);
      EXPECT_GE(d.x, 0);
      EXPECT_LE(d.x + d.w, 320);
      EXPECT_LE(d.y + d.h, 200);
      EXPECT_GE(d.confidence, c.false_positive_confidence_min);
      EXPECT_LE(d.confidence, c.false_positive_confidence_max);
      const uint16_t id =
          f.instance_ids.at(static_cast<int>(d.x + 0.5 * d.w), static_cast<int>(d.y + 0.5 * d.h));
      EXPECT_LT(id, instanceIdOfObject(0));
    }
  }
  // Object pixels cover 2.3 % of the image: rejections beyond 8 tries are negligible.
  EXPECT_NEAR(fps, 0.5 * n, 3 * std::sqrt(0.5 * n));
}

TEST(GroundTruth, FactoryRejectsBadConfigAndUnknownClasses) {
  DetectorConfig c;
  c.ground_truth.miss_probability_near = 1.5;
  EXPECT_THROW(makeDetector(c, twoClassContext()), InputError);
  c.ground_truth.miss_probability_near = 0.05;
  c.ground_truth.false_positive_class = "cat";
  try {
    makeDetector(c, twoClassContext());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.ground_truth.false_positive_class"),
              std::string::npos);
  }
  c.ground_truth.false_positive_class = "";
  const auto det = makeDetector(c, twoClassContext());
  EXPECT_EQ(det->name(), "ground_truth");
}

// The trial renders no colour for a detector that says it does not read it: the ground-truth
// detector gives the same boxes (noise included) for a frame without RGB; the colour detector
// reads it.
TEST(GroundTruth, DoesNotReadRgb) {
  DetectorConfig c;
  const auto with_rgb = makeDetector(c, twoClassContext(11));
  const auto without_rgb = makeDetector(c, twoClassContext(11));
  EXPECT_FALSE(with_rgb->usesRgb());
  Frame f = twoObjectFrame();
  Frame no_rgb = f;
  no_rgb.rgb = RgbImage();
  for (int i = 0; i < 20; ++i) {
    const Detections a = with_rgb->detect(f), b = without_rgb->detect(no_rgb);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].x, b[k].x);
      EXPECT_EQ(a[k].w, b[k].w);
      EXPECT_EQ(a[k].confidence, b[k].confidence);
    }
  }
  c.type = "color";
  EXPECT_TRUE(makeDetector(c, twoClassContext())->usesRgb());
}

}  // namespace
}  // namespace ooe::detection
