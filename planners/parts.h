#pragma once
// Parts of the RRT* planners ("ours", "volumetric", "ours_tracked"), as mav_active_3d_planning
// composes its planners from modules: the value of a branch and what to do at a dead end are
// registered by name and chosen by a key of the planner's section (`planner.ours.value`,
// `planner.ours.dead_end`); a part reads its parameters from that section. Built in: the values
// "relative" and "exponential", the dead ends "frontier" and "backtrack"; a user registers more,
// in a program of their own or a plugin, as planners are registered (planner.h).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ooe/common/params.h"
#include "ooe/planners/config.h"
#include "ooe/planners/frontier_search.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"

namespace ooe::planners {

// Turns in place at a dead end before the dead-end policy is asked (four quarter turns).
inline constexpr int kTurnsBeforeDeadEnd = 4;

// V of a branch from its summed gain and cost (Schmid et al. 2020, §III-C).
class ValueFunction {
 public:
  virtual ~ValueFunction() = default;
  virtual double value(double gain, double cost_s) const = 0;
};

// What a dead-end policy works with in one planning step: the step's map and the planner's pieces
// it may use, and the result it fills.
struct DeadEndStep {
  const MapView& map;
  const Viewpoint& current;
  const PlannerConfig& config;
  Traversability& trav;
  VisibilityCaster* caster;
  double beta;                  // beta of eq. (5), for goals' gains.
  int collision_checks_before;  // trav.checks() at the step's start (for the stats).
  FrontierSearch& frontier;     // The planner's lattice search (its barred goals included).
  std::function<FrontierSearch*()> fine_frontier;  // The same on the voxel pitch (built on the
                                                   // first call), or nullptr at that pitch.
  FrontierSearchStats& frontier_stats;             // What the last search found (for tests).
  std::vector<Viewpoint>& history;  // The executed path (segment starts), newest last.
  int& turns;                       // Turns in place since the last progress (< kTurnsBefore...).
  PlanResult& result;
};

// What the planner does when no node has positive value and it has turned in place
// kTurnsBeforeDeadEnd times: a segment (result.status kOk), or kExhausted to end the mission.
class DeadEndPolicy {
 public:
  virtual ~DeadEndPolicy() = default;
  virtual void plan(DeadEndStep& step) = 0;
  // The tree gave a segment again: progress, whatever the policy counted is over.
  virtual void onProgress() {}
};

// A part is built from the planner config it runs with and its planner's section.
template <class Part>
using PartFactory =
    std::function<std::unique_ptr<Part>(const PlannerConfig& config, const Params& section)>;

// Registering a name again replaces it. Thread-safe.
void registerValueFunction(const std::string& name, PartFactory<ValueFunction> factory);
void registerDeadEndPolicy(const std::string& name, PartFactory<DeadEndPolicy> factory);
std::vector<std::string> valueFunctionNames();
std::vector<std::string> deadEndPolicyNames();
// Throws InputError naming the known ones for an unknown name.
std::unique_ptr<ValueFunction> makeValueFunction(const std::string& name,
                                                 const PlannerConfig& config,
                                                 const Params& section);
std::unique_ptr<DeadEndPolicy> makeDeadEndPolicy(const std::string& name,
                                                 const PlannerConfig& config,
                                                 const Params& section);

// The segment to a goal a frontier search found, recorded as `action` (the executed path gets
// the current viewpoint).
void takeGoal(const FrontierGoal& goal, const char* action, const Viewpoint& current,
              std::vector<Viewpoint>* history, PlanResult* result);

}  // namespace ooe::planners
