// Per-frame time of each detector at 320 x 200 (paper §III-B). Goals: ground_truth <= 0.2 ms,
// color <= 1 ms. Frames are synthetic (two shaded orange humanoids on a noisy grey maze wall, with
// instance ids and depth, as detection/tests draw them) so the figures do not depend on the
// renderer. The dnn rows time letterbox + forward + decode with a tiny random-weight Darknet net
// (the pipeline's own overhead); set OOE_BENCH_DNN_CFG and OOE_BENCH_DNN_WEIGHTS to time a real
// YOLO (e.g. yolov4-tiny.cfg / .weights) as well. Writes bench_detection.json.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ooe/bench/harness.h"
#include "ooe/common/rng.h"
#include "ooe/detection/color_detector.h"
#include "ooe/detection/detector.h"
#include "ooe/detection/dnn_detector.h"
#include "ooe/detection/ground_truth_detector.h"
#include "ooe/detection/hog_detector.h"
#include "ooe/detection/tests/test_frames.h"

namespace {

using namespace ooe;
using namespace ooe::detection;

// The tiny net of detection/tests/dnn_detector_test.cc, at a given input size.
std::string tinyCfg(int size) {
  return "[net]\nbatch=1\nwidth=" + std::to_string(size) + "\nheight=" + std::to_string(size) +
         "\nchannels=3\n\n[convolutional]\nbatch_normalize=1\nfilters=8\nsize=3\nstride=2\npad=1\n"
         "activation=leaky\n\n[maxpool]\nsize=2\nstride=2\n\n[convolutional]\nsize=1\nstride=1\n"
         "pad=1\nfilters=255\nactivation=linear\n\n[yolo]\nmask=0,1,2\nanchors=10,14, 23,27, "
         "37,58\nclasses=80\nnum=3\n";
}

void writeTinyWeights(const std::string& path) {
  Rng rng = makeRng(1, "bench_weights");
  const size_t n = 8 * 4 + 8 * 27 + 255 + 255 * 8;
  std::vector<float> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = static_cast<float>(uniform(rng, 0.5, 1.0));
  std::ofstream out(path, std::ios::binary);
  const int32_t header[3] = {0, 2, 0};
  const uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(header), sizeof(header));
  out.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
  out.write(reinterpret_cast<const char*>(w.data()), static_cast<std::streamsize>(n * 4));
}

}  // namespace

int main() {
  Frame frame = testing::backgroundFrame(1);
  testing::drawHumanoid(&frame, 90, 40, 120, 1, 0, 2.5f);
  testing::drawHumanoid(&frame, 230, 70, 70, 2, 1, 4.0f);
  DetectorContext ctx;
  ctx.object_class_ids = {0, 0};
  ctx.seed = 1;

  bench::Suite suite("detection");
  const bench::Options opt{.warmup = 20, .repetitions = 400, .items_per_call = 1, .unit = "frame"};
  size_t boxes = 0;

  GroundTruthDetector gt(GroundTruthConfig{}, ctx);
  suite.run(
      "ground_truth", [&] { boxes += gt.detect(frame).size(); }, opt);
  GroundTruthConfig off;
  off.noise = false;
  GroundTruthDetector gt_off(off, ctx);
  suite.run(
      "ground_truth_noise_off", [&] { boxes += gt_off.detect(frame).size(); }, opt);
  ColorDetector color(ColorConfig{}, ctx);
  suite.run(
      "color", [&] { boxes += color.detect(frame).size(); }, opt);
  suite.note("color_boxes_on_frame", std::to_string(color.detect(frame).size()));
  // HOG people detector at its default 2x upscale (a 640 x 400 pyramid) and without it.
  HogDetector hog(HogConfig{}, ctx);
  suite.run("hog", [&] { boxes += hog.detect(frame).size(); },
            {.warmup = 2, .repetitions = 20, .items_per_call = 1, .unit = "frame"});
  HogConfig hog1;
  hog1.upscale = 1.0;
  HogDetector hog_native(hog1, ctx);
  suite.run("hog_no_upscale", [&] { boxes += hog_native.detect(frame).size(); },
            {.warmup = 2, .repetitions = 20, .items_per_call = 1, .unit = "frame"});
  suite.compare("color_vs_hog", "color", "hog");

  // Decoding alone on a YOLOv3-416 sized output (10647 rows x 85), 20 rows above threshold.
  {
    const Letterbox lb = letterboxFor(320, 200, 416);
    cv::Mat out(10647, 85, CV_32F, cv::Scalar(0));
    Rng rng = makeRng(2, "bench_decode");
    for (int r = 0; r < out.rows; ++r) {
      float* p = out.ptr<float>(r);
      p[0] = static_cast<float>(uniform01(rng));
      p[1] = static_cast<float>(uniform01(rng));
      p[2] = p[3] = 0.1f;
      p[4] = static_cast<float>(uniform01(rng));
      p[5] = r % 532 == 0 ? 0.9f : static_cast<float>(0.2 * uniform01(rng));
    }
    size_t n = 0;
    suite.run(
        "dnn_decode_yolov3_416", [&] { n += decodeYolo({out}, lb, {}, {0}).size(); }, opt);
    bench::doNotOptimize(n);
  }

  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("ooe_bench_detection_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(dir);
  for (int size : {64, 416}) {
    DnnConfig dc;
    dc.config_path = dir + "/tiny" + std::to_string(size) + ".cfg";
    dc.model_path = dir + "/tiny.weights";
    dc.input_size_px = size;
    std::ofstream(dc.config_path) << tinyCfg(size);
    writeTinyWeights(dc.model_path);
    DnnDetector dnn(dc, ctx);
    bench::Options o = opt;
    o.repetitions = size > 100 ? 30 : 200;
    suite.run(
        "dnn_tiny_random_" + std::to_string(size), [&] { boxes += dnn.detect(frame).size(); }, o);
  }
  const char* cfg = std::getenv("OOE_BENCH_DNN_CFG");
  const char* weights = std::getenv("OOE_BENCH_DNN_WEIGHTS");
  if (cfg != nullptr && weights != nullptr) {
    DnnConfig dc;
    dc.config_path = cfg;
    dc.model_path = weights;
    DnnDetector dnn(dc, ctx);
    bench::Options o = opt;
    o.repetitions = 20;
    suite.run(
        "dnn_user_model_416", [&] { boxes += dnn.detect(frame).size(); }, o);
  }
  std::filesystem::remove_all(dir);
  bench::doNotOptimize(boxes);
  suite.note("frame", "320x200, 2 humanoids");
  suite.print();
  suite.writeJson("bench_detection.json");
  return 0;
}
