// The top view's gray layer and size, and tick labels, on inputs whose answer is known.
#include "ooe/analysis/figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "ooe/analysis/io.h"
#include "ooe/analysis/tests/fixtures.h"

namespace ooe::analysis {
namespace {

// A 20 x 20 m map at 0.2 m: floor everywhere (z = 0.1), walls along x every 2.5 m and along y
// every 5 m (z up to 2.5), and seeded clutter of random height; several voxels per column.
MapSnapshot mazeMap(uint32_t seed) {
  MapSnapshot m;
  m.voxel_size_m = 0.2;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> height(1, 12);
  for (int ix = 0; ix < 100; ++ix) {
    for (int iy = 0; iy < 100; ++iy) {
      const double x = (ix + 0.5) * 0.2, y = (iy + 0.5) * 0.2;
      m.occupied_W.emplace_back(x, y, 0.1);
      int top = 0;
      if (iy % 12 == 0 || ix % 25 == 0) top = 12;
      if (rng() % 17 == 0) top = height(rng);
      for (int iz = 1; iz <= top; ++iz) m.occupied_W.emplace_back(x, y, 0.1 + 0.2 * iz);
    }
  }
  return m;
}

TEST(Figures, TopViewColumnsCoverEveryColumnOnceAtItsLevel) {
  const MapSnapshot map = mazeMap(7);
  const double zlo = 0.1, zhi = 2.5;
  std::map<std::pair<long, long>, double> top;
  for (const auto& c : map.occupied_W) {
    const auto key =
        std::make_pair(std::lround(std::floor(c.x() / 0.2)), std::lround(std::floor(c.y() / 0.2)));
    top[key] = std::max(top.count(key) ? top[key] : -1e9, c.z());
  }
  const auto rects = topViewColumns(map, zlo, zhi);
  std::map<std::pair<long, long>, int> covered;
  for (const GrayRect& r : rects) {
    ASSERT_LT(r.x0, r.x1);
    ASSERT_LT(r.y0, r.y1);
    for (long x = r.x0; x < r.x1; ++x) {
      for (long y = r.y0; y < r.y1; ++y) {
        ++covered[{x, y}];
        const auto it = top.find({x, y});
        ASSERT_NE(it, top.end()) << "rectangle over an empty column " << x << "," << y;
        const int level =
            std::clamp(static_cast<int>(std::floor((it->second - zlo) / (zhi - zlo) * kGrayLevels)),
                       0, kGrayLevels - 1);
        EXPECT_EQ(r.level, level) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(covered.size(), top.size());
  for (const auto& [key, n] : covered) EXPECT_EQ(n, 1) << key.first << "," << key.second;
  // Far fewer rectangles than columns (10^4): what keeps the SVG small.
  EXPECT_LT(rects.size(), top.size() / 5);
  // Holes and a lone column: covered exactly as they are.
  MapSnapshot sparse;
  sparse.occupied_W = {{0.1, 0.1, 0.1}, {0.3, 0.1, 0.1}, {0.7, 0.1, 0.1}, {0.1, 0.5, 2.5}};
  const auto s = topViewColumns(sparse, zlo, zhi);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].x1 - s[0].x0 + s[1].x1 - s[1].x0 + s[2].x1 - s[2].x0, 4);
}

// Three panels of a paper-size maze with long trajectories: SVG under 1 MB, the figure no taller
// than its panels need, the world's outline and the bounds drawn.
TEST(Figures, TopViewOfAPaperSizeMazeIsSmallAndTight) {
  testing::TempDir dir("top_view");
  std::vector<TopViewPanel> panels;
  for (int p = 0; p < 3; ++p) {
    TopViewPanel pn;
    pn.planner = "planner" + std::to_string(p);
    pn.map = mazeMap(static_cast<uint32_t>(p));
    for (int i = 0; i < 400; ++i) {
      mapping::LabelledVoxel v;
      v.index = mapping::VoxelIndex(i % 20, i / 20, 5);
      v.center_W = Eigen::Vector3d(5 + 0.2 * (i % 20), 5 + 0.2 * (i / 20), 1.0);
      v.frontier = i % 3 == 0;
      pn.map->labelled.push_back(v);
    }
    for (int i = 0; i < 9000; ++i) {
      pn.trajectory.push_back(
          {0.1 * i, Eigen::Vector3d(10 + 8 * std::cos(0.01 * i), 10 + 8 * std::sin(0.013 * i), 1.2),
           0.0});
    }
    pn.world_extent_W = AlignedBox{Eigen::Vector3d(0, 0, -0.1), Eigen::Vector3d(20, 20, 2.5)};
    pn.bounds_W = AlignedBox{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(20, 20, 2.5)};
    panels.push_back(std::move(pn));
  }
  const FigureOptions o{.width_pt = 900, .height_pt = 520, .png_scale = 2.0};
  const FigureFiles f = topView(panels, (dir.path() / "top").string(), o);
  const auto svg_bytes = std::filesystem::file_size(f.svg);
  EXPECT_LT(svg_bytes, 1000u * 1000u) << svg_bytes << " bytes";
  std::printf("top view SVG of three 20 x 20 m panels: %zu bytes\n",
              static_cast<size_t>(svg_bytes));
  // Square panels 900 pt wide in three: (900 - 20 - 180) / 3 = 233.3 pt each, so the figure is
  // 48 + 233.3 + 56 + 48 = 386 pt tall (rounded up), not the 520 asked for at most.
  EXPECT_EQ(f.png_width_px, 1800);
  EXPECT_EQ(f.png_height_px, 2 * 386);
  const std::string svg = readFile(f.svg);
  EXPECT_NE(svg.find("stroke:rgb(35%,35%,35%)"), std::string::npos);  // World extent.
  EXPECT_NE(svg.find("stroke:rgb(55%,25%,65%)"), std::string::npos);  // Bounds.
}

TEST(Figures, SimplifiedPolylineStaysWithinTolerance) {
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i <= 100; ++i) line.emplace_back(i, 0.5 * i);
  EXPECT_EQ(simplifyPolyline(line, 0.2).size(), 2u);  // Collinear: the two ends.
  // A zigzag of amplitude 1 survives a tolerance of 0.2, not one of 2.
  std::vector<Eigen::Vector2d> zig;
  for (int i = 0; i <= 10; ++i) zig.emplace_back(i, i % 2);
  EXPECT_EQ(simplifyPolyline(zig, 0.2).size(), zig.size());
  EXPECT_EQ(simplifyPolyline(zig, 2.0).size(), 2u);
  // A circle: every dropped point within the tolerance of the kept chord around it.
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i <= 1000; ++i) {
    circle.emplace_back(100 * std::cos(0.002 * M_PI * i), 100 * std::sin(0.002 * M_PI * i));
  }
  const auto kept = simplifyPolyline(circle, 0.2);
  EXPECT_LT(kept.size(), 150u);
  EXPECT_GT(kept.size(), 40u);  // A 0.2 pt sagitta on r = 100 needs chords of ~12.6 pt: ~50.
  for (const auto& p : circle) {
    double best = 1e9;
    for (size_t i = 0; i + 1 < kept.size(); ++i) {
      const Eigen::Vector2d ab = kept[i + 1] - kept[i], ap = p - kept[i];
      const double t = std::clamp(ap.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (ap - t * ab).norm());
    }
    EXPECT_LE(best, 0.2 + 1e-9);
  }
}

TEST(Figures, TickLabelsHaveNoNegativeZero) {
  EXPECT_EQ(tickLabel(-0.0, 0), "0");
  EXPECT_EQ(tickLabel(-0.0001, 0), "0");
  EXPECT_EQ(tickLabel(-0.5, 0), "0");  // %.0f rounds half to even: "-0".
  EXPECT_EQ(tickLabel(-0.04, 1), "0.0");
  EXPECT_EQ(tickLabel(-0.06, 1), "-0.1");
  EXPECT_EQ(tickLabel(-5, 0), "-5");
  EXPECT_EQ(tickLabel(20, 0), "20");
  EXPECT_EQ(tickLabel(2.5, 1), "2.5");
}

}  // namespace
}  // namespace ooe::analysis
