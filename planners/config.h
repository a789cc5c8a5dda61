#pragma once
// Config of the planners (paper §III-D, Table I and III; docs/planners.md). Conventions:
// common/config.h. `planner:` holds the keys every planner shares and one section per planner
// (`planner.ours:`, `planner.aeos:`, ..., a registered planner's `planner.<name>:`).

#include <string>

#include "ooe/common/params.h"

namespace ooe::planners {

// The parameter sections of the planners registered with parameters of their own (planner.h
// registerPlanner): one `planner.<name>:` section each, with its defaults.
ParamSections registeredPlannerParams();

// The built-in planners' sections, registered as paramsOf() of these structs (planner.h).

// `planner.ours:`: the RRT* receding-horizon planner of Schmid et al. (2020) with the gain of
// eq. (5), read by "ours" and the planners built on it ("volumetric", "ours_tracked").
struct RrtStarConfig {
  // How the tree grows, a registered part (parts.h): "rrt_star" (Schmid et al. 2020) or "none"
  // (no tree: the dead-end policy plans every step, as in "frontier").
  std::string expansion = "rrt_star";
  int samples_per_step = 30;         // Tree expansion budget per planning step (counts, not time).
  double min_edge_length_m = 0.5;    // Shorter tree extensions are rejected.
  double crop_margin_m = 0.3;        // Blocked extensions are cropped this far before the block.
  double min_node_distance_m = 1.0;  // No new node this close to an existing one.
  double rewire_radius_m = 1.6;      // RRT* neighbourhood radius.
  int rewire_max_neighbours = 20;    // RRT* neighbourhood size cap.
  int local_sampling_count = 10;     // n_local (Table III).
  double local_sampling_radius_m = 1.5;  // r_local (Table III).
  double updating_radius_m = 3.0;        // r_update (Table III).
  // The gain of a node, a registered part (parts.h): "paper" (eq. 5, with beta) or "volumetric"
  // (eq. 3 alone, the gain of "volumetric").
  std::string gain = "paper";
  double object_gain_factor = 3000.0;  // beta of eq. (5) (Table III), used by the gain "paper".
  // The value of a branch, a registered part (parts.h): relative | exponential | a user's
  // (docs/planners.md compares the two).
  std::string value = "exponential";
  double discount_lambda = 3.0;  // lambda for "ours" (Table III), used by "exponential".
  // What to do at a dead end (no node of positive value after turning in place), a registered
  // part (parts.h): "frontier" flies to the best reachable frontier through space seen free (the
  // global layer of GLocal, Schmid et al. 2021; FUEL's frontier fallback) and ends exhausted only
  // when no frontier in the bounds and under the ceiling is reachable; "backtrack" back-tracks
  // the executed path (RotateReverse), then ends exhausted; "nearest_frontier" is the frontier
  // planner's (Yamauchi 1997, every step of a planner without a tree).
  std::string dead_end = "frontier";

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("expansion", expansion, "how the tree grows (a part): rrt_star | none");
    v("samples_per_step", samples_per_step, "tree samples per planning step");
    v("min_edge_length_m", min_edge_length_m, "min. tree edge length [m]");
    v("crop_margin_m", crop_margin_m, "crop blocked edges this far before the block [m]");
    v("min_node_distance_m", min_node_distance_m, "min. distance between tree nodes [m]");
    v("rewire_radius_m", rewire_radius_m, "RRT* neighbourhood radius [m]");
    v("rewire_max_neighbours", rewire_max_neighbours, "RRT* neighbourhood size cap");
    v("local_sampling_count", local_sampling_count, "n_local");
    v("local_sampling_radius_m", local_sampling_radius_m, "r_local [m]");
    v("updating_radius_m", updating_radius_m, "r_update [m]");
    v("gain", gain, "gain of a node (a part): paper | volumetric");
    v("object_gain_factor", object_gain_factor, "beta, eq. (5)");
    v("value", value, "value of a branch (a part): relative | exponential");
    v("discount_lambda", discount_lambda, "lambda for the exponential value");
    v("dead_end", dead_end,
      "no node of value left (a part): frontier | backtrack | nearest_frontier");
  }
};

