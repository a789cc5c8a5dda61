#include "ooe/runner/replay.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "ooe/common/config.h"
#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/common/status.h"
#include "ooe/detection/detector.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/config_json.h"
#include "ooe/runner/io.h"
#include "ooe/runner/sensor_source.h"
#include "ooe/scenarios/scenario.h"
#include "ooe_version.h"

namespace ooe::runner {

namespace fs = std::filesystem;

bool ReplayConfig::isValid(std::string* why) const {
  if (!(speed_x > 0 && speed_x <= 1e4)) return invalid(why, "speed_x", "must be in (0, 1e4]");
  if (fps < 1 || fps > 120) return invalid(why, "fps", "must be in [1, 120]");
  if (!(m_per_px >= 0.01 && m_per_px <= 1)) return invalid(why, "m_per_px", "must be in [0.01, 1]");
  if (from_s && !(std::isfinite(*from_s) && *from_s >= 0))
    return invalid(why, "from_s", "must be a finite time >= 0 s");
  if (to_s && !std::isfinite(*to_s)) return invalid(why, "to_s", "must be a finite time");
  if (from_s && to_s && *to_s < *from_s) return invalid(why, "to_s", "must not be before from_s");
  return true;
}

namespace {

constexpr double kTimeEpsS = 1e-9;
constexpr int kCaptionPx = 24;
constexpr int kMaxCameraScale = 4;

// The trial's camera renders colour only for a detector that reads it: this one does, and
// detects nothing, so the camera draws what a colour detector's trial would see.
class ColourView final : public detection::Detector {
 public:
  std::string name() const override { return "replay_view"; }
  Detections detect(const Frame&) override { return {}; }
};

struct ReplayObject {
  std::string id;
  AlignedBox gt_box_W;
  std::optional<double> found_s;  // Online found time (trial.json "found").
};

struct ReplayCheckpoint {
  double time_s = 0;
  std::string path;
  bool exists = false;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// Key paths (a.b.c) where two JSON values differ, at most `max` of them.
void jsonDiff(const Json& a, const Json& b, const std::string& path, size_t max,
              std::vector<std::string>* out) {
  if (out->size() >= max || a == b) return;
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (!b.contains(k))
        out->push_back(p + " (only in the scenario file)");
      else
        jsonDiff(v, b.at(k), p, max, out);
      if (out->size() >= max) return;
    }
    for (const auto& [k, v] : b.items()) {
      if (!a.contains(k))
        out->push_back((path.empty() ? k : path + "." + k) + " (only in trial.json)");
      if (out->size() >= max) return;
    }
    return;
  }
  out->push_back(path.empty() ? "(whole config)" : path);
}

double number(const Json& j, const std::string& file, const std::string& field) {
  if (!j.is_number()) throw InputError(file + ": " + field + ": expected a number");
  return j.get<double>();
}

const Json& member(const Json& j, const char* key, const std::string& file,
                   const std::string& field) {
  if (!j.is_object() || !j.contains(key)) throw InputError(file + ": " + field + ": missing");
  return j.at(key);
}

std::vector<ReplayPose> readTrajectory(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path + ": missing (a trial folder holds trajectory.csv)");
  std::istringstream in(readFile(path));
  std::string line;
  if (!std::getline(in, line) || line != "time_s,x,y,z,yaw_rad")
    throw InputError(path + ":1: expected the header time_s,x,y,z,yaw_rad");
  std::vector<ReplayPose> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    double v[5];
    const char* p = line.c_str();
    for (int i = 0; i < 5; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(p, &end);
      const char want = i < 4 ? ',' : '\0';
      if (end == p || *end != want || !std::isfinite(v[i]))
        throw InputError(path + ":" + std::to_string(n) +
                         ": expected 5 numbers time_s,x,y,z,yaw_rad, got '" + line + "'");
      p = end + (i < 4 ? 1 : 0);
    }
    if (!rows.empty() && v[0] < rows.back().time_s)
      throw InputError(path + ":" + std::to_string(n) + ": time_s goes back (" + fmt(v[0]) +
                       " after " + fmt(rows.back().time_s) + ")");
    rows.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3]), v[4]});
  }
  if (rows.empty()) throw InputError(path + ": no rows");
  return rows;
}

// x's pixel column (or y's row) range [lo, hi) of a world interval on the plan.
cv::Rect pixelRect(const TopView& v, double x0, double y0, double x1, double y1) {
  const cv::Point a = v.px(x0, y1), b = v.px(x1, y0);
  return cv::Rect(a, b);
}

}  // namespace

