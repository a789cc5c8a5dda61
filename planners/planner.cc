#include "ooe/planners/planner.h"

#include "ooe/common/config.h"
#include "ooe/common/registry.h"
#include "ooe/common/status.h"
#include "ooe/planners/aeos_planner.h"
#include "ooe/planners/frontier_planner.h"
#include "ooe/planners/rrt_star_planner.h"

namespace ooe::planners {

namespace {

// What a name stands for: how to build the planner, its preset (empty: the scenario's config as
// it is) and its map preset (empty: the scenario's map config as it is).
struct PlannerEntry {
  PlannerFactory factory;
  PlannerPreset preset;
  MapPreset map_preset;
};

void add(ComponentRegistry<PlannerEntry>* r, PlannerRegistration p) {
  r->add(p.name, {std::move(p.factory), std::move(p.preset), std::move(p.map_preset)},
         std::move(p.params));
}

ComponentRegistry<PlannerEntry>& registry() {
  // The built-ins, one line each; their registrations live in their own files.
  static ComponentRegistry<PlannerEntry> r([](ComponentRegistry<PlannerEntry>* b) {
    for (PlannerRegistration& p : rrtStarPlanners())
      add(b, std::move(p));  // ours, volumetric,
                             // ours_tracked
    add(b, aeosPlanner());
    add(b, frontierPlanner());
  });
  return r;
}

void checkConfig(const std::string& name, const PlannerContext& context) {
  std::string why;
  if (!context.config.isValid(&why))
    throw InputError("planner '" + name + "': invalid config: " + why);
  if (!((context.bounds_W.max.array() > context.bounds_W.min.array()).all()))
    throw InputError("planner '" + name + "': exploration bounds are empty");
}

PlannerEntry findEntry(const std::string& name) {
  const auto e = registry().find(name);
  if (!e) {
    throw InputError("unknown planner '" + name + "' (known: " + registry().joinedNames() + ")");
  }
  return e->value;
}

}  // namespace

void checkPlannerName(const std::string& name, const std::string& what) {
  if (!registry().find(name)) {
    throw InputError(what + ": unknown planner '" + name + "' (known: " + registry().joinedNames() +
                     ")");
  }
}

void registerPlanner(PlannerRegistration p) {
  if (!p.params.empty()) {
    // The shared keys, without the sections of planners registered before.
    PlannerConfig shared;
    shared.params.clear();
    checkComponentName("planner", p.name, configKeys(shared));
  }
  add(&registry(), std::move(p));
}

void registerPlanner(const std::string& name, PlannerFactory factory, PlannerPreset preset,
                     Params params, MapPreset map_preset) {
  registerPlanner(PlannerRegistration{name, std::move(factory), std::move(preset),
                                      std::move(params), std::move(map_preset)});
}

ParamSections registeredPlannerParams() { return registry().paramSections(); }

std::vector<std::string> plannerNames() { return registry().names(); }

PlannerConfig plannerConfigFor(const std::string& name, const PlannerConfig& config) {
  const PlannerEntry e = findEntry(name);
  PlannerConfig c = config;
  if (e.preset) e.preset(&c);
  return c;
}

mapping::MapConfig mapConfigFor(const std::string& name, const PlannerConfig& config,
                                const mapping::MapConfig& map) {
  const PlannerEntry e = findEntry(name);
  mapping::MapConfig m = map;
  if (e.map_preset) e.map_preset(config, &m);
  return m;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerContext& context) {
  const PlannerEntry e = findEntry(name);
  PlannerContext c = context;
  if (e.preset) e.preset(&c.config);
  checkConfig(name, c);
  return e.factory(c);
}

}  // namespace ooe::planners
