#pragma once
// Ground truth of a world's explorable free space, for the coverage metric (the observed fraction
// of the explorable free volume, as the exploration community plots explored volume over time,
// e.g. mav_active_3d_planning's evaluation).
//
// On the map's voxel grid (index = floor(p / voxel_size), centre (index + 0.5) voxel_size, as
// mapping/semantic_map.h): a voxel is explorable when its centre lies in the exploration bounds at
// or below the flight ceiling, no triangle of the world (or of an object) touches it, and a
// 6-connected flood fill through such voxels from the start reaches it. Walls and people are
// solid; the space behind a person who blocks a corridor for the vehicle is still explorable here
// (the count is about space, not about the vehicle's clearance). Triangle-box overlap by the
// separating-axis test of Akenine-Moller (2001), boundary included: a surface lying exactly on a
// voxel face marks the voxels on both sides (the map's occupied test, TSDF <= r/2, puts a voxel
// whose centre lies half a voxel from a surface on the solid side too), so a wall one voxel thick
// and aligned with the grid is solid; the interior of a thicker solid is enclosed and not reached.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::sim {

// Solid voxels of a world on the map's voxel grid, over the voxels whose centres lie in a region.
struct SolidGrid {
  Eigen::Vector3i lo = Eigen::Vector3i::Zero();    // Grid index of the first voxel.
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();  // Voxels per axis (0: empty region).
  double voxel_size_m = 0.2;
  std::vector<uint8_t> solid;  // (z, y, x) order, 1 where a triangle or a box touches the voxel.

  // l: local index (0 <= l < dims).
  size_t linear(const Eigen::Vector3i& l) const {
    return (static_cast<size_t>(l.z()) * dims.y() + l.y()) * dims.x() + l.x();
  }
  // The local index of linear index i (the inverse of linear()).
  Eigen::Vector3i delinear(size_t i) const {
    const size_t xy = static_cast<size_t>(dims.x()) * dims.y();
    return Eigen::Vector3i(static_cast<int>(i % dims.x()), static_cast<int>((i % xy) / dims.x()),
                           static_cast<int>(i / xy));
  }
  bool inside(const Eigen::Vector3i& l) const {
    return (l.array() >= 0).all() && (l.array() < dims.array()).all();
  }
  Eigen::Vector3d center(const Eigen::Vector3i& l) const {
    return ((l + lo).cast<double>().array() + 0.5) * voxel_size_m;
  }
};
// Voxels touched by a triangle of mesh_W or overlapping one of the closed boxes (boundary
// included, as explorableFreeVoxels below).
SolidGrid voxelizeSolids(const TriangleMesh& mesh_W, const std::vector<AlignedBox>& solid_boxes_W,
                         const AlignedBox& region_W, double voxel_size_m);

// The explorable voxels, sorted (z, y, x). Solid: voxels touched by a triangle of mesh_W or
// overlapping one of solid_boxes_W (closed boxes; the trial passes the objects' bounds: a person's
// box takes ~60 voxels of the ~80,000 of the paper maze, at a tenth of the cost of its 28,800
// triangles). Empty when the start voxel and its 26 neighbours are all solid or outside the
// bounds. A prism's bounds count only voxels whose centres lie in its polygon.
std::vector<Eigen::Vector3i> explorableFreeVoxels(const TriangleMesh& mesh_W,
                                                  const std::vector<AlignedBox>& solid_boxes_W,
                                                  const Region& bounds_W, double ceiling_m,
                                                  double voxel_size_m,
                                                  const Eigen::Vector3d& start_W);

// Whether triangle (a, b, c) intersects the axis-aligned box centre +- half (boundary included).
bool triangleBoxOverlap(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                        const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c);

}  // namespace ooe::sim
