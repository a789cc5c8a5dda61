// What a sweep costs besides its trials' loops, and what a merge costs:
//  - fork_write: the sweep machinery alone (fork a worker, write trial.json, reap it, update the
//    manifest), per trial, with a trial function that only writes its trial.json;
//  - trial_setup: a real trial of a mission of 0.6 s through the sweep (fork, scenario and world
//    set-up, renderer and map construction, the first frames, the closing checkpoint, the
//    writes), per trial: the fixed cost every trial pays;
//  - trial_full: one whole mission on one core (default 15 minutes), for scale;
//  - merge_90: `ooe merge` of three shards of 90 trials (trial.json, trajectory.csv,
//    planner_steps.csv and 30 checkpoint files each) on one file system (hard links).
// Prints the set-up and machinery as a share of the full trial. Goals: < 5 % of a 15-minute
// trial; merge of 90 trials < 2 s.
//   bench_sweep [--minutes M] [--scenario scenarios/paper_maze.yaml] [--json bench_sweep.json]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "ooe/bench/harness.h"
#include "ooe/runner/io.h"
#include "ooe/runner/sweep.h"
#include "ooe/runner/sweep_plan.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"

namespace fs = std::filesystem;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The smallest complete trial.json (what trialComplete() and merge need).
ooe::runner::TrialOutcome writeMinimalTrialJson(const ooe::scenarios::TrialSpec& spec,
                                                const std::string& dir) {
  ooe::runner::Json j = ooe::runner::Json::object();
  j["format"] = "ooe.trial/1";
  j["scenario"] = spec.scenario_name;
  j["planner"] = spec.planner;
  j["seed"] = spec.seed;
  j["status"] = "completed";
  ooe::runner::writeJsonAtomic(dir + "/trial.json", j);
  return {};
}

// A sweep file of `count` trials of ours on `scenario`, `minutes` long.
std::string writeSweep(const fs::path& dir, const std::string& scenario, int count,
                       double minutes) {
  const fs::path p = dir / "bench_sweep.yaml";
  std::ofstream(p) << "scenarios: [" << scenario
                   << "]\nplanners: [ours]\nseeds: {from: 1, count: " << count
                   << "}\nmission_minutes: " << minutes << "\n";
  return p.string();
}

// Three shards of a 90-trial sweep, each trial folder with the files a 15-minute trial has (the
// checkpoints 64 KiB each instead of ~0.6 MB: a hard link costs the same for any size).
std::vector<std::string> fakeShards(const fs::path& dir) {
  ooe::runner::SweepPlan plan;
  for (int s = 1; s <= 90; ++s) {
    ooe::scenarios::TrialSpec t;
    t.scenario_path = "/bench/paper_maze.yaml";
    t.scenario_name = "paper_maze";
    t.planner = s <= 30 ? "ours" : s <= 60 ? "aeos" : "volumetric";
    t.seed = static_cast<uint64_t>((s - 1) % 30 + 1);
    plan.grid.push_back(t);
  }
  plan.sweep["source_path"] = "/bench/sweep.yaml";
  plan.scenarios["paper_maze"] = "name: paper_maze\n";
  const std::string blob(64 * 1024, 'x');
  const auto trial = [&](const ooe::scenarios::TrialSpec& spec, const std::string& d) {
    std::ofstream(d + "/trajectory.csv") << std::string(300 * 1024, '1');
    std::ofstream(d + "/planner_steps.csv") << std::string(60 * 1024, '2');
    fs::create_directories(d + "/checkpoints");
    for (int c = 1; c <= 30; ++c)
      std::ofstream(d + "/checkpoints/" + std::to_string(c) + ".map") << blob;
    return writeMinimalTrialJson(spec, d);
  };
  std::vector<std::string> shards;
  for (int i = 1; i <= 3; ++i) {
    ooe::runner::SweepOptions o;
    o.out_dir = (dir / ("shard" + std::to_string(i))).string();
    o.jobs = 2;
    o.progress = 0;
    o.shard = {i, 3};
    ooe::runner::runSweep(plan, trial, o);
    shards.push_back(o.out_dir);
  }
  return shards;
}

}  // namespace

