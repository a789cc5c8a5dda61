// `ooe sweep SWEEP.yaml --out DIR --jobs N [--resume] [--shard I/N]`: a grid of trials.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/sweep.h"
#include "ooe/runner/sweep_plan.h"
#include "ooe/scenarios/sweep.h"

namespace {
namespace cmd_sweep {

// A sweep with `python:` files runs in ooe's Python package (python3 -m ooe sweep, the same
// options): the folder holding the package `ooe` beside this executable (the build tree's
// python/, an install's lib/python3/dist-packages), or OOE_PYTHONPATH. Returns only when none is
// found (then the sweep is refused) or exec fails.
void handOverToPython(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("OOE_PYTHONPATH"); env != nullptr && *env != '\0')
    candidates.emplace_back(env);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "python");
    candidates.push_back(exe.parent_path().parent_path() / "lib" / "python3" / "dist-packages");
  }
  for (const fs::path& dir : candidates) {
    if (!fs::is_regular_file(dir / "ooe" / "__main__.py", ec)) continue;
    std::string path = dir.string();
    if (const char* old = std::getenv("PYTHONPATH"); old != nullptr && *old != '\0')
      path += std::string(":") + old;
    setenv("PYTHONPATH", path.c_str(), 1);
    std::vector<char*> args;
    std::string python = OOE_PYTHON_EXECUTABLE, dash_m = "-m", ooe = "ooe";
    args.push_back(python.data());
    args.push_back(dash_m.data());
    args.push_back(ooe.data());
    for (int i = 0; i < argc; ++i) args.push_back(argv[i]);  // argv[0] is "sweep".
    args.push_back(nullptr);
    std::fflush(stdout);
    execv(python.c_str(), args.data());
    std::fprintf(stderr, "ooe sweep: could not run %s: %s\n", python.c_str(), std::strerror(errno));
    return;
  }
}

constexpr const char* kUsage =
    "usage: ooe sweep SWEEP.yaml --out DIR [--jobs N] [--resume [--retry-failed]] [--shard I/N]\n"
    "                 [--progress | --quiet] [--set KEY=VALUE ...]\n"
    "\n"
    "Runs every trial of a sweep file (scenarios x variants x planners x seeds, see\n"
    "scenarios/sweep.h; variants come from its `grid:` and `variants:`, docs/cluster.md) in\n"
    "parallel worker processes. A trial that crashes or throws is recorded as failed (with its\n"
    "message) and the sweep goes on. Results: DIR/manifest.json (provenance, resolved configs)\n"
    "and DIR/trials/<scenario>[/<variant>]/<planner>/<seed>/ (docs/results-format.md).\n"
    "\n"
    "  --out DIR       results folder (required); refused when it holds another sweep\n"
    "  --jobs N        worker processes at once (default: the CPUs this process may run on,\n"
    "                  its affinity mask as taskset or a Slurm allocation sets it, or\n"
    "                  SLURM_CPUS_PER_TASK where that is set and smaller)\n"
    "  --resume        skip trials whose trial.json is complete; rerun the rest (plugins the\n"
    "                  sweep was run with are loaded again from DIR/manifest.json when no\n"
    "                  --plugin is given)\n"
    "  --retry-failed  with --resume, also rerun trials recorded as failed\n"
    "  --shard I/N     run only trials with grid index % N == I-1 (cluster job arrays: one shard\n"
    "                  per task, each with its own --out; join them with `ooe merge`)\n"
    "  --shard auto    the shard of this Slurm array task (SLURM_ARRAY_TASK_ID, _COUNT, _MIN,\n"
    "                  _STEP: any base, --array=0-7 or 1-8)\n"
    "  --progress      print progress (the default): on a terminal one line kept up to date,\n"
    "                  into a file or pipe one line per finished trial (no carriage returns)\n"
    "  --quiet         print no progress\n"
    "  --set KEY=VALUE override one scenario key in every scenario (repeatable; over the sweep\n"
    "                  file's overrides; part of the sweep: --resume needs the same --set;\n"
    "                  a key that the sweep's grid or variants set is refused)\n"
    "\n"
    "Exit status: 0 when the sweep ran (failed trials are results), 2 bad input (also: DIR is\n"
    "being written by another ooe, whose pid is named), 4 DIR cannot be written, 1 internal\n"
    "error.\n";

int runSweepCommand(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "resume", "retry-failed", "progress", "quiet"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({"out", "jobs", "resume", "retry-failed", "shard", "progress", "quiet", "set"}, 1);
  const std::string sweep_path = args.positional(0, "SWEEP.yaml");
  ooe::runner::SweepOptions opt;
  opt.out_dir = args.require("out");
  opt.jobs = static_cast<int>(args.getInt("jobs", ooe::runner::defaultJobs()));
  if (opt.jobs < 1) throw ooe::InputError("--jobs: must be >= 1");
  opt.resume = args.has("resume");
  opt.retry_failed = args.has("retry-failed");
  if (opt.retry_failed && !opt.resume) throw ooe::InputError("--retry-failed: needs --resume");
  if (args.has("shard")) {
    const std::string shard = args.require("shard");
    opt.shard = shard == "auto" ? ooe::runner::shardFromSlurm([](const char* name) {
      return static_cast<const char*>(std::getenv(name));
    })
                                : ooe::runner::parseShard(shard);
  }
  if (args.has("progress") && args.has("quiet")) {
    throw ooe::InputError("--progress and --quiet: choose one");
  }
  opt.progress = args.has("progress") ? 1 : args.has("quiet") ? 0 : -1;

  if (!ooe::scenarios::sweepPython(sweep_path).empty()) handOverToPython(argc, argv);
  if (opt.resume) ooe::runner::loadManifestPlugins(opt.out_dir);
  const ooe::runner::LoadedSweep loaded =
      ooe::runner::loadSweepPlan(sweep_path, args.getAll("set"));
  const ooe::runner::SweepReport rep =
      ooe::runner::runSweep(loaded.plan, ooe::runner::scenarioTrialFunction(loaded.scenarios), opt);
  std::string statuses;
  for (const auto& [status, n] : rep.by_status) {
    statuses += (statuses.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  }
  std::printf("sweep %s: %d trials", sweep_path.c_str(), rep.in_shard);
  if (opt.shard.count > 1) {
    std::printf(" (shard %d/%d of %d)", opt.shard.index, opt.shard.count, rep.grid);
  }
  std::printf(", ran %d%s%s%s, skipped %d complete, %.1f s; results in %s\n", rep.ran,
              statuses.empty() ? "" : " (", statuses.c_str(), statuses.empty() ? "" : ")",
              rep.skipped, rep.wall_s, opt.out_dir.c_str());
  if (rep.failed() > 0) {
    std::fprintf(stderr, "ooe sweep: %d trial(s) failed; see their trial.json message\n",
                 rep.failed());
  }
  return 0;
}

}  // namespace cmd_sweep
}  // namespace

OOE_REGISTER_COMMAND(sweep, "run a sweep (scenarios x planners x seeds) in parallel",
                     cmd_sweep::runSweepCommand);
