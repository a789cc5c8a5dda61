#pragma once
// One interface for every planner (docs/paper-map.md lists the planners and the paper sections they
// implement). The runner calls plan() whenever the vehicle reaches the end of its current segment;
// it sees planners only through these declarations (and the registry at the end).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/common/rng.h"
#include "ooe/mapping/config.h"
#include "ooe/planners/config.h"

namespace ooe::mapping {
class SemanticMap;
}

namespace ooe::planners {

// ξ = position + yaw; pitch and roll are zero for planning.
struct Viewpoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

// The path to fly next: waypoints from the current viewpoint (first) to the goal (last), joined by
// straight lines; the vehicle turns to each waypoint's yaw while flying to it.
struct Segment {
  std::vector<Viewpoint> waypoints;
  double cost_s = 0.0;  // Estimated flight time.
};

enum class PlanStatus {
  kOk,         // segment is valid.
  kExhausted,  // Nothing left worth exploring: the trial ends as `exhausted`.
  kFailed,     // Could not plan this step (e.g. no traversable sample); the runner may retry.
};

struct PlanStats {
  int samples_drawn = 0;
  int nodes_in_tree = 0;
  double best_value = 0.0;
  double best_gain_expl = 0.0;  // Gain breakdown of the chosen node (eq. 3).
  double best_gain_obj = 0.0;   // eq. (4).
  double time_ms = 0.0;         // Wall time of this step (reported, never used for decisions).
  double sampling_ms = 0.0;     // Breakdown.
  double collision_ms = 0.0;
  double gain_ms = 0.0;
  // Work counts and what the step did.
  int gain_evaluations = 0;  // Vis(xi) casts this step.
  int collision_checks = 0;  // Traversability point checks this step.
  // "tree" (tree segment), "rotate", "backtrack" (RotateReverse), "frontier" (frontier_search.h),
  // "object" (ours_tracked: toward open objects out of the tree's view, object_tracker.h).
  std::string action;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kFailed;
  std::string message;
  Segment segment;
  PlanStats stats;
};

class MapView;  // planners/map_view.h

struct PlannerInput {
  const mapping::SemanticMap* map = nullptr;
  // Optional: when set, planners read this instead of `map` (unit tests and benchmarks on
  // planners/grid_map.h). Otherwise plan() wraps `map`.
  const MapView* view = nullptr;
  Viewpoint current;
  double time_s = 0.0;
};

// What a planner is built with: its config, the exploration bounds, the start position (clearing
// radius) and a seed derived from the trial's master seed.
struct PlannerContext {
  PlannerConfig config;
  AlignedBox bounds_W;  // The exploration bounds, or the bounding box of their polygon.
  // Where the bounds are a prism: its x-y polygon (counter-clockwise) over bounds_W's z range;
  // empty for a box. Planners search and fly only inside region().
  std::vector<Eigen::Vector2d> bounds_polygon_W;
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();
  uint64_t seed = 0;

  Region region() const {
    Region r(bounds_W);
    r.polygon_W = bounds_polygon_W;
    return r;
  }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual PlanResult plan(const PlannerInput& input) = 0;
};

// Factory by name: "ours", "volumetric", "ours_tracked", "aeos", "frontier", and whatever a user
// registers (in their own program, or in a plugin loaded by `ooe --plugin`: runner/plugin.h).
using PlannerFactory = std::function<std::unique_ptr<Planner>(const PlannerContext&)>;
// What a preset changes in the scenario's planner config before its factory sees it.
using PlannerPreset = std::function<void(PlannerConfig*)>;
// What a planner asks of the map its trial builds (e.g. ours_tracked's label hygiene), from the
// planner config it runs with (preset applied); the runner builds the map with the result and
// records it in trial.json's config.mapper.
using MapPreset = std::function<void(const PlannerConfig&, mapping::MapConfig*)>;
// `preset` (may be empty) is configuration, not a hidden override: plannerConfigFor() returns the
// config the planner runs with, and the runner records that one (e.g. volumetric = ours, β = 0).
// `params` (may be empty) declares the planner's own parameters: the scenario's `planner.<name>:`
// section, read, validated, printed and recorded like the shared keys; the planner reads them as
// context.config.params.at(name). A planner with parameters needs a name that is a YAML key
// (lower case, digits, _) and not a shared key; registering a name again replaces it. Throws
// std::invalid_argument for a bad name.
void registerPlanner(const std::string& name, PlannerFactory factory, PlannerPreset preset = {},
                     Params params = {}, MapPreset map_preset = {});
// The same as one value: how the built-ins register too (each in its own file, as
// rrtStarPlanners() in rrt_star_planner.h; planner.cc lists them, one line each).
struct PlannerRegistration {
  std::string name;
  PlannerFactory factory;
  PlannerPreset preset;  // May be empty.
  Params params;         // Its `planner.<name>:` section; may be empty (paramsOf() of a Config).
  MapPreset map_preset;  // May be empty.
};
void registerPlanner(PlannerRegistration registration);
std::vector<std::string> plannerNames();
// Throws InputError "<what>: unknown planner '<name>' (known: ...)" unless `name` is registered.
void checkPlannerName(const std::string& name, const std::string& what);
// The config planner `name` runs with when the scenario gives `config`: its preset applied.
// Throws InputError for an unknown name.
PlannerConfig plannerConfigFor(const std::string& name, const PlannerConfig& config);
// The map config a trial of planner `name` builds its map with when the scenario gives `map` and
// `config`: the planner's map preset applied (none: `map` as it is). Throws InputError for an
// unknown name.
mapping::MapConfig mapConfigFor(const std::string& name, const PlannerConfig& config,
                                const mapping::MapConfig& map);
// Throws InputError for an unknown name (listing the known ones) or for a config (after the preset)
// that is not valid.
std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerContext& context);

}  // namespace ooe::planners
