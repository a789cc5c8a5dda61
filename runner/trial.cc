#include "ooe/runner/trial.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>

#include "ooe/common/files.h"
#include "ooe/common/frame.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/common/timer.h"
#include "ooe/detection/detector.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/config_json.h"
#include "ooe/runner/provenance.h"
#include "ooe/runner/sensor_source.h"
#include "ooe/runner/trial_recorder.h"
#include "ooe/sim/collision.h"
#include "ooe/sim/free_space.h"
#include "ooe/sim/trajectory.h"

namespace ooe::runner {

namespace {

using Clock = std::chrono::steady_clock;

// Adds the wall time of a scope to one stage [s].
using StageTimer = ScopedTimer<std::ratio<1>>;

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json optTime(const std::optional<double>& t) { return t ? Json(*t) : Json(nullptr); }

}  // namespace

const char* toString(TrialStatus status) {
  switch (status) {
    case TrialStatus::kCompleted:
      return "completed";
    case TrialStatus::kCollided:
      return "collided";
    case TrialStatus::kExhausted:
      return "exhausted";
    case TrialStatus::kFailed:
      return "failed";
  }
  return "failed";
}

std::ostream& operator<<(std::ostream& os, TrialStatus status) { return os << toString(status); }

// Milliseconds, not whole seconds: with whole seconds t = 0.5 and t = 1.0 shared a file.
std::string checkpointName(double t_s, long* last_ms) {
  long ms = std::lround(std::ceil(t_s * 1000.0 - 1e-6));
  ms = std::max(ms, *last_ms + 1);
  *last_ms = ms;
  char buf[48];
  if (ms % 1000 == 0)
    std::snprintf(buf, sizeof(buf), "checkpoints/%06ld.map", ms / 1000);
  else
    std::snprintf(buf, sizeof(buf), "checkpoints/%06ld_%03ld.map", ms / 1000, ms % 1000);
  return buf;
}

int detectedObject(const Detection& d, const InstanceImage& ids,
                   const std::vector<int>& object_class_ids, bool unmatched_are_false_positives) {
  const int n = static_cast<int>(object_class_ids.size());
  if (d.object_index >= 0 && d.object_index < n) return d.object_index;
  if (unmatched_are_false_positives || ids.empty() || n == 0) return -1;
  // Pixels i whose centre i + 0.5 lies in [x, x + w), clipped to the image.
  const auto first = [](double lo) { return static_cast<long>(std::ceil(lo - 0.5)); };
  const long c0 = std::max(0L, first(d.x)), c1 = std::min<long>(ids.width(), first(d.x + d.w));
  const long r0 = std::max(0L, first(d.y)), r1 = std::min<long>(ids.height(), first(d.y + d.h));
  if (c1 <= c0 || r1 <= r0) return -1;
  std::vector<long> count(static_cast<size_t>(n), 0);
  for (long r = r0; r < r1; ++r) {
    for (long c = c0; c < c1; ++c) {
      const int k = objectOfInstanceId(ids.at(static_cast<int>(c), static_cast<int>(r)));
      if (k >= 0 && k < n) ++count[static_cast<size_t>(k)];
    }
  }
  const auto best = std::max_element(count.begin(), count.end());  // The first of equal counts.
  const int k = static_cast<int>(best - count.begin());
  const double share = static_cast<double>(*best) / static_cast<double>((c1 - c0) * (r1 - r0));
  if (*best == 0 || share < kDetectionMatchMinShare) return -1;
  return object_class_ids[static_cast<size_t>(k)] == d.class_id ? k : -1;
}

Json trialSkeleton(const scenarios::Scenario& scenario, const scenarios::LoadedWorld* world) {
  Json j = Json::object();
  j["scenario"] = scenario.name;
  j["scenario_path"] = scenario.source_path;
  j["mission_s"] = scenario.mission_s;
  j["found_min_voxels"] = scenario.found_min_voxels;
  Json objects = Json::array(), found = Json::array();
  if (world != nullptr) {
    for (const auto& o : world->objects) {
      Json oj = Json::object();
      oj["id"] = o.id;
      oj["class"] = o.class_name;
      oj["class_id"] = o.class_id;
      oj["gt_box_min"] = vec3(o.gt_box_W.min);
      oj["gt_box_max"] = vec3(o.gt_box_W.max);
      objects.push_back(oj);
      Json f = Json::object();
      f["id"] = o.id;
      f["class"] = o.class_name;
      f["time_s"] = nullptr;
      found.push_back(f);
    }
  }
  j["objects"] = objects;
  if (world != nullptr) {
    const AlignedBox extent = world->world_mesh_W.bounds();
    j["world"] = Json{{"triangles", world->world_mesh_W.triangles.size()},
                      {"extent_min_m", vec3(extent.min)},
                      {"extent_max_m", vec3(extent.max)}};
  }
  j["found"] = found;
  j["found_checkpoints"] = found;
  j["first_detections"] = found;
  j["config"] = configToJson(scenario);
  return j;
}

namespace {

// The vehicle's path for a segment (at least one waypoint): from where it is, exactly, with its
// yaw (a first waypoint on the current position is dropped); a turn in place or a null segment
// still gives a two-waypoint trajectory.
std::vector<sim::Waypoint> flightPath(const planners::Segment& segment, const Eigen::Vector3d& pos,
                                      double yaw) {
  std::vector<sim::Waypoint> path;
  path.push_back({pos, yaw});
  for (size_t i = 0; i < segment.waypoints.size(); ++i) {
    const auto& w = segment.waypoints[i];
    if (i == 0 && (w.position - pos).norm() < 1e-6) continue;
    path.push_back({w.position, w.yaw_rad});
  }
  if (path.size() < 2) {
    path.push_back(path.front());
    path.back().yaw_rad = segment.waypoints.back().yaw_rad;
  }
  return path;
}

// How often the vehicle's safety layer checks the rest of the segment (ClosedLoop::brakeIfBlocked).
constexpr double kBrakeCheckPeriodS = 0.5;

// The loop's steps and what they share: the trial's parts (set up by Trial::run), the vehicle and
// the result so far. A step that returns false ends the trial (r's status and message say why).
class ClosedLoop {
 public:
  // keep_out: the planner's keep-out from people (its config, preset applied), which the brake
  // check applies to the rest of a segment as the planner did when it planned it.
  ClosedLoop(const scenarios::Scenario& sc, const scenarios::LoadedWorld& world,
             SensorSource* sensor, detection::Detector* detector, mapping::SemanticMap* map,
             planners::Planner* planner, const sim::CollisionWorld& collision,
             TrialRecorder* recorder, TrialResult* r, const planners::PlannerConfig& keep_out)
      : sc_(sc),
        object_clearance_m_(keep_out.object_clearance_m),
        object_clearance_min_confidence_(keep_out.object_clearance_min_confidence),
        world_(world),
        sensor_(*sensor),
        detector_(*detector),
        map_(*map),
        planner_(*planner),
        collision_(collision),
        recorder_(*recorder),
        r_(*r),
        pos_(sc.startPose().translation()),
        yaw_(yawOf(sc.startPose())),
        // ground_truth sets object_index on every box it takes from an object: its -1 boxes are
        // false positives, never matched by instance id.
        unmatched_are_false_positives_(detector->name() == "ground_truth") {
    r_.found_s.assign(world_.objects.size(), std::nullopt);
    r_.found_checkpoint_s.assign(world_.objects.size(), std::nullopt);
    r_.first_detection_s.assign(world_.objects.size(), std::nullopt);
    r_.found_path_length_m.assign(world_.objects.size(), std::nullopt);
    for (const auto& o : world_.objects) object_class_ids_.push_back(o.class_id);
  }

