#pragma once
// Sweeps: a grid of trials run in parallel worker processes, resumable, shardable
// over a cluster job array, with a manifest.json of provenance and resolved configs, and merge of
// shard folders. Results layout: docs/results-format.md.
//
// Each trial runs in its own fork()ed child: a crash, abort or exception in one trial is recorded
// as a `failed` trial.json (by the child for exceptions, by the parent for signals and bad exits)
// and the sweep goes on. Children die with the parent (PR_SET_PDEATHSIG), so a killed sweep leaves
// no stray trial writing behind it; `resume` then reruns exactly the trials without a complete
// trial.json.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ooe/runner/io.h"
#include "ooe/scenarios/sweep.h"

namespace ooe::runner {

// What a trial function reports back (informational: the parent reads trial.json).
struct TrialOutcome {
  std::string status = "completed";  // completed | collided | exhausted | failed
  std::string message;
};

// Runs one trial into `dir` (it exists and is empty) and writes dir/trial.json last, atomically.
// May throw: the exception's message is recorded in a failed trial.json.
using TrialFunction =
    std::function<TrialOutcome(const scenarios::TrialSpec& spec, const std::string& dir)>;

// Everything the sweep machinery needs besides the trial function; planSweep() builds it from a
// sweep file, tests build it by hand.
struct SweepPlan {
  std::vector<scenarios::TrialSpec> grid;  // The whole grid, in expandTrials() order.
  Json sweep = Json::object();             // The sweep spec, for the manifest.
  // TrialSpec::scenarioKey() ("<name>", or "<name>/<variant>") -> fully resolved YAML text.
  Json scenarios = Json::object();
  // TrialSpec::scenarioKey() -> the scenario-level keys of a trial.json (scenario, objects, found
  // with null times, config, ...), used to fill the trial.json of a trial that failed before
  // writing one.
  std::map<std::string, Json> failed_skeleton;
};

struct ShardSpec {
  int index = 1;  // 1-based.
  int count = 1;
  bool operator==(const ShardSpec&) const = default;
};

// Parses "I/N" (1 <= I <= N); throws InputError naming `what`.
ShardSpec parseShard(const std::string& text, const std::string& what = "--shard");
// The shard of a Slurm job-array task, whatever the array's base (--array=0-7 or 1-8, a step):
// its position among SLURM_ARRAY_TASK_MIN..MAX (in steps of SLURM_ARRAY_TASK_STEP) out of
// SLURM_ARRAY_TASK_COUNT. `env` reads a variable (nullptr when unset). InputError naming the
// variable when one is missing or not a number.
ShardSpec shardFromSlurm(const std::function<const char*(const char*)>& env);
// The trials of one shard: grid index % count == index - 1 (deterministic, balanced).
std::vector<scenarios::TrialSpec> shardTrials(const std::vector<scenarios::TrialSpec>& grid,
                                              const ShardSpec& shard);

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;               // Worker processes at once.
  bool resume = false;        // Skip trials whose trial.json is complete (failed ones included).
  bool retry_failed = false;  // With resume: rerun trials whose trial.json says failed.
  bool overwrite = false;     // Rerun every trial and replace the manifest (`ooe run`).
  ShardSpec shard;
  // Progress on stderr, 0 off: else a line rewritten in place on a terminal, one line per finished
  // trial into a file or pipe.
  int progress = -1;
};

struct SweepReport {
  int grid = 0;                          // Trials in the whole grid.
  int in_shard = 0;                      // Trials of this shard.
  int skipped = 0;                       // Already complete (resume).
  int ran = 0;                           // Run now.
  std::map<std::string, int> by_status;  // Status counts of the trials run now.
  double wall_s = 0;
  int failed() const;
};

// TrialSpec::key(), "<scenario>[/<variant>]/<planner>/<seed>": the trial's folder under trials/.
std::string trialKey(const scenarios::TrialSpec& spec);
// Worker processes a sweep starts by default: the CPUs of this process's affinity mask (what
// taskset or a cluster allocation grants, not every CPU of the node), at most SLURM_CPUS_PER_TASK
// where that is a positive integer; at least 1.
int defaultJobs();
std::string trialDir(const std::string& out_dir, const scenarios::TrialSpec& spec);
// True when `path` holds a parseable trial.json with a format and a status (written last).
bool trialComplete(const std::string& path, std::string* status = nullptr);
// The part of a trial.json that must be byte-identical between runs of the same trial: without
// `timing` and without provenance date, host and cpu.
Json comparableTrialJson(const Json& trial);
// The trial.json of a trial that failed before writing its own.
Json failedTrialJson(const scenarios::TrialSpec& spec, const Json& skeleton,
                     const std::string& message, double wall_s);

// For a resume: loads again the plugins that the sweep in out_dir was run with (its manifest's
// provenance.plugins), unless plugins are loaded already (a --plugin given: the user's choice), so
// that a resumed or requeued sweep needs no repeated --plugin; names each on stderr. Nothing when
// out_dir has no manifest. Throws InputError naming the manifest for a plugin that does not load.
void loadManifestPlugins(const std::string& out_dir);

// Runs the shard's trials. Throws InputError when out_dir already holds another sweep (or any
// results without resume/overwrite).
SweepReport runSweep(const SweepPlan& plan, const TrialFunction& trial,
                     const SweepOptions& options);

struct MergeReport {
  int copied = 0;                    // Trial folders brought into out_dir.
  int files_linked = 0;              // Their files hard-linked (same file system).
  int files_copied = 0;              // Their files copied (another file system, or no links).
  int identical_duplicates = 0;      // Present in several inputs with equal trial.json: kept once.
  std::vector<std::string> missing;  // Grid keys no input has.
};

// Joins shard folders into out_dir: copies trial folders (atomically: copy + rename), refuses
// (InputError) inputs of different sweeps and duplicates whose comparable trial.json differ, and
// writes a manifest of the union.
MergeReport mergeSweeps(const std::string& out_dir, const std::vector<std::string>& dirs);

// Two results folders, trial by trial (the trials/ folders' keys): what a reproducibility check or
// a sharded-against-unsharded comparison needs.
struct DiffReport {
  int same = 0;                        // Trials present in both and identical.
  std::vector<std::string> only_a;     // Trial keys only in the first folder.
  std::vector<std::string> only_b;     // ... only in the second.
  std::vector<std::string> different;  // "KEY: FILE" for each differing file of a shared trial.
  bool identical() const { return only_a.empty() && only_b.empty() && different.empty(); }
};

// Compares every complete trial: trial.json as comparableTrialJson() (timing and provenance date,
// host, cpu aside) and every other file of its folder (trajectory, planner steps, checkpoints)
// byte for byte, CSV columns named time_ms (wall-clock step times) aside. Throws InputError when a
// folder has no trials/. `results_only`: trial.json without its config and provenance too (two
// builds, or a scenario file in another layout, that should give the same results).
DiffReport diffResults(const std::string& dir_a, const std::string& dir_b,
                       bool results_only = false);

}  // namespace ooe::runner
