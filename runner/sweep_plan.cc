#include "runner/sweep_plan.h"

#include <filesystem>

#include "common/status.h"
#include "planners/planner.h"
#include "runner/trial.h"

namespace ooe::runner {
namespace fs = std::filesystem;

void checkPlannerName(const std::string& name, const std::string& what) {
  const auto names = planners::plannerNames();
  std::string list;
  for (const auto& n : names) {
    if (n == name) return;
    list += (list.empty() ? "" : ", ") + n;
  }
  throw InputError(what + ": unknown planner '" + name + "' (known: " + list + ")");
}

namespace {

void addScenario(LoadedSweep* out, const scenarios::Scenario& sc) {
  for (const auto& [path, other] : out->scenarios) {
    if (other.name == sc.name && path != sc.source_path) {
      throw InputError(sc.source_path + ": scenario name '" + sc.name + "' is also the name of " +
                       path + " (trial folders would clash)");
    }
  }
  out->scenarios[sc.source_path] = sc;
  out->plan.scenarios[sc.name] = scenarios::toYaml(sc);
  const scenarios::LoadedWorld world = scenarios::loadWorld(sc);
  out->plan.failed_skeleton[sc.source_path] = trialSkeleton(sc, &world);
}

}  // namespace

LoadedSweep loadSweepPlan(const std::string& sweep_path, const std::vector<std::string>& sets) {
  scenarios::SweepSpec spec = scenarios::loadSweep(sweep_path);
  scenarios::addSetOverrides(sets, "--set", &spec);
  for (const auto& p : spec.planners) checkPlannerName(p, sweep_path + ": planners");
  LoadedSweep out;
  for (const auto& path : spec.scenario_paths) {
    scenarios::Scenario sc = scenarios::loadScenarioForSweep(path, spec);
    sc.source_path = path;  // Keys the trial specs (expandTrials uses these paths).
    addScenario(&out, sc);
  }
  out.plan.grid = scenarios::expandTrials(spec);
  Json s = Json::object();
  s["source_path"] = fs::absolute(spec.source_path).lexically_normal().string();
  s["scenarios"] = spec.scenario_paths;
  s["planners"] = spec.planners;
  s["seeds"] = spec.seeds;
  s["mission_minutes"] = spec.mission_minutes ? Json(*spec.mission_minutes) : Json(nullptr);
  s["overrides_yaml"] = spec.overrides_yaml;
  out.plan.sweep = s;
  return out;
}

LoadedSweep singleTrialPlan(const std::string& scenario_path, const std::string& planner,
                            uint64_t seed, std::optional<double> mission_minutes,
                            const std::vector<std::string>& sets) {
  checkPlannerName(planner, "--planner");
  if (mission_minutes && !(*mission_minutes > 0)) throw InputError("--minutes: must be > 0");
  scenarios::SweepSpec overrides;
  overrides.source_path = "--set";
  scenarios::addSetOverrides(sets, "--set", &overrides);
  scenarios::Scenario sc = scenarios::loadScenarioForSweep(scenario_path, overrides);
  if (mission_minutes) sc.mission_s = *mission_minutes * 60.0;
  LoadedSweep out;
  addScenario(&out, sc);
  out.plan.grid.push_back(scenarios::TrialSpec{sc.source_path, sc.name, planner, seed});
  Json s = Json::object();
  s["run"] = fs::absolute(scenario_path).lexically_normal().string();
  s["planner"] = planner;
  s["seed"] = seed;
  s["mission_minutes"] = mission_minutes ? Json(*mission_minutes) : Json(nullptr);
  s["overrides_yaml"] = overrides.overrides_yaml;
  out.plan.sweep = s;
  return out;
}

TrialFunction scenarioTrialFunction(const std::map<std::string, scenarios::Scenario>& scenarios) {
  return [&scenarios](const scenarios::TrialSpec& spec, const std::string& dir) {
    const auto it = scenarios.find(spec.scenario_path);
    if (it == scenarios.end()) throw InputError(spec.scenario_path + ": scenario not loaded");
    Trial trial(it->second, spec.planner, spec.seed);
    const TrialResult r = trial.run(dir);
    return TrialOutcome{r.status, r.message};
  };
}

}  // namespace ooe::runner
