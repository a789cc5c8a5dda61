#pragma once
// What the walled generators without a roof (warehouse.h, yard.h) share: four outer walls inside a
// footprint on the maze's floor slab, boxes standing on that floor, and the free-space check that
// keeps the vehicle's flight space one connected piece.

#include <cstdint>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

// Appends the outer walls of the footprint [0, width_m] x [0, depth_m]: wall_m thick inside it,
// height_m high, the south (y = 0) and north walls full width, the west (x = 0) and east walls
// between them; with `floor`, first the floor slab under the whole footprint (top at z = 0,
// kFloorThicknessM thick, as the maze's) into *floor_box_W. Only exposed faces are emitted (none
// where two walls touch, no wall bottom on the floor), each wound counter-clockwise seen from
// outside. The walls' boxes go to *wall_boxes_W.
void appendWalledFloor(double width_m, double depth_m, double height_m, double wall_m, bool floor,
                       sim::TriangleMesh* mesh_W, std::vector<AlignedBox>* wall_boxes_W,
                       AlignedBox* floor_box_W);

// The footprint checks the walled generators share (building, warehouse, yard): width and depth up
// to 1 km (within the +-1e4 m that bounds and poses may span), height, wall thickness, the
// vehicle's clearance. False with *why "<field>: ..." for the first one out of range.
bool walledFootprintValid(double width_m, double depth_m, double height_m, double wall_m,
                          double clearance_m, std::string* why);

// Appends a box standing on z = 0: every face but the bottom when there is a floor (it would lie on
// the floor's top face).
void appendStandingBox(const AlignedBox& box_W, bool floor, sim::TriangleMesh* mesh_W);

// Distance between two boxes in x-y (0 when they touch or overlap) [m].
double distanceXy(const AlignedBox& a, const AlignedBox& b);

// The free space of a rectangle (its x-y extent) on a square grid: the cells whose centre lies at
// least clearance_m from every blocked box (x-y extent; every solid counted as full height, though
// the vehicle may fly over low ones), as building.cc checks its rooms on the flight space's 0.1 m
// voxels.
class FreeSpaceGrid {
 public:
  FreeSpaceGrid(const AlignedBox& area_W, double clearance_m, double cell_m = 0.1);

  void block(const AlignedBox& solid_W);
  // Whether the free cells are one connected piece (4-neighbours), none of them cut off.
  bool connected() const { return connected(free_); }
  // Whether they stay so with solid_W blocked too.
  bool staysConnectedWith(const AlignedBox& solid_W) const;
  // Whether the cell holding (x, y) is free (false outside the area).
  bool isFree(double x, double y) const;
  int freeCells() const;

 private:
  void blockInto(const AlignedBox& solid_W, std::vector<uint8_t>* free) const;
  bool connected(const std::vector<uint8_t>& free) const;

  AlignedBox area_;
  double clearance_;
  int nx_ = 1, ny_ = 1;
  double dx_ = 0.1, dy_ = 0.1;
  std::vector<uint8_t> free_;
};

}  // namespace ooe::worlds
