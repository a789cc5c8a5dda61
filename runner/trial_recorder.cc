#include "ooe/runner/trial_recorder.h"

#include <cstdio>
#include <utility>

#include "ooe/common/status.h"
#include "ooe/runner/io.h"

namespace ooe::runner {

CoverageMeter::CoverageMeter(const std::vector<Eigen::Vector3i>& voxels) {
  if (voxels.empty()) return;
  Eigen::Vector3i hi = voxels.front();
  lo_ = hi;
  for (const Eigen::Vector3i& v : voxels) {
    lo_ = lo_.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  dims_ = hi - lo_ + Eigen::Vector3i::Ones();
  offsets_.reserve(voxels.size());
  for (const Eigen::Vector3i& v : voxels) {
    const Eigen::Vector3i l = v - lo_;
    offsets_.push_back((static_cast<size_t>(l.z()) * dims_.y() + l.y()) * dims_.x() + l.x());
  }
}

double CoverageMeter::measure(const mapping::SemanticMap& map) {
  if (offsets_.empty()) return 0.0;
  classes_.resize(static_cast<size_t>(dims_.prod()));
  map.voxelClasses(lo_, dims_, classes_.data());
  int64_t seen = 0;
  const uint8_t unknown = static_cast<uint8_t>(mapping::VoxelClass::kUnknown);
  for (const size_t o : offsets_) seen += classes_[o] != unknown;
  return static_cast<double>(seen) / static_cast<double>(offsets_.size());
}

TrialRecorder::TrialRecorder(std::string out_dir, bool write_checkpoints, CoverageMeter coverage)
    : out_dir_(std::move(out_dir)),
      write_checkpoints_(write_checkpoints),
      coverage_(std::move(coverage)) {
  trajectory_ << "time_s,x,y,z,yaw_rad\n";
  steps_ << "time_s,samples,nodes,best_value,gain_expl,gain_obj,action,waypoints,goal_x,goal_y,"
            "goal_z,goal_yaw,time_ms\n";
}

void TrialRecorder::pose(double t_s, const Eigen::Vector3d& p_W, double yaw_rad) {
  char line[256];
  std::snprintf(line, sizeof(line), "%.2f,%.4f,%.4f,%.4f,%.4f\n", t_s, p_W.x(), p_W.y(), p_W.z(),
                yaw_rad);
  trajectory_ << line;
}

void TrialRecorder::collision(double t_s, const Eigen::Vector3d& p_W, double yaw_rad) {
  char line[256];
  std::snprintf(line, sizeof(line), "%.3f,%.4f,%.4f,%.4f,%.4f\n", t_s, p_W.x(), p_W.y(), p_W.z(),
                yaw_rad);
  trajectory_ << line;
}

void TrialRecorder::plannerStep(double t_s, const planners::Viewpoint& current,
                                const planners::PlanResult& plan) {
  const planners::Viewpoint& goal =
      plan.segment.waypoints.empty() ? current : plan.segment.waypoints.back();
  char line[256];
  std::snprintf(line, sizeof(line), "%.2f,%d,%d,%.6g,%.6g,%.6g,%s,%zu,%.4f,%.4f,%.4f,%.4f,%.3f\n",
                t_s, plan.stats.samples_drawn, plan.stats.nodes_in_tree, plan.stats.best_value,
                plan.stats.best_gain_expl, plan.stats.best_gain_obj,
                plan.stats.action.empty() ? "-" : plan.stats.action.c_str(),
                plan.segment.waypoints.size(), goal.position.x(), goal.position.y(),
                goal.position.z(), goal.yaw_rad, plan.stats.time_ms);
  steps_ << line;
}

void TrialRecorder::checkpoint(double t_s, const mapping::SemanticMap& map, TrialResult* r) {
  if (!write_checkpoints_) return;
  const std::string rel = checkpointName(t_s, &last_checkpoint_ms_);
  const Status st = map.save(out_dir_ + "/" + rel);
  if (!st.ok()) throw OutputError("checkpoint " + rel + ": " + st.message());
  r->checkpoint_times_s.push_back(t_s);
  r->checkpoint_files.push_back(rel);
  r->checkpoint_coverage.push_back(coverage_.measure(map));
  r->checkpoint_path_length_m.push_back(r->path_length_m);
  int surface = 0, frontier = 0;
  for (const mapping::LabelledVoxel& v : map.labelledVoxels()) (v.frontier ? frontier : surface)++;
  r->checkpoint_labelled_surface.push_back(surface);
  r->checkpoint_labelled_frontier.push_back(frontier);
}

void TrialRecorder::writeCsv() const {
  writeFileAtomic(out_dir_ + "/trajectory.csv", trajectory_.str());
  writeFileAtomic(out_dir_ + "/planner_steps.csv", steps_.str());
}

}  // namespace ooe::runner
