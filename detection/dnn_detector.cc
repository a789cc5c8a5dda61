#include "ooe/detection/dnn_detector.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "ooe/common/config.h"
#include "ooe/common/status.h"
#include "ooe/detection/opencv_image.h"

namespace ooe::detection {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == suffix;
}

void requireFile(const std::string& path, const std::string& key) {
  std::error_code ec;
  if (path.empty()) throw InputError(key + ": is required for detector type dnn");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(key + ": file not found: '" + path +
                     "' (ooe ships no weights: give the path of your own model)");
}

// OpenCV reads a Darknet weights file without checking that it holds as many floats as the cfg
// needs (a truncated file silently leaves garbage weights). Compare the file size with the
// parameters of the loaded layers: Darknet stores exactly the convolution weights and biases and
// the batch-norm scales, means and variances, after a 16-byte header (20 for format < 0.2).
void checkDarknetWeightsSize(const cv::dnn::Net& net, const std::string& weights_path) {
  std::ifstream in(weights_path, std::ios::binary);
  int32_t version[3] = {0, 0, 0};
  in.read(reinterpret_cast<char*>(version), sizeof(version));
  if (!in) throw InputError("detector.dnn.model_path: '" + weights_path + "' is too short");
  const bool long_seen =
      version[0] * 10 + version[1] >= 2 && version[0] < 1000 && version[1] < 1000;
  const uintmax_t header = 12 + (long_seen ? 8 : 4);
  uintmax_t floats = 0;
  for (const std::string& name : net.getLayerNames()) {
    const cv::Ptr<cv::dnn::Layer> layer = net.getLayer(net.getLayerId(name));
    if (layer->type != "Convolution" && layer->type != "BatchNorm" && layer->type != "InnerProduct")
      continue;
    for (const cv::Mat& blob : layer->blobs) floats += blob.total();
  }
  const uintmax_t size = std::filesystem::file_size(weights_path);
  if (size != header + 4 * floats)
    throw InputError("detector.dnn.model_path: '" + weights_path + "' has " + std::to_string(size) +
                     " bytes, the cfg needs " + std::to_string(header + 4 * floats) +
                     " (truncated, corrupt or another cfg?)");
}

}  // namespace

const std::vector<std::string>& cocoClassNames() {
  static const std::vector<std::string> kNames = {
      "person",        "bicycle",       "car",           "motorbike",
      "aeroplane",     "bus",           "train",         "truck",
      "boat",          "traffic light", "fire hydrant",  "stop sign",
      "parking meter", "bench",         "bird",          "cat",
      "dog",           "horse",         "sheep",         "cow",
      "elephant",      "bear",          "zebra",         "giraffe",
      "backpack",      "umbrella",      "handbag",       "tie",
      "suitcase",      "frisbee",       "skis",          "snowboard",
      "sports ball",   "kite",          "baseball bat",  "baseball glove",
      "skateboard",    "surfboard",     "tennis racket", "bottle",
      "wine glass",    "cup",           "fork",          "knife",
      "spoon",         "bowl",          "banana",        "apple",
      "sandwich",      "orange",        "broccoli",      "carrot",
      "hot dog",       "pizza",         "donut",         "cake",
      "chair",         "sofa",          "pottedplant",   "bed",
      "diningtable",   "toilet",        "tvmonitor",     "laptop",
      "mouse",         "remote",        "keyboard",      "cell phone",
      "microwave",     "oven",          "toaster",       "sink",
      "refrigerator",  "book",          "clock",         "vase",
      "scissors",      "teddy bear",    "hair drier",    "toothbrush"};
  return kNames;
}

Letterbox letterboxFor(int frame_width, int frame_height, int input_size_px) {
  Letterbox lb;
  lb.input_size_px = input_size_px;
  lb.frame_width = frame_width;
  lb.frame_height = frame_height;
  const double s = std::min(static_cast<double>(input_size_px) / frame_width,
                            static_cast<double>(input_size_px) / frame_height);
  const int w = std::clamp(static_cast<int>(std::lround(frame_width * s)), 1, input_size_px);
  const int h = std::clamp(static_cast<int>(std::lround(frame_height * s)), 1, input_size_px);
  lb.scale_x = static_cast<double>(w) / frame_width;
  lb.scale_y = static_cast<double>(h) / frame_height;
  lb.pad_x = (input_size_px - w) / 2;
  lb.pad_y = (input_size_px - h) / 2;
  return lb;
}

