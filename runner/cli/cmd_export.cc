// `ooe export FILE.map --ply OUT.ply`: a map checkpoint as a coloured point cloud (PLY) for
// MeshLab, CloudCompare, Open3D or assimp.

#include <cstdio>

#include "common/status.h"
#include "mapping/ply.h"
#include "mapping/semantic_map.h"
#include "runner/cli/args.h"

namespace {

int runExport(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "ascii", "no-occupied", "no-labels"});
  if (args.has("help")) {
    std::printf(
        "usage: ooe export FILE.map --ply OUT.ply [--ascii] [--no-occupied] [--no-labels]\n\n"
        "Writes a map checkpoint as a PLY point cloud, one point per voxel centre:\n"
        "  occupied voxels    grey, darker at the floor, lighter at the top\n"
        "  labelled surface   red (the detected objects)\n"
        "  labelled frontier  blue (directions towards objects beyond the mapped space)\n"
        "Binary little-endian by default (--ascii for text). Opens in MeshLab, CloudCompare,\n"
        "Open3D and assimp.\n");
    return 0;
  }
  args.allowOnly({"help", "ply", "ascii", "no-occupied", "no-labels"});
  const std::string in = args.positional(0, "FILE.map");
  const std::string out = args.require("ply");
  const ooe::mapping::SemanticMap map = ooe::mapping::SemanticMap::load(in);  // InputError: exit 2.
  ooe::mapping::PlyOptions options;
  options.ascii = args.has("ascii");
  options.occupied = !args.has("no-occupied");
  options.labelled = !args.has("no-labels");
  size_t points = 0;
  const ooe::Status s = ooe::mapping::exportPly(map, out, options, &points);
  if (!s.ok()) {
    std::fprintf(stderr, "ooe export: error: %s\n", s.message().c_str());
    return 2;
  }
  const auto labelled = map.labelledVoxels();
  size_t frontier = 0;
  for (const auto& l : labelled) frontier += l.frontier ? 1 : 0;
  std::printf("%s: %zu points (%zu labelled surface, %zu labelled frontier) -> %s\n", in.c_str(),
              points, labelled.size() - frontier, frontier, out.c_str());
  return 0;
}

}  // namespace

OOE_REGISTER_COMMAND(export, "export a map checkpoint as a PLY point cloud", runExport);
