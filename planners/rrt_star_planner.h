#pragma once
// "ours", "volumetric", "ours_tracked" and "frontier": the RRT*-based receding-horizon NBV planner
// after Schmid et al., RA-L 2020 (ethz-asl/mav_active_3d_planning), with the paper's gain
// g = g_expl + beta * g_obj (eq. 3-5, §III-D). beta = 3000 is "ours"; the gain "volumetric" (eq. 3
// alone) is the pure volumetric explorer of Schmid et al. (docs/paper-map.md). Its parts
// (parts.h): expansion (2), gain (the node's g), value (3) and dead end (4). The tree survives
// between planning steps:
//   1. keep: move the root to the vehicle, re-check every kept segment against the updated map
//      (drop subtrees whose edge now collides), re-evaluate gains within r_update of the vehicle;
//   2. expand (expansion "rrt_star"): samples_per_step samples (n_local on a shell of r_local
//      after a root change, then uniform in bounds); connect from the nearest node, clip to l_max,
//      crop at the first blocked point minus crop_margin, reject short or crowded extensions; the
//      gain at the best yaw of 12; RRT* parent choice and rewiring by value;
//   3. value V(s) = max over m in subtree(s) of the path value of root->m (relative: sum gain / sum
//      cost; exponential: sum gain * exp(-lambda sum cost)); fly to the root's child with the best
//      V, make it the root, re-attach the other children under it where traversable;
//   3b. ours_tracked only: when open objects exist (object_tracker.h) and the best child sees none
//      of them (they were seen from afar and left out of the tree's reach), fly to the best goal
//      near their labels through seen free space (FrontierSearch with targets; action "object");
//   4. nothing of value: rotate in place, then (dead_end = frontier, the default) fly to the best
//      reachable frontier through seen free space (planners/frontier_search.h) and end exhausted
//      only when none is reachable; dead_end = backtrack back-tracks along the executed path
//      (RotateReverse) and ends exhausted when that is spent.
// With expansion "none" there is no tree: the dead-end policy plans every step ("frontier": the
// policy "nearest_frontier", frontier_planner.h).
// Both keep object_clearance_m from voxels labelled as objects of interest (traversability.h).
// Effort is bounded by counts, never by wall time.

#include <memory>
#include <vector>

#include "ooe/common/rng.h"
#include "ooe/planners/frontier_search.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/node_grid.h"
#include "ooe/planners/object_tracker.h"
#include "ooe/planners/parts.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/planner_util.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"

namespace ooe::planners {

// A node as tests and figures see it.
struct TreeNodeInfo {
  Viewpoint viewpoint;
  int parent = -1;  // Index into the returned vector; -1 for the root.
  double gain = 0, gain_expl = 0, gain_obj = 0;
  double edge_cost_s = 0;  // Cost of the segment from the parent.
  double value = 0;        // V(s) at the last value computation.
};

class RrtStarPlanner : public Planner {
 public:
  // With a tracker (ours_tracked), g_obj counts the labels of objects not yet found, surface and
  // frontier (object_tracker.h); without, the labelled map-frontier voxels of eq. (4).
  RrtStarPlanner(std::string name, const PlannerContext& context,
                 std::unique_ptr<ObjectTracker> tracker = nullptr);
  std::string name() const override { return name_; }
  PlanResult plan(const PlannerInput& input) override;

  // The current tree (root first), for tests and figures.
  std::vector<TreeNodeInfo> tree() const;
  // What the last frontier search (dead end) found.
  const FrontierSearchStats& lastFrontierStats() const { return frontier_stats_; }
  // The object tracker (ours_tracked), or nullptr.
  const ObjectTracker* tracker() const { return tracker_.get(); }

 private:
  struct Node {
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    double yaw = 0;
    int parent = -1;
    std::vector<int> children;
    double gain = 0, gain_expl = 0, gain_obj = 0;
    double edge_cost = 0;
    double value = 0;
    bool alive = false;
  };

  // fine_frontier_, built on first use; nullptr where the lattice is already at the voxel pitch.
  FrontierSearch* fineFrontier();
  int newNode(const Eigen::Vector3d& p, double yaw);
  void freeNode(int id);
  void killSubtree(int id);
  void attach(int child, int parent);
  void detach(int child);
  double edgeCost(int from, int to) const;
  void pathSums(int id, double* g, double* c) const;
  double pathValue(double g, double c) const;
  bool isAncestor(int a, int b) const;
  void evaluateGain(int id, PlanStats* stats);
  void recheckTree(PlanStats* stats);
  void reevaluateGains(const Eigen::Vector3d& p, PlanStats* stats);
  void expandOnce(PlanStats* stats);
  void computeValues();
  // Makes `id` the root: re-attaches the old root's other children under it, drops the old root.
  void changeRoot(int id);
  // The dead-end policy's step (planner.ours.dead_end); every step without a tree.
  void deadEnd(const Viewpoint& current, int checks_before, PlanResult* result);
  PlanResult planStep(const PlannerInput& input);  // plan() but for the trail.
  int liveCount() const { return live_; }

  std::string name_;
  PlannerContext context_;
  const PlannerConfig& config_;
  const RrtStarConfig own_;                   // Its section, planner.ours.
  std::unique_ptr<TreeExpansion> expansion_;  // planner.ours.expansion (parts.h).
  std::unique_ptr<GainFunction> gain_;        // planner.ours.gain (parts.h).
  double beta_;  // The gain's weight of labelled voxels, for goals outside the tree.
  std::unique_ptr<ValueFunction> value_;     // planner.ours.value (parts.h).
  std::unique_ptr<DeadEndPolicy> dead_end_;  // planner.ours.dead_end (parts.h).
  Rng rng_;
  StepTools tools_;  // The steps' traversability check and gain casts (planner_util.h).
  std::unique_ptr<ObjectTracker> tracker_;
  const MapView* map_ = nullptr;  // Valid during plan().

  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3d> positions_;  // Mirror of nodes_[i].pos for the grid.
  std::vector<int> free_;
  NodeGrid grid_;
  int root_ = -1;
  int live_ = 0;
  std::vector<Viewpoint> history_;  // Executed path (segment starts), for back-tracking.
  FlownTrail trail_;                // The way flown, for the dead end's last search.
  int rotations_ = 0;               // Rotations in place since the last progress.
  FrontierSearch frontier_;
  // The same search on a lattice of the map's voxel pitch, the last try before the mission ends
  // exhausted: a gap past a person or furniture narrower than the lattice's pitch leaves every
  // coarse point beyond it unreached (built on first use).
  std::unique_ptr<FrontierSearch> fine_frontier_;
  FrontierSearchStats frontier_stats_;
  // ours_tracked: the open labels' digest of the last object search that found no goal (searched
  // again only when they change), and the goal of the last object flight.
  uint64_t object_search_failed_digest_ = 0;
  bool object_goal_active_ = false;
  Eigen::Vector3d object_goal_ = Eigen::Vector3d::Zero();
};

// The registrations of "ours" (section planner.ours: RrtStarConfig), "volumetric" (ours with
// beta = 0) and "ours_tracked" (ours with an ObjectTracker; planner.ours_tracked besides).
std::vector<PlannerRegistration> rrtStarPlanners();

}  // namespace ooe::planners
