// `ooe detect SCENARIO.yaml --pose X,Y,Z,YAW_DEG --out DIR`: renders one view of a scenario, runs
// its configured detector and writes DIR/detections.json and DIR/overlay.png (boxes on the RGB), so
// a user can see what the detector sees.
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/detection/config.h"
#include "ooe/detection/detector.h"
#include "ooe/detection/ground_truth_detector.h"
#include "ooe/detection/opencv_image.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/config_json.h"
#include "ooe/runner/io.h"
#include "ooe/runner/provenance.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/sweep.h"
#include "ooe/sim/renderer.h"

namespace {
namespace cmd_detect {

using ooe::runner::Json;

Json boxJson(const ooe::Detection& d) {
  Json j = Json::object();
  j["x"] = d.x;
  j["y"] = d.y;
  j["w"] = d.w;
  j["h"] = d.h;
  j["class"] = d.class_name;
  j["class_id"] = d.class_id;
  j["confidence"] = d.confidence;
  return j;
}

int runDetect(int argc, char** argv) {
  const std::vector<std::string> known = {"help", "pose", "out", "seed", "detector"};
  ooe::cli::Args args(argc, argv, {"help"});
  if (args.has("help")) {
    // The types from the registry: the built-ins and those of loaded plugins.
    std::string types;
    for (const std::string& t : ooe::detection::detectorTypes())
      types += (types.empty() ? "" : "|") + t;
    std::printf(
        "usage: ooe detect SCENARIO.yaml --pose X,Y,Z,YAW_DEG --out DIR [--seed N]\n"
        "                  [--detector %s]\n\n"
        "Renders the view from the vehicle pose (x, y, z [m], yaw [deg]; the camera sits on the\n"
        "vehicle as the scenario's camera section says), runs the scenario's detector (or the one\n"
        "named by --detector, with the scenario's settings for it) and writes\n"
        "  DIR/detections.json  {\"detections\": [{x, y, w, h, class, confidence}], \"detector\",\n"
        "                        \"camera\", \"ground_truth\" (visible objects), \"provenance\"}\n"
        "  DIR/overlay.png      the RGB frame with the boxes drawn.\n"
        "The detector seed is derived from --seed (default 1) as in a trial.\n",
        types.c_str());
    return 0;
  }
  args.allowOnly(known, 1);
  if (args.positionals().size() != 1)
    throw ooe::InputError("detect: expected one scenario file (see ooe detect --help)");
  const std::string path = args.positional(0, "SCENARIO.yaml");
  const std::vector<double> pose = ooe::cli::parsePose(args.require("pose"), "--pose");
  const std::string out_dir = args.require("out");
  const int64_t seed = args.getInt("seed", 1);
  if (seed < 0) throw ooe::InputError("--seed: must be >= 0");

  // --detector as an override before validation: the file's sections are checked against it.
  ooe::scenarios::SweepSpec overrides;
  overrides.source_path = "--detector";
  if (auto type = args.get("detector")) {
    ooe::scenarios::addSetOverrides({"detector.type=" + *type}, "--detector", &overrides);
  }
  ooe::scenarios::Scenario sc = ooe::scenarios::loadScenarioForSweep(path, overrides);
  const ooe::scenarios::LoadedWorld world = ooe::scenarios::loadWorld(sc);

  ooe::detection::DetectorContext ctx;
  ctx.classes = sc.classes;
  ctx.seed = ooe::deriveSeed(static_cast<uint64_t>(seed), "detector");
  std::vector<std::pair<ooe::sim::TriangleMesh, ooe::Rgb8>> objects;
  for (const auto& o : world.objects) {
    objects.emplace_back(o.mesh_W, o.color);
    ctx.object_class_ids.push_back(o.class_id);
    ctx.object_bounds_W.push_back(o.mesh_W.bounds());
  }
  auto detector = ooe::detection::makeDetector(sc.detector, ctx);

  ooe::sim::Renderer renderer(ooe::sim::makeScene(world.world_mesh_W, world.world_color, objects),
                              sc.camera, sc.renderer);
  const ooe::Transformation T_W_B =
      ooe::poseFromXyzYaw(pose[0], pose[1], pose[2], pose[3] * M_PI / 180.0);
  const ooe::Transformation T_W_C = T_W_B * sc.camera.T_B_C();
  const ooe::Frame frame = renderer.render(T_W_C);
  const ooe::Detections detections = detector->detect(frame);

  Json j = Json::object();
  Json list = Json::array();
  for (const auto& d : detections) list.push_back(boxJson(d));
  j["detections"] = list;
  j["detector"] = detector->name();
  Json cam = ooe::runner::configToJson(sc.camera);
  cam["fx"] = frame.camera.fx();
  cam["fy"] = frame.camera.fy();
  cam["cx"] = frame.camera.cx();
  cam["cy"] = frame.camera.cy();
  cam["pose"] = {{"x_m", pose[0]}, {"y_m", pose[1]}, {"z_m", pose[2]}, {"yaw_deg", pose[3]}};
  const Eigen::Vector3d p_W_C = T_W_C.translation();
  cam["position_W_m"] = {p_W_C.x(), p_W_C.y(), p_W_C.z()};
  j["camera"] = cam;
  // What the id image says is visible, to compare the detector against.
  Json truth = Json::array();
  for (const auto& o : ooe::detection::observeObjects(frame, ctx.object_bounds_W)) {
    Json t = Json::object();
    t["object"] = o.object_index < static_cast<int>(world.objects.size())
                      ? world.objects[o.object_index].id
                      : std::to_string(o.object_index);
    t["x"] = o.min_col;
    t["y"] = o.min_row;
    t["w"] = o.max_col - o.min_col + 1;
    t["h"] = o.max_row - o.min_row + 1;
    t["visible_px"] = o.pixels;
    t["distance_m"] = o.distance_m;
    t["visible_fraction"] = o.visible_fraction;
    truth.push_back(t);
  }
  j["ground_truth"] = truth;
  j["detector_config"] = ooe::runner::configToJson(sc.detector);
  j["scenario"] = sc.source_path.empty() ? path : sc.source_path;
  j["seed"] = seed;
  j["provenance"] = ooe::runner::provenanceJson();

  cv::Mat overlay = ooe::detection::toBgr(frame.rgb);
  ooe::detection::drawDetections(&overlay, detections);
  std::vector<uchar> png;
  if (!cv::imencode(".png", overlay, png)) throw std::runtime_error("cannot encode overlay.png");
  ooe::runner::writeFileAtomic(out_dir + "/overlay.png", std::string(png.begin(), png.end()));
  ooe::runner::writeJsonAtomic(out_dir + "/detections.json", j);
  std::printf("%zu detection(s) by %s; wrote %s/detections.json and %s/overlay.png\n",
              detections.size(), detector->name().c_str(), out_dir.c_str(), out_dir.c_str());
  return 0;
}

}  // namespace cmd_detect
}  // namespace

OOE_REGISTER_COMMAND(detect, "render one view, run the detector, write boxes and an overlay",
                     cmd_detect::runDetect);
