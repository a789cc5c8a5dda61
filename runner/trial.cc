#include "ooe/runner/trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "ooe/common/frame.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/common/timer.h"
#include "ooe/detection/detector.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/config_json.h"
#include "ooe/runner/provenance.h"
#include "ooe/sim/collision.h"
#include "ooe/sim/depth_noise.h"
#include "ooe/sim/free_space.h"
#include "ooe/sim/renderer.h"
#include "ooe/sim/trajectory.h"

namespace ooe::runner {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// Adds the wall time of a scope to one stage [s].
using StageTimer = ScopedTimer<std::ratio<1>>;

double peakRssMiB() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json optTime(const std::optional<double>& t) { return t ? Json(*t) : Json(nullptr); }

}  // namespace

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
  j["config"] = configToJson(scenario);
  return j;
}

Trial::Trial(const scenarios::Scenario& scenario, const std::string& planner, uint64_t seed,
             TrialOptions options)
    : scenario_(scenario), planner_(planner), seed_(seed), options_(options) {
  if (options_.mission_s) scenario_.mission_s = *options_.mission_s;
  bool known = false;
  for (const auto& n : planners::plannerNames()) known = known || n == planner;
  if (!known) {
    std::string names;
    for (const auto& n : planners::plannerNames()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--planner: unknown planner '" + planner + "' (known: " + names + ")");
  }
}

TrialResult Trial::run(const std::string& out_dir) {
  const auto wall0 = Clock::now();
  const scenarios::Scenario& sc = scenario_;
  TrialResult r;
  r.mission_s = sc.mission_s;
  createDirectories(out_dir);
  if (options_.write_checkpoints) createDirectories(out_dir + "/checkpoints");

  // --- Setup: world, renderer, collisions, detector, map, planner (seeds from one master seed).
  const scenarios::LoadedWorld world = scenarios::loadWorld(sc);
  const size_t n_obj = world.objects.size();
  std::vector<std::pair<sim::TriangleMesh, Rgb8>> object_meshes;
  sim::TriangleMesh everything = world.world_mesh_W;
  detection::DetectorContext dctx;
  dctx.classes = sc.classes;
  dctx.seed = deriveSeed(seed_, "detector");
  for (const auto& o : world.objects) {
    object_meshes.emplace_back(o.mesh_W, o.color);
    everything.append(o.mesh_W);
    dctx.object_class_ids.push_back(o.class_id);
    dctx.object_bounds_W.push_back(o.mesh_W.bounds());
  }
  sim::Renderer renderer(sim::makeScene(world.world_mesh_W, world.world_color, object_meshes),
                         sc.camera, sc.renderer);
  const sim::CollisionWorld collision(everything, sc.vehicle.collision_radius_m);
  std::unique_ptr<detection::Detector> detector = detection::makeDetector(sc.detector, dctx);
  mapping::SemanticMap map(sc.mapper);
  planners::PlannerContext pctx;
  pctx.config = sc.planner;
  pctx.bounds_W = sc.bounds();
  const Transformation T_W_start = sc.startPose();
  pctx.start_W = T_W_start.translation();
  pctx.seed = deriveSeed(seed_, "planner");
  std::unique_ptr<planners::Planner> planner = planners::makePlanner(planner_, pctx);
  Rng depth_rng = makeRng(seed_, "depth_noise");
  // Coverage ground truth: free space in the bounds under the ceiling, reachable from the start.
  const std::vector<Eigen::Vector3i> explorable = sim::explorableFreeVoxels(
      world.world_mesh_W, dctx.object_bounds_W, sc.bounds(), sc.planner.ceiling_m,
      sc.mapper.voxel_size_m, T_W_start.translation());
  r.explorable_voxels = static_cast<int64_t>(explorable.size());
  // The classes are read a block at a time over the voxels' bounding box (one hashed lookup per
  // voxel cost 5 ms a checkpoint), then looked up by offset.
  Eigen::Vector3i cov_lo = Eigen::Vector3i::Zero(), cov_dims = Eigen::Vector3i::Zero();
  std::vector<size_t> cov_offsets;
  if (!explorable.empty()) {
    Eigen::Vector3i hi = explorable.front();
    cov_lo = hi;
    for (const Eigen::Vector3i& v : explorable) {
      cov_lo = cov_lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    cov_dims = hi - cov_lo + Eigen::Vector3i::Ones();
    cov_offsets.reserve(explorable.size());
    for (const Eigen::Vector3i& v : explorable) {
      const Eigen::Vector3i l = v - cov_lo;
      cov_offsets.push_back((static_cast<size_t>(l.z()) * cov_dims.y() + l.y()) * cov_dims.x() +
                            l.x());
    }
  }
  std::vector<uint8_t> cov_classes;
  const auto coverage = [&] {
    if (explorable.empty()) return 0.0;
    cov_classes.resize(static_cast<size_t>(cov_dims.prod()));
    map.voxelClasses(cov_lo, cov_dims, cov_classes.data());
    int64_t seen = 0;
    const uint8_t unknown = static_cast<uint8_t>(mapping::VoxelClass::kUnknown);
    for (const size_t o : cov_offsets) seen += cov_classes[o] != unknown;
    return static_cast<double>(seen) / static_cast<double>(explorable.size());
  };
  // Colour is rendered only for a detector that reads it (the map uses depth only).
  // The distant world matters to a detector reading ids only where an object may be seen there.
  const sim::RenderChannels render_channels{.rgb = detector->usesRgb(),
                                            .instance_ids = true,
                                            .distant_world = detector->usesRgb(),
                                            .distant_objects_max_m = detector->maxDistanceM()};
  const Transformation T_B_C = sc.camera.T_B_C();

  r.found_s.assign(n_obj, std::nullopt);
  r.found_checkpoint_s.assign(n_obj, std::nullopt);
  std::ostringstream traj_csv, steps_csv;
  traj_csv << "time_s,x,y,z,yaw_rad\n";
  steps_csv << "time_s,samples,nodes,best_value,gain_expl,gain_obj,action,waypoints,goal_x,goal_y,"
               "goal_z,goal_yaw,time_ms\n";
  char line[256];

  // Integer step counters keep simulated times exact and identical between runs.
  const double dt = 1.0 / sc.vehicle.controller_rate_hz;
  const long n_steps = std::lround(sc.mission_s * sc.vehicle.controller_rate_hz);
  const double frame_period = 1.0 / sc.camera.rate_hz;
  const long traj_decimation =
      std::max(1L, std::lround(sc.vehicle.controller_rate_hz / 10.0));  // trajectory.csv at 10 Hz
  long next_frame = 0;       // Frame index: next frame at next_frame * frame_period.
  long next_checkpoint = 1;  // Checkpoint index: at next_checkpoint * checkpoint_period_s.

  Eigen::Vector3d pos = T_W_start.translation();
  double yaw = yawOf(T_W_start);
  std::unique_ptr<sim::Trajectory> traj;
  double traj_t0 = 0;
  double hover_until = -1;  // After a failed planning step.
  int consecutive_failures = 0;
  double sum_samples = 0, sum_nodes = 0;
  bool stop = false;
  double t = 0;
  long k = 0;

  const auto checkFound = [&](double time_s, std::vector<std::optional<double>>* found) {
    for (size_t i = 0; i < n_obj; ++i) {
      if ((*found)[i]) continue;
      const auto& o = world.objects[i];
      if (map.countLabelled(o.gt_box_W, o.class_id) >= sc.found_min_voxels) (*found)[i] = time_s;
    }
  };
  const auto allFound = [&] {
    for (const auto& f : r.found_s) {
      if (!f) return false;
    }
    return n_obj > 0;
  };
  long last_checkpoint_ms = -1;  // checkpointName() of the previous checkpoint.
  const auto checkpoint = [&](double time_s) {
    StageTimer timer(&r.stages.checkpoint);
    checkFound(time_s, &r.found_checkpoint_s);
    if (!options_.write_checkpoints) return;
    const std::string rel = checkpointName(time_s, &last_checkpoint_ms);
    const Status st = map.save(out_dir + "/" + rel);
    if (!st.ok()) throw OutputError("checkpoint " + rel + ": " + st.message());
    r.checkpoint_times_s.push_back(time_s);
    r.checkpoint_files.push_back(rel);
    r.checkpoint_coverage.push_back(coverage());
    int surface = 0, frontier = 0;
    for (const mapping::LabelledVoxel& v : map.labelledVoxels())
      (v.frontier ? frontier : surface)++;
    r.checkpoint_labelled_surface.push_back(surface);
    r.checkpoint_labelled_frontier.push_back(frontier);
  };

  Frame frame;  // Reused: render() keeps its images when the size matches.
  try {
    for (k = 0;; ++k) {
      t = static_cast<double>(k) * dt;
      if (k % traj_decimation == 0) {
        std::snprintf(line, sizeof(line), "%.2f,%.4f,%.4f,%.4f,%.4f\n", t, pos.x(), pos.y(),
                      pos.z(), yaw);
        traj_csv << line;
      }
      // Camera frame: render, detect, integrate, label, online found test.
      if (static_cast<double>(next_frame) * frame_period <= t + 1e-9) {
        ++next_frame;
        ++r.frames;
        const Transformation T_W_C = poseFromXyzYaw(pos, yaw) * T_B_C;
        {
          StageTimer timer(&r.stages.render);
          renderer.render(T_W_C, &frame, render_channels);
          frame.time_s = t;
          sim::applyDepthNoise(sc.depth_noise, depth_rng, &frame.depth_m);
        }
        Detections dets;
        {
          StageTimer timer(&r.stages.detect);
          dets = detector->detect(frame);
        }
        {
          StageTimer timer(&r.stages.integrate);
          map.integrate(frame);
        }
        if (!dets.empty()) {
          StageTimer timer(&r.stages.esdf);
          map.updateEsdf();  // label() reads ESDF gradients (eq. 2).
        }
        {
          StageTimer timer(&r.stages.label);
          map.label(dets, frame.camera, frame.T_W_C, pos);
          checkFound(t, &r.found_s);
        }
        if (sc.stop_when_all_found && allFound()) {
          r.message = "all objects found";
          stop = true;
        }
      }
      if (k > 0 && static_cast<double>(next_checkpoint) * sc.checkpoint_period_s <= t + 1e-9) {
        ++next_checkpoint;
        checkpoint(t);
      }
      if (stop || k >= n_steps) break;

      // Planning at a segment end.
      if (!traj && t + 1e-9 >= hover_until) {
        {
          StageTimer timer(&r.stages.esdf);
          map.updateEsdf();  // The planner checks its segments against the ESDF.
        }
        StageTimer timer(&r.stages.plan);
        planners::PlannerInput in;
        in.map = &map;
        in.current.position = pos;
        in.current.yaw_rad = yaw;
        in.time_s = t;
        const planners::PlanResult plan = planner->plan(in);
        ++r.planner_steps;
        if (plan.stats.best_gain_obj > 0) ++r.steps_with_object_gain;
        ++r.actions[plan.stats.action.empty() ? "none" : plan.stats.action];
        sum_samples += plan.stats.samples_drawn;
        sum_nodes += plan.stats.nodes_in_tree;
        // The chosen segment's goal goes into the step's row of planner_steps.csv.
        const planners::Viewpoint goal =
            plan.segment.waypoints.empty() ? in.current : plan.segment.waypoints.back();
        std::snprintf(line, sizeof(line),
                      "%.2f,%d,%d,%.6g,%.6g,%.6g,%s,%zu,%.4f,%.4f,%.4f,%.4f,%.3f\n", t,
                      plan.stats.samples_drawn, plan.stats.nodes_in_tree, plan.stats.best_value,
                      plan.stats.best_gain_expl, plan.stats.best_gain_obj,
                      plan.stats.action.empty() ? "-" : plan.stats.action.c_str(),
                      plan.segment.waypoints.size(), goal.position.x(), goal.position.y(),
                      goal.position.z(), goal.yaw_rad, plan.stats.time_ms);
        steps_csv << line;
        if (plan.status == planners::PlanStatus::kExhausted) {
          r.status = "exhausted";
          r.message =
              "planner: " + (plan.message.empty() ? "nothing left to explore" : plan.message);
          break;
        }
        if (plan.status == planners::PlanStatus::kFailed || plan.segment.waypoints.empty()) {
          ++r.planner_failed_steps;
          if (++consecutive_failures >= kMaxConsecutivePlanFailures) {
            r.status = "exhausted";
            r.message = "planner failed " + std::to_string(consecutive_failures) +
                        " times in a row" + (plan.message.empty() ? "" : ": " + plan.message);
            break;
          }
          hover_until = t + kPlanRetryWaitS;
        } else {
          consecutive_failures = 0;
          std::vector<sim::Waypoint> path;
          path.push_back({pos, yaw});  // The vehicle starts from where it is, exactly.
          for (size_t i = 0; i < plan.segment.waypoints.size(); ++i) {
            const auto& w = plan.segment.waypoints[i];
            if (i == 0 && (w.position - pos).norm() < 1e-6) {
              path.front().yaw_rad = yaw;
              continue;
            }
            path.push_back({w.position, w.yaw_rad});
          }
          if (path.size() < 2) {
            path.push_back(path.front());  // A turn-in-place or null segment: still a trajectory.
            path.back().yaw_rad = plan.segment.waypoints.back().yaw_rad;
          }
          int fallbacks = 0;
          traj = sim::makeTrajectory(sc.vehicle, path, &fallbacks);
          r.trajectory_fallbacks += fallbacks;
          traj_t0 = t;
          ++r.segments;
        }
      }

      // Fly one controller step (hover when there is no trajectory).
      {
        StageTimer timer(&r.stages.fly);
        if (traj) {
          const double t_next = static_cast<double>(k + 1) * dt;
          const double tau = std::min(t_next - traj_t0, traj->duration_s());
          const sim::VehicleState s = traj->sample(tau);
          // The world is static: a vehicle that does not move (hover, turn) cannot hit it.
          const bool moved = (s.position - pos).squaredNorm() > 1e-18;
          if (const auto frac = moved ? collision.sweepFraction(pos, s.position) : std::nullopt) {
            r.collided = true;
            r.collision_time_s = t + *frac * dt;
            r.collision_position_W = pos + *frac * (s.position - pos);
            r.path_length_m += (r.collision_position_W - pos).norm();
            pos = r.collision_position_W;
            r.status = "collided";
            char msg[160];
            std::snprintf(msg, sizeof(msg), "collision at t = %.3f s, (%.3f, %.3f, %.3f)",
                          r.collision_time_s, pos.x(), pos.y(), pos.z());
            r.message = msg;
            t = r.collision_time_s;
            break;
          }
          r.path_length_m += (s.position - pos).norm();
          pos = s.position;
          yaw = s.yaw_rad;
          if (t_next - traj_t0 >= traj->duration_s() - 1e-9) traj.reset();
        }
      }
    }
  } catch (const std::exception& e) {
    r.status = "failed";
    r.message = std::string("exception at t = ") + std::to_string(t) + " s: " + e.what();
  }
  r.sim_time_s = r.collided ? r.collision_time_s : t;

  // The end state is always a checkpoint: an early end (or a mission off the checkpoint grid)
  // writes one last checkpoint at its time.
  if (r.status != "failed" &&
      (r.checkpoint_times_s.empty() || r.checkpoint_times_s.back() < r.sim_time_s - 1e-9)) {
    try {
      checkpoint(r.sim_time_s);
    } catch (const std::exception& e) {
      r.status = "failed";
      r.message = e.what();
    }
  }
  r.final_coverage = coverage();
  if (r.status == "exhausted") {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "; %.1f %% of the explorable free volume observed",
                  100.0 * r.final_coverage);
    r.message += buf;
  }
  if (r.planner_steps > 0) {
    r.mean_samples = sum_samples / r.planner_steps;
    r.mean_nodes = sum_nodes / r.planner_steps;
  }

  // --- Results: trajectory and planner steps first, trial.json last (its presence = complete).
  if (r.collided) {
    std::snprintf(line, sizeof(line), "%.3f,%.4f,%.4f,%.4f,%.4f\n", r.collision_time_s, pos.x(),
                  pos.y(), pos.z(), yaw);
    traj_csv << line;
  }
  writeFileAtomic(out_dir + "/trajectory.csv", traj_csv.str());
  writeFileAtomic(out_dir + "/planner_steps.csv", steps_csv.str());

  r.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  r.real_time_factor = r.wall_s > 0 ? r.sim_time_s / r.wall_s : 0;
  r.peak_rss_mib = peakRssMiB();

  const Json skeleton = trialSkeleton(sc, &world);
  Json j = Json::object();
  j["format"] = "ooe.trial/1";
  j["scenario"] = sc.name;
  j["scenario_path"] = sc.source_path;
  j["variant"] = options_.variant;
  j["planner"] = planner_;
  j["seed"] = seed_;
  j["status"] = r.status;
  j["message"] = r.message;
  j["mission_s"] = sc.mission_s;
  j["sim_time_s"] = r.sim_time_s;
  j["path_length_m"] = r.path_length_m;
  j["found_min_voxels"] = sc.found_min_voxels;
  j["objects"] = skeleton["objects"];
  j["world"] = skeleton["world"];
  Json found = Json::array(), found_cp = Json::array();
  for (size_t i = 0; i < n_obj; ++i) {
    const auto& o = world.objects[i];
    found.push_back(Json{{"id", o.id}, {"class", o.class_name}, {"time_s", optTime(r.found_s[i])}});
    found_cp.push_back(
        Json{{"id", o.id}, {"class", o.class_name}, {"time_s", optTime(r.found_checkpoint_s[i])}});
  }
  j["found"] = found;
  j["found_checkpoints"] = found_cp;
  j["collision"] =
      r.collided ? Json{{"time_s", r.collision_time_s}, {"position", vec3(r.collision_position_W)}}
                 : Json(nullptr);
  Json cps = Json::array();
  std::optional<double> t50, t90;
  for (size_t i = 0; i < r.checkpoint_files.size(); ++i) {
    cps.push_back(Json{{"time_s", r.checkpoint_times_s[i]},
                       {"file", r.checkpoint_files[i]},
                       {"coverage", r.checkpoint_coverage[i]},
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
  ps["mean_samples"] = r.mean_samples;
  ps["mean_nodes"] = r.mean_nodes;
  ps["exhausted"] = r.status == "exhausted";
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
  j["config"]["planner"] = configToJson(planners::plannerConfigFor(planner_, sc.planner));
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
  r.json = j;
  writeJsonAtomic(out_dir + "/trial.json", j);
  return r;
}

}  // namespace ooe::runner