  // A trajectory.csv row at t_s.
  void record(double t_s) { recorder_.pose(t_s, pos_, yaw_); }

  // A camera frame: capture, detect, integrate, label, online found test. False: all objects
  // found and the scenario stops then.
  bool frame(double t_s) {
    ++r_.frames;
    {
      StageTimer timer(&r_.stages.render);
      sensor_.capture(poseFromXyzYaw(pos_, yaw_), t_s, &frame_);
    }
    Detections dets;
    {
      StageTimer timer(&r_.stages.detect);
      dets = detector_.detect(frame_);
    }
    noteDetections(t_s, dets);
    {
      StageTimer timer(&r_.stages.integrate);
      map_.integrate(frame_);
    }
    if (!dets.empty()) {
      StageTimer timer(&r_.stages.esdf);
      map_.updateEsdf();  // label() reads ESDF gradients (eq. 2).
    }
    {
      StageTimer timer(&r_.stages.label);
      map_.label(dets, frame_.camera, frame_.T_W_C, pos_, t_s, &frame_.depth_m);
      checkFound(t_s, &r_.found_s, &r_.found_path_length_m);
    }
    last_detections_ = std::move(dets);
    if (sc_.vehicle.brake_on_blocked_path) {
      StageTimer timer(&r_.stages.fly);
      brakeIfBlocked(t_s);
    }
    if (sc_.stop_when_all_found && allFound()) {
      r_.message = "all objects found";
      return false;
    }
    return true;
  }

