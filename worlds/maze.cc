#include "ooe/worlds/maze.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ooe/common/config.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"

namespace ooe::worlds {

bool MazeConfig::isValid(std::string* why) const {
  if (rows < 1 || rows > 500) return invalid(why, "rows", "must be in [1, 500]");
  if (cols < 1 || cols > 500) return invalid(why, "cols", "must be in [1, 500]");
  // rows x cols x cell_m stays within the +-1e4 m that bounds and poses may span.
  if (!(cell_m > 0 && cell_m <= 20)) return invalid(why, "cell_m", "must be in (0, 20] m");
  if (!(wall_m > 0 && wall_m < cell_m)) return invalid(why, "wall_m", "must be in (0, cell_m)");
  if (!(height_m > 0 && height_m <= 100)) return invalid(why, "height_m", "must be in (0, 100] m");
  if (!(extra_openings >= 0 && extra_openings <= 1)) {
    return invalid(why, "extra_openings", "must be in [0, 1]");
  }
  // Corridors at least 2 m wide so a 0.4 m-radius vehicle can turn (the edge cells are narrowest:
  // a full outer wall and half an interior wall).
  const double corridor = cell_m - 1.5 * wall_m;
  if (rows > 1 && cols > 1 && corridor < 2.0) {
    return invalid(why, "cell_m",
                   "corridors must be >= 2 m wide: cell_m - 1.5 * wall_m = " +
                       std::to_string(corridor) + " m");
  }
  if (cell_m - 2 * wall_m < 2.0 && (rows == 1 || cols == 1)) {
    return invalid(why, "cell_m", "corridors must be >= 2 m wide (cell_m - 2 * wall_m)");
  }
  return true;
}

namespace {

// Face of a box: axis a (0 x, 1 y, 2 z) and side (+1 max, -1 min).
enum Face { kMinX = 0, kMaxX, kMinY, kMaxY, kMinZ, kMaxZ };

constexpr unsigned kAllFaces = 0x3f;

}  // namespace

std::vector<int> MazeLayout::neighbours(int r, int c) const {
  std::vector<int> out;
  if (c + 1 < cols && eastOpen(r, c)) out.push_back(r * cols + c + 1);
  if (c > 0 && eastOpen(r, c - 1)) out.push_back(r * cols + c - 1);
  if (r + 1 < rows && northOpen(r, c)) out.push_back((r + 1) * cols + c);
  if (r > 0 && northOpen(r - 1, c)) out.push_back((r - 1) * cols + c);
  return out;
}

AlignedBox Maze::cellFreeBox(int r, int c) const {
  const double s = config.cell_m, t = config.wall_m;
  AlignedBox b;
  b.min = Eigen::Vector3d(c * s + (c == 0 ? t : t / 2), r * s + (r == 0 ? t : t / 2), 0.0);
  b.max = Eigen::Vector3d((c + 1) * s - (c + 1 == config.cols ? t : t / 2),
                          (r + 1) * s - (r + 1 == config.rows ? t : t / 2), config.height_m);
  return b;
}

Eigen::Vector2d Maze::cellCenter(int r, int c) const {
  return Eigen::Vector2d((c + 0.5) * config.cell_m, (r + 0.5) * config.cell_m);
}

int Maze::cellAt(double x, double y) const {
  const int c = static_cast<int>(std::floor(x / config.cell_m));
  const int r = static_cast<int>(std::floor(y / config.cell_m));
  if (c < 0 || r < 0 || c >= config.cols || r >= config.rows) return -1;
  return r * config.cols + c;
}

Maze generateMaze(const MazeConfig& config) {
  Maze maze;
  maze.config = config;
  const int R = config.rows, C = config.cols;
  MazeLayout& L = maze.layout;
  L.rows = R;
  L.cols = C;
  L.east_open.assign(static_cast<size_t>(R) * C, false);
  L.north_open.assign(static_cast<size_t>(R) * C, false);

  // Perfect maze: randomised depth-first search (recursive backtracker) from cell (0, 0).
  Rng rng = makeRng(config.seed, "maze");
  std::vector<bool> visited(static_cast<size_t>(R) * C, false);
  std::vector<int> stack = {0};
  visited[0] = true;
  while (!stack.empty()) {
    const int cell = stack.back();
    const int r = cell / C, c = cell % C;
    int options[4];
    int n = 0;
    if (c + 1 < C && !visited[cell + 1]) options[n++] = cell + 1;
    if (c > 0 && !visited[cell - 1]) options[n++] = cell - 1;
    if (r + 1 < R && !visited[cell + C]) options[n++] = cell + C;
    if (r > 0 && !visited[cell - C]) options[n++] = cell - C;
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int next = options[uniformIndex(rng, n)];
    if (next == cell + 1) L.east_open[cell] = true;
    if (next == cell - 1) L.east_open[cell - 1] = true;
    if (next == cell + C) L.north_open[cell] = true;
    if (next == cell - C) L.north_open[cell - C] = true;
    visited[next] = true;
    stack.push_back(next);
  }

  // Extra openings (loops): remove a fraction of the interior walls left standing.
  if (config.extra_openings > 0) {
    std::vector<std::pair<bool, int>> closed;  // (is east wall, cell index).
    for (int cell = 0; cell < R * C; ++cell) {
      if (cell % C + 1 < C && !L.east_open[cell]) closed.emplace_back(true, cell);
      if (cell / C + 1 < R && !L.north_open[cell]) closed.emplace_back(false, cell);
    }
    const size_t k = static_cast<size_t>(std::lround(config.extra_openings * closed.size()));
    for (size_t i = 0; i < k && i < closed.size(); ++i) {
      const size_t j = i + uniformIndex(rng, closed.size() - i);
      std::swap(closed[i], closed[j]);
      (closed[i].first ? L.east_open : L.north_open)[closed[i].second] = true;
    }
  }

  // Geometry.
  const double s = config.cell_m, t = config.wall_m, h = config.height_m;
  const double W = C * s, H = R * s;
  auto span = [&](int i, int n, double total) {  // Extent of the post on grid line i of n.
    if (i == 0) return std::pair<double, double>(0.0, t);
    if (i == n) return std::pair<double, double>(total - t, total);
    return std::pair<double, double>(i * s - t / 2, i * s + t / 2);
  };
  // Horizontal panel (along x) on grid line j (0..R) between corners i and i + 1.
  auto hPanel = [&](int j, int i) {
    if (i < 0 || i >= C) return false;
    if (j == 0 || j == R) return true;
    return !L.northOpen(j - 1, i);
  };
  // Vertical panel (along y) on grid line i (0..C) between corners j and j + 1.
  auto vPanel = [&](int i, int j) {
    if (j < 0 || j >= R) return false;
    if (i == 0 || i == C) return true;
    return !L.eastOpen(j, i - 1);
  };
  const double z0 = 0.0;  // Walls stand on z = 0 (the floor top).
  // With a floor, wall bottoms sit on the floor's top face and are not emitted.
  const unsigned bottom = config.floor ? 0u : (1u << kMinZ);
  auto box = [&](double x0, double x1, double y0, double y1) {
    AlignedBox b;
    b.min = Eigen::Vector3d(x0, y0, z0);
    b.max = Eigen::Vector3d(x1, y1, h);
    return b;
  };

  if (config.floor) {
    maze.floor_box_W.min = Eigen::Vector3d(0, 0, -kFloorThicknessM);
    maze.floor_box_W.max = Eigen::Vector3d(W, H, 0);
    sim::appendBox(maze.floor_box_W, &maze.mesh_W, kAllFaces);
  }
  const unsigned side_faces = (1u << kMinY) | (1u << kMaxY) | (1u << kMaxZ) | bottom;
  for (int j = 0; j <= R; ++j) {
    const auto [y0, y1] = span(j, R, H);
    for (int i = 0; i < C; ++i) {
      if (!hPanel(j, i)) continue;
      const AlignedBox b = box(span(i, C, W).second, span(i + 1, C, W).first, y0, y1);
      maze.wall_boxes_W.push_back(b);
      sim::appendBox(b, &maze.mesh_W, side_faces);  // Ends touch posts: not emitted.
    }
  }
  const unsigned front_faces = (1u << kMinX) | (1u << kMaxX) | (1u << kMaxZ) | bottom;
  for (int i = 0; i <= C; ++i) {
    const auto [x0, x1] = span(i, C, W);
    for (int j = 0; j < R; ++j) {
      if (!vPanel(i, j)) continue;
      const AlignedBox b = box(x0, x1, span(j, R, H).second, span(j + 1, R, H).first);
      maze.wall_boxes_W.push_back(b);
      sim::appendBox(b, &maze.mesh_W, front_faces);
    }
  }
  for (int j = 0; j <= R; ++j) {
    for (int i = 0; i <= C; ++i) {
      const bool east = hPanel(j, i), west = hPanel(j, i - 1);
      const bool north = vPanel(i, j), south = vPanel(i, j - 1);
      if (!east && !west && !north && !south) continue;  // A lone post would be a pillar.
      unsigned faces = (1u << kMaxZ) | bottom;
      if (!east) faces |= 1u << kMaxX;
      if (!west) faces |= 1u << kMinX;
      if (!north) faces |= 1u << kMaxY;
      if (!south) faces |= 1u << kMinY;
      const auto [x0, x1] = span(i, C, W);
      const auto [y0, y1] = span(j, R, H);
      const AlignedBox b = box(x0, x1, y0, y1);
      maze.wall_boxes_W.push_back(b);
      sim::appendBox(b, &maze.mesh_W, faces);
    }
  }
  return maze;
}

std::vector<PersonPlacement> placePeople(const Maze& maze, int count, int start_row, int start_col,
                                         double clearance_m) {
  const int R = maze.config.rows, C = maze.config.cols;
  std::vector<int> far, near;
  for (int r = 0; r < R; ++r) {
    for (int c = 0; c < C; ++c) {
      const int d = std::max(std::abs(r - start_row), std::abs(c - start_col));
      if (d >= 2) far.push_back(r * C + c);
      if (d == 1) near.push_back(r * C + c);
    }
  }
  Rng rng = makeRng(maze.config.seed, "people");
  auto pick = [&](std::vector<int>& pool, size_t k, std::vector<int>* out) {
    for (size_t i = 0; i < k && i < pool.size(); ++i) {
      const size_t j = i + uniformIndex(rng, pool.size() - i);
      std::swap(pool[i], pool[j]);
      out->push_back(pool[i]);
    }
  };
  if (count < 0) throw InputError("people: must be >= 0");
  if (static_cast<size_t>(count) > far.size() + near.size()) {
    throw InputError("people: " + std::to_string(count) + " people need as many cells other than " +
                     "the start cell; the maze has " + std::to_string(far.size() + near.size()));
  }
  std::vector<int> cells;
  pick(far, static_cast<size_t>(count), &cells);
  if (cells.size() < static_cast<size_t>(count)) pick(near, count - cells.size(), &cells);

  std::vector<PersonPlacement> out;
  for (int cell : cells) {
    PersonPlacement p;
    p.row = cell / C;
    p.col = cell % C;
    const AlignedBox free = maze.cellFreeBox(p.row, p.col);
    auto coord = [&](int a) {
      const double lo = free.min[a] + clearance_m, hi = free.max[a] - clearance_m;
      const double x = lo < hi ? uniform(rng, lo, hi) : free.center()[a];
      return std::round(x * 1000.0) / 1000.0;  // Millimetres: tidy in scenario files.
    };
    // y before x, one statement each: arguments of one call are unsequenced, and the committed
    // scenarios were placed by GCC, which drew them right to left.
    const double y = coord(1);
    p.foot_W = Eigen::Vector3d(coord(0), y, 0.0);
    p.yaw_deg = std::round(uniform(rng, 0.0, 3600.0)) / 10.0;
    if (p.yaw_deg >= 360.0) p.yaw_deg = 0.0;
    out.push_back(p);
  }
  return out;
}
}  // namespace ooe::worlds
