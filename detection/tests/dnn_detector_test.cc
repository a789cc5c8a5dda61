#include "ooe/detection/dnn_detector.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/detection/tests/test_frames.h"

namespace ooe::detection {
namespace {

namespace fs = std::filesystem;

// A tiny Darknet YOLOv3-style network: 64 x 64 input, conv (BN, leaky, stride 2) -> maxpool ->
// 1x1 conv to 3 * (5 + 80) channels -> [yolo] with 80 classes: a 16 x 16 x 3 grid of candidates.
constexpr char kTinyCfg[] = R"([net]
batch=1
width=64
height=64
channels=3

[convolutional]
batch_normalize=1
filters=8
size=3
stride=2
pad=1
activation=leaky

[maxpool]
size=2
stride=2

[convolutional]
size=1
stride=1
pad=1
filters=255
activation=linear

[yolo]
mask=0,1,2
anchors=10,14, 23,27, 37,58
classes=80
num=3
jitter=.3
ignore_thresh=.7
truth_thresh=1
random=1
)";

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("ooe_dnn_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// Darknet weights: header (major, minor, revision int32; seen uint64 for version >= 0.2), then per
// conv layer: biases, [BN scales, rolling means, rolling variances], weights. Seeded random floats.
void writeTinyWeights(const std::string& path, uint64_t seed, bool truncate = false) {
  Rng rng = makeRng(seed, "tiny_yolo_weights");
  std::vector<float> data;
  auto put = [&](size_t n, double lo, double hi) {
    for (size_t i = 0; i < n; ++i) data.push_back(static_cast<float>(uniform(rng, lo, hi)));
  };
  put(8, -0.1, 0.1);              // conv1 biases (BN beta).
  put(8, 0.5, 1.5);               // BN scales.
  put(8, -0.1, 0.1);              // Rolling means.
  put(8, 0.5, 1.5);               // Rolling variances (> 0).
  put(8 * 3 * 3 * 3, -0.5, 0.5);  // conv1 weights.
  put(255, -1.0, 1.0);            // conv2 biases.
  put(255 * 8, -0.5, 0.5);        // conv2 weights.
  std::ofstream out(path, std::ios::binary);
  const int32_t header[3] = {0, 2, 0};
  const uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(header), sizeof(header));
  out.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
  const size_t n = truncate ? data.size() / 3 : data.size();
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(n * 4));
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

DnnConfig tinyConfig(const TempDir& dir) {
  DnnConfig c;
  c.config_path = dir.file("tiny.cfg");
  c.model_path = dir.file("tiny.weights");
  c.input_size_px = 64;
  return c;
}

TEST(Dnn, LetterboxKeepsAspectAndCentres) {
  const Letterbox lb = letterboxFor(320, 200, 416);
  EXPECT_DOUBLE_EQ(lb.scale_x, 1.3);
  EXPECT_DOUBLE_EQ(lb.scale_y, 1.3);
  EXPECT_EQ(lb.pad_x, 0);
  EXPECT_EQ(lb.pad_y, 78);
  cv::Mat img(200, 320, CV_8UC3, cv::Scalar(10, 200, 30));
  const cv::Mat boxed = letterbox(img, lb);
  ASSERT_EQ(boxed.rows, 416);
  ASSERT_EQ(boxed.cols, 416);
  EXPECT_EQ(boxed.at<cv::Vec3b>(0, 200), cv::Vec3b(127, 127, 127));
  EXPECT_EQ(boxed.at<cv::Vec3b>(77, 200), cv::Vec3b(127, 127, 127));
  EXPECT_EQ(boxed.at<cv::Vec3b>(78, 200), cv::Vec3b(10, 200, 30));
  EXPECT_EQ(boxed.at<cv::Vec3b>(337, 415), cv::Vec3b(10, 200, 30));
  EXPECT_EQ(boxed.at<cv::Vec3b>(338, 0), cv::Vec3b(127, 127, 127));
}

// One YOLO output row for a frame box (x, y, w, h), through the letterbox, normalised.
std::vector<float> row(const Letterbox& lb, double x, double y, double w, double h, float obj,
                       std::vector<std::pair<int, float>> class_scores, bool normalised = true) {
  std::vector<float> r(85, 0.0f);
  const double k = normalised ? 1.0 / lb.input_size_px : 1.0;
  r[0] = static_cast<float>(((x + 0.5 * w) * lb.scale_x + lb.pad_x) * k);
  r[1] = static_cast<float>(((y + 0.5 * h) * lb.scale_y + lb.pad_y) * k);
  r[2] = static_cast<float>(w * lb.scale_x * k);
  r[3] = static_cast<float>(h * lb.scale_y * k);
  r[4] = obj;
  for (auto [c, s] : class_scores) r[5 + c] = s;
  return r;
}

cv::Mat tensor(const std::vector<std::vector<float>>& rows) {
  cv::Mat m(static_cast<int>(rows.size()), 85, CV_32F);
  for (size_t i = 0; i < rows.size(); ++i)
    std::copy(rows[i].begin(), rows[i].end(), m.ptr<float>(static_cast<int>(i)));
  return m;
}

void expectBox(const YoloBox& b, double x, double y, double w, double h, float score) {
  EXPECT_NEAR(b.box.x, x, 1e-3);
  EXPECT_NEAR(b.box.y, y, 1e-3);
  EXPECT_NEAR(b.box.width, w, 1e-3);
  EXPECT_NEAR(b.box.height, h, 1e-3);
  EXPECT_FLOAT_EQ(b.score, score);
}

TEST(Dnn, DecodesAHandMadeYoloTensorWithLetterboxAndNms) {
  const Letterbox lb = letterboxFor(320, 200, 416);
  constexpr int kPerson = 0, kDog = 16;
  const cv::Mat out = tensor({
      row(lb, 100, 50, 40, 80, 0.95f, {{kPerson, 0.9f}}),  // A: kept.
      row(lb, 102, 51, 40, 80, 0.9f, {{kPerson, 0.8f}}),   // B: IoU 0.9 with A: NMS.
      row(lb, 220, 60, 30, 70, 0.7f, {{kPerson, 0.6f}}),   // C: kept.
      row(lb, 10, 10, 20, 20, 0.2f, {{kPerson, 0.1f}}),    // D: below threshold.
      row(lb, 100, 50, 40, 80, 0.99f, {{kDog, 0.95f}}),    // E: a dog on A.
      row(lb, 300, 150, 40, 80, 0.9f, {{kPerson, 0.7f}}),  // F: clipped at the right.
  });
  DecodeOptions opt;  // 0.25, NMS 0.45.
  const auto persons = decodeYolo({out}, lb, opt, {kPerson});
  ASSERT_EQ(persons.size(), 3u);
  expectBox(persons[0], 100, 50, 40, 80, 0.9f);
  expectBox(persons[1], 300, 150, 20, 50, 0.7f);  // Clipped to the 320 x 200 frame.
  expectBox(persons[2], 220, 60, 30, 70, 0.6f);
  // Class-wise NMS: the dog does not suppress the person it overlaps.
  const auto both = decodeYolo({out}, lb, opt, {kPerson, kDog});
  ASSERT_EQ(both.size(), 4u);
  EXPECT_EQ(both[3].model_class, kDog);
  expectBox(both[3], 100, 50, 40, 80, 0.95f);
  // A looser NMS keeps B too.
  opt.nms_threshold = 0.95;
  EXPECT_EQ(decodeYolo({out}, lb, opt, {kPerson}).size(), 4u);
}

TEST(Dnn, DecodesPixelBoxesWithObjectnessAnd3dOutputs) {
  const Letterbox lb = letterboxFor(320, 200, 416);
  const cv::Mat out2d = tensor({
      row(lb, 100, 50, 40, 80, 0.5f, {{0, 0.9f}}, /*normalised=*/false),  // 0.45 after objectness.
      row(lb, 200, 50, 40, 80, 0.2f, {{0, 0.9f}}, false),                 // 0.18: dropped.
  });
  const int dims[3] = {1, out2d.rows, out2d.cols};
  const cv::Mat out3d(3, dims, CV_32F, out2d.data);
  DecodeOptions opt;
  opt.normalized_boxes = false;
  opt.multiply_objectness = true;
  const auto boxes = decodeYolo({out3d}, lb, opt, {0});
  ASSERT_EQ(boxes.size(), 1u);
  expectBox(boxes[0], 100, 50, 40, 80, 0.45f);
  // Too few columns for the kept class: a clear error, not a read past the row.
  EXPECT_THROW(decodeYolo({out2d.colRange(0, 10).clone()}, lb, opt, {16}), InputError);
}

TEST(Dnn, TinyDarknetWithRandomWeightsRunsThePipeline) {
  TempDir dir;
  writeText(dir.file("tiny.cfg"), kTinyCfg);
  writeTinyWeights(dir.file("tiny.weights"), 42);
  DnnConfig c = tinyConfig(dir);
  c.confidence_threshold = 0.0;  // Random weights: keep everything, then check the invariants.
  c.class_names = {"person", "dog:dog"};
  DetectorContext ctx;
  ctx.classes = {"person", "dog"};
  cv::setNumThreads(3);
  DnnDetector det(c, ctx);
  EXPECT_EQ(det.name(), "dnn");
  EXPECT_EQ(cv::getNumThreads(), 1);  // opencv_threads: one core per trial by default.
  Frame f = testing::blankFrame();
  testing::fillRect(&f, 0, 100, 40, 30, 90, 2.0f);
  const Detections d = det.detect(f);
  ASSERT_EQ(det.lastOutputs().size(), 1u);
  const cv::Mat& out = det.lastOutputs()[0];
  EXPECT_EQ(out.cols, 85);
  EXPECT_EQ(out.rows, 16 * 16 * 3);
  ASSERT_FALSE(d.empty());
  for (const Detection& x : d) {
    EXPECT_GE(x.x, 0);
    EXPECT_GE(x.y, 0);
    EXPECT_LE(x.x + x.w, 320 + 1e-9);
    EXPECT_LE(x.y + x.h, 200 + 1e-9);
    EXPECT_GE(x.confidence, 0);
    EXPECT_LE(x.confidence, 1);
    EXPECT_TRUE(x.class_name == "person" || x.class_name == "dog");
    EXPECT_EQ(x.class_id, x.class_name == "person" ? 0 : 1);
  }
  // Same model, same frame: the same boxes (no hidden state); NMS leaves no same-class overlaps.
  const Detections again = det.detect(f);
  ASSERT_EQ(again.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) EXPECT_EQ(again[i].x, d[i].x);
  for (size_t i = 0; i < d.size(); ++i)
    for (size_t j = i + 1; j < d.size(); ++j) {
      if (d[i].class_id == d[j].class_id) {
        EXPECT_LE(iou(d[i], d[j]), c.nms_threshold + 1e-6);
      }
    }
}

TEST(Dnn, MissingFilesNameThePathAndTheKey) {
  TempDir dir;
  DnnConfig c = tinyConfig(dir);
  try {
    DnnDetector det(c, DetectorContext{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("detector.dnn.model_path"), std::string::npos) << m;
    EXPECT_NE(m.find(c.model_path), std::string::npos) << m;
  }
  writeTinyWeights(c.model_path, 1);
  try {
    DnnDetector det(c, DetectorContext{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.dnn.config_path"), std::string::npos);
  }
  // Through the factory: an empty model path is a config error naming the key.
  DetectorConfig dc;
  dc.type = "dnn";
  try {
    makeDetector(dc, DetectorContext{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.dnn.model_path"), std::string::npos);
  }
}

// An InputError whose message names the key and the model path.
void expectLoadError(const DnnConfig& c) {
  try {
    DnnDetector det(c, DetectorContext{});
    ADD_FAILURE() << "expected InputError for " << c.model_path;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("detector.dnn.model_path"), std::string::npos) << m;
    EXPECT_NE(m.find(c.model_path), std::string::npos) << m;
    std::printf("  error: %s\n", m.substr(0, 160).c_str());
  }
}

TEST(Dnn, CorruptFilesGiveAnErrorNotACrash) {
  TempDir dir;
  DnnConfig c = tinyConfig(dir);
  writeText(c.config_path, kTinyCfg);
  writeTinyWeights(c.model_path, 1, /*truncate=*/true);
  expectLoadError(c);
  writeText(c.model_path, "this is not a weights file");
  expectLoadError(c);
  writeTinyWeights(c.model_path, 1);
  writeText(c.config_path, "[net]\nwidth=64\n[convolutional]\nfilters=-3\nsize=banana\n");
  expectLoadError(c);
  c.model_path = dir.file("garbage.onnx");
  writeText(c.model_path, "not a protobuf");
  expectLoadError(c);
}

TEST(Dnn, UnknownClassNamesAreInputErrors) {
  TempDir dir;
  DnnConfig c = tinyConfig(dir);
  c.class_names = {"unicorn"};
  EXPECT_THROW(DnnDetector(c, DetectorContext{}), InputError);
  c.class_names = {"person:victim"};  // Not a scenario class.
  EXPECT_THROW(DnnDetector(c, DetectorContext{}), InputError);
  EXPECT_EQ(cocoClassNames().size(), 80u);
  EXPECT_EQ(cocoClassNames()[0], "person");
  EXPECT_EQ(cocoClassNames()[16], "dog");
}

}  // namespace
}  // namespace ooe::detection