struct TrialReplay::Impl {
  ReplayConfig config;
  std::string dir, trial_file;
  Json trial;
  std::vector<ReplayPose> traj;
  scenarios::Scenario scenario;
  scenarios::LoadedWorld world;
  double ceiling_m = 2.25, band_floor_m = 0.5;
  TopView view;
  cv::Mat plan;
  ColourView colour_view;
  std::unique_ptr<SimulatedRgbdCamera> camera;
  Frame frame;
  std::vector<ReplayObject> objects;
  std::vector<ReplayCheckpoint> checkpoints;
  std::vector<std::string> warnings;
  int camera_scale = 1;
  cv::Size canvas;
  cv::Rect camera_rect;
  int cached_checkpoint = -2;  // Index of the layer in `layer`; -1: no checkpoint yet.
  cv::Mat layer;
  int loads = 0;
  double from_s = 0, to_s = 0;

  void readTrial() {
    trial_file = (fs::path(dir) / "trial.json").string();
    if (!fs::is_directory(dir)) throw InputError(dir + ": not a folder (expected a trial folder)");
    if (!fs::exists(trial_file))
      throw InputError(trial_file + ": missing (not a trial folder, or the trial is unfinished)");
    trial = readJson(trial_file);
    if (!trial.is_object()) throw InputError(trial_file + ": expected a JSON object");
    traj = readTrajectory((fs::path(dir) / "trajectory.csv").string());
  }

  void loadScenario() {
    std::string path = config.scenario_path;
    if (path.empty()) {
      const Json& p = member(trial, "scenario_path", trial_file, "scenario_path");
      if (!p.is_string() || p.get<std::string>().empty())
        throw InputError(trial_file + ": scenario_path: expected the scenario file's path");
      path = p.get<std::string>();
      if (!fs::exists(path))
        throw InputError(trial_file + ": scenario_path: '" + path +
                         "' cannot be found (a relative path is taken from the current folder); "
                         "give the scenario file with --scenario FILE");
    } else if (!fs::exists(path)) {
      throw InputError("--scenario: '" + path + "' cannot be found");
    }
    scenario = scenarios::loadScenario(path);
    if (trial.contains("mission_s"))
      scenario.mission_s = number(trial["mission_s"], trial_file, "mission_s");
    planners::PlannerConfig planner_config = scenario.plannerConfig();
    const std::string planner = trial.contains("planner") && trial["planner"].is_string()
                                    ? trial["planner"].get<std::string>()
                                    : std::string();
    bool planner_known = true;
    try {
      planner_config = planners::plannerConfigFor(planner, scenario.plannerConfig());
    } catch (const InputError&) {
      planner_known = false;  // A plugin's planner, not loaded here.
    }
    ceiling_m = planner_config.ceiling_m;
    band_floor_m = planner_config.floor_m;

    // The resolved scenario, as the trial records it (its planner's preset applied).
    if (trial.contains("config")) {
      Json now = configToJson(scenario);
      now["planner"] = configToJson(planner_config);
      Json then = trial["config"];
      if (!planner_known) {
        now.erase("planner");
        then.erase("planner");
      }
      std::vector<std::string> diff;
      jsonDiff(now, then, "", 6, &diff);
      if (!diff.empty()) {
        std::string keys;
        for (const auto& d : diff) keys += (keys.empty() ? "" : ", ") + d;
        warnings.push_back(path + " resolves differently from " + trial_file +
                           " \"config\" (changed file, --set or a sweep variant): " + keys);
      }
    } else {
      warnings.push_back(trial_file + " has no \"config\": the scenario could not be compared");
    }
    world = scenarios::loadWorld(scenario);
    if (trial.contains("world") && trial["world"].contains("triangles") &&
        trial["world"]["triangles"].is_number() &&
        trial["world"]["triangles"].get<size_t>() != world.world_mesh_W.triangles.size())
      warnings.push_back("the world has " + std::to_string(world.world_mesh_W.triangles.size()) +
                         " triangles, the trial's had " + trial["world"]["triangles"].dump());
  }