  // The offline found test on the map, and the checkpoint's files and numbers.
  void checkpoint(double t_s) {
    StageTimer timer(&r_.stages.checkpoint);
    checkFound(t_s, &r_.found_checkpoint_s);
    recorder_.checkpoint(t_s, map_, &r_);
  }

  // At a segment end, once a failed step's hover is over.
  bool wantsPlan(double t_s) const { return !traj_ && t_s + 1e-9 >= hover_until_; }

  // The trial's own planner's step at t_s.
  planners::PlanResult askPlanner(double t_s) {
    {
      StageTimer timer(&r_.stages.esdf);
      map_.updateEsdf();  // The planner checks its segments against the ESDF.
    }
    StageTimer timer(&r_.stages.plan);
    return planner_.plan(plannerInput(t_s));
  }

  // What a planner is given at t_s.
  planners::PlannerInput plannerInput(double t_s) const {
    planners::PlannerInput in;
    in.map = &map_;
    in.current.position = pos_;
    in.current.yaw_rad = yaw_;
    in.time_s = t_s;
    return in;
  }

  // One planning step's result taken at t_s: a segment becomes the trajectory flown from t_s.
  // False: exhausted.
  bool takePlan(double t_s, const planners::PlanResult& plan) {
    StageTimer timer(&r_.stages.plan);
    const planners::PlannerInput in = plannerInput(t_s);
    ++r_.planner_steps;
    if (plan.stats.best_gain_obj > 0) ++r_.steps_with_object_gain;
    ++r_.actions[plan.stats.action.empty() ? "none" : plan.stats.action];
    sum_samples_ += plan.stats.samples_drawn;
    sum_nodes_ += plan.stats.nodes_in_tree;
    r_.mean_samples = sum_samples_ / r_.planner_steps;
    r_.mean_nodes = sum_nodes_ / r_.planner_steps;
    recorder_.plannerStep(t_s, in.current, plan);
    if (plan.status == planners::PlanStatus::kExhausted) {
      r_.status = TrialStatus::kExhausted;
      r_.message = "planner: " + (plan.message.empty() ? "nothing left to explore" : plan.message);
      return false;
    }
    if (plan.status == planners::PlanStatus::kFailed || plan.segment.waypoints.empty()) {
      ++r_.planner_failed_steps;
      if (++consecutive_failures_ >= kMaxConsecutivePlanFailures) {
        r_.status = TrialStatus::kExhausted;
        r_.message = "planner failed " + std::to_string(consecutive_failures_) + " times in a row" +
                     (plan.message.empty() ? "" : ": " + plan.message);
        return false;
      }
      hover_until_ = t_s + kPlanRetryWaitS;
      return true;
    }
    consecutive_failures_ = 0;
    int fallbacks = 0;
    traj_ = sim::makeTrajectory(sc_.vehicle, flightPath(plan.segment, pos_, yaw_), &fallbacks);
    braking_ = false;
    r_.trajectory_fallbacks += fallbacks;
    traj_t0_ = t_s;
    ++r_.segments;
    return true;
  }

  // One controller step from t_s to t_next_s (hover without a trajectory). False: a collision,
  // recorded where and when the sphere hit.
  bool fly(double t_s, double t_next_s) {
    StageTimer timer(&r_.stages.fly);
    if (!traj_) return true;
    const double tau = std::min(t_next_s - traj_t0_, traj_->duration_s());
    const sim::VehicleState s = traj_->sample(tau);
    // The world is static: a vehicle that does not move (hover, turn) cannot hit it.
    const bool moved = (s.position - pos_).squaredNorm() > 1e-18;
    if (const auto frac = moved ? collision_.sweepFraction(pos_, s.position) : std::nullopt) {
      const double dt = t_next_s - t_s;
      r_.collided = true;
      r_.collision_time_s = t_s + *frac * dt;
      r_.collision_position_W = pos_ + *frac * (s.position - pos_);
      r_.path_length_m += (r_.collision_position_W - pos_).norm();
      pos_ = r_.collision_position_W;
      r_.status = TrialStatus::kCollided;
      char msg[160];
      std::snprintf(msg, sizeof(msg), "collision at t = %.3f s, (%.3f, %.3f, %.3f)",
                    r_.collision_time_s, pos_.x(), pos_.y(), pos_.z());
      r_.message = msg;
      recorder_.collision(r_.collision_time_s, pos_, yaw_);
      return false;
    }
    r_.path_length_m += (s.position - pos_).norm();
    pos_ = s.position;
    yaw_ = s.yaw_rad;
    if (t_next_s - traj_t0_ >= traj_->duration_s() - 1e-9) traj_.reset();
    return true;
  }

