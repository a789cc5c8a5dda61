#pragma once
// The DNN detector (paper §IV: YOLOv4 on COCO "person", there through tkDNN): OpenCV's dnn module
// running a Darknet YOLO (cfg + weights) or an ONNX model given by path in the scenario.
//   1. Letterbox: scale the RGB frame to fit input_size_px x input_size_px keeping its aspect,
//      centre it, pad with grey (127); pixels to [0, 1], RGB order, as Darknet trains.
//   2. Forward to every unconnected output layer.
//   3. Decode the YOLOv3/v4 layout: one row per candidate, [cx, cy, w, h, objectness, class scores]
//      (normalised to the network input for Darknet; pixels of it when normalized_boxes = false).
//      Score of class c = score_c (OpenCV's Darknet region layer already multiplies by objectness),
//      or objectness * score_c with multiply_objectness (typical ONNX exports). Boxes are mapped
//      back through the letterbox to frame pixels and clipped to the frame.
//   4. Keep scores >= confidence_threshold; NMS per class at nms_threshold (cv::dnn::NMSBoxes).
//   5. Map model classes to scenario classes: class_names lists the model classes kept, each "name"
//      (same scenario class name) or "name:scenario_class" (e.g. "person:victim").
// No weights are shipped or downloaded: missing or unreadable files are InputErrors naming the path
// and the key (detector.dnn.model_path / detector.dnn.config_path).

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

#include "ooe/detection/detector.h"

namespace ooe::detection {

// The 80 MS COCO class names in Darknet / YOLO order (person = 0).
const std::vector<std::string>& cocoClassNames();

// Where a frame lands in the letterboxed network input: input = frame * scale + pad.
struct Letterbox {
  int input_size_px = 0;
  double scale_x = 1.0, scale_y = 1.0;
  int pad_x = 0, pad_y = 0;
  int frame_width = 0, frame_height = 0;
};

Letterbox letterboxFor(int frame_width, int frame_height, int input_size_px);
// The letterboxed input_size x input_size image (same type as `image`).
cv::Mat letterbox(const cv::Mat& image, const Letterbox& lb);

struct DecodeOptions {
  double confidence_threshold = 0.25;
  double nms_threshold = 0.45;
  bool normalized_boxes = true;
  bool multiply_objectness = false;
};

// A decoded box in frame pixels of model class `model_class`.
struct YoloBox {
  cv::Rect2d box;
  int model_class = 0;
  float score = 0;
};

// Steps 3-4 on the network outputs (each N x (5 + classes), or 1 x N x (5 + classes)), keeping only
// the model classes in `kept_model_classes`. Result grouped by kept class (in the given order),
// each group by descending score. Throws InputError if an output has fewer than 5 + max kept class
// + 1 columns (a model whose layout is not YOLOv3/v4).
std::vector<YoloBox> decodeYolo(const std::vector<cv::Mat>& outputs, const Letterbox& lb,
                                const DecodeOptions& options,
                                const std::vector<int>& kept_model_classes);

class DnnDetector : public Detector {
 public:
  // Loads the model and runs one forward pass on a blank input to check it. Throws InputError for
  // missing files, unreadable or corrupt models, unknown class names.
  DnnDetector(const DnnConfig& config, const DetectorContext& context);
  std::string name() const override { return "dnn"; }
  Detections detect(const Frame& frame) override;

  // The raw outputs of the last forward pass (for tests and debugging).
  const std::vector<cv::Mat>& lastOutputs() const { return outputs_; }

 private:
  std::vector<cv::Mat> forward(const cv::Mat& rgb, const Letterbox& lb);

  DnnConfig config_;
  cv::dnn::Net net_;
  std::vector<std::string> output_names_;
  std::vector<int> kept_model_classes_;  // Model class index per kept entry of class_names.
  std::vector<int> scenario_class_ids_;  // Scenario class per kept entry.
  std::vector<std::string> scenario_class_names_;
  std::vector<cv::Mat> outputs_;
};

// The registration of "dnn" (the OpenCV DNN (YOLO) detector; section detector.dnn).
DetectorRegistration dnnDetector();

}  // namespace ooe::detection