  void readObjectsAndCheckpoints() {
    const Json& objs = member(trial, "objects", trial_file, "objects");
    if (!objs.is_array()) throw InputError(trial_file + ": objects: expected an array");
    for (size_t i = 0; i < objs.size(); ++i) {
      const std::string f = "objects[" + std::to_string(i) + "]";
      ReplayObject o;
      const Json& id = member(objs[i], "id", trial_file, f + ".id");
      if (!id.is_string()) throw InputError(trial_file + ": " + f + ".id: expected a string");
      o.id = id.get<std::string>();
      const Json& lo = member(objs[i], "gt_box_min", trial_file, f + ".gt_box_min");
      const Json& hi = member(objs[i], "gt_box_max", trial_file, f + ".gt_box_max");
      if (!lo.is_array() || lo.size() != 3 || !hi.is_array() || hi.size() != 3)
        throw InputError(trial_file + ": " + f + ": gt_box_min / gt_box_max: expected [x, y, z]");
      for (int k = 0; k < 3; ++k) {
        o.gt_box_W.min[k] = number(lo[k], trial_file, f + ".gt_box_min");
        o.gt_box_W.max[k] = number(hi[k], trial_file, f + ".gt_box_max");
      }
      objects.push_back(o);
    }
    if (trial.contains("found") && trial["found"].is_array()) {
      for (const Json& fj : trial["found"]) {
        if (!fj.is_object() || !fj.contains("id") || !fj.contains("time_s")) continue;
        for (auto& o : objects)
          if (fj["id"] == o.id && fj["time_s"].is_number()) o.found_s = fj["time_s"].get<double>();
      }
    }
    if (!trial.contains("checkpoints")) return;
    const Json& cps = trial["checkpoints"];
    if (!cps.is_array()) throw InputError(trial_file + ": checkpoints: expected an array");
    std::string missing;
    for (size_t i = 0; i < cps.size(); ++i) {
      const std::string f = "checkpoints[" + std::to_string(i) + "]";
      ReplayCheckpoint c;
      c.time_s =
          number(member(cps[i], "time_s", trial_file, f + ".time_s"), trial_file, f + ".time_s");
      const Json& file = member(cps[i], "file", trial_file, f + ".file");
      if (!file.is_string()) throw InputError(trial_file + ": " + f + ".file: expected a path");
      const fs::path p(file.get<std::string>());
      c.path = p.is_absolute() ? p.string() : (fs::path(dir) / p).string();
      c.exists = fs::exists(c.path);
      if (!c.exists) missing += (missing.empty() ? "" : ", ") + p.string();
      checkpoints.push_back(c);
    }
    if (!missing.empty())
      warnings.push_back("checkpoint files missing (the map shows the latest one there is): " +
                         missing);
  }

  void checkBuild() {
    std::string file_hash = "(none)";
    if (trial.contains("provenance") && trial["provenance"].is_object() &&
        trial["provenance"].contains("git_hash") && trial["provenance"]["git_hash"].is_string())
      file_hash = trial["provenance"]["git_hash"].get<std::string>();
    if (file_hash != OOE_GIT_HASH)
      warnings.push_back("the trial was run by ooe " + file_hash + ", this is ooe " + OOE_GIT_HASH +
                         ": the renderer may differ");
  }

  void layout() {
    plan = renderTopView(scenario, world, config.m_per_px, &view);
    const int cw = scenario.camera.width_px, ch = scenario.camera.height_px;
    camera_scale = std::clamp(plan.rows / ch, 1, kMaxCameraScale);
    camera_rect = cv::Rect(plan.cols, 0, cw * camera_scale, ch * camera_scale);
    int w = plan.cols + camera_rect.width;
    int h = std::max(plan.rows, camera_rect.height) + kCaptionPx;
    canvas = cv::Size(w + (w % 2), h + (h % 2));  // Even sizes: what most video codecs need.
  }

  // The latest readable checkpoint at or before t_s (-1: none yet).
  int checkpointAt(double t_s) const {
    int best = -1;
    for (size_t i = 0; i < checkpoints.size(); ++i)
      if (checkpoints[i].exists && checkpoints[i].time_s <= t_s + kTimeEpsS)
        best = static_cast<int>(i);
    return best;
  }

