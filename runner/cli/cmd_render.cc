// `ooe render SCENARIO.yaml --pose X,Y,Z,YAW_DEG --out DIR`: one simulated camera frame.
// Writes DIR/rgb.png (8-bit), DIR/depth.png (16-bit millimetres, 0 = no return), DIR/instance.png
// (16-bit ids: 0 background, 1 world, k + 2 object k) and DIR/camera.json (intrinsics, T_W_C as a
// row-major 4x4, near, far), each written to a temporary file and renamed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/top_view.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/depth_noise.h"
#include "ooe/sim/renderer.h"

namespace {
namespace cmd_render {

namespace fs = std::filesystem;
using namespace ooe;

constexpr const char* kUsage =
    "usage: ooe render SCENARIO.yaml --pose X,Y,Z,YAW_DEG --out DIR [--size WxH] [--seed N]\n"
    "       ooe render SCENARIO.yaml --top --out DIR [--m-per-px M]\n"
    "\n"
    "Renders one frame of the scenario's camera from the body pose (x, y, z in metres, yaw in\n"
    "degrees; camera pose = T_W_B * camera.T_B_C) and writes into DIR:\n"
    "  rgb.png       8-bit RGB (Lambert-shaded scenario colours)\n"
    "  depth.png     16-bit depth along the optical axis in millimetres, 0 = no return\n"
    "  instance.png  16-bit instance ids: 0 background, 1 world, k + 2 object k\n"
    "  camera.json   width, height, fx, fy, cx, cy (pixel centres at i + 0.5), T_W_C (row-major\n"
    "                4x4), near, far (= range_m, the depth range),\n"
    "                visible_far (how far colour and ids reached), and the objects' ids\n"
    "Options:\n"
    "  --size WxH    override the camera resolution (e.g. 640x400); the FoV stays\n"
    "  --seed N      seed of the depth noise when the scenario enables it (default 1)\n"
    "\n"
    "--top writes DIR/top.png, an orthographic floor plan (x right, y up) of the bounds and the\n"
    "world up to 2 m beyond them (a 100 m ground plane is cut), with a margin: the world's\n"
    "solid by the height of its top (dark: floor, light: 2.5 m\n"
    "and up), each person's extent filled orange and ground-truth box outlined red, the\n"
    "exploration bounds blue, the start green with its heading; and DIR/top.json (metres per\n"
    "pixel, the world position of pixel (0, 0)'s corner, the objects). --m-per-px: 0.05 default,\n"
    "in [0.01, 1], at most 8192 pixels a side.\n";

void writeImageAtomically(const fs::path& path, const cv::Mat& image) {
  const fs::path tmp = path.parent_path() / ("." + path.stem().string() + ".tmp.png");
  if (!cv::imwrite(tmp.string(), image)) throw OutputError("cannot write " + tmp.string());
  fs::rename(tmp, path);
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw OutputError("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

int runRender(int argc, char** argv) {
  cli::Args args(argc, argv, {"help", "top"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({"pose", "out", "size", "seed", "help", "top", "m-per-px"}, 1);
  const std::string scenario_path = args.positional(0, "SCENARIO.yaml");
  if (args.has("top")) {
    if (args.has("pose") || args.has("size") || args.has("seed"))
      throw InputError("--top: takes --out and --m-per-px only");
    const double m_per_px = args.getDouble("m-per-px", 0.05);
    if (!(m_per_px >= 0.01 && m_per_px <= 1)) throw InputError("--m-per-px: must be in [0.01, 1]");
    const fs::path out_dir = args.require("out");
    const scenarios::Scenario scenario = scenarios::loadScenario(scenario_path);
    const scenarios::LoadedWorld world = scenarios::loadWorld(scenario);
    runner::TopView view;
    const cv::Mat img = runner::renderTopView(scenario, world, m_per_px, &view);
    createDirectories(out_dir.string());
    writeImageAtomically(out_dir / "top.png", img);
    nlohmann::ordered_json j;
    j["m_per_px"] = view.m_per_px;
    j["x_left_m"] = view.x0;
    j["y_top_m"] = view.y1;
    j["width"] = img.cols;
    j["height"] = img.rows;
    j["pixel"] = "col = floor((x - x_left_m) / m_per_px), row = floor((y_top_m - y) / m_per_px)";
    j["scenario"] = scenario_path;
    nlohmann::ordered_json objects = nlohmann::ordered_json::array();
    for (const auto& o : world.objects) objects.push_back({{"id", o.id}, {"class", o.class_name}});
    j["objects"] = objects;
    writeTextAtomically(out_dir / "top.json", j.dump(2) + "\n");
    std::printf("wrote %s/top.png: %d x %d px at %.3g m/px\n", out_dir.string().c_str(), img.cols,
                img.rows, view.m_per_px);
    return 0;
  }
  const std::vector<double> pose = cli::parsePose(args.require("pose"), "--pose");
  const fs::path out_dir = args.require("out");
  scenarios::Scenario scenario = scenarios::loadScenario(scenario_path);
  if (const auto size = args.get("size")) {
    int w = 0, h = 0;
    char extra = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &w, &h, &extra) != 2)
      throw InputError("--size: expected WxH, e.g. 640x400, got '" + *size + "'");
    scenario.camera.width_px = w;
    scenario.camera.height_px = h;
    std::string why;
    if (!scenario.camera.isValid(&why)) throw InputError("--size: camera." + why);
  }
  const scenarios::LoadedWorld world = scenarios::loadWorld(scenario);

  sim::Scene scene;
  scene.meshes.push_back({world.world_mesh_W, kInstanceWorld, world.world_color});
  for (size_t k = 0; k < world.objects.size(); ++k)
    scene.meshes.push_back(
        {world.objects[k].mesh_W, instanceIdOfObject(static_cast<int>(k)), world.objects[k].color});
  sim::Renderer renderer(scene, scenario.camera, scenario.renderer);
  const Transformation T_W_B = poseFromXyzYaw(pose[0], pose[1], pose[2], pose[3] * M_PI / 180.0);
  const Transformation T_W_C = T_W_B * scenario.camera.T_B_C();
  Frame frame = renderer.render(T_W_C);
  if (scenario.depth_noise.enabled) {
    Rng rng = makeRng(static_cast<uint64_t>(args.getInt("seed", 1)), "depth_noise");
    sim::applyDepthNoise(scenario.depth_noise, rng, &frame.depth_m);
  }

  createDirectories(out_dir.string());
  const int W = frame.camera.width(), H = frame.camera.height();
  cv::Mat rgb(H, W, CV_8UC3), depth(H, W, CV_16UC1), ids(H, W, CV_16UC1);
  int returns = 0;
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      const Rgb8 p = frame.rgb.at(c, r);
      rgb.at<cv::Vec3b>(r, c) = cv::Vec3b(p.b, p.g, p.r);  // OpenCV writes BGR.
      const float z = frame.depth_m.at(c, r);
      depth.at<uint16_t>(r, c) =
          z > 0 ? static_cast<uint16_t>(std::min(65535.0, std::round(z * 1000.0))) : 0;
      returns += z > 0;
      ids.at<uint16_t>(r, c) = frame.instance_ids.at(c, r);
    }
  }
  writeImageAtomically(out_dir / "rgb.png", rgb);
  writeImageAtomically(out_dir / "depth.png", depth);
  writeImageAtomically(out_dir / "instance.png", ids);

  nlohmann::ordered_json j;
  j["width"] = W;
  j["height"] = H;
  j["fx"] = frame.camera.fx();
  j["fy"] = frame.camera.fy();
  j["cx"] = frame.camera.cx();
  j["cy"] = frame.camera.cy();
  j["pixel_center"] = "col + 0.5, row + 0.5";
  std::vector<std::vector<double>> T(4, std::vector<double>(4));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T[r][c] = T_W_C.matrix()(r, c);
  j["T_W_C"] = T;
  j["near"] = frame.camera.nearM();
  j["far"] = frame.camera.rangeM();
  j["visible_far"] = renderer.lastStats().far_plane_m;
  j["depth_unit"] = "mm";
  j["scenario"] = scenario_path;
  j["body_pose_xyz_yaw_deg"] = pose;
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (size_t k = 0; k < world.objects.size(); ++k)
    objects.push_back({{"instance_id", instanceIdOfObject(static_cast<int>(k))},
                       {"id", world.objects[k].id},
                       {"class", world.objects[k].class_name}});
  j["objects"] = objects;
  writeTextAtomically(out_dir / "camera.json", j.dump(2) + "\n");
  std::printf("rendered %dx%d, %d of %d pixels with depth, %d meshes drawn -> %s\n", W, H, returns,
              W * H, renderer.lastStats().meshes_drawn, out_dir.string().c_str());
  return 0;
}

}  // namespace cmd_render
}  // namespace

OOE_REGISTER_COMMAND(render, "render one camera frame (rgb, depth, ids) of a scenario",
                     cmd_render::runRender);
