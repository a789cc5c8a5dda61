// Maze generator: determinism, reachability, size, non-overlapping walls, exposed outward faces,
// people placement, and the assimp export/import round trip.
#include "ooe/worlds/maze.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <queue>
#include <set>
#include <sstream>

#include "ooe/common/status.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/tests/box_util.h"
#include "ooe/worlds/tests/temp_files.h"

namespace ooe::worlds::maze_test {
namespace {

namespace fs = std::filesystem;

std::string tempPath(const std::string& name) {
  return (testutil::processTempDir() / name).string();
}

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

MazeConfig config(uint64_t seed, int rows = 8, int cols = 8, double extra = 0.1) {
  MazeConfig c;
  c.seed = seed;
  c.rows = rows;
  c.cols = cols;
  c.extra_openings = extra;
  return c;
}

using testutil::overlapVolume;
using testutil::strictlyInside;

int reachableCells(const MazeLayout& L) {
  std::vector<bool> seen(L.rows * L.cols, false);
  std::queue<int> q;
  q.push(0);
  seen[0] = true;
  int n = 0;
  while (!q.empty()) {
    const int cell = q.front();
    q.pop();
    ++n;
    for (int next : L.neighbours(cell / L.cols, cell % L.cols)) {
      if (!seen[next]) {
        seen[next] = true;
        q.push(next);
      }
    }
  }
  return n;
}

TEST(Maze, SameSeedGivesByteIdenticalMeshFiles) {
  for (const char* ext : {".obj", ".ply", ".stl"}) {
    const std::string a = tempPath(std::string("a") + ext), b = tempPath(std::string("b") + ext);
    sim::saveMesh(generateMaze(config(7)).mesh_W, a);
    sim::saveMesh(generateMaze(config(7)).mesh_W, b);
    const std::string bytes = readBytes(a);
    EXPECT_GT(bytes.size(), 1000u) << ext;
    EXPECT_EQ(bytes, readBytes(b)) << ext;
  }
  // A different seed gives a different maze.
  EXPECT_NE(generateMaze(config(7)).layout.east_open, generateMaze(config(8)).layout.east_open);
}

TEST(Maze, EveryCellIsReachable) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    for (double extra : {0.0, 0.1, 0.5}) {
      const Maze m = generateMaze(config(seed, 3 + seed % 7, 2 + seed % 9, extra));
      EXPECT_EQ(reachableCells(m.layout), m.config.rows * m.config.cols)
          << "seed " << seed << " extra " << extra;
    }
  }
}

TEST(Maze, PerfectMazeIsATree) {
  // No extra openings: exactly cells - 1 passages and all cells connected, so no loops.
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Maze m = generateMaze(config(seed, 8, 8, 0.0));
    const int passages =
        static_cast<int>(std::count(m.layout.east_open.begin(), m.layout.east_open.end(), true) +
                         std::count(m.layout.north_open.begin(), m.layout.north_open.end(), true));
    EXPECT_EQ(passages, 63);
    EXPECT_EQ(reachableCells(m.layout), 64);
  }
  // Extra openings add loops: more passages.
  const Maze loops = generateMaze(config(1, 8, 8, 0.5));
  const int passages = static_cast<int>(
      std::count(loops.layout.east_open.begin(), loops.layout.east_open.end(), true) +
      std::count(loops.layout.north_open.begin(), loops.layout.north_open.end(), true));
  EXPECT_EQ(passages, 63 + 25);  // 112 interior walls - 63 opened = 49 left; half (rounded) go.
}

