#pragma once
// Parts of the RRT* planners ("ours", "volumetric", "ours_tracked", "frontier"), as
// mav_active_3d_planning composes its planners from modules: how the tree grows, the gain of a
// node, the value of a branch and what to do at a dead end are registered by name and chosen by a
// key of the planner's section (`planner.ours.expansion`, `gain`, `value`, `dead_end`); a part
// reads its parameters from that section. Built in: the expansions "rrt_star" and "none", the
// gains "paper" and "volumetric", the values "relative" and "exponential", the dead ends
// "frontier", "backtrack" and "nearest_frontier"; a user registers more, in a program of their own
// or a plugin, as planners are registered (planner.h). "volumetric" is ours with the gain
// "volumetric"; "frontier" is expansion "none" (no tree: every step is a dead end) with the dead
// end "nearest_frontier".

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ooe/common/params.h"
#include "ooe/common/rng.h"
#include "ooe/planners/config.h"
#include "ooe/planners/frontier_search.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"

namespace ooe::planners {

// Turns in place at a dead end before the dead-end policy is asked (four quarter turns).
inline constexpr int kTurnsBeforeDeadEnd = 4;

// What an expansion works with in one sample: the step's map and checks, the planner's random
// stream, and the tree as it stands (read only).
struct ExpansionStep {
  const MapView& map;
  const PlannerContext& context;
  const PlannerConfig& config;
  Traversability& trav;
  Rng& rng;
  const Eigen::Vector3d& root_W;  // The root's position (the vehicle's).
  // The live node nearest p (-1: none) and its squared distance.
  std::function<int(const Eigen::Vector3d& p, double* d2)> nearest;
  std::function<const Eigen::Vector3d&(int node)> position;
  PlanStats& stats;  // For the sampling and collision timers.
};

// How the tree grows: each sample proposes a new node's position and the node it extends; the
// planner then chooses its parent and rewires (RRT*, by value).
class TreeExpansion {
 public:
  virtual ~TreeExpansion() = default;
  // False: the planner keeps no tree, and every step is the dead-end policy's.
  virtual bool growsTree() const { return true; }
  // Samples per planning step (counts, not time).
  virtual int samplesPerStep() const = 0;
  // One sample: false when it adds no node; else *p_W and *from (an existing node).
  virtual bool propose(ExpansionStep& step, int* from, Eigen::Vector3d* p_W) = 0;
  // The root is a new node (the start, or the end of the last segment).
  virtual void onNewRoot() {}
};

// What a gain works with: the step's casts.
struct GainStep {
  VisibilityCaster& caster;
  CachedMapView& cache;
  const PlannerConfig& config;
};

// A node's best yaw and gain (eq. 3-5).
struct NodeGain {
  double yaw_rad = 0;
  double gain = 0;       // What the value sums.
  double gain_expl = 0;  // eq. (3): unknown voxels seen.
  double gain_obj = 0;   // eq. (4): labelled voxels seen (recorded whether weighed or not).
};

// The gain of a node from where it stands.
class GainFunction {
 public:
  virtual ~GainFunction() = default;
  virtual NodeGain evaluate(GainStep& step, const Eigen::Vector3d& p_W) = 0;
  // The weight of labelled voxels in goals found outside the tree (beta of eq. 5; 0 for none).
  virtual double objectWeight() const = 0;
};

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
  const PlannerContext& context;  // The planner's (bounds, start), for checks of a policy's own.
  const FlownTrail& trail;        // The way flown so far, up to the current position.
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
void registerTreeExpansion(const std::string& name, PartFactory<TreeExpansion> factory);
void registerGainFunction(const std::string& name, PartFactory<GainFunction> factory);
void registerValueFunction(const std::string& name, PartFactory<ValueFunction> factory);
void registerDeadEndPolicy(const std::string& name, PartFactory<DeadEndPolicy> factory);
std::vector<std::string> treeExpansionNames();
std::vector<std::string> gainFunctionNames();
std::vector<std::string> valueFunctionNames();
std::vector<std::string> deadEndPolicyNames();
// Throws InputError naming the known ones for an unknown name.
std::unique_ptr<TreeExpansion> makeTreeExpansion(const std::string& name,
                                                 const PlannerConfig& config,
                                                 const Params& section);
std::unique_ptr<GainFunction> makeGainFunction(const std::string& name, const PlannerConfig& config,
                                               const Params& section);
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