int main(int argc, char** argv) {
  double minutes = 15.0;
  std::string scenario = std::string(OOE_SOURCE_DIR) + "/scenarios/paper_maze.yaml";
  std::string json = "bench_sweep.json";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--minutes") {
      minutes = std::atof(v.c_str());
    } else if (k == "--scenario") {
      scenario = fs::absolute(v).string();
    } else if (k == "--json") {
      json = v;
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const fs::path dir = fs::temp_directory_path() / ("ooe_bench_sweep_" + std::to_string(getpid()));
  try {
    fs::create_directories(dir);
    ooe::bench::Suite suite("sweep");
    ooe::bench::Options per_trial{.warmup = 0, .repetitions = 1, .unit = "trial"};

    // The machinery alone: 40 trials that only write trial.json, one worker.
    {
      ooe::runner::SweepPlan plan;
      for (int s = 1; s <= 40; ++s) {
        ooe::scenarios::TrialSpec t;
        t.scenario_path = "/bench/toy.yaml";
        t.scenario_name = "toy";
        t.planner = "ours";
        t.seed = static_cast<uint64_t>(s);
        plan.grid.push_back(t);
      }
      plan.sweep["source_path"] = "/bench/toy_sweep.yaml";
      plan.scenarios["toy"] = "name: toy\n";
      const auto trial = [](const ooe::scenarios::TrialSpec& spec, const std::string& d) {
        return writeMinimalTrialJson(spec, d);
      };
      ooe::runner::SweepOptions o;
      o.out_dir = (dir / "machinery").string();
      o.jobs = 1;
      o.progress = 0;
      const auto t0 = std::chrono::steady_clock::now();
      ooe::runner::runSweep(plan, trial, o);
      per_trial.items_per_call = 40;
      suite.addSamples("fork_write", {seconds(t0) * 1e3}, per_trial);
    }
    // A real trial's fixed cost: 5 trials of 0.6 s missions through the sweep.
    {
      const std::string sweep = writeSweep(dir, scenario, 5, 0.01);
      const ooe::runner::LoadedSweep loaded = ooe::runner::loadSweepPlan(sweep);
      ooe::runner::SweepOptions o;
      o.out_dir = (dir / "setup").string();
      o.jobs = 1;
      o.progress = 0;
      const auto t0 = std::chrono::steady_clock::now();
      ooe::runner::runSweep(loaded.plan, ooe::runner::scenarioTrialFunction(loaded.scenarios), o);
      per_trial.items_per_call = 5;
      suite.addSamples("trial_setup", {seconds(t0) * 1e3}, per_trial);
    }
    // One whole mission, for scale.
    double full_s = 0;
    {
      ooe::scenarios::Scenario sc = ooe::scenarios::loadScenario(scenario);
      ooe::runner::TrialOptions opt;
      opt.mission_s = minutes * 60.0;
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = ooe::runner::Trial(sc, "ours", 1, opt).run((dir / "full").string());
      full_s = seconds(t0);
      per_trial.items_per_call = 1;
      suite.addSamples("trial_full", {full_s * 1e3}, per_trial);
      char buf[96];
      std::snprintf(buf, sizeof(buf), "%.0f of %.0f s simulated (%s)", r.sim_time_s,
                    opt.mission_s.value(), ooe::runner::toString(r.status));
      suite.note("trial_full_sim", buf);
      // A trial that ended early (exhausted) would shrink the reference: scale it to the mission.
      if (r.sim_time_s > 0) full_s *= opt.mission_s.value() / r.sim_time_s;
    }
    // Merge of 90 trials, three times into a fresh folder.
    {
      const std::vector<std::string> shards = fakeShards(dir);
      std::vector<double> ms;
      int linked = 0;
      for (int rep = 0; rep < 3; ++rep) {
        const fs::path out = dir / ("merged" + std::to_string(rep));
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = ooe::runner::mergeSweeps(out.string(), shards);
        ms.push_back(seconds(t0) * 1e3);
        linked = r.files_linked;
        if (r.copied != 90 || !r.missing.empty()) throw std::runtime_error("merge: not 90 trials");
      }
      suite.addSamples("merge_90", ms, {.warmup = 0, .repetitions = 3, .unit = "merge"});
      suite.note("merge_files_linked", std::to_string(linked));
    }
    const auto share = [&](const char* name) {
      for (const auto& r : suite.results()) {
        if (r.name == name) return 100.0 * r.perItemMedianMs() / (full_s * 1e3);
      }
      return 0.0;
    };
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%.3f %% of a %.0f-minute trial (goal < 5 %%)",
                  share("trial_setup"), minutes);
    suite.note("setup_share", buf);
    std::snprintf(buf, sizeof(buf), "%.3f %% of a %.0f-minute trial", share("fork_write"), minutes);
    suite.note("machinery_share", buf);
    suite.print();
    suite.writeJson(json);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sweep: %s\n", e.what());
    fs::remove_all(dir);
    return 1;
  }
  fs::remove_all(dir);
  return 0;
}
