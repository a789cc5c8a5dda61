// Real-time factor of one trial: simulated seconds per wall second of one mission of a planner on
// the paper maze, on one core, with the wall time per stage and the peak resident memory. Goal:
// >= 100x real time, <= 200 MB.
//   bench_trial [--minutes M] [--planner ours] [--seed 1] [--scenario scenarios/paper_maze.yaml]
//               [--set KEY=VALUE ...] [--json bench_trial.json]
// --set overrides a scenario key as `ooe run --set` does (e.g. mapper.integrator=fast,
// camera.width=640): the same trial under another setting without a copy of the scenario.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "ooe/bench/harness.h"
#include "ooe/runner/sweep_plan.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"

int main(int argc, char** argv) {
  double minutes = 15.0;
  std::string planner = "ours";
  uint64_t seed = 1;
  std::string scenario_path = std::string(OOE_SOURCE_DIR) + "/scenarios/paper_maze.yaml";
  std::string json = "bench_trial.json";
  std::vector<std::string> sets;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--minutes")
      minutes = std::atof(v.c_str());
    else if (k == "--planner")
      planner = v;
    else if (k == "--seed")
      seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (k == "--scenario")
      scenario_path = v;
    else if (k == "--json")
      json = v;
    else if (k == "--set")
      sets.push_back(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  try {
    const ooe::runner::LoadedSweep loaded =
        ooe::runner::singleTrialPlan(scenario_path, planner, seed, minutes, sets);
    const ooe::scenarios::Scenario sc = loaded.scenarios.begin()->second;
    ooe::runner::TrialOptions opt;
    opt.mission_s = minutes * 60.0;
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("ooe_bench_trial_" + std::to_string(getpid()));
    const ooe::runner::TrialResult r = ooe::runner::Trial(sc, planner, seed, opt).run(dir.string());
    fs::remove_all(dir);

    ooe::bench::Suite suite("trial");
    const auto& s = r.stages;
    const double frames = r.frames > 0 ? r.frames : 1;
    const auto stage = [&](const char* name, double total_s, double items, const char* unit) {
      ooe::bench::Options o;
      o.repetitions = 1;
      o.items_per_call = items;
      o.unit = unit;
      suite.addSamples(std::string("stage_") + name, {total_s * 1e3}, o);
    };
    stage("render", s.render, frames, "frame");
    stage("detect", s.detect, frames, "frame");
    stage("integrate", s.integrate, frames, "frame");
    stage("esdf", s.esdf, frames, "frame");
    stage("label", s.label, frames, "frame");
    stage("plan", s.plan, r.planner_steps > 0 ? r.planner_steps : 1, "step");
    stage("checkpoint", s.checkpoint, r.checkpoint_files.empty() ? 1 : r.checkpoint_files.size(),
          "checkpoint");
    stage("fly", s.fly, r.sim_time_s * sc.vehicle.controller_rate_hz, "controller step");
    char buf[64];
    const auto note = [&](const char* key, double v, const char* fmt) {
      std::snprintf(buf, sizeof(buf), fmt, v);
      suite.note(key, buf);
    };
    suite.note("scenario", sc.name);
    suite.note("planner", planner);
    suite.note("status",
               ooe::runner::toString(r.status) + (r.message.empty() ? "" : " (" + r.message + ")"));
    note("sim_time_s", r.sim_time_s, "%.1f");
    note("wall_s", r.wall_s, "%.2f");
    note("real_time_factor", r.real_time_factor, "%.1f");
    note("peak_rss_mib", ooe::bench::peakRssMiB(), "%.1f");
    note("frames", r.frames, "%.0f");
    note("planner_steps", r.planner_steps, "%.0f");
    note("path_length_m", r.path_length_m, "%.1f");
    const double total = s.total() > 0 ? s.total() : 1;
    for (const auto& [name, v] : {std::pair{"share_render", s.render},
                                  {"share_detect", s.detect},
                                  {"share_integrate", s.integrate},
                                  {"share_esdf", s.esdf},
                                  {"share_label", s.label},
                                  {"share_plan", s.plan},
                                  {"share_checkpoint", s.checkpoint},
                                  {"share_fly", s.fly}}) {
      note(name, 100.0 * v / total, "%.1f %%");
    }
    // The trial against its render floor: how many times its rendering the whole trial costs,
    // and each other stage as a multiple of the rendering.
    if (s.render > 0) {
      note("trial_over_render", r.wall_s / s.render, "%.2fx");
      note("integrate_over_render", s.integrate / s.render, "%.2fx");
      note("esdf_over_render", s.esdf / s.render, "%.2fx");
      note("plan_over_render", s.plan / s.render, "%.2fx");
      note("checkpoint_over_render", s.checkpoint / s.render, "%.2fx");
    }
    suite.note("integrator", sc.mapper.integrator);
    char cam[64];
    std::snprintf(cam, sizeof(cam), "%d x %d", sc.camera.width_px, sc.camera.height_px);
    suite.note("camera", cam);
    int found = 0;
    for (const auto& f : r.found_checkpoint_s) found += f.has_value();
    note("objects_found_at_checkpoints", found, "%.0f");
    suite.print();
    suite.writeJson(json);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_trial: %s\n", e.what());
    return 1;
  }
  return 0;
}
