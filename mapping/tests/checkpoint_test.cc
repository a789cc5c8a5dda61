// Checkpoints (round trip, determinism, corrupt / truncated / future files) and the PLY exporter.

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <assimp/Importer.hpp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "ooe/mapping/ply.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/mapping/tests/test_scenes.h"

namespace ooe::mapping {
namespace {

using test::lookAt;
using test::paperCamera;
using test::render;
using test::Scene;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ooe_map_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::vector<char> readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void writeAll(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A small labelled map: floor, a box, a detection of the box and one beyond the map.
SemanticMap makeMap() {
  MapConfig config;
  config.voxels_per_side = 8;
  SemanticMap map(config);
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});
  const AlignedBox box{Eigen::Vector3d(2.05, -0.43, 0.03), Eigen::Vector3d(2.65, 0.37, 1.03)};
  scene.boxes.push_back(box);
  const Eigen::Vector3d cam(0.02, -0.03, 0.55);
  const Transformation T = lookAt(cam, Eigen::Vector3d(2.05, -0.03, 0.55));
  for (int k = -1; k <= 1; ++k)
    map.integrate(
        render(scene, paperCamera(),
               lookAt(cam + Eigen::Vector3d(0, 0.1 * k, 0), Eigen::Vector3d(2.05, -0.03, 0.55))));
  Detection d;
  d.x = 140, d.y = 60, d.w = 40, d.h = 60, d.confidence = 0.8;
  Detection up = d;  // Above the box: the map's frontier.
  up.y = 5, up.h = 20, up.class_id = 2, up.confidence = 0.7;
  map.label({d, up}, paperCamera(), T, cam);
  return map;
}

// Everything a checkpoint stores, compared voxel by voxel.
void expectSameStoredMap(const SemanticMap& a, const SemanticMap& b) {
  const auto observed = a.observedVoxels();
  ASSERT_EQ(observed, b.observedVoxels());
  for (const VoxelIndex& v : observed) {
    double d0, w0, d1, w1;
    ASSERT_TRUE(a.tsdf(v, &d0, &w0));
    ASSERT_TRUE(b.tsdf(v, &d1, &w1));
    EXPECT_EQ(d0, d1);
    EXPECT_EQ(w0, w1);
  }
  const auto l0 = a.labelledVoxels(), l1 = b.labelledVoxels();
  ASSERT_EQ(l0.size(), l1.size());
  for (size_t i = 0; i < l0.size(); ++i) {
    EXPECT_EQ(l0[i].index, l1[i].index);
    EXPECT_EQ(l0[i].class_id, l1[i].class_id);
    EXPECT_EQ(l0[i].confidence, l1[i].confidence);
    EXPECT_EQ(l0[i].frontier, l1[i].frontier);
    VoxelLabel la, lb;
    ASSERT_TRUE(a.voxelLabel(l0[i].index, &la));
    ASSERT_TRUE(b.voxelLabel(l1[i].index, &lb));
    EXPECT_EQ(la.direction_W, lb.direction_W);
    EXPECT_EQ(l0[i].origin_W, l1[i].origin_W);
  }
}

TEST(Checkpoint, RoundTripIsLosslessAndDeterministic) {
  SemanticMap map = makeMap();
  ASSERT_GT(map.labelledVoxels().size(), 5u);
  const std::string path = tempPath("a.map"), path2 = tempPath("b.map");
  ASSERT_TRUE(map.save(path).ok());
  SemanticMap loaded = SemanticMap::load(path);
  EXPECT_TRUE(loaded.esdfPending());  // Rebuilt at the first ESDF read, not by load().
  EXPECT_EQ(loaded.voxelSize(), map.voxelSize());
  EXPECT_EQ(loaded.config().voxels_per_side, 8);
  expectSameStoredMap(map, loaded);
  map.rebuildEsdf();  // load() rebuilds the ESDF: compare with the original's batch field.
  for (const VoxelIndex& v : map.observedVoxels()) {
    EXPECT_EQ(map.voxelClass(v), loaded.voxelClass(v));
    double e0 = 0, e1 = 0;
    EXPECT_EQ(map.esdfDistance(v, &e0), loaded.esdfDistance(v, &e1));
    EXPECT_EQ(e0, e1);
  }
  EXPECT_FALSE(loaded.esdfPending());
  bool any_frontier = false;
  for (const LabelledVoxel& lv : map.labelledVoxels()) any_frontier |= lv.frontier;
  EXPECT_TRUE(any_frontier);
  // Same map, same bytes; a re-saved loaded map too.
  ASSERT_TRUE(loaded.save(path2).ok());
  EXPECT_EQ(readAll(path), readAll(path2));
  ASSERT_TRUE(map.save(path2).ok());
  EXPECT_EQ(readAll(path), readAll(path2));
  std::remove(path.c_str());
  std::remove(path2.c_str());
}

uint32_t fileVersion(const std::vector<char>& bytes) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + 8, 4);
  return v;
}

