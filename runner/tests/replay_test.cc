// `ooe replay` on a short small-maze trial run here: the frames of a window, the vehicle where
// trajectory.csv has it, people green only from their found time, the camera half the same
// pixels as a direct render at that pose, the PNG sequence, and what it says about a trial it
// cannot reproduce.
#include "ooe/runner/replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/common/status.h"
#include "ooe/runner/io.h"
#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/renderer.h"

namespace ooe::runner::replay_test {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(OOE_SOURCE_DIR) + "/scenarios/small_maze.yaml";

using testutil::TempDir;

// trajectory.csv rows as the trial wrote them.
std::vector<ReplayPose> csvRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<ReplayPose> rows;
  while (std::getline(in, line)) {
    ReplayPose p;
    char c;
    std::istringstream s(line);
    s >> p.time_s >> c >> p.position_W.x() >> c >> p.position_W.y() >> c >> p.position_W.z() >> c >>
        p.yaw_rad;
    rows.push_back(p);
  }
  return rows;
}

const ReplayPose& rowAt(const std::vector<ReplayPose>& rows, double t_s) {
  for (const auto& r : rows)
    if (std::abs(r.time_s - t_s) < 1e-6) return r;
  ADD_FAILURE() << "no trajectory row at " << t_s;
  return rows.front();
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// One 20 s trial of `ours` on the small maze, checkpoints every 5 s (a scenario file of its own,
// so the trial's config is the file's); a person's found time set in its trial.json when none
// was found that early (replay only reads it).
class ReplayTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir("ooe_replay_test");
    dir_ = *tmp_ / "trial";
    scenario_ = *tmp_ / "small_maze_5s.yaml";
    std::string yaml = readAll(kScenario);
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"mission_s: 120.0", "mission_s: 20.0"},
          {"checkpoint_period_s: 30.0", "checkpoint_period_s: 5.0"}}) {
      const size_t at = yaml.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      yaml.replace(at, from.size(), to);
    }
    std::ofstream(scenario_) << yaml;
    const scenarios::Scenario sc = scenarios::loadScenario(scenario_);
    ASSERT_EQ(sc.checkpoint_period_s, 5.0);
    const TrialResult r = Trial(sc, "ours", 1).run(dir_);
    ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
    Json j = readJson(dir_ + "/trial.json");
    if (j["found"][0]["time_s"].is_null()) {
      j["found"][0]["time_s"] = 8.0;
      writeJsonAtomic(dir_ + "/trial.json", j);
    }
    found_s_ = j["found"][0]["time_s"].get<double>();
  }
  static void TearDownTestSuite() { delete tmp_; }

  static TempDir* tmp_;
  static std::string dir_, scenario_;
  static double found_s_;
};

TempDir* ReplayTest::tmp_ = nullptr;
std::string ReplayTest::dir_, ReplayTest::scenario_;
double ReplayTest::found_s_ = 0;

TEST_F(ReplayTest, WritesOneFramePerStepOfTheWindow) {
  ReplayConfig c;
  c.speed_x = 2;
  c.fps = 5;
  c.from_s = 1;
  c.to_s = 7;
  c.png_sequence = true;
  TrialReplay replay(dir_, c);
  // 1, 1.4, ..., 7: (7 - 1) / (2 / 5) + 1.
  ASSERT_EQ(replay.frameTimes().size(), 16u);
  EXPECT_DOUBLE_EQ(replay.frameTimes().back(), 7.0);
  const ReplayOutput out = replay.writeVideo(*tmp_ / "v/window.mp4");
  EXPECT_FALSE(out.video);
  EXPECT_EQ(out.frames, 16);
  EXPECT_EQ(out.path, *tmp_ / "v/window_frames/");
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out.path)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 16);
  const cv::Mat first = cv::imread(out.path + "frame_000000.png");
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.cols % 2, 0);
  EXPECT_EQ(first.rows % 2, 0);
  // Once per checkpoint shown, not once per frame: 5 s is the only one in [1, 7].
  EXPECT_EQ(replay.checkpointLoads(), 1);

  // A shorter sequence into the same folder leaves no frames of the longer one.
  c.to_s = 3;
  TrialReplay shorter(dir_, c);
  EXPECT_EQ(shorter.writeVideo(*tmp_ / "v/window.mp4").frames, 6);
  pngs = 0;
  for (const auto& e : fs::directory_iterator(out.path)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 6);
}

