#pragma once
// "frontier": the classic frontier-based explorer (Yamauchi, CIRA 1997), in 3-D, as a baseline
// beside AEOS that knows nothing of objects. Each step:
//  1. Frontier: map-frontier voxels (unknown, with a free 26-neighbour) in the bounds and under the
//     ceiling, clustered by 26-connectivity; clusters of fewer than frontier_min_cluster_voxels
//     are ignored (Yamauchi's minimum region size).
//  2. Goal: the nearest point reachable through space seen free (the lattice Dijkstra of
//     planners/frontier_search.h, path length) that lies at the frontier, within 1 m of a kept
//     cluster through free space, and whose best yaw sees at least frontier_min_gain unknown
//     voxels; fly there along the shortened lattice path.
//  3. Look around: on arrival, turn in place through a full circle in quarter turns (Yamauchi's
//     sensor sweep at each frontier), then search again.
// A goal reached that is chosen again at once (its frontier cannot be observed from there) is
// barred for the rest of the mission, as in the global layer of "ours". No reachable frontier
// after one more look around: a last search on the map's voxel pitch (a gap narrower than the
// lattice's pitch threads), then the mission ends `exhausted`. The object term is not used
// (object_gain_factor 0 by its preset, recorded in trial.json).

#include <Eigen/Core>
#include <memory>

#include "ooe/planners/frontier_search.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/planner_util.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"

namespace ooe::planners {

class FrontierPlanner : public Planner {
 public:
  explicit FrontierPlanner(const PlannerContext& context);
  std::string name() const override { return "frontier"; }
  PlanResult plan(const PlannerInput& input) override;

 private:
  static constexpr int kQuarterTurns = 4;   // One full circle on arrival.
  static constexpr int kMaxResearches = 4;  // Goals barred and searched again within one step.
  // Goals lie at the frontier, as Yamauchi's robot drives to it: within this distance of a kept
  // cluster through free space (the lattice is 0.4 m) [m].
  static constexpr double kGoalToFrontierM = 1.0;

  PlannerContext context_;
  const PlannerConfig& config_;
  const FrontierExplorerConfig own_;  // Its section, planner.frontier.
  StepTools tools_;  // The steps' traversability check and gain casts (planner_util.h).
  FrontierSearch search_;
  // The same search on the map's voxel pitch, the last try before the mission ends exhausted.
  std::unique_ptr<FrontierSearch> fine_search_;
  FrontierSearchStats search_stats_;
  int turns_left_ = kQuarterTurns;  // The start is looked around from first.
  int failures_ = 0;                // Searches in a row without a goal.
  bool goal_active_ = false;        // The last segment flew to a frontier goal.
  Eigen::Vector3d goal_W_ = Eigen::Vector3d::Zero();
};

// The registration of "frontier" (section planner.frontier: FrontierExplorerConfig).
PlannerRegistration frontierPlanner();

}  // namespace ooe::planners
