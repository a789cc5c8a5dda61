#pragma once
// People placed so that the scene stays fair, in any world (a generated maze, a mesh, a registered
// source): each stands on the floor, clear of the world, where the vehicle can come near, and no
// one closes a passage (sim/flight_space.h, with the planner's clearance: every part of the flight
// space reachable without them stays reachable with them). scenarios/placement.h places them in a
// scenario.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/flight_space.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

// Flight space cut off by one object beyond which it closes a passage [m^3]: a 1 x 1 m patch of
// the paper's 1.75 m flight band is 1.75 m^3.
inline constexpr double kClosesPassageM3 = 1.0;
// How close the vehicle must be able to come to a person for the scene to be fair [m]: within the
// camera's depth range of the person's box.
inline constexpr double kReachWithinM = 1.5;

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

// The world people are placed in.
struct PlacementSite {
  const sim::TriangleMesh* world_W = nullptr;              // The world's mesh, people left out.
  const std::vector<AlignedBox>* solid_boxes_W = nullptr;  // A generated world's solids, or empty.
  Region region;                                      // The exploration bounds (a box or a prism).
  double floor_z = 0;                                 // The floor people stand on [m].
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();  // The vehicle's start.
  sim::FlightSpaceConfig flight_space;                // The fairness checks' flight space.
  double height_m = 1.75;                             // Each person's height.
};

// A person as placed: the foot point (millimetres) and the heading (tenths of a degree).
struct PlacedPerson {
  Eigen::Vector3d foot_W = Eigen::Vector3d::Zero();
  double yaw_deg = 0;
};

// config.people people (the default figure or config.mesh), deterministic in (site, config): foot
// points on a grid of the floor over the world's solid, tried in a seeded order. Throws
// InputError when fewer fit, saying how many did.
std::vector<PlacedPerson> placePeople(const PlacementSite& site, const PlacementConfig& config);

}  // namespace ooe::worlds