  const Frame& frame() const { return frame_; }
  const Detections& lastDetections() const { return last_detections_; }
  planners::Viewpoint current() const { return {pos_, yaw_}; }
  bool flying() const { return traj_ != nullptr; }

 private:
  // The vehicle's safety layer (vehicle.brake_on_blocked_path). A planner checks a segment
  // against the map when it plans it; a surface mapped or labelled during the flight (a person's
  // arm, the far side of a post) is not in that check. After each map update the rest of the
  // segment is sampled every 0.1 s of flight; where it now passes closer to a mapped surface than
  // the collision radius, or closer to a labelled person than the planner's object_clearance_m,
  // while the vehicle itself is clear of both, the vehicle brakes to rest along its velocity and
  // the planner plans again from there. The check runs every kBrakeCheckPeriodS and reads only
  // the path within reach of what the map can have learnt since the last one: surfaces are
  // mapped within the depth range of the camera, which moved at most v_max * period since.
  void brakeIfBlocked(double t_s) {
    if (!traj_ || braking_ || t_s + 1e-9 < next_brake_check_s_) return;
    next_brake_check_s_ = t_s + kBrakeCheckPeriodS;
    const double tau = t_s - traj_t0_;
    const double end_s = traj_->duration_s();
    if (tau >= end_s) return;
    const double r = sc_.vehicle.collision_radius_m;
    const double reach_m = sc_.camera.range_m + std::max(r, object_clearance_m_) +
                           sc_.vehicle.v_max_m_s * kBrakeCheckPeriodS;
    // Up to the first sample out of reach (a path that comes back is checked when the vehicle
    // is nearer), at most kMaxSamples (the next 20 s of a slow flight).
    constexpr double kStepS = 0.1;
    constexpr int kMaxSamples = 200;
    std::vector<Eigen::Vector3d> ahead;
    AlignedBox span{pos_, pos_};
    for (int k = 1; k <= kMaxSamples; ++k) {
      const double t_k = std::min(tau + k * kStepS, end_s);
      const Eigen::Vector3d p = traj_->sample(t_k).position;
      if ((p - pos_).squaredNorm() > reach_m * reach_m) break;
      ahead.push_back(p);
      span.min = span.min.cwiseMin(p);
      span.max = span.max.cwiseMax(p);
      if (t_k >= end_s) break;
    }
    if (ahead.empty()) return;
    double d = 0;
    if (!map_.distance(pos_, &d) || d < r) return;  // The map disagrees with the flight so far.
    // The labelled surface voxels the planners keep clear of (Traversability::setKeepOut) that
    // were labelled after the segment was planned, near the path. Older labels were in the
    // planner's check, or left out of it on purpose (a dead end's last search releases the
    // keep-out).
    std::vector<Eigen::Vector3d> people;
    if (object_clearance_m_ > 0) {
      const Eigen::Vector3d grow = Eigen::Vector3d::Constant(object_clearance_m_);
      const AlignedBox near{span.min - grow, span.max + grow};
      for (const mapping::LabelledVoxel& v : map_.labelledVoxels())
        if (!v.frontier && v.first_s > traj_t0_ + 1e-6 &&
            v.confidence >= object_clearance_min_confidence_ && near.contains(v.center_W))
          people.push_back(v.center_W);
    }
    const double c2 = object_clearance_m_ * object_clearance_m_;
    const auto nearPerson = [&](const Eigen::Vector3d& p) {
      for (const Eigen::Vector3d& q : people)
        if ((p - q).squaredNorm() < c2) return true;
      return false;
    };
    if (nearPerson(pos_)) return;  // Inside the keep-out already: the planner's escape is flown.
    for (const Eigen::Vector3d& p : ahead) {
      if ((map_.distance(p, &d) && d < r) || nearPerson(p)) {
        traj_ = sim::makeBrakingTrajectory(sc_.vehicle, traj_->sample(tau));
        traj_t0_ = t_s;
        braking_ = true;
        ++r_.brakes;
        return;
      }
    }
  }

  // Found objects get t_s in *found and, when given, the path flown so far in *path_length_m.
  void checkFound(double t_s, std::vector<std::optional<double>>* found,
                  std::vector<std::optional<double>>* path_length_m = nullptr) const {
    for (size_t i = 0; i < world_.objects.size(); ++i) {
      if ((*found)[i]) continue;
      const auto& o = world_.objects[i];
      if (map_.countLabelled(o.gt_box_W, o.class_id) >= sc_.found_min_voxels) {
        (*found)[i] = t_s;
        if (path_length_m != nullptr) (*path_length_m)[i] = r_.path_length_m;
      }
    }
  }