cv::Mat letterbox(const cv::Mat& image, const Letterbox& lb) {
  const int w = static_cast<int>(std::lround(lb.frame_width * lb.scale_x));
  const int h = static_cast<int>(std::lround(lb.frame_height * lb.scale_y));
  cv::Mat out(lb.input_size_px, lb.input_size_px, image.type(), cv::Scalar::all(127));
  cv::Mat roi = out(cv::Rect(lb.pad_x, lb.pad_y, w, h));
  cv::resize(image, roi, roi.size(), 0, 0, cv::INTER_LINEAR);
  return out;
}

std::vector<YoloBox> decodeYolo(const std::vector<cv::Mat>& outputs, const Letterbox& lb,
                                const DecodeOptions& options,
                                const std::vector<int>& kept_model_classes) {
  int max_class = -1;
  for (int c : kept_model_classes) max_class = std::max(max_class, c);
  std::vector<std::vector<cv::Rect2d>> boxes(kept_model_classes.size());
  std::vector<std::vector<float>> scores(kept_model_classes.size());
  const double S = lb.input_size_px;
  const double W = lb.frame_width, H = lb.frame_height;
  for (const cv::Mat& raw : outputs) {
    cv::Mat out = raw;
    if (out.dims == 3) out = raw.reshape(1, raw.size[1]);  // 1 x N x C -> N x C.
    if (out.dims != 2 || out.type() != CV_32F)
      throw InputError("detector.dnn: model output is not a float N x (5 + classes) tensor");
    if (out.cols < 5 + max_class + 1)
      throw InputError("detector.dnn: model output has " + std::to_string(out.cols) +
                       " columns, fewer than 5 + classes (not a YOLOv3/v4 layout?)");
    for (int r = 0; r < out.rows; ++r) {
      const float* row = out.ptr<float>(r);
      const double k = options.normalized_boxes ? S : 1.0;
      const double cx = row[0] * k, cy = row[1] * k, bw = row[2] * k, bh = row[3] * k;
      // Undo the letterbox, then clip to the frame.
      const double x0 = std::clamp((cx - 0.5 * bw - lb.pad_x) / lb.scale_x, 0.0, W);
      const double y0 = std::clamp((cy - 0.5 * bh - lb.pad_y) / lb.scale_y, 0.0, H);
      const double x1 = std::clamp((cx + 0.5 * bw - lb.pad_x) / lb.scale_x, 0.0, W);
      const double y1 = std::clamp((cy + 0.5 * bh - lb.pad_y) / lb.scale_y, 0.0, H);
      for (size_t i = 0; i < kept_model_classes.size(); ++i) {
        float score = row[5 + kept_model_classes[i]];
        if (options.multiply_objectness) score *= row[4];
        if (!(score >= options.confidence_threshold) || !(x1 > x0) || !(y1 > y0)) continue;
        boxes[i].emplace_back(x0, y0, x1 - x0, y1 - y0);
        scores[i].push_back(score);
      }
    }
  }
  std::vector<YoloBox> result;
  for (size_t i = 0; i < kept_model_classes.size(); ++i) {
    std::vector<int> keep;
    cv::dnn::NMSBoxes(boxes[i], scores[i], static_cast<float>(options.confidence_threshold),
                      static_cast<float>(options.nms_threshold), keep);
    // NMSBoxes returns the kept indices by descending score; make ties deterministic.
    std::stable_sort(keep.begin(), keep.end(),
                     [&](int a, int b) { return scores[i][a] > scores[i][b]; });
    for (int k : keep) result.push_back({boxes[i][k], kept_model_classes[i], scores[i][k]});
  }
  return result;
}

