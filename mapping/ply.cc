#include "ooe/mapping/ply.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "ooe/mapping/map_impl.h"

namespace ooe::mapping {

namespace {

struct Vertex {
  float x, y, z;
  uint8_t r, g, b;
};

struct ExportVoxel {
  VoxelIndex index;
  uint8_t r, g, b;
};

// The six faces of a unit cube: outward normal n and tangents a, b with a x b = n, so that the
// corners c + (-a-b), (a-b), (a+b), (-a+b) run counter-clockwise seen from outside.
struct CubeFace {
  Eigen::Vector3i n, a, b;
};
const std::array<CubeFace, 6> kFaces = {{
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
    {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
    {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
}};

std::vector<ExportVoxel> collect(const SemanticMap& map, const PlyOptions& options) {
  std::vector<ExportVoxel> out;
  std::vector<LabelledVoxel> labelled;
  if (options.labelled) labelled = map.labelledVoxels();
  std::unordered_map<uint64_t, char, KeyHash> labelled_set;
  for (const LabelledVoxel& lv : labelled) labelled_set[packIndex(lv.index)] = 1;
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
      if (labelled_set.count(packIndex(v))) continue;  // Drawn in its label colour.
      // Grey by height: dark at the floor, light at the top.
      const uint8_t grey = static_cast<uint8_t>(60 + 170 * (p.z() - zmin) / span);
      out.push_back({v, grey, grey, grey});
    }
  }
  if (!options.hypotheses) {
    for (const LabelledVoxel& lv : labelled)
      out.push_back({lv.index, static_cast<uint8_t>(lv.frontier ? 0 : 255), 0,
                     static_cast<uint8_t>(lv.frontier ? 255 : 0)});
    return out;
  }
  // Open hypotheses cycle through colours far from the greys, the green and the violet.
  static constexpr uint8_t kOpen[6][3] = {{230, 25, 75},  {255, 140, 0},  {0, 130, 200},
                                          {240, 50, 230}, {255, 225, 25}, {70, 240, 240}};
  const ObjectHypotheses h = buildHypotheses(labelled, options.hypothesis_config);
  for (size_t i = 0; i < labelled.size(); ++i) {
    const ObjectHypothesis& hyp = h.hypotheses[h.of_voxel[i]];
    const uint8_t* c = kOpen[h.of_voxel[i] % 6];
    if (hyp.localized) {
      static constexpr uint8_t kGreen[3] = {60, 180, 75};
      c = kGreen;
    } else if (hyp.unconfirmed) {
      static constexpr uint8_t kViolet[3] = {150, 120, 170};
      c = kViolet;
    }
    out.push_back({labelled[i].index, c[0], c[1], c[2]});
  }
  return out;
}

}  // namespace

Status exportPly(const SemanticMap& map, const std::string& path, const PlyOptions& options,
                 PlyStats* stats) {
  const std::vector<ExportVoxel> voxels = collect(map, options);
  const double r = map.voxelSize();
  std::vector<Vertex> vertices;
  std::vector<std::array<int32_t, 4>> faces;
  if (options.points) {
    for (const ExportVoxel& ev : voxels) {
      const Eigen::Vector3d p = map.centerOf(ev.index);
      vertices.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z()), ev.r, ev.g, ev.b});
    }
  } else {
    std::unordered_map<uint64_t, char, KeyHash> present;
    present.reserve(voxels.size() * 2);
    for (const ExportVoxel& ev : voxels) present[packIndex(ev.index)] = 1;
    for (const ExportVoxel& ev : voxels) {
      for (const CubeFace& f : kFaces) {
        if (present.count(packIndex(ev.index + f.n))) continue;  // Hidden by its neighbour.
        // Corners in doubled voxel units around the voxel centre (2v + 1): exact integers.
        const Eigen::Vector3i c2 = 2 * ev.index + Eigen::Vector3i::Ones() + f.n;
        const std::array<Eigen::Vector3i, 4> corners = {c2 - f.a - f.b, c2 + f.a - f.b,
                                                        c2 + f.a + f.b, c2 - f.a + f.b};
        const int32_t first = static_cast<int32_t>(vertices.size());
        for (const Eigen::Vector3i& q : corners) {
          const Eigen::Vector3d p = q.cast<double>() * (0.5 * r);
          vertices.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                              static_cast<float>(p.z()), ev.r, ev.g, ev.b});
        }
        faces.push_back({first, first + 1, first + 2, first + 3});
      }
    }
  }
  std::ostringstream header;
  header << "ply\nformat " << (options.ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
         << "comment ooe semantic map export: grey occupied (by height), red labelled surface, "
            "blue labelled map-frontier\n"
         << "comment voxel_size " << r << "\n"
         << "comment geometry " << (options.points ? "points (voxel centres)" : "voxel cubes")
         << "\n"
         << "element vertex " << vertices.size() << "\n"
         << "property float x\nproperty float y\nproperty float z\n"
         << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!options.points)
    header << "element face " << faces.size() << "\nproperty list uchar int vertex_indices\n";
  header << "end_header\n";
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Status::Invalid(path + ": cannot open " + tmp + " for writing");
    out << header.str();
    if (options.ascii) {
      char line[128];
      for (const Vertex& p : vertices) {
        std::snprintf(line, sizeof(line), "%.4f %.4f %.4f %u %u %u\n", p.x, p.y, p.z, p.r, p.g,
                      p.b);
        out << line;
      }
      for (const auto& f : faces) {
        std::snprintf(line, sizeof(line), "4 %d %d %d %d\n", f[0], f[1], f[2], f[3]);
        out << line;
      }
    } else {
      static_assert(sizeof(float) == 4 && std::endian::native == std::endian::little);
      std::string buf;
      buf.reserve(vertices.size() * 15 + faces.size() * 17);
      for (const Vertex& p : vertices) {
        char rec[15];
        std::memcpy(rec, &p.x, 4);
        std::memcpy(rec + 4, &p.y, 4);
        std::memcpy(rec + 8, &p.z, 4);
        rec[12] = static_cast<char>(p.r);
        rec[13] = static_cast<char>(p.g);
        rec[14] = static_cast<char>(p.b);
        buf.append(rec, sizeof(rec));
      }
      for (const auto& f : faces) {
        char rec[17];
        rec[0] = 4;
        std::memcpy(rec + 1, f.data(), 16);
        buf.append(rec, sizeof(rec));
      }
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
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
  if (stats) *stats = {voxels.size(), vertices.size(), faces.size()};
  return Status::Ok();
}

}  // namespace ooe::mapping
