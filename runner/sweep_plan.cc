#include "ooe/runner/sweep_plan.h"

#include <filesystem>

#include "ooe/common/status.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/plugin.h"
#include "ooe/runner/trial.h"

namespace ooe::runner {
namespace fs = std::filesystem;

namespace {

// `key`: the trials' TrialSpec::scenarioKey().
void addScenario(LoadedSweep* out, const scenarios::Scenario& sc, const std::string& key) {
  for (const auto& [k, other] : out->scenarios) {
    if (other.name == sc.name && other.source_path != sc.source_path) {
      throw InputError(sc.source_path + ": scenario name '" + sc.name + "' is also the name of " +
                       other.source_path + " (trial folders would clash)");
    }
  }
  out->scenarios[key] = sc;
  out->plan.scenarios[key] = scenarios::toYaml(sc);
  const scenarios::LoadedWorld world = scenarios::loadWorld(sc);
  out->plan.failed_skeleton[key] = trialSkeleton(sc, &world);
}

}  // namespace

LoadedSweep loadSweepPlan(const std::string& sweep_path, const std::vector<std::string>& sets) {
  // Its plugins first: they add planner names and scenario sections that the rest may use.
  for (const std::string& plugin : scenarios::sweepPlugins(sweep_path)) loadPlugin(plugin);
  for (const std::string& file : scenarios::sweepPython(sweep_path)) loadPythonFile(file);
  scenarios::SweepSpec spec = scenarios::loadSweep(sweep_path);
  scenarios::addSetOverrides(sets, "--set", &spec);
  for (const auto& p : spec.planners) planners::checkPlannerName(p, sweep_path + ": planners");
  LoadedSweep out;
  for (const auto& path : spec.scenario_paths) {
    std::vector<const scenarios::Variant*> variants;
    for (const auto& v : spec.variants) variants.push_back(&v);
    if (variants.empty()) variants.push_back(nullptr);
    for (const scenarios::Variant* v : variants) {
      scenarios::Scenario sc = scenarios::loadScenarioForSweep(path, spec, v);
      sc.source_path = path;
      scenarios::TrialSpec probe;
      probe.scenario_name = sc.name;
      probe.variant = v != nullptr ? v->name : "";
      addScenario(&out, sc, probe.scenarioKey());
    }
  }
  out.plan.grid = scenarios::expandTrials(spec);
  Json s = Json::object();
  s["source_path"] = fs::absolute(spec.source_path).lexically_normal().string();
  s["scenarios"] = spec.scenario_paths;
  s["planners"] = spec.planners;
  s["seeds"] = spec.seeds;
  s["mission_minutes"] = spec.mission_minutes ? Json(*spec.mission_minutes) : Json(nullptr);
  s["overrides_yaml"] = spec.overrides_yaml;
  // Only with variants, so the manifests of sweeps without them stay as they were (resume).
  if (!spec.variants.empty()) {
    Json vs = Json::array();
    for (const auto& v : spec.variants)
      vs.push_back({{"name", v.name}, {"overrides_yaml", v.overrides_yaml}});
    s["variants"] = vs;
  }
  out.plan.sweep = s;
  return out;
}

LoadedSweep singleTrialPlan(const std::string& scenario_path, const std::string& planner,
                            uint64_t seed, std::optional<double> mission_minutes,
                            const std::vector<std::string>& sets) {
  planners::checkPlannerName(planner, "--planner");
  if (mission_minutes && !(*mission_minutes > 0)) throw InputError("--minutes: must be > 0");
  scenarios::SweepSpec overrides;
  overrides.source_path = "--set";
  scenarios::addSetOverrides(sets, "--set", &overrides);
  scenarios::Scenario sc = scenarios::loadScenarioForSweep(scenario_path, overrides);
  if (mission_minutes) sc.mission_s = *mission_minutes * 60.0;
  LoadedSweep out;
  scenarios::TrialSpec t;
  t.scenario_path = sc.source_path;
  t.scenario_name = sc.name;
  t.planner = planner;
  t.seed = seed;
  addScenario(&out, sc, t.scenarioKey());
  out.plan.grid.push_back(t);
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
    const auto it = scenarios.find(spec.scenarioKey());
    if (it == scenarios.end()) throw InputError(spec.scenarioKey() + ": scenario not loaded");
    TrialOptions options;
    options.variant = spec.variant;
    Trial trial(it->second, spec.planner, spec.seed, options);
    const TrialResult r = trial.run(dir);
    return TrialOutcome{toString(r.status), r.message};
  };
}

}  // namespace ooe::runner