  // The plan with checkpoint i's map drawn over it: observed columns (a voxel under the ceiling
  // observed), occupied ones (an occupied voxel in the flight band, so the floor does not count),
  // labelled voxels on top.
  const cv::Mat& mapLayer(int i) {
    if (i == cached_checkpoint) return layer;
    cached_checkpoint = i;
    layer = plan.clone();
    if (i < 0) return layer;
    const mapping::SemanticMap map = mapping::SemanticMap::load(checkpoints[i].path);
    ++loads;
    const double r = map.voxelSize();
    const double x1 = view.x0 + plan.cols * view.m_per_px, y0 = view.y1 - plan.rows * view.m_per_px;
    const double z0 = scenario.bounds_min_m[2] - 0.5;
    const mapping::VoxelIndex lo = map.indexOf(Eigen::Vector3d(view.x0, y0, z0));
    const mapping::VoxelIndex hi = map.indexOf(Eigen::Vector3d(x1, view.y1, ceiling_m));
    const Eigen::Vector3i dims = (hi - lo).array() + 1;
    std::vector<uint8_t> cls(static_cast<size_t>(dims.prod()));
    map.voxelClasses(lo, dims, cls.data());
    // Per column: 0 unknown, 1 observed, 2 occupied in the band.
    std::vector<uint8_t> column(static_cast<size_t>(dims.x()) * dims.y(), 0);
    for (int z = 0; z < dims.z(); ++z) {
      const double zc = (lo.z() + z + 0.5) * r;
      if (zc > ceiling_m) break;
      const bool in_band = zc >= band_floor_m;
      for (int y = 0; y < dims.y(); ++y)
        for (int x = 0; x < dims.x(); ++x) {
          const auto c = static_cast<mapping::VoxelClass>(
              cls[(static_cast<size_t>(z) * dims.y() + y) * dims.x() + x]);
          uint8_t& col = column[static_cast<size_t>(y) * dims.x() + x];
          if (c == mapping::VoxelClass::kOccupied && in_band)
            col = 2;
          else if (c != mapping::VoxelClass::kUnknown && col == 0)
            col = 1;
        }
    }
    for (int row = 0; row < layer.rows; ++row) {
      const double y = view.y1 - (row + 0.5) * view.m_per_px;
      const int iy = static_cast<int>(std::floor(y / r)) - lo.y();
      if (iy < 0 || iy >= dims.y()) continue;
      for (int colx = 0; colx < layer.cols; ++colx) {
        const double x = view.x0 + (colx + 0.5) * view.m_per_px;
        const int ix = static_cast<int>(std::floor(x / r)) - lo.x();
        if (ix < 0 || ix >= dims.x()) continue;
        const uint8_t s = column[static_cast<size_t>(iy) * dims.x() + ix];
        if (s == 0) continue;
        cv::Vec3b& p = layer.at<cv::Vec3b>(row, colx);
        const cv::Vec3b tint = s == 2 ? kReplayOccupiedBgr : kReplayFreeBgr;
        const double a = s == 2 ? 0.75 : 0.6;  // Enough of the plan left to see the walls.
        for (int k = 0; k < 3; ++k)
          p[k] = static_cast<uint8_t>(std::lround((1 - a) * p[k] + a * tint[k]));
      }
    }
    const cv::Rect all(0, 0, layer.cols, layer.rows);
    for (const auto& v : map.labelledVoxels()) {
      const Eigen::Vector3d c = v.center_W;
      const cv::Rect px =
          pixelRect(view, c.x() - r / 2, c.y() - r / 2, c.x() + r / 2, c.y() + r / 2) & all;
      if (px.area() > 0) layer(px).setTo(cv::Scalar(kReplayLabelledBgr));
    }
    return layer;
  }

