#pragma once
// The global layer of "ours" and "volumetric" at a dead end (PlannerConfig::dead_end = frontier):
// when no tree node has positive value after turning in place, fly to the best reachable frontier
// through space already seen free, as the global planner of GLocal (Schmid et al., RA-L 2021) and
// FUEL's frontier fallback (Zhou et al., RA-L 2021) do for their local planners.
//
// One search:
//  1. Frontier: the map-frontier voxels (unknown, with a free 26-neighbour) whose centres lie in
//     the exploration bounds and under the flight ceiling.
//  2. Reachable space: Dijkstra over a lattice of points frontier_lattice_m apart in the flight
//     volume (bounds, floor_m..ceiling_m), from the vehicle; a point is a node when it is
//     traversable (planners/traversability.h: observed, clear of the ESDF by radius + margin, of
//     unknown space around it and of labelled objects); two 26-neighbours are joined when their
//     ESDF clearances guarantee the straight line between them (1-Lipschitz: c(p) + c(q) >
//     2 (radius + margin) + |p - q|) or its midpoint is traversable too.
//  3. Goals: reached points with a frontier voxel within frontier_view_distance_m through free
//     space (breadth-first from the frontier over free voxels: frontier behind a wall is not near),
//     not barred, evaluated nearest first, thinned to one per metre, at most
//     frontier_max_candidates, with the tree's gain: the best yaw of g = g_expl + beta * g_obj (eq.
//     3-5), so labelled map-frontier voxels come first when beta > 0. The goal maximises g / travel
//     time (path length / v_max + v_max / a_max) among those with g >= frontier_min_gain.
//  4. Path: the lattice path, shortened by skipping points while the straight line passes the full
//     segment check (5 cm steps); it stops before the first lattice edge that fails it (the next
//     planning step goes on from there). Intermediate waypoints face the direction of travel.
// No goal: the frontier is not reachable (or every goal near it is barred or shows less gain than
// frontier_min_gain); the caller ends the mission as exhausted and the stats say how much is left.
// Effort is bounded by the lattice size and the candidate count, never by time.

#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/planners/config.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"

namespace ooe::planners {

struct FrontierGoal {
  std::vector<Viewpoint> waypoints;              // The current viewpoint first, the goal last.
  double travel_s = 0;                           // Estimated flight time of the path.
  double gain = 0, gain_expl = 0, gain_obj = 0;  // At the goal, eq. (3)-(5).
};

// How a search chooses (the defaults are the global layer of "ours" described above).
struct FrontierSearchMode {
  // True: the nearest reachable goal (by path length) whose gain reaches frontier_min_gain, as
  // Yamauchi's frontier explorer flies to the nearest frontier region; false: the best gain per
  // travel time among the candidates.
  bool nearest = false;
  // Frontier voxels in 26-connected clusters of fewer voxels do not make goals (1: every one).
  int min_cluster_voxels = 1;
  // A goal lies this close to a frontier voxel through free space [m]; 0: the config's
  // frontier_view_distance_m.
  double view_distance_m = 0.0;
  // When set: goals lie near these voxels instead of near the frontier (through free space from
  // their free 26-neighbours): ours_tracked's way to objects seen but out of the tree's reach.
  const std::vector<VoxelIndex>* targets = nullptr;
  // Goal candidates evaluated at most; 0: the config's frontier_max_candidates, < 0: every one
  // (thinned to one per metre).
  int max_candidates = 0;
  // When set: goals keep object_clearance_m from these centres, though a path may pass closer
  // (a search that released the keep-out of the people a planner localized).
  const std::vector<Eigen::Vector3d>* goals_clear_of = nullptr;
};

// reached and candidates stop counting once a goal is chosen (the evaluation budget spent); a
// search without a goal counts them all.
struct FrontierSearchStats {
  int lattice_points = 0;     // Lattice points in the flight volume.
  int reached = 0;            // Lattice points reached through seen free space.
  int frontier_voxels = 0;    // Map-frontier voxels in the bounds under the ceiling.
  int frontier_clusters = 0;  // Their 26-connected clusters kept (min_cluster_voxels > 1 only).
  int candidates = 0;         // Reached points near a frontier voxel (barred ones excluded).
  int evaluated = 0;          // Gains evaluated.
  int barred = 0;             // Barred goal regions so far.
};

class FrontierSearch {
 public:
  FrontierSearch(const PlannerConfig& config, const Region& bounds_W);

