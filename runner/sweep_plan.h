#pragma once
// From files to a SweepPlan: loads a sweep file and its scenarios (scenarios/), checks planner
// names, and provides the trial function that runs a real Trial (runner/trial.h) in each worker.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ooe/runner/sweep.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/sweep.h"

namespace ooe::runner {

struct LoadedSweep {
  SweepPlan plan;
  // By TrialSpec::scenarioKey() ("<name>" or "<name>/<variant>"), fully resolved.
  std::map<std::string, scenarios::Scenario> scenarios;
};

// Throws InputError (file, line, key) for a bad sweep or scenario file, an unknown planner or two
// scenarios with the same name (their trials would share folders).
// `sets`: command-line overrides "key=value" (--set), applied over the file's overrides.
LoadedSweep loadSweepPlan(const std::string& sweep_path, const std::vector<std::string>& sets = {});
// One trial as a sweep of one (`ooe run`): the scenario file, with mission_minutes and the
// "key=value" overrides when given.
LoadedSweep singleTrialPlan(const std::string& scenario_path, const std::string& planner,
                            uint64_t seed, std::optional<double> mission_minutes,
                            const std::vector<std::string>& sets = {});
// Runs Trial(scenarios.at(spec.scenarioKey()), spec.planner, spec.seed) into the trial folder.
TrialFunction scenarioTrialFunction(const std::map<std::string, scenarios::Scenario>& scenarios);

}  // namespace ooe::runner