  cv::Mat render(double t_s) {
    if (!(t_s >= traj.front().time_s - kTimeEpsS && t_s <= traj.back().time_s + kTimeEpsS))
      throw InputError("frame time " + fmt(t_s) + " s is outside the trial (" +
                       fmt(traj.front().time_s) + " .. " + fmt(traj.back().time_s) + " s)");
    cv::Mat out(canvas, CV_8UC3, cv::Scalar(40, 40, 40));
    const int cp = checkpointAt(t_s);
    cv::Mat top = out(cv::Rect(0, 0, plan.cols, plan.rows));
    mapLayer(cp).copyTo(top);
    const ReplayPose pose = poseAt(t_s);
    const double m = view.m_per_px;

    // The path flown up to t_s.
    std::vector<cv::Point> path;
    for (const auto& p : traj) {
      if (p.time_s > t_s) break;
      path.push_back(view.px(p.position_W.x(), p.position_W.y()));
    }
    path.push_back(view.px(pose.position_W.x(), pose.position_W.y()));
    const int path_px = std::max(1, static_cast<int>(std::lround(0.06 / m)));
    cv::polylines(top, path, false, cv::Scalar(kReplayPathBgr), path_px, cv::LINE_AA);

    // People: red until found, then green.
    int found = 0;
    const int box_px = std::max(2, static_cast<int>(std::lround(0.08 / m)));
    for (const auto& o : objects) {
      const bool is_found = o.found_s && *o.found_s <= t_s + kTimeEpsS;
      found += is_found;
      cv::rectangle(top, view.px(o.gt_box_W.min.x(), o.gt_box_W.max.y()),
                    view.px(o.gt_box_W.max.x(), o.gt_box_W.min.y()),
                    cv::Scalar(is_found ? kReplayFoundBgr : kReplayNotFoundBgr), box_px);
    }

    // The vehicle: a disk with a line along its heading.
    const cv::Point c = view.px(pose.position_W.x(), pose.position_W.y());
    const int radius = std::max(3, static_cast<int>(std::lround(0.2 / m)));
    const cv::Point head = view.px(pose.position_W.x() + 0.6 * std::cos(pose.yaw_rad),
                                   pose.position_W.y() + 0.6 * std::sin(pose.yaw_rad));
    cv::line(top, c, head, cv::Scalar(0, 0, 0), std::max(2, path_px), cv::LINE_AA);
    cv::circle(top, c, radius, cv::Scalar(kReplayVehicleBgr), cv::FILLED, cv::LINE_8);
    cv::circle(top, c, radius, cv::Scalar(0, 0, 0), 1, cv::LINE_8);

    // The camera at that pose, by the trial's own camera model.
    camera->capture(poseFromXyzYaw(pose.position_W, pose.yaw_rad), t_s, &frame);
    const int W = frame.rgb.width(), H = frame.rgb.height();
    cv::Mat rgb(H, W, CV_8UC3);
    for (int r = 0; r < H; ++r) {
      const Rgb8* src = frame.rgb.data() + static_cast<size_t>(r) * W;
      cv::Vec3b* dst = rgb.ptr<cv::Vec3b>(r);
      for (int k = 0; k < W; ++k) dst[k] = cv::Vec3b(src[k].b, src[k].g, src[k].r);
    }
    cv::resize(rgb, out(camera_rect), camera_rect.size(), 0, 0, cv::INTER_NEAREST);

    char caption[160];
    if (cp >= 0)
      std::snprintf(caption, sizeof(caption), "t = %.1f s   found %d / %zu   map at %.0f s", t_s,
                    found, objects.size(), checkpoints[cp].time_s);
    else
      std::snprintf(caption, sizeof(caption), "t = %.1f s   found %d / %zu   no map yet", t_s,
                    found, objects.size());
    cv::putText(out, caption, cv::Point(6, out.rows - 8), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    return out;
  }

  ReplayPose poseAt(double t_s) const {
    if (t_s <= traj.front().time_s) return traj.front();
    if (t_s >= traj.back().time_s) return traj.back();
    const auto it = std::upper_bound(traj.begin(), traj.end(), t_s,
                                     [](double t, const ReplayPose& p) { return t < p.time_s; });
    const ReplayPose& b = *it;
    const ReplayPose& a = *(it - 1);
    if (t_s == a.time_s || b.time_s <= a.time_s) return a;
    const double f = (t_s - a.time_s) / (b.time_s - a.time_s);
    ReplayPose p;
    p.time_s = t_s;
    p.position_W = a.position_W + f * (b.position_W - a.position_W);
    const double dyaw = std::remainder(b.yaw_rad - a.yaw_rad, 2 * M_PI);
    p.yaw_rad = a.yaw_rad + f * dyaw;
    return p;
  }
};

TrialReplay::TrialReplay(const std::string& trial_dir, const ReplayConfig& config)
    : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("replay: " + why);
  Impl& m = *impl_;
  m.config = config;
  m.dir = trial_dir;
  m.readTrial();
  m.checkBuild();
  m.loadScenario();
  m.readObjectsAndCheckpoints();
  const double start = m.traj.front().time_s, end = m.traj.back().time_s;
  m.from_s = config.from_s.value_or(start);
  m.to_s = config.to_s.value_or(end);
  if (m.from_s < start - kTimeEpsS || m.from_s > end + kTimeEpsS)
    throw InputError("from_s (--from): " + fmt(m.from_s) + " s is outside the trial (" +
                     fmt(start) + " .. " + fmt(end) + " s, " + trial_dir + "/trajectory.csv)");
  if (m.to_s < m.from_s || m.to_s > end + kTimeEpsS)
    throw InputError("to_s (--to): " + fmt(m.to_s) + " s is outside " + fmt(m.from_s) + " .. " +
                     fmt(end) + " s (" + trial_dir + "/trajectory.csv)");
  m.layout();
  // Seed 1: the depth noise it draws is never shown.
  m.camera = std::make_unique<SimulatedRgbdCamera>(m.world, m.scenario, 1, m.colour_view);
}

