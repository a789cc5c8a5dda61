#pragma once
// Seeded perfect-maze generator (paper §IV-A: 20 x 20 x 2.5 m maze without roof).
//
// Layout: cell (row r, col c) spans x in [c, c + 1] * cell_m, y in [r, r + 1] * cell_m. Interior
// walls are centred on the grid lines; the outer walls lie inside the footprint ([0, wall_m] and
// [W - wall_m, W]), so the maze's bounding box is exactly cols * cell_m x rows * cell_m x height_m
// above the floor slab (top at z = 0, kFloorThicknessM thick).
// Walls are built from posts (wall_m squares at grid corners) and panels between posts: the boxes
// touch but never overlap, and faces where two boxes touch are not emitted (no coplanar faces).
// Every face winds counter-clockwise seen from outside, with outward normals.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

inline constexpr double kFloorThicknessM = 0.1;  // The floor slab spans z in [-0.1, 0].

// Parameters of the seeded perfect-maze generator (paper §IV-A: 20 x 20 x 2.5 m, no roof).
struct MazeConfig {
  uint64_t seed = 1;      // Generator seed (independent of the trial seed).
  int rows = 8;           // Cells along y.
  int cols = 8;           // Cells along x.
  double cell_m = 2.5;    // Cell pitch (wall centre to wall centre).
  double wall_m = 0.2;    // Wall thickness.
  double height_m = 2.5;  // Wall height.
  double extra_openings =
      0.1;            // Fraction of interior walls removed after the perfect maze (loops).
  bool floor = true;  // Add a floor slab at z = 0.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("seed", seed, "maze generator seed");
    v("rows", rows, "cells along y");
    v("cols", cols, "cells along x");
    v("cell_m", cell_m, "cell pitch [m]");
    v("wall_m", wall_m, "wall thickness [m]");
    v("height_m", height_m, "wall height [m]");
    v("extra_openings", extra_openings, "fraction of interior walls removed (loops)");
    v("floor", floor, "add a floor");
  }
};

struct MazeLayout {
  int rows = 0, cols = 0;
  // east_open[r * cols + c]: passage between (r, c) and (r, c + 1) (c < cols - 1).
  std::vector<bool> east_open;
  // north_open[r * cols + c]: passage between (r, c) and (r + 1, c) (r < rows - 1).
  std::vector<bool> north_open;

  bool eastOpen(int r, int c) const { return east_open[r * cols + c]; }
  bool northOpen(int r, int c) const { return north_open[r * cols + c]; }
  // Open neighbours of a cell, as cell indices r * cols + c.
  std::vector<int> neighbours(int r, int c) const;
};

struct Maze {
  MazeConfig config;
  MazeLayout layout;
  sim::TriangleMesh mesh_W;              // Walls and floor, world frame.
  std::vector<AlignedBox> wall_boxes_W;  // Posts and panels (not the floor).
  AlignedBox floor_box_W;                // The floor slab (empty box when config.floor is off).

  // Free (wall-free) rectangle of a cell in x, y.
  AlignedBox cellFreeBox(int r, int c) const;
  Eigen::Vector2d cellCenter(int r, int c) const;
  // The cell containing (x, y), or -1 outside.
  int cellAt(double x, double y) const;
};

// Deterministic in config (same config, byte-identical mesh). config must be valid.
Maze generateMaze(const MazeConfig& config);

struct PersonPlacement {
  int row = 0, col = 0;
  Eigen::Vector3d foot_W = Eigen::Vector3d::Zero();
  double yaw_deg = 0.0;
};

// Places `count` people in distinct cells at least two cells (Chebyshev) from the start cell when
// possible, each at least `clearance_m` from every wall (a circle of that radius around the foot
// point stays in the cell's free box), standing on the floor (z = 0). Seeded from the maze seed.
// Throws InputError when there are not enough cells.
std::vector<PersonPlacement> placePeople(const Maze& maze, int count, int start_row, int start_col,
                                         double clearance_m = 0.6);

}  // namespace ooe::worlds
