#pragma once
// "aeos": Autonomous Exploration and simultaneous Object Search (Dang, Papachristos, Alexis, IEEE
// Aerospace 2018), the baseline of the paper's §IV-A (docs/paper-map.md, docs/planners.md).
//
// What follows whom. The AEOS paper's text and code are not at hand, so the structure follows its
// parent planners:
//  - the tree and the step (Bircher et al., ICRA 2016, ethz-asl/nbvplanner): a new RRT rooted at
//    the vehicle every step; the remaining nodes of the previous best branch re-inserted first
//    (edges re-checked, gains recomputed); uniform samples in the bounds, connected from the
//    nearest node, clipped to the extension range (l_max), rejected when not traversable; yaw
//    uniform in [-pi, pi); accumulated gain G(n) = G(parent) + g(n) * exp(-lambda * d(root, n)),
//    lambda = 0.5, d the path length; sample until >= N_init nodes exist and the best G > 0, give
//    up at N_max nodes ("no gain found": exploration ends); execute the first edge of the best
//    branch.
//  - the volumetric term (nbvplanner): g_vol = unknown voxels in Vis(n) times the voxel volume.
//  - the object term (Dang's saliency planner VSEP's resolution factor): g_obj = gamma * sum over
//    labelled voxels v in Vis(n) of exp(-tau * z^2 / (f_x f_y)), z the depth of v in the candidate
//    camera, tau = 1e5. gamma's role in AEOS is not known here: it weights the object term relative
//    to the volumetric one (configurable: aeos_gamma).
// Same map, sensor (Vis(xi) with the same caster and f_sub), limits and traversability as "ours";
// the per-step budget is counts (nodes, samples), never time. Not tuned to lose.

#include <memory>
#include <vector>

#include "ooe/common/rng.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/node_grid.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/planner_util.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"

namespace ooe::planners {

class AeosPlanner : public Planner {
 public:
  explicit AeosPlanner(const PlannerContext& context);
  std::string name() const override { return "aeos"; }
  PlanResult plan(const PlannerInput& input) override;

  // Viewpoints of the best branch kept for the next step (after the executed first edge).
  const std::vector<Viewpoint>& keptBranch() const { return kept_branch_; }

 private:
  struct Node {
    Eigen::Vector3d pos;
    double yaw = 0;
    int parent = -1;
    double path_length = 0;  // d(root, n) along the tree.
    double gain_vol = 0, gain_obj = 0;
    double value = 0;  // G(n).
  };
  int addNode(const Eigen::Vector3d& p, double yaw, int parent, PlanStats* stats);

  PlannerContext context_;
  const PlannerConfig& config_;
  const AeosConfig own_;  // Its section, planner.aeos.
  Rng rng_;
  StepTools tools_;              // The steps' traversability check and gain casts (planner_util.h).
  double resolution_coeff_ = 0;  // tau / (f_x f_y).
  const MapView* map_ = nullptr;

  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3d> positions_;
  NodeGrid grid_;
  std::vector<Viewpoint> kept_branch_;
  static constexpr int kLookAroundQuarterTurns = 4;  // Turns in place before `exhausted`.
  int look_around_left_ = kLookAroundQuarterTurns;
};

// The registration of "aeos" (section planner.aeos: AeosConfig).
PlannerRegistration aeosPlanner();

}  // namespace ooe::planners
