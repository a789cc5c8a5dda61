#pragma once
// A sweep file: scenarios x planners x seeds (grid expansion), e.g. the paper's 30 seeds per
// planner (§IV-A, scenarios/paper_sweep.yaml):
//   scenarios: [paper_maze.yaml]        # relative to the sweep file, or absolute
//   planners: [ours, aeos]
//   seeds: [1, 2, 3]  or  seeds: {from: 1, count: 30}
//   mission_minutes: 15                 # optional, overrides every scenario's mission_s
//   overrides: {planner: {samples_per_step: 40}}   # optional, same keys as a scenario file

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace ooe::scenarios {

struct SweepSpec {
  std::string source_path;                  // The sweep file.
  std::vector<std::string> scenario_paths;  // Absolute paths.
  std::vector<std::string> planners;
  std::vector<uint64_t> seeds;
  std::optional<double> mission_minutes;
  std::string overrides_yaml;  // The `overrides:` node as YAML text ("" if none).
};

struct TrialSpec {
  std::string scenario_path;
  std::string scenario_name;
  std::string planner;
  uint64_t seed = 0;
  // Stable key "<scenario>/<planner>/<seed>", also the trial's folder under trials/.
  std::string key() const;
};

// Throws InputError "FILE:LINE: KEY: message".
SweepSpec loadSweep(const std::string& path);
// Adds command-line overrides "key.path=value" (value in YAML: 0.5, [4, 6], mesh) to the sweep's
// overrides, after and over those of the file; the keys are checked like a scenario's (an unknown
// one is an InputError naming `what` and the key).
void addSetOverrides(const std::vector<std::string>& sets, const std::string& what,
                     SweepSpec* sweep);
// Loads a scenario and applies the sweep's overrides and mission length (validated after).
Scenario loadScenarioForSweep(const std::string& scenario_path, const SweepSpec& sweep);
// The grid in a fixed order: scenario-major, then planner, then seed.
std::vector<TrialSpec> expandTrials(const SweepSpec& sweep);

}  // namespace ooe::scenarios