  // Best goal from `from` (step 3); false when there is none. `caster` is the planner's (its gain
  // casts read this search's class grid through a memo of their own).
  bool search(const MapView& map, VisibilityCaster* caster, const Traversability& trav,
              const Viewpoint& from, double beta, FrontierGoal* goal, FrontierSearchStats* stats,
              PlanStats* plan_stats, const FrontierSearchMode& mode = {});
  // search(), and when it finds no goal, `release_keep_out` is set and `trav` keeps clear of
  // labels, once more clear of trav->releasedKeepOut() alone, and then on the ESDF's clearance
  // alone with its goal clear of those (labels on walls beside a person, where the detector's ray
  // missed its thin body, can leave no way out clear of them). `trav`'s keep-out is restored after.
  bool searchReleasingKeepOut(const MapView& map, VisibilityCaster* caster, Traversability* trav,
                              const Viewpoint& from, double beta, bool release_keep_out,
                              FrontierGoal* goal, FrontierSearchStats* stats, PlanStats* plan_stats,
                              const FrontierSearchMode& mode = {});
  // Bars goals within frontier_blacklist_radius_m of p for the rest of the mission (a goal that
  // was reached and left the planner at a dead end again: its gain is not observable).
  void bar(const Eigen::Vector3d& p_W) { barred_.push_back(p_W); }
  int barredCount() const { return static_cast<int>(barred_.size()); }
  const std::vector<Eigen::Vector3d>& barredPoints() const { return barred_; }

 private:
  int index(int x, int y, int z) const { return (z * dims_.y() + y) * dims_.x() + x; }
  Eigen::Vector3d point(int i) const;
  bool isBarred(const Eigen::Vector3d& p) const;

  PlannerConfig config_;
  Region bounds_;
  double spacing_;
  Eigen::Vector3d origin_;  // Lattice point (0, 0, 0).
  Eigen::Vector3i dims_;
  std::vector<Eigen::Vector3d> barred_;
  std::vector<std::pair<int, int>> bad_edges_;  // Lattice edges that failed the full check.
  CachedMapView search_cache_;                  // Memo of the gain casts of one search.
  bool search_cache_ready_ = false;
};

// The last try of a dead end: a search like config's on a lattice of the map's voxel pitch, where
// a gap the vehicle fits through is narrower than the coarse lattice threads. Built into *fine on
// first use; nullptr where config's lattice is already that fine.
FrontierSearch* fineFrontierSearch(const PlannerConfig& config, const Region& bounds_W,
                                   double voxel_size_m, std::unique_ptr<FrontierSearch>* fine);

// A keep-out released in steps around `search` (searches with *trav and *mode): first clear of
// trav->releasedKeepOut() alone (the people a planner localized), then with no keep-out for the
// path but goals clear of those (mode->goals_clear_of). trav's keep-out is restored after; false
// when neither step finds a goal. Without extras (every planner but ours_tracked) it is one
// search on the ESDF's clearance alone.
template <class Search>
bool searchReleasingInSteps(Traversability* trav, FrontierSearchMode* mode, Search&& search) {
  const std::vector<Eigen::Vector3d> keep_out = trav->keepOut();
  const std::vector<double> extra = trav->keepOutExtra();
  const std::vector<Eigen::Vector3d> kept = trav->releasedKeepOut();
  trav->setKeepOut(kept);
  bool found = search();
  if (!found && !kept.empty()) {
    trav->setKeepOut({});
    const std::vector<Eigen::Vector3d>* before = mode->goals_clear_of;
    mode->goals_clear_of = &kept;
    found = search();
    mode->goals_clear_of = before;
  }
  trav->setKeepOut(keep_out, extra);
  return found;
}

}  // namespace ooe::planners
