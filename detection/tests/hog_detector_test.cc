// The HOG people detector: no box in a rendered view without a person; its config checks. (Its
// hit on a rendered person is runner/tests/hog_test.cc, in the small maze's lighting; the thin
// assimp figure of rendered_frames.h, 33 x 137 px, flat orange, is missed at every setting tried.)
#include "ooe/detection/hog_detector.h"

#include <gtest/gtest.h>

#include "ooe/common/status.h"
#include "ooe/detection/tests/test_frames.h"

#ifdef OOE_DETECTION_TEST_SIM
#include "ooe/detection/tests/rendered_frames.h"
#endif

namespace ooe::detection {
namespace {

#ifdef OOE_DETECTION_TEST_SIM
TEST(Hog, NoPersonInAnEmptyView) {
  HogDetector det(HogConfig{}, DetectorContext{});
  EXPECT_TRUE(det.detect(testing::renderScene(false)).empty());
}
#endif

TEST(Hog, BadConfigAndUnknownClassAreInputErrors) {
  HogConfig c;
  c.upscale = 0;
  EXPECT_THROW(HogDetector(c, DetectorContext{}), InputError);
  HogConfig other;
  other.class_name = "dog";
  try {
    HogDetector det(other, DetectorContext{});
    ADD_FAILURE() << "a class not in the scenario was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.hog.class_name"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ooe::detection