  // The first frame at which a detection reports each object.
  void noteDetections(double t_s, const Detections& dets) {
    for (const Detection& d : dets) {
      const int k =
          detectedObject(d, frame_.instance_ids, object_class_ids_, unmatched_are_false_positives_);
      if (k >= 0 && !r_.first_detection_s[static_cast<size_t>(k)])
        r_.first_detection_s[static_cast<size_t>(k)] = t_s;
    }
  }

  bool allFound() const {
    for (const auto& f : r_.found_s) {
      if (!f) return false;
    }
    return !world_.objects.empty();
  }

  const scenarios::Scenario& sc_;
  const double object_clearance_m_, object_clearance_min_confidence_;  // For brakeIfBlocked().
  const scenarios::LoadedWorld& world_;
  SensorSource& sensor_;
  detection::Detector& detector_;
  mapping::SemanticMap& map_;
  planners::Planner& planner_;
  const sim::CollisionWorld& collision_;
  TrialRecorder& recorder_;
  TrialResult& r_;
  Frame frame_;                 // Reused: capture() keeps its images when the size matches.
  Detections last_detections_;  // The last frame's.
  Eigen::Vector3d pos_;
  double yaw_;
  const bool unmatched_are_false_positives_;  // For detectedObject().
  std::vector<int> object_class_ids_;         // Class id of object k.
  std::unique_ptr<sim::Trajectory> traj_;     // The segment being flown; none: hover.
  double traj_t0_ = 0;
  bool braking_ = false;  // traj_ is a stop (brakeIfBlocked), not a planned segment.
  double next_brake_check_s_ = 0;
  double hover_until_ = -1;  // After a failed planning step.
  int consecutive_failures_ = 0;
  double sum_samples_ = 0, sum_nodes_ = 0;
};

// trial.json: the scenario's keys (trialSkeleton), then what the trial reached.
Json trialJson(const scenarios::Scenario& sc, const scenarios::LoadedWorld& world,
               const std::string& planner, uint64_t seed, const std::string& variant,
               const TrialResult& r) {
  const Json skeleton = trialSkeleton(sc, &world);
  Json j = Json::object();
  j["format"] = "ooe.trial/1";
  j["scenario"] = sc.name;
  j["scenario_path"] = sc.source_path;
  j["variant"] = variant;
  j["planner"] = planner;
  j["seed"] = seed;
  j["status"] = toString(r.status);
  j["message"] = r.message;
  j["mission_s"] = sc.mission_s;
  j["sim_time_s"] = r.sim_time_s;
  j["path_length_m"] = r.path_length_m;
  j["found_min_voxels"] = sc.found_min_voxels;
  j["objects"] = skeleton["objects"];
  j["world"] = skeleton["world"];
  Json found = Json::array(), found_cp = Json::array(), first_det = Json::array();
  for (size_t i = 0; i < world.objects.size(); ++i) {
    const auto& o = world.objects[i];
    found.push_back(Json{{"id", o.id},
                         {"class", o.class_name},
                         {"time_s", optTime(r.found_s[i])},
                         {"path_length_m", optTime(r.found_path_length_m[i])}});
    found_cp.push_back(
        Json{{"id", o.id}, {"class", o.class_name}, {"time_s", optTime(r.found_checkpoint_s[i])}});
    first_det.push_back(
        Json{{"id", o.id}, {"class", o.class_name}, {"time_s", optTime(r.first_detection_s[i])}});
  }
  j["found"] = found;
  j["found_checkpoints"] = found_cp;
  j["first_detections"] = first_det;
  j["collision"] =
      r.collided ? Json{{"time_s", r.collision_time_s}, {"position", vec3(r.collision_position_W)}}
                 : Json(nullptr);
  Json cps = Json::array();
  std::optional<double> t50, t90;
  for (size_t i = 0; i < r.checkpoint_files.size(); ++i) {
    cps.push_back(Json{{"time_s", r.checkpoint_times_s[i]},
                       {"file", r.checkpoint_files[i]},
                       {"coverage", r.checkpoint_coverage[i]},
                       {"path_length_m", r.checkpoint_path_length_m[i]},
                       {"labelled_surface", r.checkpoint_labelled_surface[i]},
                       {"labelled_frontier", r.checkpoint_labelled_frontier[i]}});
    if (!t50 && r.checkpoint_coverage[i] >= 0.5) t50 = r.checkpoint_times_s[i];
    if (!t90 && r.checkpoint_coverage[i] >= 0.9) t90 = r.checkpoint_times_s[i];
  }
  j["checkpoints"] = cps;
  j["coverage"] = Json{{"explorable_voxels", r.explorable_voxels},
                       {"voxel_size_m", sc.mapper.voxel_size_m},
                       {"ceiling_m", sc.planner.ceiling_m},
                       {"final", r.final_coverage},
                       {"time_to_50_s", optTime(t50)},
                       {"time_to_90_s", optTime(t90)}};
  Json ps = Json::object();
  ps["steps"] = r.planner_steps;
  ps["failed_steps"] = r.planner_failed_steps;
  ps["segments"] = r.segments;
  ps["brakes"] = r.brakes;
  ps["mean_samples"] = r.mean_samples;
  ps["mean_nodes"] = r.mean_nodes;
  ps["exhausted"] = r.status == TrialStatus::kExhausted;
  ps["trajectory_fallbacks"] = r.trajectory_fallbacks;
  ps["steps_with_object_gain"] = r.steps_with_object_gain;
  ps["object_gain_share"] =
      r.planner_steps > 0 ? static_cast<double>(r.steps_with_object_gain) / r.planner_steps : 0.0;
  Json actions = Json::object();
  for (const auto& [name, count] : r.actions) actions[name] = count;
  ps["actions"] = actions;
  j["planner_stats"] = ps;
  j["frames"] = r.frames;
  j["config"] = skeleton["config"];
  // What the planner ran with (its preset applied), not only what the scenario gave.
  j["config"]["planner"] = configToJson(planners::plannerConfigFor(planner, sc.plannerConfig()));
  j["provenance"] = provenanceJson();
  Json timing = Json::object();
  timing["wall_s"] = r.wall_s;
  timing["real_time_factor"] = r.real_time_factor;
  timing["peak_rss_mib"] = r.peak_rss_mib;
  Json stages = Json::object();
  stages["render"] = r.stages.render;
  stages["detect"] = r.stages.detect;
  stages["integrate"] = r.stages.integrate;
  stages["esdf"] = r.stages.esdf;
  stages["label"] = r.stages.label;
  stages["plan"] = r.stages.plan;
  stages["checkpoint"] = r.stages.checkpoint;
  stages["fly"] = r.stages.fly;
  timing["stages_s"] = stages;
  j["timing"] = timing;
  return j;
}

}  // namespace

Trial::Trial(const scenarios::Scenario& scenario, const std::string& planner, uint64_t seed,
             TrialOptions options)
    : scenario_(scenario), planner_(planner), seed_(seed), options_(options) {
  if (options_.mission_s) scenario_.mission_s = *options_.mission_s;
  planners::checkPlannerName(planner, "--planner");
  // The map the planner asks for (its map preset), recorded as config.mapper.
  scenario_.mapper = planners::mapConfigFor(
      planner, planners::plannerConfigFor(planner, scenario_.plannerConfig()), scenario_.mapper);
}

// Everything a trial holds: its set-up (world, collisions, detector, map, planner, sensor,
// recorder; seeds from one master seed), the closed loop and the loop's counters.
struct TrialEpisode::State {
  State(const scenarios::Scenario& scenario, const std::string& planner_name, uint64_t seed_in,
        const TrialOptions& options_in, const std::string& out)
      : sc(scenario),
        planner_name(planner_name),
        seed(seed_in),
        options(options_in),
        out_dir(out),
        write(!out.empty()),
        wall0(Clock::now()),
        world(scenarios::loadWorld(sc)) {
    r.mission_s = sc.mission_s;
    if (write) {
      createDirectories(out_dir);
      if (options.write_checkpoints) createDirectories(out_dir + "/checkpoints");
    }
    // The world mesh, and each object as a placed instance of its source mesh where it has one:
    // people of one figure share one BVH (most of a trial's setup was building four copies).
    sim::TriangleMesh everything = world.world_mesh_W;
    std::vector<sim::MeshInstance> instances;
    detection::DetectorContext dctx;
    dctx.classes = sc.classes;
    dctx.seed = deriveSeed(seed, "detector");
    for (const auto& o : world.objects) {
      if (o.mesh_M != nullptr)
        instances.push_back({o.mesh_M, o.mesh_scale, o.T_W_M});
      else
        everything.append(o.mesh_W);
      dctx.object_class_ids.push_back(o.class_id);
      dctx.object_bounds_W.push_back(o.mesh_W.bounds());
    }
    collision =
        std::make_unique<sim::CollisionWorld>(everything, instances, sc.vehicle.collision_radius_m);
    detector = detection::makeDetector(sc.detector, dctx);
    map = std::make_unique<mapping::SemanticMap>(sc.mapper);
    {
      // Where labels may go with mapper.label_in_region: the bounds, from their floor up to what
      // the camera sees from the flight ceiling (the planners' gain rays reach nothing else).
      Region label_region = sc.region();
      const double reach_m = sc.planner.ceiling_m +
                             sc.planner.camera_range_m * std::tan(0.5 * sc.camera.v_fov_deg *
                                                                  3.14159265358979323846 / 180.0);
      label_region.box.max.z() = std::min(label_region.box.max.z(), reach_m);
      map->setLabelRegion(label_region);
    }
    planners::PlannerContext pctx;
    pctx.config = sc.plannerConfig();
    pctx.bounds_W = sc.bounds();
    pctx.bounds_polygon_W = sc.region().polygon_W;
    const Transformation T_W_start = sc.startPose();
    pctx.start_W = T_W_start.translation();
    pctx.seed = deriveSeed(seed, "planner");
    planner = planners::makePlanner(planner_name, pctx);
    sensor = std::make_unique<SimulatedRgbdCamera>(world, sc, seed, *detector, options.render_rgb);
    // Coverage ground truth: free space in the bounds under the ceiling, reachable from the start.
    recorder = std::make_unique<TrialRecorder>(
        out_dir, write && options.write_checkpoints,
        CoverageMeter(sim::explorableFreeVoxels(world.world_mesh_W, dctx.object_bounds_W,
                                                sc.region(), sc.planner.ceiling_m,
                                                sc.mapper.voxel_size_m, T_W_start.translation())));
    r.explorable_voxels = recorder->explorableVoxels();
    loop = std::make_unique<ClosedLoop>(
        sc, world, sensor.get(), detector.get(), map.get(), planner.get(), *collision,
        recorder.get(), &r, planners::plannerConfigFor(planner_name, sc.plannerConfig()));
    dt = 1.0 / sc.vehicle.controller_rate_hz;
    n_steps = std::lround(sc.mission_s * sc.vehicle.controller_rate_hz);
    frame_period = 1.0 / sc.camera.rate_hz;
    traj_decimation = std::max(1L, std::lround(sc.vehicle.controller_rate_hz / 10.0));
  }

