#pragma once
// PLY export of a SemanticMap: occupied voxels coloured by height (grey scale, as the paper's
// Fig. 4), labelled surface voxels red, labelled map-frontier voxels blue (or labelled voxels by
// object hypothesis).
//
// Default geometry: every exported voxel is a cube of the voxel size; only the faces that do not
// touch another exported voxel are written (the inside of a wall is not), each face as a quad with
// four vertices of the voxel's colour, wound counter-clockwise seen from outside. A mesh, not a
// point cloud, so that assimp's default validation (which rejects a PLY without faces) and mesh
// viewers read it. `points` writes the old point cloud instead (one vertex per voxel centre), for
// CloudCompare / Open3D users who want points.
//
// Binary little-endian PLY: vertex x, y, z (float), red, green, blue (uchar); face vertex_indices
// (list uchar int). MeshLab, CloudCompare, Open3D and assimp read it.

#include <cstddef>
#include <string>

#include "ooe/common/status.h"
#include "ooe/mapping/object_hypotheses.h"
#include "ooe/mapping/semantic_map.h"

namespace ooe::mapping {

struct PlyOptions {
  bool occupied = true;  // Export occupied voxels.
  bool labelled = true;  // Export labelled voxels (surface red, frontier blue).
  bool ascii = false;    // ASCII instead of binary little-endian.
  bool points = false;   // One vertex per voxel centre, no faces (a point cloud) instead of cubes.
  // Colour labelled voxels by object hypothesis (object_hypotheses.h) instead of surface /
  // frontier: localized ones green, unconfirmed ones grey-violet, each open one a colour of its
  // own.
  bool hypotheses = false;
  HypothesisConfig hypothesis_config;  // How hypotheses are built with `hypotheses`.
};

// What exportPly wrote.
struct PlyStats {
  size_t voxels = 0;    // Voxels exported.
  size_t vertices = 0;  // Vertices written.
  size_t faces = 0;     // Quads written (0 for points).
};

// Written atomically (temp + rename); *stats filled when non-null.
Status exportPly(const SemanticMap& map, const std::string& path, const PlyOptions& options = {},
                 PlyStats* stats = nullptr);

}  // namespace ooe::mapping
