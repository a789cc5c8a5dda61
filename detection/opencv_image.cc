#include "ooe/detection/opencv_image.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace ooe::detection {

static_assert(sizeof(Rgb8) == 3, "Rgb8 must be three packed bytes to wrap it as CV_8UC3");

cv::Mat wrapRgb(const RgbImage& image) {
  return cv::Mat(image.height(), image.width(), CV_8UC3,
                 const_cast<Rgb8*>(image.data()));  // Read-only use by the detectors.
}

cv::Mat toBgr(const RgbImage& image) {
  cv::Mat bgr;
  if (image.empty()) return bgr;
  cv::cvtColor(wrapRgb(image), bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

RgbImage fromBgr(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  RgbImage out(bgr.cols, bgr.rows);
  cv::Mat dst(out.height(), out.width(), CV_8UC3, out.data());
  cv::cvtColor(bgr, dst, cv::COLOR_BGR2RGB);
  return out;
}

void drawDetections(cv::Mat* bgr, const Detections& detections) {
  static const cv::Scalar kPalette[] = {{0, 255, 0},   {255, 0, 255}, {255, 255, 0},
                                        {0, 255, 255}, {255, 128, 0}, {128, 0, 255}};
  for (const Detection& d : detections) {
    const cv::Scalar color = kPalette[static_cast<size_t>(std::max(0, d.class_id)) % 6];
    const cv::Point p0(static_cast<int>(std::lround(d.x)), static_cast<int>(std::lround(d.y)));
    const cv::Point p1(static_cast<int>(std::lround(d.x + d.w)) - 1,
                       static_cast<int>(std::lround(d.y + d.h)) - 1);
    cv::rectangle(*bgr, p0, p1, color, 1);
    char label[64];
    std::snprintf(label, sizeof(label), "%s %.2f", d.class_name.c_str(), d.confidence);
    const cv::Point text(p0.x, std::max(8, p0.y - 2));
    cv::putText(*bgr, label, text, cv::FONT_HERSHEY_PLAIN, 0.7, color, 1, cv::LINE_AA);
  }
}

}  // namespace ooe::detection
