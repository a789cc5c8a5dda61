#include "ooe/detection/color_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/detection/ground_truth_detector.h"
#include "ooe/detection/tests/test_frames.h"

#ifdef OOE_DETECTION_TEST_SIM
#include "ooe/detection/tests/rendered_frames.h"
#endif

namespace ooe::detection {
namespace {

using testing::backgroundFrame;
using testing::blankFrame;
using testing::drawHumanoid;
using testing::shade;
using testing::truthBox;

TEST(Color, FindsAnOrangeHumanoidWithHighIoU) {
  ColorDetector det(ColorConfig{}, DetectorContext{});
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Frame f = backgroundFrame(seed);
    drawHumanoid(&f, 60 + 40 * static_cast<int>(seed), 30 + 5 * static_cast<int>(seed),
                 70 + 10 * static_cast<int>(seed), seed);
    const Detection truth = truthBox(f);
    const Detections d = det.detect(f);
    ASSERT_EQ(d.size(), 1u) << "seed " << seed;
    EXPECT_GE(iou(d[0], truth), 0.7) << "seed " << seed;
    EXPECT_EQ(d[0].class_name, "person");
    EXPECT_GT(d[0].confidence, 0.5);
    EXPECT_LE(d[0].confidence, 1.0);
  }
}

TEST(Color, NoBoxWithoutAPerson) {
  ColorDetector det(ColorConfig{}, DetectorContext{});
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Frame f = backgroundFrame(seed);
    // Distractors outside the orange range: a dark red-brown door, a pale yellow sign, sky blue.
    Rng rng = makeRng(seed, "distractors");
    for (int r = 40; r < 140; ++r)
      for (int c = 20; c < 70; ++c) f.rgb.at(c, r) = shade(Rgb8{110, 30, 20}, 1.0, rng);
    for (int r = 20; r < 50; ++r)
      for (int c = 200; c < 260; ++c) f.rgb.at(c, r) = shade(Rgb8{240, 230, 140}, 1.0, rng);
    for (int r = 150; r < 190; ++r)
      for (int c = 120; c < 300; ++c) f.rgb.at(c, r) = shade(Rgb8{90, 160, 230}, 1.0, rng);
    EXPECT_TRUE(det.detect(f).empty()) << "seed " << seed;
  }
}

TEST(Color, SmallBlobsAreDroppedAndConfidenceGrowsWithArea) {
  ColorConfig c;
  c.min_area_px = 50;
  ColorDetector det(c, DetectorContext{});
  Frame f = blankFrame();
  Rng rng = makeRng(1, "blobs");
  auto square = [&](int c0, int r0, int side) {
    for (int r = r0; r < r0 + side; ++r)
      for (int col = c0; col < c0 + side; ++col) f.rgb.at(col, r) = shade({255, 115, 0}, 1, rng, 0);
  };
  square(10, 10, 6);    // 36 px: dropped.
  square(100, 10, 10);  // 100 px.
  square(200, 10, 30);  // 900 px.
  const Detections d = det.detect(f);
  ASSERT_EQ(d.size(), 2u);
  const Detection& small = d[0].w < d[1].w ? d[0] : d[1];
  const Detection& big = d[0].w < d[1].w ? d[1] : d[0];
  EXPECT_EQ(small.x, 100);
  EXPECT_EQ(small.w, 10);
  EXPECT_EQ(big.x, 200);
  EXPECT_EQ(big.h, 30);
  EXPECT_LT(small.confidence, big.confidence);
  // Full squares: fill = 1, confidence = 1 - exp(-area / area_scale_px).
  EXPECT_NEAR(big.confidence, 1 - std::exp(-900 / c.area_scale_px), 1e-9);
}

TEST(Color, TwoColourClassesGiveTwoClasses) {
  ColorConfig c;
  ColorClassConfig blue;
  blue.class_name = "backpack";
  blue.hsv_min = {100, 150, 100};
  blue.hsv_max = {130, 255, 255};
  c.classes.push_back(blue);
  DetectorContext ctx;
  ctx.classes = {"person", "backpack"};
  ColorDetector det(c, ctx);
  Frame f = backgroundFrame(3);
  drawHumanoid(&f, 100, 40, 100, 3);
  for (int r = 60; r < 90; ++r)
    for (int col = 220; col < 250; ++col) f.rgb.at(col, r) = Rgb8{20, 60, 230};
  const Detections d = det.detect(f);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].class_id, 0);
  EXPECT_EQ(d[1].class_id, 1);
  EXPECT_EQ(d[1].class_name, "backpack");
  EXPECT_EQ(d[1].x, 220);
  EXPECT_EQ(d[1].w, 30);
}

TEST(Color, UnknownClassIsAnInputErrorNamingTheKey) {
  ColorConfig c;
  c.classes[0].class_name = "victim";
  try {
    ColorDetector det(c, DetectorContext{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.color.classes[0].class_name"),
              std::string::npos);
  }
}

#ifdef OOE_DETECTION_TEST_SIM
using testing::renderScene;

TEST(Color, RenderedOrangePersonOverlapsTheGroundTruthBox) {
  const Frame f = renderScene(true);
  const Detection truth = truthBox(f);
  ASSERT_GT(truth.h, 50) << "the person should stand tall in the view";
  ColorDetector det(ColorConfig{}, DetectorContext{});
  const Detections d = det.detect(f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_GE(iou(d[0], truth), 0.7)
      << "colour box " << d[0].x << "," << d[0].y << " " << d[0].w << "x" << d[0].h << " truth "
      << truth.x << "," << truth.y << " " << truth.w << "x" << truth.h;
}

TEST(Color, RenderedFrameWithoutPersonHasNoBox) {
  const Frame f = renderScene(false);
  ColorDetector det(ColorConfig{}, DetectorContext{});
  EXPECT_TRUE(det.detect(f).empty());
}
#endif

}  // namespace
}  // namespace ooe::detection
