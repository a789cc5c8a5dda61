#pragma once
// Configs of the detectors (paper §III-B). Conventions: common/config.h.

#include <string>
#include <vector>

#include "ooe/common/params.h"

namespace ooe::detection {

// Noise model of the ground-truth detector (detection/ground_truth_detector.h documents it in
// full). Defaults resemble a mid-size YOLO (YOLOv4 at 416 px input) on the 320 x 200 frame of the
// paper's camera (f_y = 214 px): a 1.75 m person stands 1.75 f_y / d px tall, 94 px at 4 m, 63 px
// at 6 m, 38 px at 10 m (49 px at the network input, ~11 px wide: COCO "small", the smallest
// anchors' size). So a few percent misses up close, half of them missed at 10 m, and nothing beyond
// 10 m; more misses with occlusion; boxes within ~2 px; rare ghosts. docs/sensor-model.md gives the
// reasoning. The miss curve (near..far) does not move with the cut-off max_distance_m, so a sweep
// over max_distance_m changes only how far the detector reaches.
struct GroundTruthConfig {
  bool noise = true;        // Master switch of the random parts (misses, jitter, false positives).
  int min_visible_px = 40;  // Fewer visible pixels: not detectable (always applied; 1 = off).
  double max_distance_m = 10.0;  // Farther objects: not detectable (always applied).
  double near_distance_m = 1.0;  // Distance at which miss_probability_near applies.
  double far_distance_m = 10.0;  // Distance at which miss_probability_far applies (and beyond).
  double miss_probability_near =
      0.05;                           // Miss probability at near_distance_m or closer, unoccluded.
  double miss_probability_far = 0.5;  // Miss probability at far_distance_m, unoccluded.
  double occlusion_miss_gain = 0.5;   // Extra miss probability per unit of hidden fraction.
  double jitter_center_px = 2.0;      // Box centre jitter sigma.
  double jitter_size_frac = 0.05;     // Box size jitter sigma, fraction of size.
  double confidence_max = 0.95;       // Confidence of a near, fully visible object.
  double confidence_visibility_weight =
      0.5;                                  // Share of the confidence that scales with visibility.
  double confidence_distance_drop = 0.3;    // Fractional confidence drop from near to far distance.
  double false_positives_per_frame = 0.01;  // Expected background false positives per frame.
  std::string false_positive_class;         // Class of false positives (empty: the first class).
  int false_positive_min_px = 8;            // False-positive box side, min.
  int false_positive_max_px = 48;           // False-positive box side, max.
  double false_positive_confidence_min = 0.25;  // False-positive confidence, uniform from ...
  double false_positive_confidence_max = 0.5;   // ... to this.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("noise", noise, "enable the random parts of the noise model");
    v("min_visible_px", min_visible_px, "min. visible pixels to be detectable");
    v("max_distance_m", max_distance_m, "max. distance to be detectable [m]");
    v("near_distance_m", near_distance_m, "distance of miss_probability_near [m]");
    v("far_distance_m", far_distance_m, "distance of miss_probability_far [m]");
    v("miss_probability_near", miss_probability_near, "miss probability near, unoccluded");
    v("miss_probability_far", miss_probability_far, "miss probability at far_distance_m");
    v("occlusion_miss_gain", occlusion_miss_gain, "extra miss probability per hidden fraction");
    v("jitter_center_px", jitter_center_px, "box centre jitter sigma [px]");
    v("jitter_size_frac", jitter_size_frac, "box size jitter sigma [fraction]");
    v("confidence_max", confidence_max, "confidence of a near, fully visible object");
    v("confidence_visibility_weight", confidence_visibility_weight,
      "share of confidence scaled by visible fraction");
    v("confidence_distance_drop", confidence_distance_drop,
      "fractional confidence drop from near to far distance");
    v("false_positives_per_frame", false_positives_per_frame, "expected false positives per frame");
    v("false_positive_class", false_positive_class, "class of false positives (empty: first)");
    v("false_positive_min_px", false_positive_min_px, "false-positive box side min. [px]");
    v("false_positive_max_px", false_positive_max_px, "false-positive box side max. [px]");
    v("false_positive_confidence_min", false_positive_confidence_min,
      "false-positive confidence min.");
    v("false_positive_confidence_max", false_positive_confidence_max,
      "false-positive confidence max.");
  }
};

