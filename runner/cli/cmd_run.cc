// `ooe run SCENARIO.yaml --planner NAME --seed N --out DIR [--minutes M]`: one trial.
#include <cstdio>
#include <optional>
#include <string>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/sweep.h"
#include "ooe/runner/sweep_plan.h"
#include "ooe/scenarios/scenario.h"

namespace {
namespace cmd_run {

constexpr const char* kUsage =
    "usage: ooe run SCENARIO.yaml --planner NAME [--seed N] [--out DIR] [--minutes M]\n"
    "               [--set KEY=VALUE ...]\n"
    "\n"
    "Runs one trial (scenario, planner, seed) on simulated time and writes\n"
    "DIR/trials/<scenario>/<planner>/<seed>/{trial.json, trajectory.csv, planner_steps.csv,\n"
    "checkpoints/NNNNNN.map} and DIR/manifest.json (docs/results-format.md). The trial runs in a\n"
    "worker process: a crash is recorded as a failed trial. A previous run of the same trial in\n"
    "DIR is replaced.\n"
    "\n"
    "  --planner NAME  ours | aeos | volumetric (or any registered planner)\n"
    "  --seed N        master seed of the trial (default 1)\n"
    "  --out DIR       results folder (default results/run)\n"
    "  --minutes M     mission length in simulated minutes (default: the scenario's mission_s)\n"
    "  --set KEY=VALUE override one scenario key (repeatable), e.g. --set "
    "planner.ours.object_gain_factor=0\n"
    "                  or --set detector.ground_truth.max_distance_m=6 (value in YAML)\n"
    "\n"
    "Exit status: 0 when the trial ran (any status but failed), 1 when it failed, 2 bad input\n"
    "(also: DIR is being written by another ooe), 4 DIR cannot be written.\n";

int runRun(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({"planner", "seed", "out", "minutes", "set"}, 1);
  const std::string scenario = args.positional(0, "SCENARIO.yaml");
  const std::string planner = args.require("planner");
  const int64_t seed = args.getInt("seed", 1);
  if (seed < 0) throw ooe::InputError("--seed: must be >= 0");
  std::optional<double> minutes;
  if (args.has("minutes")) {
    minutes = args.getDouble("minutes", 0);
    if (!(*minutes > 0 && *minutes * 60.0 <= ooe::scenarios::kMaxMissionS))
      throw ooe::InputError("--minutes: must be in (0, " +
                            std::to_string(ooe::scenarios::kMaxMissionS / 60.0) + "]");
  }
  const std::string out = args.getOr("out", "results/run");

  const ooe::runner::LoadedSweep loaded = ooe::runner::singleTrialPlan(
      scenario, planner, static_cast<uint64_t>(seed), minutes, args.getAll("set"));
  ooe::runner::SweepOptions opt;
  opt.out_dir = out;
  opt.overwrite = true;
  opt.progress = 0;
  ooe::runner::runSweep(loaded.plan, ooe::runner::scenarioTrialFunction(loaded.scenarios), opt);

  const std::string path = ooe::runner::trialDir(out, loaded.plan.grid.front()) + "/trial.json";
  const ooe::runner::Json j = ooe::runner::readJson(path);
  const std::string status = j.value("status", std::string("failed"));
  std::printf("%s: %s%s%s\n", loaded.plan.grid.front().scenario_name.c_str(), status.c_str(),
              j.value("message", std::string()).empty() ? "" : ": ",
              j.value("message", std::string()).c_str());
  if (j.contains("sim_time_s")) {
    std::printf("simulated %.1f s, path %.1f m", j["sim_time_s"].get<double>(),
                j["path_length_m"].get<double>());
    if (j["timing"].contains("real_time_factor")) {
      std::printf(
          ", wall %.1f s (%.0fx real time), peak %.0f MiB", j["timing"]["wall_s"].get<double>(),
          j["timing"]["real_time_factor"].get<double>(), j["timing"]["peak_rss_mib"].get<double>());
    }
    std::printf("\n");
  }
  if (j.contains("found") && j["found"].is_array()) {
    for (size_t i = 0; i < j["found"].size(); ++i) {
      const auto& f = j["found"][i];
      const auto& fc = j["found_checkpoints"][i];
      std::printf(
          "  %-12s online %s, checkpoints %s\n", f["id"].get<std::string>().c_str(),
          f["time_s"].is_null() ? "not found"
                                : (std::to_string(f["time_s"].get<double>()) + " s").c_str(),
          fc["time_s"].is_null() ? "not found"
                                 : (std::to_string(fc["time_s"].get<double>()) + " s").c_str());
    }
  }
  std::printf("%s\n", path.c_str());
  return status == "failed" ? 1 : 0;
}

}  // namespace cmd_run
}  // namespace

OOE_REGISTER_COMMAND(run, "run one trial (scenario, planner, seed)", cmd_run::runRun);
