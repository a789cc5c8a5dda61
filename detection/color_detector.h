#pragma once
// The colour detector (paper §III-B, "legacy computer vision"): for each configured colour class,
//   1. threshold the frame in HSV (OpenCV ranges: H 0-180, S and V 0-255) to a binary mask;
//   2. open (removes speckles) then close (bridges shading seams and thin occluders) with square
//      kernels of open_kernel_px and close_kernel_px;
//   3. 8-connected components; each blob of at least min_area_px pixels becomes one box, the blob's
//      tight bounding box, of that class;
//   4. confidence = (1 - exp(-area / area_scale_px)) * (0.5 + 0.5 * fill), fill = area / (w * h):
//      big, compact blobs score high, small or stringy ones low.
// Works on rendered frames where the scenario dresses people in a distinct colour (high-visibility
// orange, the default ColorClassConfig range). Deterministic: no random draws.

#include <opencv2/core.hpp>
#include <vector>

#include "ooe/detection/detector.h"

namespace ooe::detection {

class ColorDetector : public Detector {
 public:
  // Throws InputError when a colour class is not a scenario class.
  ColorDetector(const ColorConfig& config, const DetectorContext& context);
  std::string name() const override { return "color"; }
  Detections detect(const Frame& frame) override;

  // The cleaned binary mask (255 = in range) of colour class i for the last frame (for debugging).
  const cv::Mat& mask(size_t i) const { return masks_.at(i); }

 private:
  ColorConfig config_;
  std::vector<int> class_ids_;
  std::vector<std::string> class_names_;
  cv::Mat open_kernel_, close_kernel_;
  // Scratch reused across frames (no allocation per frame at a fixed size).
  cv::Mat hsv_, labels_, stats_, centroids_;
  std::vector<cv::Mat> masks_;
};

// The registration of "color" (the colour-segmentation detector; section detector.color).
DetectorRegistration colorDetector();

}  // namespace ooe::detection
