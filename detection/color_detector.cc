#include "ooe/detection/color_detector.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "ooe/common/config.h"
#include "ooe/detection/opencv_image.h"

namespace ooe::detection {

ColorDetector::ColorDetector(const ColorConfig& config, const DetectorContext& context)
    : config_(config), masks_(config.classes.size()) {
  for (size_t i = 0; i < config_.classes.size(); ++i) {
    const std::string& name = config_.classes[i].class_name;
    class_ids_.push_back(
        classIdOf(context, name, "detector.color.classes[" + std::to_string(i) + "].class_name"));
    class_names_.push_back(name);
  }
  if (config_.open_kernel_px > 1)
    open_kernel_ = cv::getStructuringElement(
        cv::MORPH_RECT, cv::Size(config_.open_kernel_px, config_.open_kernel_px));
  if (config_.close_kernel_px > 1)
    close_kernel_ = cv::getStructuringElement(
        cv::MORPH_RECT, cv::Size(config_.close_kernel_px, config_.close_kernel_px));
}

Detections ColorDetector::detect(const Frame& frame) {
  Detections out;
  if (frame.rgb.empty()) return out;
  cv::cvtColor(wrapRgb(frame.rgb), hsv_, cv::COLOR_RGB2HSV);
  for (size_t i = 0; i < config_.classes.size(); ++i) {
    const ColorClassConfig& cc = config_.classes[i];
    cv::Mat& mask = masks_[i];
    cv::inRange(hsv_, cv::Scalar(cc.hsv_min[0], cc.hsv_min[1], cc.hsv_min[2]),
                cv::Scalar(cc.hsv_max[0], cc.hsv_max[1], cc.hsv_max[2]), mask);
    if (!open_kernel_.empty()) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, open_kernel_);
    if (!close_kernel_.empty()) cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, close_kernel_);
    const int n = cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S);
    for (int label = 1; label < n; ++label) {
      const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
      if (area < config_.min_area_px) continue;
      Detection d;
      d.x = stats_.at<int>(label, cv::CC_STAT_LEFT);
      d.y = stats_.at<int>(label, cv::CC_STAT_TOP);
      d.w = stats_.at<int>(label, cv::CC_STAT_WIDTH);
      d.h = stats_.at<int>(label, cv::CC_STAT_HEIGHT);
      const double fill = area / (d.w * d.h);
      d.confidence = (1.0 - std::exp(-area / config_.area_scale_px)) * (0.5 + 0.5 * fill);
      d.class_id = class_ids_[i];
      d.class_name = class_names_[i];
      out.push_back(d);
    }
  }
  return out;
}

DetectorRegistration colorDetector() {
  return builtInDetector<ColorDetector>("color", &DetectorConfig::color);
}

}  // namespace ooe::detection
