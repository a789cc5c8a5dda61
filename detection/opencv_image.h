#pragma once
// Bridges between ooe's images (common/image.h) and OpenCV, and the overlay drawing used by
// `ooe detect`.

#include <opencv2/core.hpp>

#include "ooe/common/detection_types.h"
#include "ooe/common/image.h"

namespace ooe::detection {

// A CV_8UC3 header over the image's pixels, channel order R, G, B (no copy: valid while the
// image lives and is not resized). Row-major Rgb8 is three packed bytes.
cv::Mat wrapRgb(const RgbImage& image);
// A deep copy as CV_8UC3 in B, G, R order, for drawing and cv::imwrite.
cv::Mat toBgr(const RgbImage& image);
RgbImage fromBgr(const cv::Mat& bgr);

// Draws each box with its class and confidence onto a BGR image (class-coloured; false positives,
// object_index < 0 in ground-truth runs, are drawn the same: a detector cannot tell).
void drawDetections(cv::Mat* bgr, const Detections& detections);

}  // namespace ooe::detection