TEST(Maze, BoundingBoxEqualsRequestedSize) {
  MazeConfig c = config(3, 5, 7);
  c.cell_m = 3.0;
  c.wall_m = 0.25;
  c.height_m = 2.0;
  const Maze m = generateMaze(c);
  const AlignedBox b = m.mesh_W.bounds();
  EXPECT_NEAR(b.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(b.min.y(), 0.0, 1e-6);
  EXPECT_NEAR(b.min.z(), -kFloorThicknessM, 1e-6);
  EXPECT_NEAR(b.max.x(), 7 * 3.0, 1e-5);
  EXPECT_NEAR(b.max.y(), 5 * 3.0, 1e-5);
  EXPECT_NEAR(b.max.z(), 2.0, 1e-6);
  c.floor = false;
  const AlignedBox nf = generateMaze(c).mesh_W.bounds();
  EXPECT_NEAR(nf.min.z(), 0.0, 1e-6);
  EXPECT_NEAR(nf.max.x(), 21.0, 1e-5);
  // The paper maze: 20 x 20 x 2.5 m.
  const AlignedBox p = generateMaze(MazeConfig{}).mesh_W.bounds();
  EXPECT_NEAR(p.max.x(), 20.0, 1e-5);
  EXPECT_NEAR(p.max.y(), 20.0, 1e-5);
  EXPECT_NEAR(p.max.z(), 2.5, 1e-6);
}

TEST(Maze, WallBoxesDoNotOverlapAndCoverTheWalls) {
  for (uint64_t seed : {1, 7, 42}) {
    const Maze m = generateMaze(config(seed, 6, 8, 0.3));
    ASSERT_GT(m.wall_boxes_W.size(), 10u);
    for (size_t i = 0; i < m.wall_boxes_W.size(); ++i) {
      EXPECT_GT(m.wall_boxes_W[i].size().minCoeff(), 0.0);
      for (size_t j = i + 1; j < m.wall_boxes_W.size(); ++j) {
        ASSERT_LT(overlapVolume(m.wall_boxes_W[i], m.wall_boxes_W[j]), 1e-12)
            << "boxes " << i << " and " << j << " overlap (seed " << seed << ")";
      }
    }
    // Every closed wall between two cells is covered by a box: the midpoint of the shared wall
    // is inside a box; an open passage's midpoint is not.
    const double s = m.config.cell_m;
    for (int r = 0; r < m.config.rows; ++r) {
      for (int c = 0; c + 1 < m.config.cols; ++c) {
        const Eigen::Vector3d mid((c + 1) * s, (r + 0.5) * s, 1.0);
        bool covered = false;
        for (const auto& b : m.wall_boxes_W) covered |= b.contains(mid);
        EXPECT_EQ(covered, !m.layout.eastOpen(r, c)) << r << "," << c;
      }
    }
  }
}

TEST(Maze, EveryFaceIsExposedOutwardAndCcw) {
  // Each wall face (not the floor) must be exposed: a point just outside it (along its normal) is
  // in no box, so no two boxes share a coplanar face; a point just inside is in a box (outward
  // normal); the stored normal equals the CCW geometric normal.
  for (bool floor : {true, false}) {
    MazeConfig c = config(11, 6, 6, 0.3);
    c.floor = floor;
    const Maze m = generateMaze(c);
    std::vector<AlignedBox> all = m.wall_boxes_W;
    if (floor) all.push_back(m.floor_box_W);
    ASSERT_EQ(m.mesh_W.normals.size(), m.mesh_W.vertices.size());
    size_t floor_tris = floor ? 12 : 0;  // The floor slab comes first.
    for (size_t t = 0; t < m.mesh_W.triangles.size(); ++t) {
      const auto& tri = m.mesh_W.triangles[t];
      const Eigen::Vector3d a = m.mesh_W.vertices[tri[0]].cast<double>();
      const Eigen::Vector3d b = m.mesh_W.vertices[tri[1]].cast<double>();
      const Eigen::Vector3d cc = m.mesh_W.vertices[tri[2]].cast<double>();
      const Eigen::Vector3d n = (b - a).cross(cc - a).normalized();
      for (int k = 0; k < 3; ++k) {
        ASSERT_NEAR((m.mesh_W.normals[tri[k]].cast<double>() - n).norm(), 0.0, 1e-6);
      }
      const Eigen::Vector3d centroid = (a + b + cc) / 3.0;
      bool inside = false;
      for (const auto& box : all) inside |= strictlyInside(box, centroid - 1e-4 * n);
      ASSERT_TRUE(inside) << "triangle " << t << " faces inward";
      if (t < floor_tris) continue;
      bool hidden = false;
      for (const auto& box : all) hidden |= strictlyInside(box, centroid + 1e-4 * n);
      ASSERT_FALSE(hidden) << "triangle " << t << " is a hidden (coplanar) face";
      if (floor) {
        ASSERT_FALSE(n.z() < -0.5 && std::abs(centroid.z()) < 1e-6) << "wall bottom on the floor";
      }
    }
  }
}

TEST(Maze, PeopleStandInDistinctFreeCellsAwayFromTheStart) {
  for (uint64_t seed = 1; seed <= 15; ++seed) {
    const Maze m = generateMaze(config(seed, 3 + seed % 6, 3 + seed % 5));
    const auto people = placePeople(m, 4, 0, 0);
    ASSERT_EQ(people.size(), 4u);
    std::set<int> cells;
    for (const auto& p : people) {
      EXPECT_TRUE(cells.insert(p.row * m.config.cols + p.col).second) << "two people in a cell";
      EXPECT_GE(std::max(p.row, p.col), 2) << "too near the start cell";
      EXPECT_EQ(m.cellAt(p.foot_W.x(), p.foot_W.y()), p.row * m.config.cols + p.col);
      EXPECT_EQ(p.foot_W.z(), 0.0);
      // A 0.6 m circle around the foot point is inside the cell's free box: outside every wall.
      const AlignedBox free = m.cellFreeBox(p.row, p.col);
      EXPECT_GE(p.foot_W.x() - free.min.x(), 0.6 - 1e-3);
      EXPECT_GE(free.max.x() - p.foot_W.x(), 0.6 - 1e-3);
      EXPECT_GE(p.foot_W.y() - free.min.y(), 0.6 - 1e-3);
      EXPECT_GE(free.max.y() - p.foot_W.y(), 0.6 - 1e-3);
      AlignedBox body;
      body.min = p.foot_W - Eigen::Vector3d(0.55, 0.55, 0);
      body.max = p.foot_W + Eigen::Vector3d(0.55, 0.55, 1.8);
      for (const auto& w : m.wall_boxes_W) EXPECT_EQ(overlapVolume(body, w), 0.0);
      EXPECT_GE(p.yaw_deg, 0.0);
      EXPECT_LT(p.yaw_deg, 360.0);
    }
  }
  // Same seed, same places.
  const Maze m = generateMaze(config(7));
  const auto a = placePeople(m, 4, 0, 0), b = placePeople(m, 4, 0, 0);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].foot_W, b[i].foot_W);
  // Too many people for the cells is an error, not a crash.
  EXPECT_THROW(placePeople(generateMaze(config(1, 2, 2)), 4, 0, 0), InputError);
}