DnnDetector::DnnDetector(const DnnConfig& config, const DetectorContext& context)
    : config_(config) {
  // Class mapping first: cheap errors before touching files.
  const std::vector<std::string>& model_classes =
      config_.model_class_names.empty() ? cocoClassNames() : config_.model_class_names;
  for (const std::string& entry : config_.class_names) {
    const size_t colon = entry.find(':');
    const std::string model_name = entry.substr(0, colon);
    const std::string scenario_name = colon == std::string::npos ? entry : entry.substr(colon + 1);
    const auto it = std::find(model_classes.begin(), model_classes.end(), model_name);
    if (it == model_classes.end())
      throw InputError("detector.dnn.class_names: '" + model_name +
                       "' is not a class of the model" +
                       (config_.model_class_names.empty() ? " (COCO names, e.g. 'person')" : ""));
    const int model_class = static_cast<int>(it - model_classes.begin());
    if (std::find(kept_model_classes_.begin(), kept_model_classes_.end(), model_class) !=
        kept_model_classes_.end())
      throw InputError("detector.dnn.class_names: '" + model_name + "' is listed twice");
    kept_model_classes_.push_back(model_class);
    scenario_class_ids_.push_back(classIdOf(context, scenario_name, "detector.dnn.class_names"));
    scenario_class_names_.push_back(scenario_name);
  }

  requireFile(config_.model_path, "detector.dnn.model_path");
  const bool onnx = endsWith(config_.model_path, ".onnx");
  if (!onnx) requireFile(config_.config_path, "detector.dnn.config_path");
  try {
    if (onnx) {
      net_ = cv::dnn::readNetFromONNX(config_.model_path);
    } else if (endsWith(config_.model_path, ".weights")) {
      net_ = cv::dnn::readNetFromDarknet(config_.config_path, config_.model_path);
      checkDarknetWeightsSize(net_, config_.model_path);
    } else {
      throw InputError("detector.dnn.model_path: '" + config_.model_path +
                       "' is neither a Darknet .weights nor an .onnx file");
    }
    if (net_.empty()) throw cv::Exception(0, "empty network", "readNet", __FILE__, __LINE__);
    if (config_.opencv_threads > 0) cv::setNumThreads(config_.opencv_threads);
    net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    output_names_ = net_.getUnconnectedOutLayersNames();
    // One pass on a blank frame: a model that loads but cannot run fails here, not mid-trial.
    const cv::Mat blank(config_.input_size_px, config_.input_size_px, CV_8UC3, cv::Scalar::all(0));
    const Letterbox lb = letterboxFor(blank.cols, blank.rows, config_.input_size_px);
    decodeYolo(forward(blank, lb), lb, DecodeOptions{}, kept_model_classes_);
  } catch (const cv::Exception& e) {
    throw InputError("detector.dnn.model_path: cannot load '" + config_.model_path + "'" +
                     (onnx ? "" : " with config '" + config_.config_path + "'") + ": " + e.what());
  } catch (const std::exception& e) {
    if (dynamic_cast<const InputError*>(&e) != nullptr) throw;
    throw InputError("detector.dnn.model_path: cannot load '" + config_.model_path +
                     "': " + e.what());
  }
}

std::vector<cv::Mat> DnnDetector::forward(const cv::Mat& rgb, const Letterbox& lb) {
  const cv::Mat input = letterbox(rgb, lb);
  // RGB already (Darknet's order): no channel swap; [0, 255] -> [0, 1].
  const cv::Mat blob = cv::dnn::blobFromImage(input, 1.0 / 255.0, cv::Size(), cv::Scalar(),
                                              /*swapRB=*/false, /*crop=*/false);
  net_.setInput(blob);
  outputs_.clear();
  net_.forward(outputs_, output_names_);
  return outputs_;
}

Detections DnnDetector::detect(const Frame& frame) {
  Detections out;
  if (frame.rgb.empty()) return out;
  const Letterbox lb = letterboxFor(frame.rgb.width(), frame.rgb.height(), config_.input_size_px);
  DecodeOptions options;
  options.confidence_threshold = config_.confidence_threshold;
  options.nms_threshold = config_.nms_threshold;
  options.normalized_boxes = config_.normalized_boxes;
  options.multiply_objectness = config_.multiply_objectness;
  std::map<int, size_t> entry_of_model_class;
  for (size_t i = 0; i < kept_model_classes_.size(); ++i)
    entry_of_model_class.emplace(kept_model_classes_[i], i);
  for (const YoloBox& b :
       decodeYolo(forward(wrapRgb(frame.rgb), lb), lb, options, kept_model_classes_)) {
    const size_t i = entry_of_model_class.at(b.model_class);
    Detection d;
    d.x = b.box.x;
    d.y = b.box.y;
    d.w = b.box.width;
    d.h = b.box.height;
    d.class_id = scenario_class_ids_[i];
    d.class_name = scenario_class_names_[i];
    d.confidence = std::clamp(static_cast<double>(b.score), 0.0, 1.0);
    out.push_back(d);
  }
  return out;
}

DetectorRegistration dnnDetector() {
  DetectorRegistration r = builtInDetector<DnnDetector>("dnn", &DetectorConfig::dnn);
  const auto section_ok = r.check;
  r.check = [section_ok](const DetectorConfig& c, std::string* why) {
    if (!section_ok(c, why)) return false;
    if (c.dnn.model_path.empty()) return invalid(why, "dnn.model_path", "is required for type dnn");
    return true;
  };
  r.paths = [](DetectorConfig* c, const std::function<void(std::string*)>& f) {
    f(&c->dnn.model_path);
    f(&c->dnn.config_path);
  };
  return r;
}

}  // namespace ooe::detection