TrialReplay::~TrialReplay() = default;

const std::vector<std::string>& TrialReplay::warnings() const { return impl_->warnings; }
double TrialReplay::startS() const { return impl_->traj.front().time_s; }
double TrialReplay::endS() const { return impl_->traj.back().time_s; }
const TopView& TrialReplay::topView() const { return impl_->view; }
cv::Rect TrialReplay::cameraRect() const { return impl_->camera_rect; }
int TrialReplay::cameraScale() const { return impl_->camera_scale; }
int TrialReplay::checkpointLoads() const { return impl_->loads; }
ReplayPose TrialReplay::poseAt(double t_s) const { return impl_->poseAt(t_s); }
cv::Mat TrialReplay::frame(double t_s) { return impl_->render(t_s); }

std::vector<double> TrialReplay::frameTimes() const {
  const Impl& m = *impl_;
  const double step = m.config.speed_x / m.config.fps;
  const long n = std::lround(std::floor((m.to_s - m.from_s) / step + 1e-9)) + 1;
  std::vector<double> t(static_cast<size_t>(n));
  for (long k = 0; k < n; ++k) t[k] = m.from_s + static_cast<double>(k) * step;
  return t;
}

void TrialReplay::writeFrame(double t_s, const std::string& png_path) {
  const cv::Mat img = frame(t_s);
  const fs::path parent = fs::path(png_path).parent_path();
  if (!parent.empty()) createDirectories(parent.string());
  // One frame, often kept (docs, reports): worth the smallest file.
  if (!cv::imwrite(png_path, img, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    throw OutputError("cannot write " + png_path);
}

namespace {

// Progress on stderr: a bar redrawn on a terminal, else a line per 10 %.
class ReplayProgress {
 public:
  ReplayProgress(bool on, size_t total) : on_(on), total_(total), tty_(::isatty(2) != 0) {}
  void update(size_t done) {
    if (!on_ || total_ == 0) return;
    const int pct = static_cast<int>(100 * done / total_);
    if (tty_) {
      const int bar = pct * 30 / 100;
      std::fprintf(stderr, "\rreplay [%.*s%*s] %3d %% %zu / %zu frames", bar,
                   "##############################", 30 - bar, "", pct, done, total_);
      if (done == total_) std::fprintf(stderr, "\n");
    } else if (pct / 10 > last_decile_ || done == total_) {
      last_decile_ = pct / 10;
      std::fprintf(stderr, "replay: %d %% (%zu / %zu frames)\n", pct, done, total_);
    }
  }

 private:
  bool on_;
  size_t total_;
  bool tty_;
  int last_decile_ = 0;
};

}  // namespace

ReplayOutput TrialReplay::writeVideo(const std::string& out_path) {
  const auto wall0 = std::chrono::steady_clock::now();
  const fs::path out(out_path);
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".mp4" && ext != ".avi")
    throw InputError("--out: '" + out_path + "': must end in .mp4 or .avi");
  if (!out.parent_path().empty()) createDirectories(out.parent_path().string());
  const std::vector<double> times = frameTimes();
  ReplayProgress progress(impl_->config.progress, times.size());
  ReplayOutput result;
  cv::VideoWriter writer;
  if (!impl_->config.png_sequence) {
    const int fourcc = ext == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                     : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    writer.open(out_path, fourcc, impl_->config.fps, impl_->canvas, true);
  }
  if (writer.isOpened()) {
    result.path = out_path;
    result.video = true;
    for (size_t i = 0; i < times.size(); ++i) {
      writer.write(frame(times[i]));
      progress.update(i + 1);
    }
    writer.release();
    if (!fs::exists(out_path) || fs::file_size(out_path) == 0)
      throw OutputError("cannot write " + out_path + " (the video writer wrote nothing)");
  } else {
    const fs::path folder = out.parent_path() / (out.stem().string() + "_frames");
    createDirectories(folder.string());
    for (const auto& e : fs::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png") fs::remove(e.path());
    }
    result.path = folder.string() + "/";
    for (size_t i = 0; i < times.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%06zu.png", i);
      const std::string p = (folder / name).string();
      if (!cv::imwrite(p, frame(times[i]))) throw OutputError("cannot write " + p);
      progress.update(i + 1);
    }
  }
  result.frames = static_cast<int>(times.size());
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace ooe::runner
