#pragma once
// One trial (scenario, planner, seed): the closed loop on simulated time (paper §IV-A protocol).
//
// Loop, at the controller rate (vehicle.controller_rate_hz, step dt):
//   - at a segment end (or at the start) ask the planner for the next segment and turn it into a
//     trajectory (sim::makeTrajectory; its first waypoint is the current pose);
//   - fly one step: sample the trajectory, sweep the collision sphere from the previous position to
//     the new one against the world mesh and every object (a real collision is with anything);
//   - at the camera rate: the sensor's frame at T_W_B(t) (runner/sensor_source.h: the simulated
//     RGB-D camera renders at T_W_B(t) * T_B_C and adds depth noise), detect (and note each
//     object's first detection: detectedObject below), integrate the map, run the Wavefront
//     Raycast (label), test every object online (countLabelled >= n_vox, noting the path flown);
//   - every checkpoint_period_s: save the map to checkpoints/SSSSSS.map (simulated second;
//     SSSSSS_mmm.map off the whole second, checkpointName below) and test every object on it
//     (the paper's offline criterion, also recomputed by `ooe analyze`); record the coverage
//     (observed fraction of the world's explorable free volume, sim/free_space.h: free space in
//     the bounds under the planner's ceiling, reachable from the start) and the labelled surface /
//     map-frontier voxel counts (when the object term can steer). runner/trial_recorder.h keeps
//     these and writes them with trajectory.csv and planner_steps.csv.
// Ends: mission_s reached (completed); a collision (collided, with where and when); the planner
// says kExhausted, or kFailed kMaxConsecutivePlanFailures times in a row (exhausted); all objects
// found when stop_when_all_found (completed). An early end writes one last checkpoint at its time.
// After a kFailed step the vehicle hovers kPlanRetryWaitS (frames keep coming, so the map can
// change) before it asks again.
//
// One master seed: planner, detector and depth noise generators are deriveSeed(seed, "planner" /
// "detector" / "depth_noise"). Wall time is only measured (steady_clock) and reported in `timing`,
// never used for a decision, so the same inputs give byte-identical trial.json (minus timing and
// provenance date/host/cpu), trajectory.csv and checkpoints.

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ooe/common/detection_types.h"
#include "ooe/common/frame.h"
#include "ooe/common/image.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/io.h"
#include "ooe/scenarios/scenario.h"

namespace ooe::runner {

inline constexpr int kMaxConsecutivePlanFailures = 20;
inline constexpr double kPlanRetryWaitS = 0.5;

// Wall time per stage [s]. integrate is the TSDF and the Fig. 2 label update; esdf the ESDF
// updates (esdf_update = on_demand: run before a planning step and before a label() with
// detections, i.e. where the ESDF is read).
struct StageTimes {
  double render = 0, detect = 0, integrate = 0, esdf = 0, label = 0, plan = 0, checkpoint = 0,
         fly = 0;
  double total() const {
    return render + detect + integrate + esdf + label + plan + checkpoint + fly;
  }
};

// How a trial ended (the Ends above); failed: an exception during the loop or the last checkpoint.
enum class TrialStatus { kCompleted, kCollided, kExhausted, kFailed };
// trial.json's status: "completed", "collided", "exhausted" or "failed".
const char* toString(TrialStatus status);
std::ostream& operator<<(std::ostream& os, TrialStatus status);  // toString(); gtest prints it.

struct TrialResult {
  TrialStatus status = TrialStatus::kCompleted;
  std::string message;
  double mission_s = 0;
  double sim_time_s = 0;
  double path_length_m = 0;
  std::vector<std::optional<double>> found_s;             // Per object, online (every frame).
  std::vector<std::optional<double>> found_checkpoint_s;  // Per object, at checkpoints.
  // Per object: the first frame whose detections report it (detectedObject below) [s].
  std::vector<std::optional<double>> first_detection_s;
  // Per object: path_length_m when it was found online (found_s).
  std::vector<std::optional<double>> found_path_length_m;
  bool collided = false;
  double collision_time_s = 0;
  Eigen::Vector3d collision_position_W = Eigen::Vector3d::Zero();
  std::vector<double> checkpoint_times_s;
  std::vector<std::string> checkpoint_files;  // Relative to the trial folder.
  // Per checkpoint: observed fraction of the explorable free volume (sim/free_space.h) and the
  // labelled surface / map-frontier voxels in the map.
  std::vector<double> checkpoint_coverage;
  std::vector<double> checkpoint_path_length_m;  // Per checkpoint: path flown by its time [m].
  std::vector<int> checkpoint_labelled_surface, checkpoint_labelled_frontier;
  int64_t explorable_voxels = 0;       // Ground-truth explorable voxels (the coverage denominator).
  double final_coverage = 0;           // At the end of the trial.
  int steps_with_object_gain = 0;      // Planning steps whose chosen node had g_obj > 0 (eq. 4).
  std::map<std::string, int> actions;  // Planning steps by PlanStats::action.
  int planner_steps = 0, planner_failed_steps = 0, segments = 0, trajectory_fallbacks = 0;
  int brakes = 0;  // Segments cut short by vehicle.brake_on_blocked_path.
  double mean_samples = 0, mean_nodes = 0;
  int frames = 0;
  double wall_s = 0, real_time_factor = 0, peak_rss_mib = 0;
  StageTimes stages;
  Json json;  // The trial.json written.
};

struct TrialOptions {
  std::optional<double> mission_s;  // Overrides the scenario's mission length.
  bool write_checkpoints = true;    // Off only in benchmarks that time the loop alone.
  std::string variant;              // The sweep variant run, recorded in trial.json ("": none).
  // Render colour (and ids of the whole view) whatever the detector reads (ooe.Env's images).
  // Ids then reach past the depth range for every detector, which may change what one reports.
  bool render_rgb = false;
};

class Trial {
 public:
  // Throws InputError for an unknown planner name.
  Trial(const scenarios::Scenario& scenario, const std::string& planner, uint64_t seed,
        TrialOptions options = {});
  // Runs the loop and writes trial.json (last), trajectory.csv, planner_steps.csv and checkpoints/
  // into out_dir. Setup errors (world, detector, renderer) throw; an exception during the loop is
  // recorded as a `failed` trial.json with what was reached.
  TrialResult run(const std::string& out_dir);

