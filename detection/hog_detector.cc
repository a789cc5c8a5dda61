#include "ooe/detection/hog_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "ooe/common/config.h"
#include "ooe/common/status.h"
#include "ooe/detection/opencv_image.h"

namespace ooe::detection {

HogDetector::HogDetector(const HogConfig& config, const DetectorContext& context)
    : config_(config) {
  std::string why;
  if (!config_.isValid(&why)) throw InputError("detector.hog." + why);
  class_id_ = classIdOf(context, config_.class_name, "detector.hog.class_name");
  hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

Detections HogDetector::detect(const Frame& frame) {
  Detections out;
  if (frame.rgb.width() <= 0 || frame.rgb.height() <= 0) return out;
  cv::Mat gray;
  cv::cvtColor(wrapRgb(frame.rgb), gray, cv::COLOR_RGB2GRAY);
  cv::Mat scaled;
  cv::resize(gray, scaled, cv::Size(), config_.upscale, config_.upscale, cv::INTER_LINEAR);
  if (scaled.cols < hog_.winSize.width || scaled.rows < hog_.winSize.height) return out;
  std::vector<cv::Rect> boxes;
  std::vector<double> scores;
  const cv::Size stride(config_.win_stride_px, config_.win_stride_px);
  hog_.detectMultiScale(scaled, boxes, scores, config_.hit_threshold, stride, cv::Size(0, 0),
                        config_.scale_step, config_.group_threshold);
  const double s = 1.0 / config_.upscale;
  const double W = frame.rgb.width(), H = frame.rgb.height();
  for (size_t i = 0; i < boxes.size(); ++i) {
    const double x0 = std::clamp(boxes[i].x * s, 0.0, W), y0 = std::clamp(boxes[i].y * s, 0.0, H);
    const double x1 = std::clamp((boxes[i].x + boxes[i].width) * s, 0.0, W);
    const double y1 = std::clamp((boxes[i].y + boxes[i].height) * s, 0.0, H);
    if (x1 - x0 < 1 || y1 - y0 < 1) continue;
    Detection d;
    d.x = x0;
    d.y = y0;
    d.w = x1 - x0;
    d.h = y1 - y0;
    d.class_id = class_id_;
    d.class_name = config_.class_name;
    const double score = i < scores.size() ? std::max(0.0, scores[i]) : 0.0;
    d.confidence = 1.0 - std::exp(-score / config_.confidence_scale);
    out.push_back(d);
  }
  return out;
}

DetectorRegistration hogDetector() {
  return builtInDetector<HogDetector>("hog", &DetectorConfig::hog);
}

}  // namespace ooe::detection
