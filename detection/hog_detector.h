#pragma once
// The HOG people detector (paper §III-B's "legacy computer vision"; Dalal & Triggs, CVPR 2005):
// OpenCV's HOGDescriptor with its built-in linear SVM for upright people
// (getDefaultPeopleDetector), no weights of one's own. The frame is scaled by `upscale` first
// (the model's 64 x 128 px window would otherwise miss everyone under 128 px tall at 320 x 200),
// windows are grouped by OpenCV, and each box's SVM score becomes a confidence
// 1 - exp(-score / confidence_scale). Boxes are clipped to the image. Deterministic.

#include <opencv2/objdetect.hpp>
#include <string>

#include "ooe/detection/config.h"
#include "ooe/detection/detector.h"

namespace ooe::detection {

class HogDetector : public Detector {
 public:
  // Throws InputError when class_name is not a scenario class or the config is invalid.
  HogDetector(const HogConfig& config, const DetectorContext& context);
  std::string name() const override { return "hog"; }
  Detections detect(const Frame& frame) override;

 private:
  HogConfig config_;
  int class_id_ = 0;
  cv::HOGDescriptor hog_;
};

// The registration of "hog" (the OpenCV HOG people detector; section detector.hog).
DetectorRegistration hogDetector();

}  // namespace ooe::detection
