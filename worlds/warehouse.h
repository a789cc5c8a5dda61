#pragma once
// Seeded generator of a warehouse hall without a roof: rows of shelf racks forming long aisles,
// with long sightlines along them.
//
// Layout: the footprint spans x in [0, width_m], y in [0, depth_m]; the outer walls lie inside it,
// so the bounding box is exactly width_m x depth_m x height_m above the floor slab (top at z = 0,
// kFloorThicknessM thick, as the maze's). Rack rows run along x, rack_depth_m deep, as many as fit
// with aisles at least aisle_width_m clear between them and the south and north walls (the rows
// fill the depth: every aisle gets the same width, aisle_width_m or a little more). They span x
// from the start band (x in [wall_m, wall_m + start_aisle_m], free for every seed: a start at
// (wall_m + start_aisle_m / 2, depth_m / 2, 1.2) is in it) to the end band (end_aisle_m along the
// x = width_m wall), and cross_aisles cut them at seeded x. Between those, each row is a sequence
// of racks of seeded length and height, apart by seeded gaps (those wider than 2 * clearance_m are
// passages between aisles). Pallets and low boxes stand in the aisles against a rack or a wall,
// within a rack segment's x span (never in a cross aisle or a band), leaving 2 * clearance_m + 0.2
// m of the aisle clear beside them, their spans along one aisle 2 * clearance_m apart (so every
// aisle stays passable along its whole length for a vehicle centre clearance_m from every solid),
// and kept only if the hall's free space stays one connected piece (checked on a 0.1 m grid, every
// solid counted as full height).
// Solids touch only where walls meet, racks and pallets stand apart from everything: faces where
// solids touch are not emitted, so no two faces overlap, and every face winds counter-clockwise
// seen from outside.

#include <cstdint>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

// Parameters of the warehouse generator. (Kept free of scenario.h, which includes this.)
struct WarehouseConfig {
  uint64_t seed = 1;                 // Generator seed (independent of the trial seed).
  double width_m = 30.0;             // Footprint along x (the aisles' direction).
  double depth_m = 20.0;             // Footprint along y.
  double height_m = 2.5;             // Outer wall height (racks are no higher).
  double wall_m = 0.2;               // Outer wall thickness.
  double aisle_width_m = 2.4;        // Least clear width of an aisle along x (between rows).
  int cross_aisles = 1;              // Aisles along y across the rack rows, at seeded x.
  double cross_aisle_width_m = 2.4;  // Clear width of a cross aisle.
  double start_aisle_m = 3.0;        // Clear band along the x = 0 wall (the start's), every seed.
  double end_aisle_m = 2.4;          // Clear band along the x = width_m wall.
  double rack_depth_m = 1.0;         // Rack extent across its row (y).
  double rack_min_length_m = 3.0;    // Shortest rack along its row (a segment's last may be less).
  double rack_max_length_m = 8.0;    // Longest rack along its row.
  double rack_min_height_m = 2.0;    // Lowest rack.
  double rack_max_height_m = 2.4;    // Highest rack (at most height_m).
  double rack_gap_min_m = 0.4;       // Narrowest gap between two racks of a row.
  double rack_gap_max_m = 2.0;       // Widest gap between two racks of a row.
  int pallets = 6;                   // Pallets and low boxes (0.3 - 1.0 m high) tried in aisles.
  double clearance_m = 0.7;          // Vehicle centre clearance every aisle keeps passable [m].
  bool floor = true;                 // Add a floor slab at z = 0.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("seed", seed, "warehouse generator seed");
    v("width_m", width_m, "footprint along x (the aisles) [m]");
    v("depth_m", depth_m, "footprint along y [m]");
    v("height_m", height_m, "outer wall height [m]");
    v("wall_m", wall_m, "outer wall thickness [m]");
    v("aisle_width_m", aisle_width_m, "least clear width of an aisle between rack rows [m]");
    v("cross_aisles", cross_aisles, "aisles along y across the rack rows");
    v("cross_aisle_width_m", cross_aisle_width_m, "clear width of a cross aisle [m]");
    v("start_aisle_m", start_aisle_m, "clear band along the x = 0 wall (the start) [m]");
    v("end_aisle_m", end_aisle_m, "clear band along the x = width_m wall [m]");
    v("rack_depth_m", rack_depth_m, "rack depth across its row [m]");
    v("rack_min_length_m", rack_min_length_m, "shortest rack [m]");
    v("rack_max_length_m", rack_max_length_m, "longest rack [m]");
    v("rack_min_height_m", rack_min_height_m, "lowest rack [m]");
    v("rack_max_height_m", rack_max_height_m, "highest rack (<= height_m) [m]");
    v("rack_gap_min_m", rack_gap_min_m, "narrowest gap between racks of a row [m]");
    v("rack_gap_max_m", rack_gap_max_m, "widest gap between racks of a row [m]");
    v("pallets", pallets, "pallets and low boxes tried in the aisles");
    v("clearance_m", clearance_m, "vehicle clearance every aisle keeps passable [m]");
    v("floor", floor, "add a floor");
  }
};

inline constexpr double kPalletMinHeightM = 0.3;
inline constexpr double kPalletMaxHeightM = 1.0;
inline constexpr double kPalletMinLengthM = 0.8;  // Along the aisle.
inline constexpr double kPalletMaxLengthM = 1.6;
inline constexpr double kPalletMinDepthM = 0.6;  // Across the aisle (less if the aisle is narrow).
inline constexpr double kPalletMaxDepthM = 1.2;
// Pallets stand this far from the rack or wall behind them (touching faces would overlap).
inline constexpr double kPalletGapM = 0.05;

struct WarehouseRack {
  AlignedBox box_W;  // z in [0, its height].
  int row = 0;       // Rows count from the south (y = 0) wall.
};

struct WarehousePallet {
  AlignedBox box_W;  // z in [0, its height].
  int aisle = 0;     // Index into Warehouse::aisles_W.
};

struct Warehouse {
  WarehouseConfig config;
  sim::TriangleMesh mesh_W;              // Walls, racks, pallets and floor, world frame.
  std::vector<AlignedBox> wall_boxes_W;  // Every solid box (walls, racks, pallets), not the floor.
  AlignedBox floor_box_W;                // The floor slab (empty box when config.floor is off).
  int rows = 0;                          // Rack rows.
  double aisle_clear_m = 0.0;            // Every aisle's clear width (>= aisle_width_m).
  // The aisles along x, from the south wall north, each over the whole interior length (wall face
  // to wall face), z in [0, height_m]: rows + 1 of them.
  std::vector<AlignedBox> aisles_W;
  std::vector<AlignedBox> cross_aisles_W;  // Along y, wall face to wall face.
  AlignedBox start_band_W;                 // Free for every seed.
  std::vector<WarehouseRack> racks;
  std::vector<WarehousePallet> pallets;
};

// Deterministic in config (same config, byte-identical mesh). Throws InputError for an invalid
// config (naming the field).
Warehouse generateWarehouse(const WarehouseConfig& config);

}  // namespace ooe::worlds
