// The HOG people detector (detection/hog_detector.h) on frames rendered in the small maze as a
// trial renders them: person_1 seen from 2.0 and 2.7 m is found, its box overlapping the
// ground-truth box (from the instance ids) with IoU >= 0.5 (measured 0.55 and 0.61); a view of
// walls alone gives no box.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ooe/common/rng.h"
#include "ooe/detection/detector.h"
#include "ooe/detection/ground_truth_detector.h"
#include "ooe/detection/hog_detector.h"
#include "ooe/runner/tests/test_scenes.h"
#include "ooe/scenarios/scenario.h"

namespace ooe {
namespace {

TEST(Hog, FindsPersonOneInTheSmallMazeOverlappingItsGroundTruthBox) {
  runner::testutil::SceneView v(
      scenarios::loadScenario(std::string(OOE_SOURCE_DIR) + "/scenarios/small_maze.yaml"));
  detection::HogDetector hog(detection::HogConfig{}, v.ctx);
  detection::GroundTruthConfig exact;
  exact.noise = false;
  detection::GroundTruthDetector truth(exact, v.ctx);
  for (const double y : {2.0, 1.3}) {  // person_1 stands at (6.59, 4.23): 2.0 and 2.7 m ahead.
    const Frame f = v.render(6.59, y, 1.0, 90);
    const Detections t = truth.detect(f);
    ASSERT_EQ(t.size(), 1u) << "person_1 should be in view from y = " << y;
    const Detections d = hog.detect(f);
    ASSERT_FALSE(d.empty()) << "HOG found no one from y = " << y;
    double best = 0;
    for (const Detection& b : d) best = std::max(best, iou(b, t[0]));
    std::printf("hog from y = %.1f: %zu box(es), best IoU %.2f (truth %.0f x %.0f px)\n", y,
                d.size(), best, t[0].w, t[0].h);
    EXPECT_GE(best, 0.5);
  }
  // Walls only (the drone at the start, facing +x): no person, no box.
  const Frame walls = v.render(4.6, 4.23, 1.0, 0);
  EXPECT_TRUE(truth.detect(walls).empty());
  EXPECT_TRUE(hog.detect(walls).empty());
}

}  // namespace
}  // namespace ooe
