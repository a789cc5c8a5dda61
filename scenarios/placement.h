#pragma once
// People placed so that the scene stays fair, in any world (a generated maze, a mesh, a registered
// source): each stands on the floor, clear of the world, where the vehicle can come near, and no
// one closes a passage (sim/flight_space.h, with the planner's clearance: every part of the flight
// space reachable without them stays reachable with them).

#include <cstdint>
#include <string>
#include <vector>

#include "ooe/scenarios/scenario.h"

namespace ooe::scenarios {

struct PlacementConfig {
  int people = 4;                         // How many to place.
  uint64_t seed = 1;                      // Placement seed (candidate order and headings).
  std::string mode = "anywhere";          // anywhere | against_walls (backs to a wall or a corner).
  double min_separation_m = 2.0;          // Between two people's foot points.
  double min_start_distance_m = 3.0;      // From the start position (x-y).
  double reach_within_m = kReachWithinM;  // The vehicle can come this close to each person.
  double wall_distance_max_m = 0.55;      // against_walls: world within this of the body axis.
  double candidate_pitch_m = 0.25;        // Foot points tried on this grid of the floor.
  std::string mesh;               // The people's mesh file (resolved); empty: default figure.
  sim::MeshImportOptions import;  // Up axis and scale of that mesh.

  bool isValid(std::string* why) const;
};

// The scenario's objects replaced by config.people people (class `person`, 1.75 m tall, the
// default figure or config.mesh, ids person_1 ...), deterministic in (scenario, config). People
// stand on the floor of describeWorld (the bounds' floor, or z = 0 within them), over the world's
// solid; foot points on a grid, tried in a seeded order. Throws InputError when fewer fit, saying
// how many did.
std::vector<ObjectSpec> placePeople(const Scenario& scenario, const PlacementConfig& config);

}  // namespace ooe::scenarios