TEST(Maze, ExportImportRoundTripKeepsTrianglesAndBounds) {
  const Maze m = generateMaze(config(5, 4, 6, 0.2));
  const AlignedBox b0 = m.mesh_W.bounds();
  for (const char* ext : {".obj", ".ply", ".stl"}) {
    const std::string path = tempPath(std::string("roundtrip") + ext);
    sim::saveMesh(m.mesh_W, path);
    const sim::TriangleMesh back = sim::loadMesh(path);
    EXPECT_EQ(back.numTriangles(), m.mesh_W.numTriangles()) << ext;
    const AlignedBox b1 = back.bounds();
    EXPECT_LT((b1.min - b0.min).cwiseAbs().maxCoeff(), 1e-3) << ext;
    EXPECT_LT((b1.max - b0.max).cwiseAbs().maxCoeff(), 1e-3) << ext;
    // Winding survives: total signed volume of the closed floor slab + walls is positive.
    double volume = 0;
    for (const auto& t : back.triangles) {
      volume += back.vertices[t[0]].cast<double>().dot(
                    back.vertices[t[1]].cast<double>().cross(back.vertices[t[2]].cast<double>())) /
                6.0;
    }
    EXPECT_GT(volume, 0.0) << ext;
  }
}

TEST(Maze, CorridorsMustBeTwoMetresWide) {
  MazeConfig c;
  c.cell_m = 2.2;
  std::string why;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("cell_m"), std::string::npos) << why;
  c.cell_m = 2.5;
  EXPECT_TRUE(c.isValid(&why)) << why;
  c.extra_openings = 1.5;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("extra_openings"), std::string::npos);
}

}  // namespace
}  // namespace ooe::worlds::maze_test