TEST_F(ReplayTest, VideoHasTheFramesOfTheWindow) {
  ReplayConfig c;
  c.speed_x = 4;
  c.fps = 5;
  c.to_s = 8;
  TrialReplay replay(dir_, c);
  for (const char* name : {"w.avi", "w.mp4"}) {
    const ReplayOutput out = replay.writeVideo(*tmp_ / name);
    EXPECT_EQ(out.frames, 11) << name;
    if (!out.video) {  // No codec on this host: the PNG fallback, as asked.
      EXPECT_TRUE(fs::exists(out.path + "frame_000010.png")) << name;
      continue;
    }
    cv::VideoCapture cap(out.path);
    if (!cap.isOpened()) continue;  // Written, but no reader for it here.
    int n = 0;
    for (cv::Mat f; cap.read(f);) ++n;
    EXPECT_EQ(n, 11) << name;
  }
  EXPECT_THROW(replay.writeVideo(*tmp_ / "w.mkv"), InputError);
}

TEST_F(ReplayTest, VehicleIsDrawnAtItsTrajectoryPosition) {
  TrialReplay replay(dir_, {});
  const auto rows = csvRows(dir_ + "/trajectory.csv");
  for (double t : {0.0, 4.0, 11.0, replay.endS()}) {
    const ReplayPose& p = rowAt(rows, t);
    const cv::Mat f = replay.frame(t);
    const cv::Point px = replay.topView().px(p.position_W.x(), p.position_W.y());
    EXPECT_EQ(f.at<cv::Vec3b>(px), kReplayVehicleBgr) << "t = " << t;
    EXPECT_EQ(replay.poseAt(t).position_W, p.position_W);
  }
  // Between rows: linear.
  const ReplayPose a = rowAt(rows, 4.0), b = rowAt(rows, 4.1);
  EXPECT_TRUE(replay.poseAt(4.05).position_W.isApprox(0.5 * (a.position_W + b.position_W), 1e-12));
  EXPECT_THROW(replay.frame(replay.endS() + 1), InputError);
}

TEST_F(ReplayTest, PersonTurnsGreenOnlyFromItsFoundTime) {
  TrialReplay replay(dir_, {});
  const Json j = readJson(dir_ + "/trial.json");
  const Json& o = j["objects"][0];
  const double x = o["gt_box_min"][0].get<double>(), y = o["gt_box_max"][1].get<double>();
  const cv::Point corner = replay.topView().px(x, y);
  for (double t : {found_s_ - 1.0, found_s_ - 0.1, found_s_, found_s_ + 0.1, replay.endS()}) {
    if (t < 0 || t > replay.endS()) continue;
    const ReplayPose p = replay.poseAt(t);
    ASSERT_GT(std::hypot(p.position_W.x() - x, p.position_W.y() - y), 0.5) << "vehicle on it";
    EXPECT_EQ(replay.frame(t).at<cv::Vec3b>(corner),
              t >= found_s_ ? kReplayFoundBgr : kReplayNotFoundBgr)
        << "t = " << t << ", found at " << found_s_;
  }
}