struct ColorClassConfig {
  std::string class_name = "person";             // Class reported for this colour range.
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
  int min_area_px = 30;                                          // Smaller blobs are dropped.
  int open_kernel_px = 3;        // Morphological opening (removes speckles); 0 or 1 = off.
  int close_kernel_px = 5;       // Morphological closing (bridges shading gaps); 0 or 1 = off.
  double area_scale_px = 300.0;  // Confidence area term 1 - exp(-area / area_scale_px).

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v.list("classes", classes);
    v("min_area_px", min_area_px, "min. blob area [px]");
    v("open_kernel_px", open_kernel_px, "opening kernel size [px] (<= 1: off)");
    v("close_kernel_px", close_kernel_px, "closing kernel size [px] (<= 1: off)");
    v("area_scale_px", area_scale_px, "confidence area scale [px]");
  }
};

struct DnnConfig {
  std::string model_path;              // Darknet .weights or .onnx file.
  std::string config_path;             // Darknet .cfg (empty for ONNX).
  int input_size_px = 416;             // Network input (square, letterboxed).
  double confidence_threshold = 0.25;  // Drop boxes below.
  double nms_threshold = 0.45;         // NMS IoU threshold.
  // Model class names kept, each "name" or "name:scenario_class" (mapped to that scenario class).
  std::vector<std::string> class_names = {"person"};
  std::vector<std::string>
      model_class_names;             // The model's classes in output order; empty: COCO 80.
  bool normalized_boxes = true;      // Box columns in [0, 1] of the input (Darknet); else pixels.
  bool multiply_objectness = false;  // Score = objectness * class score (most ONNX exports);
                                     // false: class scores already include it (OpenCV Darknet).
  // OpenCV worker threads for inference (cv::setNumThreads, process-wide: a trial runs in its own
  // worker process). 1: one core per trial, like the renderer, so `ooe sweep --jobs N` does not
  // oversubscribe the machine; 0: OpenCV's default (all cores).
  int opencv_threads = 1;

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("model_path", model_path, "Darknet .weights or ONNX model file");
    v("config_path", config_path, "Darknet .cfg file (empty for ONNX)");
    v("input_size_px", input_size_px, "network input size [px]");
    v("confidence_threshold", confidence_threshold, "min. confidence");
    v("nms_threshold", nms_threshold, "NMS IoU threshold");
    v("class_names", class_names, "model class names kept (name or name:scenario_class)");
    v("model_class_names", model_class_names, "model classes in output order (empty: COCO)");
    v("normalized_boxes", normalized_boxes, "box outputs normalised to [0, 1] (Darknet)");
    v("multiply_objectness", multiply_objectness, "multiply class scores by objectness");
    v("opencv_threads", opencv_threads, "OpenCV inference threads (1 per trial; 0: all cores)");
  }
};

// OpenCV's HOG + linear SVM people detector (Dalal & Triggs 2005, its built-in people model):
// the paper's "legacy computer vision" option that needs no weights of one's own.
struct HogConfig {
  std::string class_name = "person";  // Scenario class of its boxes.
  double upscale = 2.0;          // Image scale before detection: the model's window is 64 x 128 px,
                                 // so at 320 x 200 only people over 128 px tall would be seen.
  double hit_threshold = 0.0;    // SVM margin a window must pass.
  int win_stride_px = 8;         // Window stride in the scaled image [px].
  double scale_step = 1.05;      // Pyramid scale between levels.
  double group_threshold = 2.0;  // Overlapping windows needed to keep a box (OpenCV's grouping).
  double confidence_scale = 1.0;  // Confidence = 1 - exp(-score / confidence_scale).

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("class_name", class_name, "scenario class of the boxes");
    v("upscale", upscale, "image scale before detection");
    v("hit_threshold", hit_threshold, "min. SVM margin of a window");
    v("win_stride_px", win_stride_px, "window stride [px]");
    v("scale_step", scale_step, "pyramid scale step");
    v("group_threshold", group_threshold, "windows needed to keep a box");
    v("confidence_scale", confidence_scale, "confidence = 1 - exp(-score / confidence_scale)");
  }
};

// The parameter sections of detectors registered with parameters of their own (detector.h
// registerDetector): one `detector.<type>:` section each, with its defaults.
ParamSections registeredDetectorParams();
// Every detector type: the built-ins and the registered ones.
std::vector<std::string> detectorTypes();

struct DetectorConfig {
  std::string type = "ground_truth";  // ground_truth | color | dnn | hog | a registered type.
  GroundTruthConfig ground_truth;     // Used when type is ground_truth.
  ColorConfig color;                  // Used when type is color.
  DnnConfig dnn;                      // Used when type is dnn.
  HogConfig hog;                      // Used when type is hog.
  ParamSections params = registeredDetectorParams();  // Registered types' own sections.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("type", type, "detector: ground_truth | color | dnn | hog | a registered type");
    v.section("ground_truth", ground_truth);
    v.section("color", color);
    v.section("dnn", dnn);
    v.section("hog", hog);
    visitSections(v, params);
  }
};

}  // namespace ooe::detection
