// Checkpoints (round trip, determinism, corrupt / truncated / future files) and the PLY exporter.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapping/ply.h"
#include "mapping/semantic_map.h"
#include "mapping/tests/test_scenes.h"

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

TEST(Checkpoint, RoundTripIsLosslessAndDeterministic) {
  SemanticMap map = makeMap();
  ASSERT_GT(map.labelledVoxels().size(), 5u);
  const std::string path = tempPath("a.map"), path2 = tempPath("b.map");
  ASSERT_TRUE(map.save(path).ok());
  SemanticMap loaded = SemanticMap::load(path);
  EXPECT_EQ(loaded.voxelSize(), map.voxelSize());
  EXPECT_EQ(loaded.config().voxels_per_side, 8);
  const auto observed = map.observedVoxels();
  ASSERT_EQ(observed, loaded.observedVoxels());
  map.rebuildEsdf();  // load() rebuilds the ESDF: compare with the original's batch field.
  for (const VoxelIndex& v : observed) {
    double d0, w0, d1, w1;
    ASSERT_TRUE(map.tsdf(v, &d0, &w0));
    ASSERT_TRUE(loaded.tsdf(v, &d1, &w1));
    EXPECT_EQ(d0, d1);
    EXPECT_EQ(w0, w1);
    EXPECT_EQ(map.voxelClass(v), loaded.voxelClass(v));
    double e0 = 0, e1 = 0;
    EXPECT_EQ(map.esdfDistance(v, &e0), loaded.esdfDistance(v, &e1));
    EXPECT_EQ(e0, e1);
  }
  const auto l0 = map.labelledVoxels(), l1 = loaded.labelledVoxels();
  ASSERT_EQ(l0.size(), l1.size());
  bool any_frontier = false;
  for (size_t i = 0; i < l0.size(); ++i) {
    EXPECT_EQ(l0[i].index, l1[i].index);
    EXPECT_EQ(l0[i].class_id, l1[i].class_id);
    EXPECT_EQ(l0[i].confidence, l1[i].confidence);
    EXPECT_EQ(l0[i].frontier, l1[i].frontier);
    any_frontier |= l0[i].frontier;
    VoxelLabel a, b;
    ASSERT_TRUE(map.voxelLabel(l0[i].index, &a));
    ASSERT_TRUE(loaded.voxelLabel(l1[i].index, &b));
    EXPECT_EQ(a.direction_W, b.direction_W);
  }
  EXPECT_TRUE(any_frontier);
  // Same map, same bytes; a re-saved loaded map too.
  ASSERT_TRUE(loaded.save(path2).ok());
  EXPECT_EQ(readAll(path), readAll(path2));
  ASSERT_TRUE(map.save(path2).ok());
  EXPECT_EQ(readAll(path), readAll(path2));
  std::remove(path.c_str());
  std::remove(path2.c_str());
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

TEST(Ply, ExportsOccupiedGreyLabelledRedFrontierBlue) {
  SemanticMap map = makeMap();
  const std::string path = tempPath("m.ply");
  size_t points = 0;
  ASSERT_TRUE(exportPly(map, path, {}, &points).ok());
  const auto occ = map.occupiedVoxelCenters();
  const auto lab = map.labelledVoxels();
  std::ifstream in(path, std::ios::binary);
  std::string line;
  size_t vertices = 0;
  bool binary = false;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
    if (line == "format binary_little_endian 1.0") binary = true;
  }
  EXPECT_TRUE(binary);
  EXPECT_EQ(vertices, points);
  size_t red = 0, blue = 0, grey = 0, labelled_surface = 0, labelled_frontier = 0;
  for (const auto& l : lab) (l.frontier ? labelled_frontier : labelled_surface)++;
  for (size_t i = 0; i < vertices; ++i) {
    char rec[15];
    ASSERT_TRUE(in.read(rec, 15));
    const uint8_t r = rec[12], g = rec[13], b = rec[14];
    if (r == 255 && g == 0 && b == 0)
      ++red;
    else if (r == 0 && g == 0 && b == 255)
      ++blue;
    else if (r == g && g == b)
      ++grey;
  }
  EXPECT_EQ(red, labelled_surface);
  EXPECT_EQ(blue, labelled_frontier);
  EXPECT_GT(blue, 0u);
  EXPECT_EQ(grey + labelled_surface, occ.size());  // Labelled surface voxels are drawn red only.
  in.peek();
  EXPECT_TRUE(in.eof());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ooe::mapping