TEST_F(ReplayTest, CameraHalfIsTheDirectRenderAtThatPose) {
  TrialReplay replay(dir_, {});
  const auto rows = csvRows(dir_ + "/trajectory.csv");
  const scenarios::Scenario sc = scenarios::loadScenario(scenario_);
  const scenarios::LoadedWorld w = scenarios::loadWorld(sc);
  std::vector<std::pair<sim::TriangleMesh, Rgb8>> objects;
  for (const auto& o : w.objects) objects.emplace_back(o.mesh_W, o.color);
  sim::Renderer renderer(sim::makeScene(w.world_mesh_W, w.world_color, objects), sc.camera,
                         sc.renderer);
  for (double t : {3.0, 12.0}) {
    const ReplayPose& p = rowAt(rows, t);
    const Frame direct =
        renderer.render(poseFromXyzYaw(p.position_W, p.yaw_rad) * sc.camera.T_B_C());
    cv::Mat bgr(direct.rgb.height(), direct.rgb.width(), CV_8UC3);
    for (int r = 0; r < bgr.rows; ++r)
      for (int c = 0; c < bgr.cols; ++c) {
        const Rgb8 v = direct.rgb.at(c, r);
        bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(v.b, v.g, v.r);
      }
    cv::Mat scaled;
    cv::resize(bgr, scaled, replay.cameraRect().size(), 0, 0, cv::INTER_NEAREST);
    const cv::Mat half = replay.frame(t)(replay.cameraRect());
    cv::Mat diff;
    cv::absdiff(half, scaled, diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "t = " << t;
    EXPECT_EQ(replay.cameraRect().width, sc.camera.width_px * replay.cameraScale());
  }
}

TEST_F(ReplayTest, MapGrowsWithTheCheckpoints) {
  TrialReplay replay(dir_, {});
  const TopView& v = replay.topView();
  const auto mapped = [&](const cv::Mat& f) {
    int n = 0;
    const cv::Rect plan(0, 0, replay.cameraRect().x, replay.cameraRect().height);
    for (int r = 0; r < f.rows && r < plan.height; ++r)
      for (int c = 0; c < plan.width; ++c) {
        const cv::Vec3b p = f.at<cv::Vec3b>(r, c);
        n += p == kReplayLabelledBgr || (p[0] > p[2] + 20 && p[0] > 150);  // Pale blue: observed.
      }
    return n;
  };
  (void)v;
  const int before = mapped(replay.frame(4.9));  // No checkpoint yet.
  const int at5 = mapped(replay.frame(5.0));
  const int at15 = mapped(replay.frame(15.0));
  EXPECT_GT(at5, before);
  EXPECT_GT(at15, at5);
  EXPECT_EQ(replay.checkpointLoads(), 2);
  replay.frame(15.5);  // The same checkpoint: not read again.
  EXPECT_EQ(replay.checkpointLoads(), 2);
}

TEST_F(ReplayTest, SaysWhatItCannotReproduce) {
  EXPECT_TRUE(TrialReplay(dir_, {}).warnings().empty());
  const std::string copy = *tmp_ / "changed";
  fs::copy(dir_, copy, fs::copy_options::recursive);
  Json j = readJson(copy + "/trial.json");
  j["config"]["camera"]["h_fov_deg"] = 75.5;
  j["provenance"]["git_hash"] = "0123456789ab";
  writeJsonAtomic(copy + "/trial.json", j);
  fs::remove(copy + "/" + j["checkpoints"][0]["file"].get<std::string>());
  TrialReplay replay(copy, {});
  std::string all;
  for (const auto& w : replay.warnings()) all += w + "\n";
  EXPECT_NE(all.find("camera.h_fov_deg"), std::string::npos) << all;
  EXPECT_NE(all.find("0123456789ab"), std::string::npos) << all;
  EXPECT_NE(all.find(j["checkpoints"][0]["file"].get<std::string>()), std::string::npos) << all;
  // The missing checkpoint's time shows no map; the next one's its own.
  EXPECT_NO_THROW(replay.frame(7.0));
  EXPECT_EQ(replay.checkpointLoads(), 0);
  EXPECT_NO_THROW(replay.frame(10.0));
  EXPECT_EQ(replay.checkpointLoads(), 1);
}

TEST_F(ReplayTest, BadInputNamesTheFileOrField) {
  const auto message = [](const std::string& dir, const ReplayConfig& c) -> std::string {
    try {
      TrialReplay r(dir, c);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(message(*tmp_ / "nowhere", {}).find("not a folder"), std::string::npos);
  fs::create_directories(*tmp_ / "empty");
  EXPECT_NE(message(*tmp_ / "empty", {}).find("trial.json: missing"), std::string::npos);
  ReplayConfig c;
  c.speed_x = 0;
  std::string why;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_EQ(why.rfind("speed_x:", 0), 0u) << why;
  EXPECT_NE(message(dir_, c).find("speed_x"), std::string::npos);
  c = {};
  c.fps = 0;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_EQ(why.rfind("fps:", 0), 0u) << why;
  c = {};
  c.from_s = 1000;
  EXPECT_NE(message(dir_, c).find("from_s"), std::string::npos);
  c = {};
  c.scenario_path = *tmp_ / "missing.yaml";
  EXPECT_NE(message(dir_, c).find("cannot be found"), std::string::npos);
  // A scenario_path that is gone: said, with the way out.
  const std::string moved = *tmp_ / "moved";
  fs::copy(dir_, moved, fs::copy_options::recursive);
  Json j = readJson(moved + "/trial.json");
  j["scenario_path"] = *tmp_ / "gone.yaml";
  writeJsonAtomic(moved + "/trial.json", j);
  const std::string m = message(moved, {});
  EXPECT_NE(m.find("scenario_path"), std::string::npos) << m;
  EXPECT_NE(m.find("--scenario"), std::string::npos) << m;
  c = {};
  c.scenario_path = scenario_;
  EXPECT_EQ(message(moved, c), "(no error)");
}

}  // namespace
}  // namespace ooe::runner::replay_test
