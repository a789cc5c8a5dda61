#pragma once
// Seeded generator of one building floor: rooms of several sizes along corridors, doors, furniture
// and rubble, without a roof (like the maze, so it can be seen from above).
//
// Layout: the footprint spans x in [0, width_m], y in [0, depth_m]; the outer walls lie inside it,
// so the floor's bounding box is exactly width_m x depth_m x height_m above the floor slab (top at
// z = 0, kFloorThicknessM thick, as the maze's). A main corridor runs along x, centred in y (a
// start at (1.5, depth_m / 2) is in it for every seed); cross_corridors cross it along y at seeded
// x. The corridors cut the footprint into strips on either side of the main corridor; each strip is
// split along x into rooms by a seeded recursive subdivision. Every room has a door to the main
// corridor; some walls between neighbouring rooms, or between a room and a cross corridor, get a
// door too (loops). Doors are full-height gaps, door_width_m wide, or each of a seeded width up
// to door_width_max_m (office doors: 0.8 - 1.0 m).
// Furniture (tables, shelves and counters against walls) and rubble are axis-aligned boxes on the
// floor, inside rooms, door_clear_m from every door, and kept so that the room's free space stays
// one connected piece reaching every door for a vehicle centre clearance_m from every solid
// (checked on a 0.1 m grid, every piece counted as full height: the vehicle may also fly over the
// low ones). Solids touch (walls) or stay apart (furniture, 5 cm from walls): faces where solids
// touch are not emitted, so no two faces overlap, and every face winds counter-clockwise seen from
// outside.

#include <cstdint>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

// Parameters of the building-floor generator. (Kept free of scenario.h, which includes this.)
struct BuildingConfig {
  uint64_t seed = 1;              // Generator seed (independent of the trial seed).
  double width_m = 20.0;          // Footprint along x (the main corridor's direction).
  double depth_m = 15.0;          // Footprint along y.
  double height_m = 2.5;          // Wall height.
  double wall_m = 0.2;            // Wall thickness.
  double corridor_width_m = 2.4;  // Clear width of every corridor.
  int cross_corridors = 1;        // Corridors along y across the main one.
  double door_width_m = 2.0;      // Clear width of a door (as the maze's narrowest corridors).
  double door_width_max_m = 0.0;  // > door_width_m: each door draws its width up to this.
  double min_room_m = 3.0;        // Smallest room extent along its corridor.
  double max_room_m = 6.5;        // Largest room extent along its corridor (larger ones split).
  double connecting_doors = 0.3;  // Chance of a door in each wall between neighbouring rooms.
  bool entrance = true;           // A door in the outer wall at the main corridor's x = 0 end.
  int furniture_per_room = 3;     // Tables and shelves tried per room (those that fit stay).
  int counters_per_room = 0;      // Counters (1.05 m high, 0.6 m deep, along a wall) per room.
  double furniture_min_m = 0.6;   // Smallest side of a table, shortest shelf.
  double furniture_max_m = 1.6;   // Largest side of a table, longest shelf.
  int rubble = 6;                 // Rubble boxes (0.3 - 0.6 m high) over the whole floor's rooms.
  double clearance_m = 0.7;       // Free space kept connected for a vehicle centre this far out.
  double door_clear_m = 0.8;      // No furniture or rubble within this of a door opening.
  bool floor = true;              // Add a floor slab at z = 0.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("seed", seed, "building generator seed");
    v("width_m", width_m, "footprint along x (main corridor) [m]");
    v("depth_m", depth_m, "footprint along y [m]");
    v("height_m", height_m, "wall height [m]");
    v("wall_m", wall_m, "wall thickness [m]");
    v("corridor_width_m", corridor_width_m, "clear corridor width [m]");
    v("cross_corridors", cross_corridors, "corridors along y across the main one");
    v("door_width_m", door_width_m, "clear door width (the narrowest, with door_width_max_m) [m]");
    v("door_width_max_m", door_width_max_m, "widest door; 0: every door door_width_m [m]");
    v("min_room_m", min_room_m, "smallest room extent along its corridor [m]");
    v("max_room_m", max_room_m, "largest room extent along its corridor [m]");
    v("connecting_doors", connecting_doors, "chance of a door between neighbouring rooms");
    v("entrance", entrance, "door in the outer wall at the main corridor's x = 0 end");
    v("furniture_per_room", furniture_per_room, "tables and shelves tried per room");
    v("counters_per_room", counters_per_room, "counters tried per room, along its walls");
    v("furniture_min_m", furniture_min_m, "smallest furniture side [m]");
    v("furniture_max_m", furniture_max_m, "largest furniture side [m]");
    v("rubble", rubble, "rubble boxes over the floor's rooms");
    v("clearance_m", clearance_m, "vehicle clearance the furniture leaves connected [m]");
    v("door_clear_m", door_clear_m, "furniture-free distance around doors [m]");
    v("floor", floor, "add a floor");
  }
};

inline constexpr double kTableHeightM = 0.75;
inline constexpr double kShelfHeightM = 1.8;
inline constexpr double kShelfDepthM = 0.4;
inline constexpr double kCounterHeightM = 1.05;
inline constexpr double kCounterDepthM = 0.6;
inline constexpr double kRubbleMinHeightM = 0.3;
inline constexpr double kRubbleMaxHeightM = 0.6;
// Furniture stands this far from walls and from each other (touching faces would overlap).
inline constexpr double kFurnitureGapM = 0.05;

struct BuildingRoom {
  AlignedBox box_W;        // Free interior (wall face to wall face), z in [0, height_m].
  std::vector<int> doors;  // Indices into Building::doors.
};

struct BuildingDoor {
  AlignedBox opening_W;   // The gap through the wall, z in [0, height_m].
  int room = -1;          // The room it opens (-1: the entrance, from the main corridor).
  int other_room = -1;    // The room on the other side, or -1: a corridor (or outside).
  bool entrance = false;  // In the outer wall.
};

enum class FurnitureKind { kTable, kShelf, kRubble, kCounter };

struct FurniturePiece {
  FurnitureKind kind = FurnitureKind::kTable;
  AlignedBox box_W;
  int room = -1;
};

struct Building {
  BuildingConfig config;
  sim::TriangleMesh mesh_W;              // Walls, furniture and floor, world frame.
  std::vector<AlignedBox> wall_boxes_W;  // Every solid box (walls, then furniture), not the floor.
  AlignedBox floor_box_W;                // The floor slab (empty box when config.floor is off).
  std::vector<AlignedBox> corridors_W;   // Corridor interiors (the main one first).
  std::vector<BuildingRoom> rooms;
  std::vector<BuildingDoor> doors;
  std::vector<FurniturePiece> furniture;  // Tables, shelves and rubble.
};

// Deterministic in config (same config, byte-identical mesh). Throws InputError for an invalid
// config (naming the field).
Building generateBuilding(const BuildingConfig& config);

}  // namespace ooe::worlds