 private:
  scenarios::Scenario scenario_;
  std::string planner_;
  uint64_t seed_;
  TrialOptions options_;
};

// One trial as steps, for callers that fly segments of their own (ooe.Env in Python) or watch the
// loop: set up as Trial::run does; advance() runs the loop to the next point where the vehicle
// wants a segment, and submit() gives it one, the trial's own planner's (plan()) or another's.
// Trial::run is `while (advance()) submit(plan()); finish();`. The scenario must outlive it.
class TrialEpisode {
 public:
  // Setup errors throw, as for Trial::run. out_dir "": nothing is written and no checkpoints are
  // taken (the found times online are kept).
  TrialEpisode(const scenarios::Scenario& scenario, const std::string& planner, uint64_t seed,
               TrialOptions options, const std::string& out_dir);
  ~TrialEpisode();
  TrialEpisode(const TrialEpisode&) = delete;
  TrialEpisode& operator=(const TrialEpisode&) = delete;

  // Runs the loop (frames, checkpoints, flight) to the next plan point: true there; false when
  // the trial has ended (mission time, collision, all found, exhausted, an exception: failed).
  bool advance();
  // At a plan point: the trial's planner's step (an exception fails the trial).
  planners::PlanResult plan();
  // At a plan point: the step taken (recorded in planner_steps.csv; its segment is flown from
  // now; kExhausted ends the trial, kFailed hovers kPlanRetryWaitS).
  void submit(const planners::PlanResult& plan);
  // Ends the trial: the last checkpoint, the files (with out_dir), trial.json's Json. Once;
  // later calls return the same result. Before the loop's own end: status as reached, message
  // "ended by its caller at t = ...".
  const TrialResult& finish();

  bool ended() const;
  double timeS() const;                      // Simulated time of the current loop step.
  const Frame& frame() const;                // The last frame (its images are reused by the next).
  const Detections& lastDetections() const;  // The last frame's.
  planners::Viewpoint current() const;       // The vehicle's pose.
  const mapping::SemanticMap& map() const;
  const TrialResult& result() const;  // So far.
  const scenarios::Scenario& scenario() const;
  const scenarios::LoadedWorld& world() const;
  double coverage();  // Observed share of the explorable free volume now.
  // Brings the map's ESDF up to date now (a planning step does it first; readers between steps
  // may want it sooner).
  void updateEsdf();

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// Scenario-level trial.json keys (scenario, objects, found with null times, config ...), the
// skeleton of a failed trial's record.
Json trialSkeleton(const scenarios::Scenario& scenario, const scenarios::LoadedWorld* world);

// Share of a detection's box that the instance ids of one object must cover for the box to
// report that object (detectedObject): a person fills roughly half of its tight box, and less
// of a looser one (HOG's window has margins); below this the box is mostly something else.
inline constexpr double kDetectionMatchMinShare = 0.25;

// The object (index into the scenario's objects, object k with class object_class_ids[k]) that a
// detection reports, or -1 for none (a false positive, or a box mostly on the world):
//  - object_index in range (the ground-truth detector, plugins that know): that object;
//  - else, when unmatched_are_false_positives (a detector that sets object_index on every true
//    box, such as ground_truth: its -1 boxes are its false positives): -1;
//  - else (colour, HOG, DNN): the object whose instance id (common/frame.h) is the most frequent
//    among the pixels whose centre lies in the box (background and world ignored; ties: the lower
//    index), when it covers at least kDetectionMatchMinShare of those pixels and its class is
//    the detection's class_id; -1 otherwise, or when `ids` is empty.
int detectedObject(const Detection& detection, const InstanceImage& ids,
                   const std::vector<int>& object_class_ids, bool unmatched_are_false_positives);

// A checkpoint's file, relative to the trial folder: its simulated time in milliseconds rounded
// up, checkpoints/SSSSSS.map on a whole second (what integer periods always give) and
// checkpoints/SSSSSS_mmm.map otherwise; both sort in time order ('.' < '_'). A checkpoint within
// a millisecond of the one before (an early end just after a periodic one) takes the next
// millisecond, so no two checkpoints of a trial share a file. *last_ms: the previous checkpoint's
// milliseconds (-1 before the first), updated.
std::string checkpointName(double t_s, long* last_ms);

}  // namespace ooe::runner