// `planner.aeos:`: AEOS (Dang et al. 2018 on the RH-NBV of Bircher et al. 2016).
struct AeosConfig {
  double aeos_lambda = 0.5;     // Distance discount lambda (Table III).
  double aeos_gamma = 0.3;      // Object term weight gamma (Table III).
  double aeos_tau = 1e5;        // Resolution factor tau (Table III).
  int aeos_n_init = 15;         // Min. tree size per step.
  int aeos_n_max = 200;         // Max. tree size before "no gain".
  int aeos_max_samples = 2000;  // Sample cap per step (rejected samples add no node).

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("aeos_lambda", aeos_lambda, "AEOS distance discount lambda");
    v("aeos_gamma", aeos_gamma, "AEOS object term weight gamma");
    v("aeos_tau", aeos_tau, "AEOS resolution factor tau");
    v("aeos_n_init", aeos_n_init, "AEOS min. nodes per step");
    v("aeos_n_max", aeos_n_max, "AEOS max. nodes before no-gain");
    v("aeos_max_samples", aeos_max_samples, "AEOS sample cap per step");
  }
};

// `planner.frontier:`: the nearest-frontier explorer (Yamauchi 1997 in 3-D).
struct FrontierExplorerConfig {
  // Frontier voxels in 26-connected clusters of fewer voxels are ignored (Yamauchi's minimum
  // region size: specks of noise are not worth a flight).
  int frontier_min_cluster_voxels = 10;
  // The last search before the mission ends exhausted keeps this ESDF margin, the shared default,
  // instead of the wider one of its preset: a gap beside a person that the fairness checks pass
  // is narrower than the preset's margin lets its lattice thread [m].
  double last_try_esdf_margin_m = 0.2;
  // The look around on arrival at a goal: "unknown" turns only to the quarters whose view still
  // holds at least look_around_min_unknown unknown voxels (nearest first) and searches once none
  // does; "full" turns through the whole circle in quarter turns (Yamauchi's sensor sweep), which
  // spends half a mission turning where goals are many and close.
  std::string look_around = "unknown";
  double look_around_min_unknown = 10.0;  // A quarter worth turning to [voxels, as eq. (3)].

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("frontier_min_cluster_voxels", frontier_min_cluster_voxels,
      "smaller frontier clusters are ignored [voxels]");
    v("last_try_esdf_margin_m", last_try_esdf_margin_m,
      "ESDF margin of the last search before the mission ends [m]");
    v("look_around", look_around,
      "on arrival: full (every quarter) | unknown (quarters with some)");
    v("look_around_min_unknown", look_around_min_unknown,
      "look_around unknown: a quarter's view needs this many unknown voxels");
  }
};

// The keys of `planner:` every planner shares, then one section per planner (docs/planners.md).
struct PlannerConfig {
  // From the scenario's `vehicle:` section (Table I), not keys of `planner:`: the vehicle and the
  // planner's model of it are one (scenarios::Scenario::plannerConfig() copies them).
  double v_max_m_s = 1.0;           // Segment cost uses the vehicle limits.
  double a_max_m_s2 = 1.0;          // Max. acceleration.
  double yaw_rate_max_rad_s = 1.6;  // Max. yaw rate.
  double collision_radius_m = 0.4;  // Traversability clearance.
  // From the scenario's `camera:` section (Table I), likewise.
  double camera_h_fov_deg = 80.0;  // Planner camera horizontal FoV.
  double camera_v_fov_deg = 50.0;  // Planner camera vertical FoV.
  int camera_width_px = 320;       // Image width, for the focal length f_x (AEOS resolution term).
  int camera_height_px = 200;      // Image height, for f_y.

