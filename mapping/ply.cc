#include "mapping/ply.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace ooe::mapping {

namespace {

struct Point {
  float x, y, z;
  uint8_t r, g, b;
};

}  // namespace

Status exportPly(const SemanticMap& map, const std::string& path, const PlyOptions& options,
                 size_t* num_points) {
  std::vector<Point> points;
  std::vector<LabelledVoxel> labelled;
  if (options.labelled) labelled = map.labelledVoxels();
  std::set<std::tuple<int, int, int>> labelled_set;
  for (const LabelledVoxel& lv : labelled)
    labelled_set.insert({lv.index.x(), lv.index.y(), lv.index.z()});
  if (options.occupied) {
    const std::vector<Eigen::Vector3d> occ = map.occupiedVoxelCenters();
    double zmin = 0, zmax = 1;
    if (!occ.empty()) {
      zmin = zmax = occ.front().z();
      for (const auto& p : occ) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
    }
    const double span = std::max(zmax - zmin, 1e-9);
    for (const auto& p : occ) {
      const VoxelIndex v = map.indexOf(p);
      if (labelled_set.count({v.x(), v.y(), v.z()})) continue;  // Drawn in its label colour.
      // Grey by height: dark at the floor, light at the top.
      const uint8_t grey = static_cast<uint8_t>(60 + 170 * (p.z() - zmin) / span);
      points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                        static_cast<float>(p.z()), grey, grey, grey});
    }
  }
  for (const LabelledVoxel& lv : labelled) {
    const Eigen::Vector3d& p = lv.center_W;
    points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                      static_cast<float>(p.z()), static_cast<uint8_t>(lv.frontier ? 0 : 255), 0,
                      static_cast<uint8_t>(lv.frontier ? 255 : 0)});
  }
  std::ostringstream header;
  header << "ply\nformat " << (options.ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
         << "comment ooe semantic map export: grey occupied (by height), red labelled surface, "
            "blue labelled map-frontier\n"
         << "comment voxel_size " << map.voxelSize() << "\n"
         << "element vertex " << points.size() << "\n"
         << "property float x\nproperty float y\nproperty float z\n"
         << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Status::Invalid(path + ": cannot open " + tmp + " for writing");
    out << header.str();
    if (options.ascii) {
      char line[128];
      for (const Point& p : points) {
        std::snprintf(line, sizeof(line), "%.4f %.4f %.4f %u %u %u\n", p.x, p.y, p.z, p.r, p.g,
                      p.b);
        out << line;
      }
    } else {
      static_assert(sizeof(float) == 4);
      for (const Point& p : points) {
        char rec[15];
        std::memcpy(rec, &p.x, 4);
        std::memcpy(rec + 4, &p.y, 4);
        std::memcpy(rec + 8, &p.z, 4);
        rec[12] = static_cast<char>(p.r);
        rec[13] = static_cast<char>(p.g);
        rec[14] = static_cast<char>(p.b);
        out.write(rec, sizeof(rec));
      }
    }
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      return Status::Invalid(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return Status::Invalid(path + ": cannot rename " + tmp + " into place");
  }
  if (num_points) *num_points = points.size();
  return Status::Ok();
}

}  // namespace ooe::mapping
