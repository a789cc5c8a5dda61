#include "ooe/planners/planner.h"

#include <algorithm>
#include <map>
#include <mutex>

#include "ooe/common/config.h"
#include "ooe/common/status.h"
#include "ooe/planners/aeos_planner.h"
#include "ooe/planners/frontier_planner.h"
#include "ooe/planners/rrt_star_planner.h"

namespace ooe::planners {

namespace {
struct Entry {
  Entry(PlannerFactory f = {}, PlannerPreset p = {}, Params q = {})
      : factory(std::move(f)), preset(std::move(p)), params(std::move(q)) {}
  PlannerFactory factory;
  PlannerPreset preset;  // Empty: the scenario's config as it is.
  Params params;         // The planner's own section (empty for the built-ins).
};
std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> r;
  return r;
}
std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}

void checkConfig(const std::string& name, const PlannerContext& context) {
  std::string why;
  if (!context.config.isValid(&why))
    throw InputError("planner '" + name + "': invalid config: " + why);
  if (!((context.bounds_W.max.array() > context.bounds_W.min.array()).all()))
    throw InputError("planner '" + name + "': exploration bounds are empty");
}

// Built-ins are registered on first use (static registrars in a static library can be dropped by
// the linker). A user planner: one file with its class, plus one registerPlanner() call.
void registerBuiltinPlanners() {
  static std::once_flag once;
  std::call_once(once, [] {
    registry()["ours"] = {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                            return std::make_unique<RrtStarPlanner>("ours", c);
                          },
                          {}};
    // beta = 0: pure exploration (Schmid et al.), the same planner otherwise.
    registry()["volumetric"] = {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                                  return std::make_unique<RrtStarPlanner>("volumetric", c);
                                },
                                [](PlannerConfig* c) { c->object_gain_factor = 0.0; }};
    registry()["aeos"] = {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                            return std::make_unique<AeosPlanner>(c);
                          },
                          {}};
    // Yamauchi's nearest-frontier explorer: no object term, so beta is 0 in what it records. Its
    // goals lie at the frontier, beside what is only partly mapped (a person's thin arm, labels
    // still unsure): it keeps clear of every labelled voxel and 0.1 m more of the ESDF (with the
    // defaults, 4 of 10 runs in one of our mazes touched a person's arm).
    registry()["frontier"] = {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                                return std::make_unique<FrontierPlanner>(c);
                              },
                              [](PlannerConfig* c) {
                                c->object_gain_factor = 0.0;
                                c->object_clearance_min_confidence = 0.0;
                                c->esdf_margin_m = std::max(c->esdf_margin_m, 0.3);
                              }};
  });
}
}  // namespace

void registerPlanner(const std::string& name, PlannerFactory factory, PlannerPreset preset,
                     Params params) {
  if (!params.empty()) {
    // The shared keys, without the sections of planners registered before.
    PlannerConfig shared;
    shared.params.clear();
    checkComponentName("planner", name, configKeys(shared));
  }
  std::lock_guard<std::mutex> lock(registryMutex());
  registerBuiltinPlanners();
  registry()[name] = {std::move(factory), std::move(preset), std::move(params)};
}

ParamSections registeredPlannerParams() {
  std::lock_guard<std::mutex> lock(registryMutex());
  registerBuiltinPlanners();
  ParamSections sections;
  for (const auto& [name, e] : registry())
    if (!e.params.empty()) sections.emplace(name, e.params);
  return sections;
}

std::vector<std::string> plannerNames() {
  std::lock_guard<std::mutex> lock(registryMutex());
  registerBuiltinPlanners();
  std::vector<std::string> names;
  for (const auto& [name, e] : registry()) names.push_back(name);
  return names;
}

namespace {
Entry findEntry(const std::string& name) {
  std::lock_guard<std::mutex> lock(registryMutex());
  registerBuiltinPlanners();
  auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& [n, e] : registry()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown planner '" + name + "' (known: " + known + ")");
  }
  return it->second;
}
}  // namespace

PlannerConfig plannerConfigFor(const std::string& name, const PlannerConfig& config) {
  const Entry e = findEntry(name);
  PlannerConfig c = config;
  if (e.preset) e.preset(&c);
  return c;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerContext& context) {
  const Entry e = findEntry(name);
  PlannerContext c = context;
  if (e.preset) e.preset(&c.config);
  checkConfig(name, c);
  return e.factory(c);
}

}  // namespace ooe::planners