  // An exception in the loop: the trial is failed, with what was reached.
  void fail(const std::exception& e) {
    r.status = TrialStatus::kFailed;
    r.message = std::string("exception at t = ") + std::to_string(t) + " s: " + e.what();
    ended = true;
  }

  const scenarios::Scenario& sc;
  const std::string planner_name;
  const uint64_t seed;
  const TrialOptions options;
  const std::string out_dir;
  const bool write;  // Files go to out_dir.
  const Clock::time_point wall0;
  TrialResult r;
  const scenarios::LoadedWorld world;
  std::unique_ptr<sim::CollisionWorld> collision;
  std::unique_ptr<detection::Detector> detector;
  std::unique_ptr<mapping::SemanticMap> map;
  std::unique_ptr<planners::Planner> planner;
  std::unique_ptr<SimulatedRgbdCamera> sensor;
  std::unique_ptr<TrialRecorder> recorder;
  std::unique_ptr<ClosedLoop> loop;

  // The loop. Integer step counters keep simulated times exact and identical between runs.
  double dt = 0, frame_period = 0;
  long n_steps = 0, traj_decimation = 1;
  long k = 0;                // Controller step.
  long next_frame = 0;       // Frame index: next frame at next_frame * frame_period.
  long next_checkpoint = 1;  // Checkpoint index: at next_checkpoint * checkpoint_period_s.
  double t = 0;
  enum class Phase { kStart, kAtPlan, kFly } phase = Phase::kStart;
  bool ended = false, finished = false;
};

TrialEpisode::TrialEpisode(const scenarios::Scenario& scenario, const std::string& planner,
                           uint64_t seed, TrialOptions options, const std::string& out_dir)
    : s_(std::make_unique<State>(scenario, planner, seed, options, out_dir)) {}

TrialEpisode::~TrialEpisode() = default;

bool TrialEpisode::advance() {
  State& s = *s_;
  if (s.ended) return false;
  try {
    for (;;) {
      if (s.phase == State::Phase::kAtPlan) return true;
      if (s.phase == State::Phase::kStart) {
        s.t = static_cast<double>(s.k) * s.dt;
        if (s.k % s.traj_decimation == 0) s.loop->record(s.t);
        bool stop = false;
        if (static_cast<double>(s.next_frame) * s.frame_period <= s.t + 1e-9) {
          ++s.next_frame;
          stop = !s.loop->frame(s.t);
        }
        if (s.k > 0 &&
            static_cast<double>(s.next_checkpoint) * s.sc.checkpoint_period_s <= s.t + 1e-9) {
          ++s.next_checkpoint;
          s.loop->checkpoint(s.t);
        }
        if (stop || s.k >= s.n_steps) {
          s.ended = true;
          return false;
        }
        if (s.loop->wantsPlan(s.t)) {
          s.phase = State::Phase::kAtPlan;
          return true;
        }
        s.phase = State::Phase::kFly;
      }
      if (!s.loop->fly(s.t, static_cast<double>(s.k + 1) * s.dt)) {
        s.ended = true;
        return false;
      }
      ++s.k;
      s.phase = State::Phase::kStart;
    }
  } catch (const std::exception& e) {
    s.fail(e);
    return false;
  }
}

planners::PlanResult TrialEpisode::plan() {
  State& s = *s_;
  assert(s.phase == State::Phase::kAtPlan && !s.ended);
  try {
    return s.loop->askPlanner(s.t);
  } catch (const std::exception& e) {
    s.fail(e);
    return {};
  }
}

void TrialEpisode::submit(const planners::PlanResult& plan) {
  State& s = *s_;
  if (s.ended) return;  // plan() failed the trial.
  assert(s.phase == State::Phase::kAtPlan);
  try {
    if (!s.loop->takePlan(s.t, plan)) {
      s.ended = true;
      return;
    }
    s.phase = State::Phase::kFly;
  } catch (const std::exception& e) {
    s.fail(e);
  }
}

const TrialResult& TrialEpisode::finish() {
  State& s = *s_;
  TrialResult& r = s.r;
  if (s.finished) return r;
  if (!s.ended && r.message.empty()) {
    // Closed by its caller before its end (ooe.Env.close): say so, with the time reached.
    char buf[96];
    std::snprintf(buf, sizeof(buf), "ended by its caller at t = %.3f s", s.t);
    r.message = buf;
  }
  s.finished = s.ended = true;
  // The end. Its state is always a checkpoint: an early end (or a mission off the checkpoint
  // grid) writes one last checkpoint at its time.
  r.sim_time_s = r.collided ? r.collision_time_s : s.t;
  if (r.status != TrialStatus::kFailed &&
      (r.checkpoint_times_s.empty() || r.checkpoint_times_s.back() < r.sim_time_s - 1e-9)) {
    try {
      s.loop->checkpoint(r.sim_time_s);
    } catch (const std::exception& e) {
      r.status = TrialStatus::kFailed;
      r.message = e.what();
    }
  }
  r.final_coverage = s.recorder->coverage(*s.map);
  if (r.status == TrialStatus::kExhausted) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "; %.1f %% of the explorable free volume observed",
                  100.0 * r.final_coverage);
    r.message += buf;
  }
  // Trajectory and planner steps first, trial.json last (its presence = complete).
  if (s.write) s.recorder->writeCsv();
  r.wall_s = std::chrono::duration<double>(Clock::now() - s.wall0).count();
  r.real_time_factor = r.wall_s > 0 ? r.sim_time_s / r.wall_s : 0;
  r.peak_rss_mib = peakRssMiB();
  r.json = trialJson(s.sc, s.world, s.planner_name, s.seed, s.options.variant, r);
  if (s.write) writeJsonAtomic(s.out_dir + "/trial.json", r.json);
  return r;
}

bool TrialEpisode::ended() const { return s_->ended; }
double TrialEpisode::timeS() const { return s_->t; }
const Frame& TrialEpisode::frame() const { return s_->loop->frame(); }
const Detections& TrialEpisode::lastDetections() const { return s_->loop->lastDetections(); }
planners::Viewpoint TrialEpisode::current() const { return s_->loop->current(); }
const mapping::SemanticMap& TrialEpisode::map() const { return *s_->map; }
const TrialResult& TrialEpisode::result() const { return s_->r; }
const scenarios::Scenario& TrialEpisode::scenario() const { return s_->sc; }
const scenarios::LoadedWorld& TrialEpisode::world() const { return s_->world; }
double TrialEpisode::coverage() { return s_->recorder->coverage(*s_->map); }
void TrialEpisode::updateEsdf() { s_->map->updateEsdf(); }

TrialResult Trial::run(const std::string& out_dir) {
  if (out_dir.empty()) throw InputError("trial: no output folder");
  TrialEpisode episode(scenario_, planner_, seed_, options_, out_dir);
  while (episode.advance()) episode.submit(episode.plan());
  return episode.finish();
}

}  // namespace ooe::runner
