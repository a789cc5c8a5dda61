#include "ooe/planners/planner.h"

#include <algorithm>

#include "ooe/common/config.h"
#include "ooe/common/registry.h"
#include "ooe/common/status.h"
#include "ooe/planners/aeos_planner.h"
#include "ooe/planners/frontier_planner.h"
#include "ooe/planners/object_tracker.h"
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

ComponentRegistry<PlannerEntry>& registry() {
  static ComponentRegistry<PlannerEntry> r([](ComponentRegistry<PlannerEntry>* b) {
    b->add("ours", {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                      return std::make_unique<RrtStarPlanner>("ours", c);
                    },
                    {},
                    {}});
    // beta = 0: pure exploration (Schmid et al.), the same planner otherwise.
    b->add("volumetric", {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                            return std::make_unique<RrtStarPlanner>("volumetric", c);
                          },
                          [](PlannerConfig* c) { c->ours.object_gain_factor = 0.0; },
                          {}});
    // ours with the object term on objects not yet found (object_tracker.h): its own section
    // planner.ours_tracked.
    b->add("ours_tracked",
           {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
              const ObjectTrackerConfig tc =
                  objectTrackerConfig(c.config.params.at("ours_tracked"));
              std::string why;
              if (!tc.isValid(&why))
                throw InputError("planner 'ours_tracked': planner.ours_tracked." + why);
              return std::make_unique<RrtStarPlanner>(
                  "ours_tracked", c, std::make_unique<ObjectTracker>(tc, c.config, c.region()));
            },
            {},
            // Its map's label hygiene, from its own section (docs/mapping.md).
            [](const PlannerConfig& c, mapping::MapConfig* m) {
              const Params& p = c.params.at("ours_tracked");
              m->label_in_region = p.getBool("label_in_region");
              m->wavefront_seed_pixels = p.getInt("wavefront_seed_pixels");
              m->wavefront_depth_gate = p.getBool("wavefront_depth_gate");
            }},
           objectTrackerParams());
    b->add("aeos", {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                      return std::make_unique<AeosPlanner>(c);
                    },
                    {},
                    {}});
    // Yamauchi's nearest-frontier explorer: no object term, so beta is 0 in what it records. Its
    // goals lie at the frontier, beside what is only partly mapped (a person's thin arm, labels
    // still unsure): it keeps clear of every labelled voxel and 0.1 m more of the ESDF (with the
    // defaults, 4 of 10 runs in one of our mazes touched a person's arm).
    b->add("frontier", {[](const PlannerContext& c) -> std::unique_ptr<Planner> {
                          return std::make_unique<FrontierPlanner>(c);
                        },
                        [](PlannerConfig* c) {
                          c->ours.object_gain_factor = 0.0;
                          c->object_clearance_min_confidence = 0.0;
                          c->esdf_margin_m = std::max(c->esdf_margin_m, 0.3);
                        },
                        {}});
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

void registerPlanner(const std::string& name, PlannerFactory factory, PlannerPreset preset,
                     Params params, MapPreset map_preset) {
  if (!params.empty()) {
    // The shared keys, without the sections of planners registered before.
    PlannerConfig shared;
    shared.params.clear();
    checkComponentName("planner", name, configKeys(shared));
  }
  registry().add(name, {std::move(factory), std::move(preset), std::move(map_preset)},
                 std::move(params));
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
