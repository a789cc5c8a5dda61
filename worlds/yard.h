#pragma once
// Seeded generator of an open yard without a roof: scattered containers and crates, and low
// obstacles, inside perimeter walls, with long sightlines between them.
//
// Layout: the footprint spans x in [0, width_m], y in [0, depth_m]; the perimeter walls lie inside
// it, so the bounding box is exactly width_m x depth_m x height_m above the floor slab (top at
// z = 0, kFloorThicknessM thick, as the maze's). The start area, the square x, y in
// [wall_m, start_clear_m] in the (0, 0) corner, is free for every seed: a start at
// (start_clear_m / 2, start_clear_m / 2, 1.2) is in it. Blocks (containers, crates: sides from
// block_min_m to block_max_m, block_min_height_m to block_max_height_m high) are drawn at seeded
// places until they cover a seeded share of the floor (drawn in [cover_min, cover_max]); then
// low_obstacles boxes 0.3 - 1.0 m high are tried. Every solid stays gap_m from every other, from
// the walls and out of the start area, and is kept only if the yard's free space stays one
// connected piece for a vehicle centre clearance_m from every solid (checked on a 0.1 m grid, every
// solid counted as full height: the vehicle may also fly over the low ones).
// Solids touch only where walls meet: faces where solids touch are not emitted, so no two faces
// overlap, and every face winds counter-clockwise seen from outside.

#include <cstdint>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

// Parameters of the yard generator. (Kept free of scenario.h, which includes this.)
struct YardConfig {
  uint64_t seed = 1;                // Generator seed (independent of the trial seed).
  double width_m = 30.0;            // Footprint along x.
  double depth_m = 30.0;            // Footprint along y.
  double height_m = 2.5;            // Perimeter wall height (blocks are no higher).
  double wall_m = 0.2;              // Perimeter wall thickness.
  double cover_min = 0.08;          // Least share of the floor the blocks cover (seeded in range).
  double cover_max = 0.14;          // Largest share of the floor the blocks cover.
  double block_min_m = 1.0;         // Smallest side of a container or crate.
  double block_max_m = 4.0;         // Largest side of a container or crate.
  double block_min_height_m = 2.0;  // Lowest block.
  double block_max_height_m = 2.5;  // Highest block (at most height_m).
  int low_obstacles = 12;           // Low obstacles (0.3 - 1.0 m high) tried after the blocks.
  double low_min_m = 0.4;           // Smallest side of a low obstacle.
  double low_max_m = 1.2;           // Largest side of a low obstacle.
  double gap_m = 1.6;               // Least distance between two solids, or a solid and a wall.
  double start_clear_m = 4.0;       // The start area: x, y in [wall_m, start_clear_m] stays free.
  double clearance_m = 0.7;         // Free space kept connected for a vehicle centre this far out.
  bool floor = true;                // Add a floor slab at z = 0.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("seed", seed, "yard generator seed");
    v("width_m", width_m, "footprint along x [m]");
    v("depth_m", depth_m, "footprint along y [m]");
    v("height_m", height_m, "perimeter wall height [m]");
    v("wall_m", wall_m, "perimeter wall thickness [m]");
    v("cover_min", cover_min, "least share of the floor the blocks cover");
    v("cover_max", cover_max, "largest share of the floor the blocks cover");
    v("block_min_m", block_min_m, "smallest side of a container or crate [m]");
    v("block_max_m", block_max_m, "largest side of a container or crate [m]");
    v("block_min_height_m", block_min_height_m, "lowest block [m]");
    v("block_max_height_m", block_max_height_m, "highest block (<= height_m) [m]");
    v("low_obstacles", low_obstacles, "low obstacles tried after the blocks");
    v("low_min_m", low_min_m, "smallest side of a low obstacle [m]");
    v("low_max_m", low_max_m, "largest side of a low obstacle [m]");
    v("gap_m", gap_m, "least distance between solids, and to the walls [m]");
    v("start_clear_m", start_clear_m, "free start area x, y in [wall_m, start_clear_m] [m]");
    v("clearance_m", clearance_m, "vehicle clearance the free space keeps connected [m]");
    v("floor", floor, "add a floor");
  }
};

inline constexpr double kLowObstacleMinHeightM = 0.3;
inline constexpr double kLowObstacleMaxHeightM = 1.0;

struct Yard {
  YardConfig config;
  sim::TriangleMesh mesh_W;  // Walls, blocks, low obstacles and floor, world frame.
  std::vector<AlignedBox>
      wall_boxes_W;                  // Every solid box (walls, blocks, low ones), not the floor.
  AlignedBox floor_box_W;            // The floor slab (empty box when config.floor is off).
  AlignedBox start_area_W;           // Free for every seed, z in [0, height_m].
  std::vector<AlignedBox> blocks_W;  // Containers and crates.
  std::vector<AlignedBox> low_W;     // Low obstacles.
  double cover_target = 0.0;         // The share drawn in [cover_min, cover_max].
  double cover = 0.0;  // The share of the interior floor (wall face to wall face) blocks cover.
};

// Deterministic in config (same config, byte-identical mesh). Throws InputError for an invalid
// config (naming the field).
Yard generateYard(const YardConfig& config);

}  // namespace ooe::worlds