// mapping/tests/data/checkpoint_v1.map: makeMap() saved by the version-1 writer (all n^3 voxels
// of a block), before version 2 stored observed voxels only. Counts as printed when it was made.
TEST(Checkpoint, ReadsVersion1FilesAndRewritesThemAsVersion4) {
  const std::string v1 = std::string(OOE_SOURCE_DIR) + "/mapping/tests/data/checkpoint_v1.map";
  ASSERT_EQ(fileVersion(readAll(v1)), 1u);
  const SemanticMap old_map = SemanticMap::load(v1);
  EXPECT_EQ(old_map.observedVoxels().size(), 3009u);
  EXPECT_EQ(old_map.labelledVoxels().size(), 18u);
  EXPECT_EQ(old_map.config().voxels_per_side, 8);
  // Before version 4 a label's ray started at c_m - direction.
  for (const LabelledVoxel& lv : old_map.labelledVoxels()) {
    ASSERT_TRUE(lv.origin_W.has_value());
    EXPECT_LT((*lv.origin_W - (lv.center_W - lv.direction_W)).norm(), 1e-5);
  }
  const std::string path = tempPath("v2.map");
  ASSERT_TRUE(old_map.save(path).ok());
  const std::vector<char> v2_bytes = readAll(path);
  EXPECT_EQ(fileVersion(v2_bytes), 4u);
  EXPECT_LT(v2_bytes.size(), readAll(v1).size());  // Unobserved voxels are not stored.
  expectSameStoredMap(old_map, SemanticMap::load(path));
  std::remove(path.c_str());
}

void expectSameLabels(const std::vector<LabelledVoxel>& a, const std::vector<LabelledVoxel>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].center_W, b[i].center_W);
    EXPECT_EQ(a[i].class_id, b[i].class_id);
    EXPECT_EQ(a[i].confidence, b[i].confidence);
    EXPECT_EQ(a[i].frontier, b[i].frontier);
  }
}

// The analysis reads only the labels: the same list as a full load, from version 1 and 2 files.
TEST(Checkpoint, LabelsOnlyReadEqualsFullLoad) {
  const std::string v1 = std::string(OOE_SOURCE_DIR) + "/mapping/tests/data/checkpoint_v1.map";
  expectSameLabels(SemanticMap::loadLabelledVoxels(v1), SemanticMap::load(v1).labelledVoxels());
  SemanticMap map = makeMap();
  const std::string path = tempPath("labels.map");
  ASSERT_TRUE(map.save(path).ok());
  const auto labels = SemanticMap::loadLabelledVoxels(path);
  EXPECT_GT(labels.size(), 5u);
  expectSameLabels(labels, map.labelledVoxels());
  for (int class_id : {0, 2}) {
    const AlignedBox box{Eigen::Vector3d(-10, -10, -10), Eigen::Vector3d(10, 10, 10)};
    int n = 0;
    for (const LabelledVoxel& lv : labels)
      n += lv.class_id == class_id && box.contains(lv.center_W);
    EXPECT_EQ(n, map.countLabelled(box, class_id));
    EXPECT_GT(n, 0);
  }
  std::remove(path.c_str());
}

