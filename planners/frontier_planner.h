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

// It is a composition of the RRT* planner's parts (parts.h): expansion "none" (no tree), the
// dead-end policy "nearest_frontier" at every step, the gain "volumetric".

#include "ooe/planners/planner.h"

namespace ooe::planners {

// The registration of "frontier" (section planner.frontier: FrontierExplorerConfig).
PlannerRegistration frontierPlanner();

}  // namespace ooe::planners
