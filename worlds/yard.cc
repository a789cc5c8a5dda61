#include "ooe/worlds/yard.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ooe/common/config.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/worlds/walled_floor.h"

namespace ooe::worlds {

namespace {

// Blocks drawn, in all, while they cover less than the drawn share (most draws that fail do so on
// the gap, before the free-space check).
constexpr int kBlockDraws = 5000;
constexpr int kTries = 20;  // Candidate boxes drawn per low obstacle before it is left out.

AlignedBox box(double x0, double y0, double z0, double x1, double y1, double z1) {
  AlignedBox b;
  b.min = Eigen::Vector3d(x0, y0, z0);
  b.max = Eigen::Vector3d(x1, y1, z1);
  return b;
}

}  // namespace

bool YardConfig::isValid(std::string* why) const {
  if (!walledFootprintValid(width_m, depth_m, height_m, wall_m, clearance_m, why)) return false;
  if (!(cover_min >= 0 && cover_min <= 0.5))
    return invalid(why, "cover_min", "must be in [0, 0.5]");
  if (!(cover_max >= cover_min && cover_max <= 0.5))
    return invalid(why, "cover_max", "must be in [cover_min, 0.5]");
  if (!(block_min_m > 0 && block_min_m <= 100))
    return invalid(why, "block_min_m", "must be in (0, 100] m");
  if (!(block_max_m >= block_min_m && block_max_m <= 100))
    return invalid(why, "block_max_m", "must be in [block_min_m, 100] m");
  if (!(block_min_height_m > 0 && block_min_height_m <= height_m))
    return invalid(why, "block_min_height_m", "must be in (0, height_m] m");
  if (!(block_max_height_m >= block_min_height_m && block_max_height_m <= height_m)) {
    return invalid(why, "block_max_height_m",
                   "must be in [block_min_height_m, height_m] m (blocks no higher than the walls)");
  }
  if (low_obstacles < 0 || low_obstacles > 10000)
    return invalid(why, "low_obstacles", "must be in [0, 10000]");
  if (!(low_min_m > 0 && low_min_m <= 10)) return invalid(why, "low_min_m", "must be in (0, 10] m");
  if (!(low_max_m >= low_min_m && low_max_m <= 10))
    return invalid(why, "low_max_m", "must be in [low_min_m, 10] m");
  // The vehicle passes between any two solids: clearance_m from both, two grid cells between.
  if (!(gap_m >= 2 * clearance_m + 0.2 && gap_m <= 100)) {
    return invalid(why, "gap_m",
                   "must be in [2 * clearance_m + 0.2, 100] m (the vehicle passes between any two "
                   "solids), got " +
                       std::to_string(gap_m));
  }
  // The start area is a place to turn in: 2 m as the maze's narrowest corridors.
  if (!(start_clear_m - wall_m >= std::max(2.0, 2 * clearance_m + 0.2) && start_clear_m <= 1000)) {
    return invalid(why, "start_clear_m",
                   "must be in [wall_m + max(2, 2 * clearance_m + 0.2), 1000] m, got " +
                       std::to_string(start_clear_m));
  }
  if (width_m < start_clear_m + wall_m)
    return invalid(why, "width_m", "must be >= start_clear_m + wall_m (the start area fits)");
  if (depth_m < start_clear_m + wall_m)
    return invalid(why, "depth_m", "must be >= start_clear_m + wall_m (the start area fits)");
  return true;
}

Yard generateYard(const YardConfig& c) {
  std::string why;
  if (!c.isValid(&why)) throw InputError("yard: " + why);
  Yard y;
  y.config = c;
  const double W = c.width_m, D = c.depth_m, h = c.height_m, t = c.wall_m;
  // Streams per stage: more low obstacles leave the blocks as they were.
  Rng cover_rng = makeRng(c.seed, "yard.cover");
  Rng block_rng = makeRng(c.seed, "yard.blocks");
  Rng low_rng = makeRng(c.seed, "yard.low");

  appendWalledFloor(W, D, h, t, c.floor, &y.mesh_W, &y.wall_boxes_W, &y.floor_box_W);
  y.start_area_W = box(t, t, 0, c.start_clear_m, c.start_clear_m, h);
  const AlignedBox interior = box(t, t, 0, W - t, D - t, h);
  const double area = (W - 2 * t) * (D - 2 * t);
  y.cover_target = uniform(cover_rng, c.cover_min, c.cover_max);

  FreeSpaceGrid grid(interior, c.clearance_m);
  for (const AlignedBox& b : y.wall_boxes_W) grid.block(b);
  std::vector<AlignedBox> placed;
  // Whether a candidate may stand: gap_m inside the walls and from every solid, out of the start
  // area, the free space staying one connected piece.
  auto fits = [&](const AlignedBox& p) {
    if (p.min.x() < t + c.gap_m - 1e-9 || p.min.y() < t + c.gap_m - 1e-9 ||
        p.max.x() > W - t - c.gap_m + 1e-9 || p.max.y() > D - t - c.gap_m + 1e-9)
      return false;
    // Out of the start area (it may reach its edge).
    if (p.min.x() < y.start_area_W.max.x() && p.min.y() < y.start_area_W.max.y()) return false;
    for (const AlignedBox& q : placed)
      if (distanceXy(p, q) < c.gap_m) return false;
    return grid.staysConnectedWith(p);
  };
  auto place = [&](const AlignedBox& p, std::vector<AlignedBox>* list) {
    grid.block(p);
    placed.push_back(p);
    list->push_back(p);
  };
  // The interior less the walls' gap: where a box's corner may go.
  const double x_lo = t + c.gap_m, x_hi = W - t - c.gap_m;
  const double y_lo = t + c.gap_m, y_hi = D - t - c.gap_m;
  double covered = 0.0;
  const bool room = grid.connected() && x_hi > x_lo && y_hi > y_lo;
  for (int draw = 0; room && draw < kBlockDraws && covered < y.cover_target * area; ++draw) {
    const double sx = uniform(block_rng, c.block_min_m, c.block_max_m);
    const double sy = uniform(block_rng, c.block_min_m, c.block_max_m);
    const double hz = uniform(block_rng, c.block_min_height_m, c.block_max_height_m);
    const double x0 = uniform(block_rng, x_lo, x_hi - sx);
    const double y0 = uniform(block_rng, y_lo, y_hi - sy);
    const AlignedBox p = box(x0, y0, 0, x0 + sx, y0 + sy, hz);
    if (!fits(p)) continue;
    place(p, &y.blocks_W);
    covered += sx * sy;
  }
  y.cover = covered / area;
  for (int n = 0; room && n < c.low_obstacles; ++n) {
    for (int attempt = 0; attempt < kTries; ++attempt) {
      const double sx = uniform(low_rng, c.low_min_m, c.low_max_m);
      const double sy = uniform(low_rng, c.low_min_m, c.low_max_m);
      const double hz = uniform(low_rng, kLowObstacleMinHeightM, kLowObstacleMaxHeightM);
      const double x0 = uniform(low_rng, x_lo, x_hi - sx);
      const double y0 = uniform(low_rng, y_lo, y_hi - sy);
      const AlignedBox p = box(x0, y0, 0, x0 + sx, y0 + sy, hz);
      if (fits(p)) {
        place(p, &y.low_W);
        break;
      }
    }
  }

  for (const AlignedBox& b : placed) {
    y.wall_boxes_W.push_back(b);
    appendStandingBox(b, c.floor, &y.mesh_W);
  }
  return y;
}

}  // namespace ooe::worlds