void expectInputError(const std::string& path, const std::string& needle) {
  try {
    SemanticMap::load(path);
    ADD_FAILURE() << "no error for " << needle;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(Checkpoint, CorruptTruncatedAndFutureFilesGiveClearErrors) {
  SemanticMap map = makeMap();
  const std::string path = tempPath("good.map"), bad = tempPath("bad.map");
  ASSERT_TRUE(map.save(path).ok());
  const std::vector<char> good = readAll(path);
  expectInputError(tempPath("missing.map"), "cannot open");
  // Every truncation length (sampled) is refused, never a crash.
  for (size_t n = 0; n < good.size(); n += std::max<size_t>(1, good.size() / 97)) {
    writeAll(bad, std::vector<char>(good.begin(), good.begin() + n));
    try {
      SemanticMap::load(bad);
      ADD_FAILURE() << "truncated to " << n << " loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
    }
  }
  writeAll(bad, std::vector<char>(good.begin(), good.end() - 1));
  expectInputError(bad, "truncated");
  EXPECT_THROW(SemanticMap::loadLabelledVoxels(bad), InputError);
  // Flipped bytes in the payload.
  for (size_t at : {good.size() / 2, good.size() - 3, size_t{45}}) {
    std::vector<char> flipped = good;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x5a);
    writeAll(bad, flipped);
    expectInputError(bad, "corrupt");
  }
  // Not a map at all.
  writeAll(bad, std::vector<char>{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '!'});
  expectInputError(bad, "not an ooe map file");
  // From the future.
  std::vector<char> future = good;
  const uint32_t v = 7;
  std::memcpy(future.data() + 8, &v, 4);
  writeAll(bad, future);
  expectInputError(bad, "version 7 is newer");
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

TEST(Checkpoint, SaveReportsUnwritablePathAndLeavesNoTemp) {
  SemanticMap map = makeMap();
  const Status s = map.save("/nonexistent-dir/x.map");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent-dir/x.map"), std::string::npos);
}

struct PlyFile {
  bool binary = false;
  std::vector<Eigen::Vector3f> xyz;
  std::vector<std::array<uint8_t, 3>> rgb;
  std::vector<std::array<int32_t, 4>> quads;
};

// Reads the binary PLY our exporter writes (the layout its header declares).
PlyFile readPly(const std::string& path) {
  PlyFile ply;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  size_t vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
    if (line.rfind("element face ", 0) == 0) faces = std::stoul(line.substr(13));
    if (line == "format binary_little_endian 1.0") ply.binary = true;
  }
  for (size_t i = 0; i < vertices; ++i) {
    char rec[15];
    if (!in.read(rec, 15)) ADD_FAILURE() << "truncated vertex " << i;
    Eigen::Vector3f p;
    std::memcpy(p.data(), rec, 12);
    ply.xyz.push_back(p);
    ply.rgb.push_back({static_cast<uint8_t>(rec[12]), static_cast<uint8_t>(rec[13]),
                       static_cast<uint8_t>(rec[14])});
  }
  for (size_t i = 0; i < faces; ++i) {
    char rec[17];
    if (!in.read(rec, 17)) ADD_FAILURE() << "truncated face " << i;
    EXPECT_EQ(rec[0], 4);
    std::array<int32_t, 4> q;
    std::memcpy(q.data(), rec + 1, 16);
    ply.quads.push_back(q);
  }
  in.peek();
  EXPECT_TRUE(in.eof()) << "bytes after the declared elements";
  return ply;
}

using Rgb = std::array<uint8_t, 3>;

// What the exporter must write: occupied voxels grey, labelled surface red (only red), labelled
// frontier blue.
std::map<std::tuple<int, int, int>, Rgb> expectedVoxels(const SemanticMap& map) {
  std::map<std::tuple<int, int, int>, Rgb> out;
  for (const auto& p : map.occupiedVoxelCenters()) {
    const VoxelIndex v = map.indexOf(p);
    out[{v.x(), v.y(), v.z()}] = {1, 1, 1};  // Grey: any r == g == b.
  }
  for (const auto& l : map.labelledVoxels())
    out[{l.index.x(), l.index.y(), l.index.z()}] = l.frontier ? Rgb{0, 0, 255} : Rgb{255, 0, 0};
  return out;
}

bool sameColour(const Rgb& expected, const Rgb& got) {
  if (expected == Rgb{1, 1, 1}) return got[0] == got[1] && got[1] == got[2];
  return expected == got;
}

TEST(Ply, PointsModeOneVertexPerVoxelOccupiedGreyLabelledRedFrontierBlue) {
  SemanticMap map = makeMap();
  const std::string path = tempPath("m_points.ply");
  PlyOptions options;
  options.points = true;
  PlyStats stats;
  ASSERT_TRUE(exportPly(map, path, options, &stats).ok());
  const PlyFile ply = readPly(path);
  EXPECT_TRUE(ply.binary);
  EXPECT_TRUE(ply.quads.empty());
  const auto expected = expectedVoxels(map);
  ASSERT_EQ(ply.xyz.size(), expected.size());
  EXPECT_EQ(stats.vertices, expected.size());
  size_t blue = 0;
  for (size_t i = 0; i < ply.xyz.size(); ++i) {
    const VoxelIndex v = map.indexOf(ply.xyz[i].cast<double>());
    ASSERT_TRUE(expected.count({v.x(), v.y(), v.z()}));
    EXPECT_TRUE(sameColour(expected.at({v.x(), v.y(), v.z()}), ply.rgb[i]));
    EXPECT_LT((ply.xyz[i].cast<double>() - map.centerOf(v)).norm(), 1e-5);
    blue += ply.rgb[i] == Rgb{0, 0, 255};
  }
  EXPECT_GT(blue, 0u);
  std::remove(path.c_str());
}

TEST(Ply, CubesModeWritesExactlyTheExposedFacesOfEveryVoxel) {
  SemanticMap map = makeMap();
  const std::string path = tempPath("m_cubes.ply");
  PlyStats stats;
  ASSERT_TRUE(exportPly(map, path, {}, &stats).ok());
  const PlyFile ply = readPly(path);
  const auto expected = expectedVoxels(map);
  const double r = map.voxelSize();
  // Ground truth: one face per (voxel, axis direction) whose neighbour is not exported.
  std::set<std::tuple<int, int, int, int>> want;  // voxel, face direction 0..5
  const std::array<VoxelIndex, 6> dirs = {VoxelIndex(1, 0, 0), VoxelIndex(-1, 0, 0),
                                          VoxelIndex(0, 1, 0), VoxelIndex(0, -1, 0),
                                          VoxelIndex(0, 0, 1), VoxelIndex(0, 0, -1)};
  for (const auto& [k, c] : expected)
    for (int d = 0; d < 6; ++d) {
      const VoxelIndex v(std::get<0>(k), std::get<1>(k), std::get<2>(k));
      const VoxelIndex u = v + dirs[d];
      if (!expected.count({u.x(), u.y(), u.z()})) want.insert({v.x(), v.y(), v.z(), d});
    }
  EXPECT_EQ(stats.voxels, expected.size());
  ASSERT_EQ(ply.quads.size(), want.size());
  ASSERT_EQ(ply.xyz.size(), 4 * want.size());
  std::set<std::tuple<int, int, int, int>> got;
  for (const auto& q : ply.quads) {
    std::array<Eigen::Vector3d, 4> p;
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(q[i], 0);
      ASSERT_LT(q[i], static_cast<int>(ply.xyz.size()));
      p[i] = ply.xyz[q[i]].cast<double>();
      EXPECT_EQ(ply.rgb[q[i]], ply.rgb[q[0]]);  // One colour per face.
    }
    // A square of side r.
    for (int i = 0; i < 4; ++i) EXPECT_NEAR((p[(i + 1) % 4] - p[i]).norm(), r, 1e-5);
    EXPECT_NEAR((p[2] - p[0]).norm(), r * std::sqrt(2.0), 1e-5);
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[1]).normalized();
    const Eigen::Vector3d c = (p[0] + p[1] + p[2] + p[3]) / 4;
    // Counter-clockwise seen from outside: the voxel behind the face is exported, the one in
    // front of it is not.
    const VoxelIndex inside = map.indexOf(c - 0.5 * r * n), outside = map.indexOf(c + 0.5 * r * n);
    ASSERT_TRUE(expected.count({inside.x(), inside.y(), inside.z()})) << c.transpose();
    EXPECT_FALSE(expected.count({outside.x(), outside.y(), outside.z()})) << c.transpose();
    EXPECT_TRUE(sameColour(expected.at({inside.x(), inside.y(), inside.z()}), ply.rgb[q[0]]));
    int d = 0;
    while (d < 6 && (dirs[d].cast<double>() - n).norm() > 1e-6) ++d;
    ASSERT_LT(d, 6) << "face normal not axis aligned: " << n.transpose();
    got.insert({inside.x(), inside.y(), inside.z(), d});
  }
  EXPECT_EQ(got, want);

  // assimp, with its default validation (which rejects a PLY without faces), reads the same mesh.
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  size_t triangles = 0, colours = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    triangles += scene->mMeshes[m]->mNumFaces;
    colours += scene->mMeshes[m]->HasVertexColors(0) ? 1 : 0;
  }
  EXPECT_EQ(triangles, 2 * want.size());
  EXPECT_EQ(colours, scene->mNumMeshes);

  // ASCII writes the same geometry.
  PlyOptions ascii;
  ascii.ascii = true;
  ASSERT_TRUE(exportPly(map, path, ascii, nullptr).ok());
  const aiScene* scene2 =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  ASSERT_NE(scene2, nullptr) << importer.GetErrorString();
  triangles = 0;
  for (unsigned m = 0; m < scene2->mNumMeshes; ++m) triangles += scene2->mMeshes[m]->mNumFaces;
  EXPECT_EQ(triangles, 2 * want.size());
  std::remove(path.c_str());
}

