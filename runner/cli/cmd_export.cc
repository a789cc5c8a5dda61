// `ooe export FILE.map --ply OUT.ply`: a map checkpoint as a coloured voxel mesh (PLY) for
// MeshLab, CloudCompare, Open3D or assimp.

#include <cstdio>

#include "ooe/common/status.h"
#include "ooe/mapping/ply.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/runner/cli/args.h"

namespace {

int runExport(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "ascii", "points", "no-occupied", "no-labels"});
  if (args.has("help")) {
    std::printf(
        "usage: ooe export FILE.map --ply OUT.ply [--ascii] [--points] [--no-occupied]\n"
        "                  [--no-labels]\n\n"
        "Writes a map checkpoint as a PLY mesh of voxel cubes (only the faces not touching\n"
        "another exported voxel), coloured per voxel:\n"
        "  occupied voxels    grey, darker at the floor, lighter at the top\n"
        "  labelled surface   red (the detected objects)\n"
        "  labelled frontier  blue (directions towards objects beyond the mapped space)\n"
        "--points writes a point cloud instead (one vertex per voxel centre, no faces; for\n"
        "CloudCompare / Open3D: assimp's default validation rejects a PLY without faces).\n"
        "Binary little-endian by default (--ascii for text). Opens in MeshLab, CloudCompare,\n"
        "Open3D and assimp.\n");
    return 0;
  }
  args.allowOnly({"help", "ply", "ascii", "points", "no-occupied", "no-labels"}, 1);
  const std::string in = args.positional(0, "FILE.map");
  const std::string out = args.require("ply");
  const ooe::mapping::SemanticMap map = ooe::mapping::SemanticMap::load(in);  // InputError: exit 2.
  ooe::mapping::PlyOptions options;
  options.ascii = args.has("ascii");
  options.occupied = !args.has("no-occupied");
  options.labelled = !args.has("no-labels");
  options.points = args.has("points");
  ooe::mapping::PlyStats stats;
  const ooe::Status s = ooe::mapping::exportPly(map, out, options, &stats);
  if (!s.ok()) throw ooe::OutputError(s.message());
  const auto labelled = map.labelledVoxels();
  size_t frontier = 0;
  for (const auto& l : labelled) frontier += l.frontier ? 1 : 0;
  std::printf(
      "%s: %zu voxels (%zu labelled surface, %zu labelled frontier), %zu vertices, %zu faces "
      "-> %s\n",
      in.c_str(), stats.voxels, labelled.size() - frontier, frontier, stats.vertices, stats.faces,
      out.c_str());
  return 0;
}

}  // namespace

OOE_REGISTER_COMMAND(export, "export a map checkpoint as a PLY voxel mesh", runExport);
