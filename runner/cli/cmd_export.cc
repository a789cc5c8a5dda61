// `ooe export FILE.map --ply OUT.ply`: a map checkpoint as a coloured voxel mesh (PLY) for
// MeshLab, CloudCompare, Open3D or assimp.

#include <cstdio>

#include "ooe/common/status.h"
#include "ooe/mapping/object_hypotheses.h"
#include "ooe/mapping/ply.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/io.h"

namespace {
namespace cmd_export {

// The map's object hypotheses (mapping/object_hypotheses.h, default parameters) as JSON.
ooe::runner::Json hypothesesJson(const std::string& map_file,
                                 const std::vector<ooe::mapping::LabelledVoxel>& labelled) {
  const ooe::mapping::HypothesisConfig config;
  const ooe::mapping::ObjectHypotheses h = ooe::mapping::buildHypotheses(labelled, config);
  ooe::runner::Json j;
  j["map"] = map_file;
  j["labelled_voxels"] = labelled.size();
  ooe::runner::Json c;
  c["cluster_distance_m"] = config.cluster_distance_m;
  c["attribution_radius_m"] = config.attribution_radius_m;
  c["localized_min_voxels"] = config.localized_min_voxels;
  c["localized_box_m"] = {config.localized_box_xy_m, config.localized_box_xy_m,
                          config.localized_box_z_m};
  j["config"] = c;
  j["hypotheses"] = ooe::runner::Json::array();
  const auto vec = [](const Eigen::Vector3d& v) { return ooe::runner::Json{v.x(), v.y(), v.z()}; };
  const auto time = [](double t) { return t >= 0 ? ooe::runner::Json(t) : ooe::runner::Json(); };
  for (const ooe::mapping::ObjectHypothesis& x : h.hypotheses) {
    ooe::runner::Json e;
    e["class_id"] = x.class_id;
    e["state"] = x.localized ? "localized" : x.unconfirmed ? "unconfirmed" : "open";
    e["surface_voxels"] = x.surface_voxels;
    e["frontier_voxels"] = x.frontier_voxels;
    e["box_voxels"] = x.box_voxels;
    e["centroid_m"] = vec(x.centroid_W);
    e["extent_min_m"] = vec(x.extent_W.min);
    e["extent_max_m"] = vec(x.extent_W.max);
    e["detections"] = x.detections;
    e["first_detection_s"] = time(x.first_detection_s);
    e["last_detection_s"] = time(x.last_detection_s);
    j["hypotheses"].push_back(e);
  }
  return j;
}

int runExport(int argc, char** argv) {
  ooe::cli::Args args(argc, argv,
                      {"help", "ascii", "points", "no-occupied", "no-labels", "hypotheses"});
  if (args.has("help")) {
    std::printf(
        "usage: ooe export FILE.map --ply OUT.ply [--ascii] [--points] [--no-occupied]\n"
        "                  [--no-labels] [--hypotheses] [--hypotheses-json OUT.json]\n\n"
        "Writes a map checkpoint as a PLY mesh of voxel cubes (only the faces not touching\n"
        "another exported voxel), coloured per voxel:\n"
        "  occupied voxels    grey, darker at the floor, lighter at the top\n"
        "  labelled surface   red (the detected objects)\n"
        "  labelled frontier  blue (directions towards objects beyond the mapped space)\n"
        "--points writes a point cloud instead (one vertex per voxel centre, no faces; for\n"
        "CloudCompare / Open3D: assimp's default validation rejects a PLY without faces).\n"
        "Binary little-endian by default (--ascii for text). Opens in MeshLab, CloudCompare,\n"
        "Open3D and assimp.\n"
        "--hypotheses colours the labelled voxels by object hypothesis instead (labels grouped\n"
        "into objects from the map alone, docs/mapping.md): localized green, unconfirmed\n"
        "grey-violet, each open one a colour of its own. --hypotheses-json OUT.json lists the\n"
        "hypotheses (state, voxel counts, centroid, extent, detections, first and last\n"
        "detection time); with it, --ply may be left out.\n");
    return 0;
  }
  args.allowOnly({"help", "ply", "ascii", "points", "no-occupied", "no-labels", "hypotheses",
                  "hypotheses-json"},
                 1);
  const std::string in = args.positional(0, "FILE.map");
  const std::string json_out = args.getOr("hypotheses-json", "");
  const ooe::mapping::SemanticMap map = ooe::mapping::SemanticMap::load(in);  // InputError: exit 2.
  if (!json_out.empty()) {
    const ooe::runner::Json j = hypothesesJson(in, map.labelledVoxels());
    ooe::runner::writeJsonAtomic(json_out, j);
    std::printf("%s: %zu object hypotheses -> %s\n", in.c_str(), j["hypotheses"].size(),
                json_out.c_str());
    if (!args.has("ply")) return 0;
  }
  const std::string out = args.require("ply");
  ooe::mapping::PlyOptions options;
  options.ascii = args.has("ascii");
  options.occupied = !args.has("no-occupied");
  options.labelled = !args.has("no-labels");
  options.points = args.has("points");
  options.hypotheses = args.has("hypotheses");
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

}  // namespace cmd_export
}  // namespace

OOE_REGISTER_COMMAND(export, "export a map checkpoint as a PLY voxel mesh", cmd_export::runExport);
