#pragma once
// Hand-made results folders for the analysis tests: trial.json + trajectory.csv written by the
// test, following docs/results-format.md.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace ooe::analysis::testing {

// A fresh, empty temporary folder removed at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("ooe_analysis_" + tag + "_" + std::to_string(rd()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string str() const { return path_.string(); }
  std::filesystem::path path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// Two objects, person_0 in box [0,1]x[0,1]x[0,2] and person_1 in [5,6]x[5,6]x[0,2].
inline nlohmann::json trialJson(const std::string& planner, int seed, const std::string& status,
                                std::vector<std::optional<double>> found_cp,
                                double mission_s = 300.0) {
  using nlohmann::json;
  json j = json::object();
  j["format"] = "ooe.trial/1";
  j["scenario"] = "tiny";
  j["planner"] = planner;
  j["seed"] = seed;
  j["status"] = status;
  j["message"] = status == "failed" ? "boom" : "";
  j["provenance"] = {{"version", "0.1.0"}, {"git_hash", "abc123"}, {"host", "testhost"}};
  if (status == "failed") return j;
  j["mission_s"] = mission_s;
  j["sim_time_s"] = mission_s;
  j["path_length_m"] = 100.0;
  j["found_min_voxels"] = 20;
  j["objects"] = json::array({{{"id", "person_0"},
                               {"class", "person"},
                               {"class_id", 0},
                               {"gt_box_min", {0.0, 0.0, 0.0}},
                               {"gt_box_max", {1.0, 1.0, 2.0}}},
                              {{"id", "person_1"},
                               {"class", "person"},
                               {"class_id", 0},
                               {"gt_box_min", {5.0, 5.0, 0.0}},
                               {"gt_box_max", {6.0, 6.0, 2.0}}}});
  json f = json::array();
  for (size_t i = 0; i < found_cp.size(); ++i) {
    f.push_back({{"id", "person_" + std::to_string(i)},
                 {"class", "person"},
                 {"time_s", found_cp[i] ? json(*found_cp[i]) : json(nullptr)}});
  }
  j["found"] = f;
  j["found_checkpoints"] = f;
  j["checkpoints"] = json::array();
  j["collision"] = nullptr;
  return j;
}

// Adds the coverage keys (docs/results-format.md) as the runner writes them: a checkpoint every
// 30 s with coverage[i] (labelled_surface 1000 coverage[i], labelled_frontier i), the "coverage"
// block derived from them (final = last; time_to_50_s / time_to_90_s = first checkpoint with
// coverage >= 0.5 / 0.9, null if never) and planner_stats with object_gain_share (when given).
inline void addCoverage(nlohmann::json& j, const std::vector<double>& coverage,
                        std::optional<double> object_gain_share) {
  using nlohmann::json;
  json cps = json::array();
  json t50 = nullptr, t90 = nullptr;
  for (size_t i = 0; i < coverage.size(); ++i) {
    const int t = 30 * static_cast<int>(i + 1);
    char file[64];
    std::snprintf(file, sizeof(file), "checkpoints/%06d.map", t);
    cps.push_back({{"time_s", static_cast<double>(t)},
                   {"file", file},
                   {"coverage", coverage[i]},
                   {"labelled_surface", static_cast<long long>(std::lround(1000 * coverage[i]))},
                   {"labelled_frontier", static_cast<long long>(i)}});
    if (t50.is_null() && coverage[i] >= 0.5) t50 = static_cast<double>(t);
    if (t90.is_null() && coverage[i] >= 0.9) t90 = static_cast<double>(t);
  }
  j["checkpoints"] = cps;
  j["coverage"] = {{"explorable_voxels", 108234},
                   {"voxel_size_m", 0.2},
                   {"ceiling_m", 2.25},
                   {"final", coverage.empty() ? json(nullptr) : json(coverage.back())},
                   {"time_to_50_s", t50},
                   {"time_to_90_s", t90}};
  json ps = {{"steps", 100}, {"failed_steps", 0}, {"exhausted", j["status"] == "exhausted"}};
  if (object_gain_share) {
    ps["steps_with_object_gain"] = std::lround(100 * *object_gain_share);
    ps["object_gain_share"] = *object_gain_share;
  }
  ps["actions"] = {{"tree", 90}, {"rotate", 6}, {"frontier", 4}, {"backtrack", 0}};
  j["planner_stats"] = ps;
}

// Writes DIR/trials/tiny/[<variant>/]<planner>/<seed>/trial.json and a straight-line
// trajectory.csv.
inline std::filesystem::path writeTrial(const std::filesystem::path& dir, const nlohmann::json& j) {
  const std::string variant = j.value("variant", "");
  const auto folder = dir / "trials" / j["scenario"].get<std::string>() / variant /
                      j["planner"].get<std::string>() / std::to_string(j["seed"].get<int>());
  writeText(folder / "trial.json", j.dump(2));
  std::string traj = "time_s,x,y,z,yaw_rad\n";
  for (int i = 0; i <= 30; ++i) {
    traj += std::to_string(i * 10.0) + "," + std::to_string(0.2 * i) + "," +
            std::to_string(0.1 * i + 0.05 * j["seed"].get<int>()) + ",1.5,0.0\n";
  }
  writeText(folder / "trajectory.csv", traj);
  return folder;
}

}  // namespace ooe::analysis::testing
