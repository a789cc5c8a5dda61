#pragma once
// The object-search measures of a trial, from what it recorded (docs/results-format.md):
//  - first detection: trial.json first_detections[].time_s, the first camera frame whose
//    detections reported the object (runner/trial.h detectedObject);
//  - detection-to-localization latency: found time (the analysis's, from the checkpoints) minus
//    first detection, for objects both detected and found;
//  - object precision: among the planning steps (planner_steps.csv) whose chosen node had
//    g_obj > 0 while at least one object was not yet found, the share whose goal lies within
//    radius_m (kObjectPrecisionRadiusM) of an object not yet found at that step's time. "Found"
//    is the analysis's found time (found at t when its found time <= t); an object's distance is
//    from the goal to the nearest point of its ground-truth box (0 inside). No such step: no value.
//  - path length to a find: checkpoints[].path_length_m at the found time (a checkpoint time).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ooe/analysis/results.h"
#include "ooe/common/geometry.h"

namespace ooe::analysis {

// Default radius of the object precision [m]: the camera's range d_max (4 m, Table I: the depth
// range the label raycast and g_obj work within) plus 2 m of margin, so a goal this close can
// have the object in sensing range from there or from a short turn or step after it.
inline constexpr double kObjectPrecisionRadiusM = 6.0;

// One planner_steps.csv row, the columns the measures read.
struct PlannerStepRow {
  double time_s = 0;
  double gain_obj = 0;  // g_obj of the chosen node (eq. 4).
  Eigen::Vector3d goal_W = Eigen::Vector3d::Zero();
};

// planner_steps.csv, its columns found by the header's names (time_s, gain_obj, goal_x, goal_y,
// goal_z). Throws InputError naming the file and line for a missing column or a bad number.
std::vector<PlannerStepRow> readPlannerSteps(const std::string& path);

// Distance from p_W to box_W (0 inside or on it).
double distanceToBox(const AlignedBox& box_W, const Eigen::Vector3d& p_W);

struct ObjectPrecision {
  int steps = 0;           // Steps with g_obj > 0 while some object was not yet found.
  int toward_unfound = 0;  // Of those, goals within the radius of an object not yet found.
  // toward_unfound / steps; empty when steps == 0.
  std::optional<double> value() const {
    if (steps == 0) return std::nullopt;
    return static_cast<double>(toward_unfound) / static_cast<double>(steps);
  }
};

// found_times_s: per objects entry, the found time (empty: never found).
ObjectPrecision objectPrecision(const std::vector<PlannerStepRow>& steps,
                                const std::vector<ObjectInfo>& objects,
                                const std::vector<std::optional<double>>& found_times_s,
                                double radius_m = kObjectPrecisionRadiusM);

// Per trial.objects entry, its first_detections time (matched by id); all empty when the trial
// does not record them.
std::vector<std::optional<double>> firstDetectionTimes(const TrialRecord& trial);

// The path flown by time_s: the path_length_m of the checkpoint at time_s (within 1e-6 s); empty
// when no checkpoint is at that time or it does not record one.
std::optional<double> pathLengthAtCheckpoint(const TrialRecord& trial, double time_s);

// Whether some checkpoint of the trial records path_length_m.
bool recordsCheckpointPathLength(const TrialRecord& trial);

}  // namespace ooe::analysis