  // Shared keys.
  double esdf_margin_m = 0.2;  // Extra clearance over collision_radius_m for ESDF errors (the
                               // projective TSDF reads too far near thin posts and corners).
  double ceiling_m = 2.25;     // Flight ceiling (paper §IV-A).
  double floor_m = 0.5;        // Lowest allowed flight height.
  // Also probe below the vehicle (straight down and 45 deg down, at the collision radius): a point
  // over unknown space there is not traversable. Catches the unseen top of a box just under the
  // flight height (docs/planners.md); off by default, it changes every trial's path.
  bool probe_unknown_below = false;
  double clearing_radius_m = 0.5;  // Unobserved space counts as free this close to the start:
                                   // less than the start's distance to the nearest wall less the
                                   // collision radius and margin (docs/planners.md).
  double camera_range_m = 4.0;     // d_max^planner (Table I).
  double edge_length_m = 1.5;      // l_max (Table I).
  double ray_subsampling = 3.0;    // f_sub (Table III).
  double check_step_m = 0.05;      // Traversability check spacing along a segment.
  int yaw_directions = 12;         // Candidate yaws per viewpoint, evenly spaced (12 x 30 deg).
  // Keep this far from voxels labelled as objects of interest (vehicle centre to voxel centre; 0 =
  // off): the 0.2 m map misses heads and arms (the default person's hands reach 0.57 m from its
  // axis). From labels on the near side of the body 0.8 m keeps the collision sphere off them;
  // labels at the axis (a thin figure seen all round) leave a hand in reach, which ours_tracked
  // closes for localized objects (planner.ours_tracked.localized_clearance_m, docs/planners.md).
  double object_clearance_m = 0.8;
  // Only labels of at least this confidence are kept clear of: a stray false positive (the
  // ground-truth detector's score 0.25-0.5) labels a patch of wall or floor, which would otherwise
  // close a corridor; a person seen once scores 0.5-0.95 within the depth range.
  double object_clearance_min_confidence = 0.5;
  // frontier's last search before the mission ends exhausted also takes points within a voxel of
  // the way the vehicle has flown with this ESDF margin alone (no unknown probes; the keep-out
  // holds): a passage it came through can read a few centimetres narrower once the map has seen
  // it from the other side, and shut it off from the frontier it left [m]. Negative: off.
  double trail_esdf_margin_m = 0.05;
  // The frontier search (frontier_search.h): the dead end of "ours" and the goals of "frontier".
  double frontier_lattice_m = 0.4;           // Spacing of the lattice searched for paths [m].
  double frontier_view_distance_m = 3.0;     // A lattice point this close to a frontier through
                                             // free space is a goal candidate [m].
  int frontier_max_candidates = 40;          // Candidate goals evaluated per search (nearest first;
                                             // each a full-circle gain cast).
  double frontier_min_gain = 1.0;            // A goal must see at least this gain (voxels).
  double frontier_blacklist_radius_m = 1.0;  // A goal reached without a gain of its own is barred
                                             // this far around for the rest of the mission [m].

  // The planners' own sections (`planner.<name>:`), by planner name, as registered: the
  // built-ins' ("ours": RrtStarConfig, "aeos": AeosConfig, "frontier": FrontierExplorerConfig,
  // "ours_tracked") and any a user registers.
  ParamSections params = registeredPlannerParams();

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("esdf_margin_m", esdf_margin_m, "extra ESDF clearance for discretisation [m]");
    v("ceiling_m", ceiling_m, "flight ceiling [m]");
    v("floor_m", floor_m, "lowest flight height [m]");
    v("probe_unknown_below", probe_unknown_below,
      "unknown space under the vehicle's sphere blocks a point (box tops)");
    v("clearing_radius_m", clearing_radius_m, "unobserved counts as free this close to start [m]");
    v("camera_range_m", camera_range_m, "planner camera range d_max [m]");
    v("edge_length_m", edge_length_m, "max. tree edge length l_max [m]");
    v("ray_subsampling", ray_subsampling, "ray sub-sampling factor f_sub");
    v("check_step_m", check_step_m, "traversability check spacing [m]");
    v("yaw_directions", yaw_directions, "candidate yaws per viewpoint");
    v("object_clearance_m", object_clearance_m,
      "distance kept from voxels labelled as objects [m]; 0 = off");
    v("object_clearance_min_confidence", object_clearance_min_confidence,
      "min. label confidence of the voxels kept clear of");
    v("trail_esdf_margin_m", trail_esdf_margin_m,
      "frontier's last search: this margin within a voxel of the way flown (< 0: off) [m]");
    v("frontier_lattice_m", frontier_lattice_m, "frontier search lattice spacing [m]");
    v("frontier_view_distance_m", frontier_view_distance_m,
      "lattice points this close to a frontier (through free space) are goal candidates [m]");
    v("frontier_max_candidates", frontier_max_candidates, "candidate goals evaluated per search");
    v("frontier_min_gain", frontier_min_gain, "min. gain of a frontier goal [voxels]");
    v("frontier_blacklist_radius_m", frontier_blacklist_radius_m,
      "goals without gain of their own are barred this far around [m]");
    visitSections(v, params);
  }
};

}  // namespace ooe::planners