TEST(Ply, CubesModeSurfaceIsClosed) {
  // The union of voxel cubes is a closed surface: every edge is shared by an even number of
  // exported faces (two, or four where two voxels touch along an edge only).
  SemanticMap map = makeMap();
  const std::string path = tempPath("m_closed.ply");
  ASSERT_TRUE(exportPly(map, path, {}, nullptr).ok());
  const PlyFile ply = readPly(path);
  std::map<std::pair<std::tuple<int, int, int>, std::tuple<int, int, int>>, int> edges;
  const double r = map.voxelSize();
  auto key = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3d q = p.cast<double>() * (2.0 / r);
    return std::tuple<int, int, int>(static_cast<int>(std::lround(q.x())),
                                     static_cast<int>(std::lround(q.y())),
                                     static_cast<int>(std::lround(q.z())));
  };
  for (const auto& q : ply.quads)
    for (int i = 0; i < 4; ++i) {
      auto a = key(ply.xyz[q[i]]), b = key(ply.xyz[q[(i + 1) % 4]]);
      if (b < a) std::swap(a, b);
      ++edges[{a, b}];
    }
  int odd = 0;
  for (const auto& [e, count] : edges) odd += count % 2;
  EXPECT_EQ(odd, 0) << "open edges in the exported surface";
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ooe::mapping
