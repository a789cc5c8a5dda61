#pragma once
// PLY export of a SemanticMap (issue 4 item 7): occupied voxels as points coloured by height
// (grey scale, as the paper's Fig. 4), labelled surface voxels red, labelled map-frontier voxels
// blue. Binary little-endian PLY with x, y, z (float) and red, green, blue (uchar) vertex
// properties: MeshLab, CloudCompare, Open3D and assimp read it.

#include <string>

#include "common/status.h"
#include "mapping/semantic_map.h"

namespace ooe::mapping {

struct PlyOptions {
  bool occupied = true;  // Export occupied voxels.
  bool labelled = true;  // Export labelled voxels (surface red, frontier blue).
  bool ascii = false;    // ASCII instead of binary little-endian.
};

// Number of points written in *points when non-null. Written atomically (temp + rename).
Status exportPly(const SemanticMap& map, const std::string& path, const PlyOptions& options = {},
                 size_t* points = nullptr);

}  // namespace ooe::mapping
