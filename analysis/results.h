#pragma once
// Reading a results folder (docs/results-format.md): trial.json files found recursively, in sorted
// order, so every output of `ooe analyze` is deterministic. Failed trials are kept (counted and
// listed) but carry no times.

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"

namespace ooe::analysis {

struct ObjectInfo {
  std::string id;       // "person_0".
  std::string cls;      // Class name, "person".
  int class_id = 0;     // Class index as the map labels it.
  AlignedBox gt_box_W;  // Ground-truth box used for scoring.
};

struct FoundEntry {
  std::string id;
  std::optional<double> time_s;         // Empty: never found (or detected).
  std::optional<double> path_length_m;  // found[] only: path flown when found; empty: not recorded.
};

struct CheckpointRef {
  double time_s = 0;
  std::string file;                // Relative to the trial folder, as written in trial.json.
  std::optional<double> coverage;  // Observed fraction of the explorable free volume, [0, 1].
  std::optional<long long> labelled_surface;   // Labelled surface voxels in the map.
  std::optional<long long> labelled_frontier;  // Labelled map-frontier voxels.
  std::optional<double> path_length_m;         // Path flown by time_s [m].
};

// Time at which a trial first reached a coverage level (first checkpoint with coverage >= level).
struct CoverageTime {
  bool known = false;            // trial.json states it (a number, or null for never reached).
  std::optional<double> time_s;  // Empty: never reached (known) or not stated (!known).
};

// trial.json "coverage": the observed fraction of the explorable free volume.
struct CoverageSummary {
  std::optional<long long> explorable_voxels;  // Free voxels the vehicle could observe.
  std::optional<double> voxel_size_m;          // Voxel edge used to count them [m].
  std::optional<double> ceiling_m;             // Height above which volume does not count [m].
  std::optional<double> final;                 // Coverage at the last checkpoint, [0, 1].
  CoverageTime time_to_50, time_to_90;         // First reaching 50 % and 90 % coverage.
};

// trial.json "planner_stats" (every key optional for the reader).
struct TrialPlannerStats {
  std::optional<long long> steps;                   // Planning steps.
  std::optional<long long> steps_with_object_gain;  // Steps whose chosen node had g_obj > 0.
  std::optional<double> object_gain_share;          // steps_with_object_gain / steps, [0, 1].
  std::map<std::string, long long> actions;         // Steps per action (tree, rotate, ...).
};

struct TrialRecord {
  std::string path;  // trial.json path.
  std::string dir;   // Its folder (checkpoints and trajectory.csv are relative to it).
  std::string scenario;
  std::string variant;  // The sweep variant ("" when none, or not recorded).
  std::string planner;
  long long seed = 0;
  std::string status;  // completed | collided | exhausted | failed.
  std::string message;
  double mission_s = 0;
  double sim_time_s = 0;
  double path_length_m = 0;
  int found_min_voxels = 20;
  double checkpoint_period_s = 0;  // config.checkpoint_period_s; 0: not recorded.
  std::vector<ObjectInfo> objects;
  std::optional<AlignedBox> world_extent_W;   // trial.json world.extent_min_m / _max_m.
  std::optional<AlignedBox> bounds_W;         // config.bounds_min_m / _max_m.
  std::vector<FoundEntry> found;              // Online, every frame.
  std::vector<FoundEntry> found_checkpoints;  // At checkpoints (the paper's offline method).
  // First frame whose detections reported each object; empty unless records_first_detections.
  std::vector<FoundEntry> first_detections;
  bool records_first_detections = false;    // trial.json has "first_detections" (newer runners).
  std::vector<CheckpointRef> checkpoints;   // Sorted by time.
  std::optional<CoverageSummary> coverage;  // Empty: trial.json has no "coverage".
  TrialPlannerStats planner_stats;
  nlohmann::json provenance;  // As written by the runner (may be null).

  bool failed() const { return status == "failed"; }
  // Coverage is recorded: the "coverage" block or a checkpoint with "coverage".
  bool hasCoverage() const;
};

// Parses one trial.json. Throws InputError naming the file and the field for malformed content.
TrialRecord readTrial(const std::string& path);

// All trial.json under dir (dir itself included), sorted by path. Throws InputError if dir does not
// exist.
std::vector<std::string> findTrialFiles(const std::string& dir);

// readTrial() on every findTrialFiles(dir). Throws InputError when there is none.
std::vector<TrialRecord> readResults(const std::string& dir);

// The sweep's manifest.json, or null when absent.
nlohmann::json readManifest(const std::string& dir);

// Trajectory samples from trajectory.csv (time_s,x,y,z,yaw_rad; header line optional).
struct TrajectorySample {
  double time_s = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0;
};
std::vector<TrajectorySample> readTrajectory(const std::string& path);

}  // namespace ooe::analysis
