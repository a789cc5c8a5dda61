#pragma once
// A sweep file: scenarios x planners x seeds (grid expansion), e.g. the paper's 30 seeds per
// planner (§IV-A, experiments/paper_sweep.yaml):
//   scenarios: [paper_maze.yaml]        # relative to the sweep file, or absolute
//   planners: [ours, aeos]
//   seeds: [1, 2, 3]  or  seeds: {from: 1, count: 30}
//   mission_minutes: 15                 # optional, overrides every scenario's mission_s
//   overrides: {planner: {ours: {samples_per_step: 40}}}   # optional, keys of a scenario file
//   grid:                               # optional: every combination of the listed values
//     planner.ours.object_gain_factor: [0, 3000]
//     detector.ground_truth.max_distance_m: [4, 10]
//   variants:                           # optional: named override sets
//     slow: {vehicle: {v_max_m_s: 0.5}}
//   plugins: [build/libmy_planner.so]   # optional: loaded before the rest is read
//   python: [my_planner.py]             # optional: Python files registering planners (ooe.sweep)
// Each grid point and each variant is a variant of the sweep: a dimension of its results (a folder
// level under trials/, a column of summary.csv). A grid point is named by its values
// ("object_gain_factor=0+max_distance_m=4", a key's last part unless two keys share it); with both
// grid and variants every variant is combined with every grid point ("slow+object_gain_factor=0").
// A variant's overrides apply over `overrides`.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ooe/scenarios/scenario.h"

namespace ooe::scenarios {

// A named set of scenario overrides (one grid point, a named variant, or both combined).
struct Variant {
  std::string name;            // Folder-safe: letters, digits, _ - . = +
  std::string overrides_yaml;  // Scenario keys as YAML text, applied over the sweep's overrides.
};

struct SweepSpec {
  std::string source_path;                  // The sweep file.
  std::vector<std::string> scenario_paths;  // Absolute paths.
  std::vector<std::string> planners;
  std::vector<uint64_t> seeds;
  std::optional<double> mission_minutes;
  std::string overrides_yaml;        // The `overrides:` node as YAML text ("" if none).
  std::vector<Variant> variants;     // Grid points x named variants, in file order; empty: none.
  std::vector<std::string> plugins;  // `plugins:` as absolute paths (runner/plugin.h loads them).
  // `python:` as absolute paths: Python files registering planners (ooe's Python package loads
  // them; runner/plugin.h).
  std::vector<std::string> python;
};

struct TrialSpec {
  std::string scenario_path;
  std::string scenario_name;
  std::string variant;  // Variant name, "" when the sweep has none.
  std::string planner;
  uint64_t seed = 0;
  // Stable key "<scenario>[/<variant>]/<planner>/<seed>", also the trial's folder under trials/.
  std::string key() const;
  // "<scenario>[/<variant>]": which resolved scenario the trial runs.
  std::string scenarioKey() const;
};

// Throws InputError "FILE:LINE: KEY: message". Planner names and scenario sections are checked
// against what is registered: load the sweep's plugins (sweepPlugins) first.
SweepSpec loadSweep(const std::string& path);
// The sweep file's `python:` alone, as absolute paths (each must exist). Throws InputError.
std::vector<std::string> sweepPython(const std::string& path);
// The sweep file's `plugins:` alone, as absolute paths (each must exist). Throws InputError.
std::vector<std::string> sweepPlugins(const std::string& path);
// Adds command-line overrides "key.path=value" (value in YAML: 0.5, [4, 6], mesh) to the sweep's
// overrides, after and over those of the file; the keys are checked like a scenario's (an unknown
// one is an InputError naming `what` and the key). A key that a variant of the sweep sets is an
// InputError too: it would make the variants equal.
void addSetOverrides(const std::vector<std::string>& sets, const std::string& what,
                     SweepSpec* sweep);
// Loads a scenario and applies the sweep's overrides, the variant's (when given) and the mission
// length (validated after).
Scenario loadScenarioForSweep(const std::string& scenario_path, const SweepSpec& sweep,
                              const Variant* variant = nullptr);
// The grid in a fixed order: scenario-major, then variant, then planner, then seed.
std::vector<TrialSpec> expandTrials(const SweepSpec& sweep);

}  // namespace ooe::scenarios
