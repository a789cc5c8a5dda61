#pragma once
// What a trial records besides trial.json: trajectory.csv (the poses), planner_steps.csv (one row
// per planning step) and the checkpoints (the map files and, per checkpoint, its time, coverage
// and labelled voxel counts in the TrialResult). Formats: docs/results-format.md.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/trial.h"

namespace ooe::runner {

// The observed fraction of a fixed set of voxels (a trial's explorable free volume,
// sim/free_space.h): voxels the map holds as anything but kUnknown.
class CoverageMeter {
 public:
  explicit CoverageMeter(const std::vector<Eigen::Vector3i>& voxels);

  int64_t voxels() const { return static_cast<int64_t>(offsets_.size()); }
  // 0 for no voxels.
  double measure(const mapping::SemanticMap& map);

 private:
  // The classes are read a block at a time over the voxels' bounding box (one hashed lookup per
  // voxel cost 5 ms a checkpoint), then looked up by offset.
  Eigen::Vector3i lo_ = Eigen::Vector3i::Zero(), dims_ = Eigen::Vector3i::Zero();
  std::vector<size_t> offsets_;
  std::vector<uint8_t> classes_;  // The block, reused.
};

class TrialRecorder {
 public:
  // Writes into out_dir (created by the caller, with checkpoints/ when write_checkpoints).
  // write_checkpoints off: checkpoint() records nothing (benchmarks that time the loop alone).
  TrialRecorder(std::string out_dir, bool write_checkpoints, CoverageMeter coverage);

  // A trajectory.csv row, the vehicle at p_W with yaw at t_s.
  void pose(double t_s, const Eigen::Vector3d& p_W, double yaw_rad);
  // The last trajectory.csv row of a collided trial: where and when (to the millisecond) it hit.
  void collision(double t_s, const Eigen::Vector3d& p_W, double yaw_rad);
  // A planner_steps.csv row: the step at t_s from `current`, with its chosen segment's goal
  // (`current` for an empty segment).
  void plannerStep(double t_s, const planners::Viewpoint& current,
                   const planners::PlanResult& plan);
  // Saves the map to the checkpoint's file (checkpointName) and appends the checkpoint's time,
  // file, coverage, path flown so far (r->path_length_m) and labelled surface / frontier counts
  // to *r. Throws OutputError when the file
  // cannot be written.
  void checkpoint(double t_s, const mapping::SemanticMap& map, TrialResult* r);
  // The map's coverage now.
  double coverage(const mapping::SemanticMap& map) { return coverage_.measure(map); }
  int64_t explorableVoxels() const { return coverage_.voxels(); }
  // trajectory.csv and planner_steps.csv, each written atomically.
  void writeCsv() const;

 private:
  std::string out_dir_;
  bool write_checkpoints_;
  CoverageMeter coverage_;
  std::ostringstream trajectory_, steps_;
  long last_checkpoint_ms_ = -1;  // checkpointName() of the previous checkpoint.
};

}  // namespace ooe::runner
