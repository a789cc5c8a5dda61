#pragma once
// Configs of the detectors (issue 5). Conventions: common/config.h.

#include <string>
#include <vector>

namespace ooe::detection {

struct GroundTruthConfig {
  bool noise = true;                   // Master switch of the noise model below.
  int min_visible_px = 40;             // Fewer visible pixels: not detectable.
  double max_distance_m = 6.0;         // Farther objects: not detectable.
  double miss_probability_near = 0.05;  // Miss probability at 1 m, unoccluded.
  double miss_probability_far = 0.4;    // Miss probability at max_distance_m.
  double jitter_center_px = 2.0;        // Box centre jitter sigma.
  double jitter_size_frac = 0.05;       // Box size jitter sigma, fraction of size.
  double false_positives_per_frame = 0.01;  // Expected background false positives per frame.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("noise", noise, "enable the noise model");
    v("min_visible_px", min_visible_px, "min. visible pixels to be detectable");
    v("max_distance_m", max_distance_m, "max. distance to be detectable [m]");
    v("miss_probability_near", miss_probability_near, "miss probability at 1 m, unoccluded");
    v("miss_probability_far", miss_probability_far, "miss probability at max_distance_m");
    v("jitter_center_px", jitter_center_px, "box centre jitter sigma [px]");
    v("jitter_size_frac", jitter_size_frac, "box size jitter sigma [fraction]");
    v("false_positives_per_frame", false_positives_per_frame, "expected false positives per frame");
  }
};

struct ColorClassConfig {
  std::string class_name = "person";  // Class reported for this colour range.
  std::vector<double> hsv_min = {5, 150, 120};   // Lower HSV bound (OpenCV ranges: H 0-180).
  std::vector<double> hsv_max = {20, 255, 255};  // Upper HSV bound.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("class_name", class_name, "class reported for this colour");
    v("hsv_min", hsv_min, "lower HSV bound [H 0-180, S, V 0-255]");
    v("hsv_max", hsv_max, "upper HSV bound");
  }
};

struct ColorConfig {
  std::vector<ColorClassConfig> classes = {ColorClassConfig{}};  // One entry per colour class.
  int min_area_px = 30;  // Smaller blobs are dropped.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v.list("classes", classes);
    v("min_area_px", min_area_px, "min. blob area [px]");
  }
};

struct DnnConfig {
  std::string model_path;   // Darknet .weights or .onnx file.
  std::string config_path;  // Darknet .cfg (empty for ONNX).
  int input_size_px = 416;  // Network input (square, letterboxed).
  double confidence_threshold = 0.25;  // Drop boxes below.
  double nms_threshold = 0.45;         // NMS IoU threshold.
  std::vector<std::string> class_names = {"person"};  // COCO class names kept, in scenario order.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("model_path", model_path, "Darknet .weights or ONNX model file");
    v("config_path", config_path, "Darknet .cfg file (empty for ONNX)");
    v("input_size_px", input_size_px, "network input size [px]");
    v("confidence_threshold", confidence_threshold, "min. confidence");
    v("nms_threshold", nms_threshold, "NMS IoU threshold");
    v("class_names", class_names, "COCO class names kept");
  }
};

struct DetectorConfig {
  std::string type = "ground_truth";  // ground_truth | color | dnn.
  GroundTruthConfig ground_truth;     // Used when type is ground_truth.
  ColorConfig color;                  // Used when type is color.
  DnnConfig dnn;                      // Used when type is dnn.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("type", type, "detector: ground_truth | color | dnn");
    v.section("ground_truth", ground_truth);
    v.section("color", color);
    v.section("dnn", dnn);
  }
};

}  // namespace ooe::detection
