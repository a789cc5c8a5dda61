#include "ooe/worlds/warehouse.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ooe/common/config.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/worlds/walled_floor.h"

namespace ooe::worlds {

namespace {

constexpr int kTries = 20;  // Candidate boxes drawn per pallet before it is left out.
// Clear width beside a pallet beyond 2 * clearance_m: two cells of the 0.1 m check grid.
constexpr double kPassM = 0.2;

AlignedBox box(double x0, double y0, double z0, double x1, double y1, double z1) {
  AlignedBox b;
  b.min = Eigen::Vector3d(x0, y0, z0);
  b.max = Eigen::Vector3d(x1, y1, z1);
  return b;
}

// A passage the vehicle turns in: 2 m as the maze's narrowest corridors, and clearance_m from both
// sides with two grid cells between.
bool passage(double width_m, double clearance_m) {
  return width_m >= std::max(2.0, 2 * clearance_m + kPassM) && width_m <= 50;
}

}  // namespace

bool WarehouseConfig::isValid(std::string* why) const {
  if (!walledFootprintValid(width_m, depth_m, height_m, wall_m, clearance_m, why)) return false;
  const std::string turn = "must be in [max(2, 2 * clearance_m + 0.2), 50] m (the vehicle passes)";
  if (!passage(aisle_width_m, clearance_m))
    return invalid(why, "aisle_width_m", turn + ", got " + std::to_string(aisle_width_m));
  if (cross_aisles < 0 || cross_aisles > 50)
    return invalid(why, "cross_aisles", "must be in [0, 50]");
  if (!passage(cross_aisle_width_m, clearance_m)) {
    return invalid(why, "cross_aisle_width_m",
                   turn + ", got " + std::to_string(cross_aisle_width_m));
  }
  if (!passage(start_aisle_m, clearance_m))
    return invalid(why, "start_aisle_m", turn + ", got " + std::to_string(start_aisle_m));
  if (!passage(end_aisle_m, clearance_m))
    return invalid(why, "end_aisle_m", turn + ", got " + std::to_string(end_aisle_m));
  if (!(rack_depth_m > 0 && rack_depth_m <= 10))
    return invalid(why, "rack_depth_m", "must be in (0, 10] m");
  if (!(rack_min_length_m > 0 && rack_min_length_m <= 100))
    return invalid(why, "rack_min_length_m", "must be in (0, 100] m");
  if (!(rack_max_length_m >= rack_min_length_m && rack_max_length_m <= 1000))
    return invalid(why, "rack_max_length_m", "must be in [rack_min_length_m, 1000] m");
  if (!(rack_min_height_m > 0 && rack_min_height_m <= height_m))
    return invalid(why, "rack_min_height_m", "must be in (0, height_m] m");
  if (!(rack_max_height_m >= rack_min_height_m && rack_max_height_m <= height_m)) {
    return invalid(why, "rack_max_height_m",
                   "must be in [rack_min_height_m, height_m] m (racks no higher than the walls)");
  }
  // Racks of a row stay apart (touching faces would overlap).
  if (!(rack_gap_min_m > 0 && rack_gap_min_m <= 100))
    return invalid(why, "rack_gap_min_m", "must be in (0, 100] m");
  if (!(rack_gap_max_m >= rack_gap_min_m && rack_gap_max_m <= 100))
    return invalid(why, "rack_gap_max_m", "must be in [rack_gap_min_m, 100] m");
  if (pallets < 0 || pallets > 10000) return invalid(why, "pallets", "must be in [0, 10000]");
  const double need_depth = 2 * wall_m + 2 * aisle_width_m + rack_depth_m;
  if (depth_m < need_depth) {
    return invalid(why, "depth_m",
                   "must be >= " + std::to_string(need_depth) +
                       " m: one rack row between two aisles of aisle_width_m, and walls");
  }
  const double need_width = 2 * wall_m + start_aisle_m + end_aisle_m +
                            (cross_aisles + 1) * rack_min_length_m +
                            cross_aisles * cross_aisle_width_m;
  if (width_m < need_width) {
    return invalid(why, "width_m",
                   "must be >= " + std::to_string(need_width) +
                       " m: the start and end bands, racks of rack_min_length_m between "
                       "cross_aisles, and walls");
  }
  return true;
}

Warehouse generateWarehouse(const WarehouseConfig& c) {
  std::string why;
  if (!c.isValid(&why)) throw InputError("warehouse: " + why);
  Warehouse w;
  w.config = c;
  const double W = c.width_m, D = c.depth_m, h = c.height_m, t = c.wall_m;
  // Streams per stage: more pallets leave the racks as they were.
  Rng layout_rng = makeRng(c.seed, "warehouse.layout");
  Rng rack_rng = makeRng(c.seed, "warehouse.racks");
  Rng pallet_rng = makeRng(c.seed, "warehouse.pallets");

  appendWalledFloor(W, D, h, t, c.floor, &w.mesh_W, &w.wall_boxes_W, &w.floor_box_W);
  w.start_band_W = box(t, t, 0, t + c.start_aisle_m, D - t, h);

  // Rows fill the depth: n rows of rack_depth_m between n + 1 aisles of one width.
  const double inner = D - 2 * t, d = c.rack_depth_m;
  w.rows = std::max(
      1, static_cast<int>(std::floor((inner - c.aisle_width_m) / (d + c.aisle_width_m) + 1e-9)));
  const double a = (inner - w.rows * d) / (w.rows + 1);
  w.aisle_clear_m = a;
  for (int i = 0; i <= w.rows; ++i) {
    const double y0 = t + i * (d + a);
    w.aisles_W.push_back(box(t, y0, 0, W - t, y0 + a, h));
  }

  // Cross aisles at seeded x: segments of at least rack_min_length_m between them share the slack.
  const int k = c.cross_aisles;
  const double x_lo = t + c.start_aisle_m, x_hi = W - t - c.end_aisle_m;
  const double cw = c.cross_aisle_width_m;
  const double slack = std::max(0.0, x_hi - x_lo - (k + 1) * c.rack_min_length_m - k * cw);
  std::vector<double> weights(k + 1);
  double total = 0.0;
  for (double& wt : weights) total += (wt = 0.5 + uniform01(layout_rng));
  std::vector<std::pair<double, double>> segments;
  double x = x_lo;
  for (int i = 0; i <= k; ++i) {
    const double end = i == k ? x_hi : x + c.rack_min_length_m + slack * weights[i] / total;
    segments.emplace_back(x, end);
    if (i == k) break;
    w.cross_aisles_W.push_back(box(end, t, 0, end + cw, D - t, h));
    x = end + cw;
  }

  // Racks: each row's segments filled from their start with racks of seeded length, gap and
  // height; the last rack reaches the segment's end when it may, else a gap is left there.
  for (int r = 0; r < w.rows; ++r) {
    const double y0 = t + a + r * (d + a);
    for (const auto& [s0, s1] : segments) {
      double rx = s0;
      while (s1 - rx >= c.rack_min_length_m - 1e-9) {
        double len = uniform(rack_rng, c.rack_min_length_m, c.rack_max_length_m);
        const double gap = uniform(rack_rng, c.rack_gap_min_m, c.rack_gap_max_m);
        const double height = uniform(rack_rng, c.rack_min_height_m, c.rack_max_height_m);
        if (s1 - (rx + len + gap) < c.rack_min_length_m)
          len = std::min(s1 - rx, c.rack_max_length_m);
        len = std::min(len, s1 - rx);
        WarehouseRack rack;
        rack.box_W = box(rx, y0, 0, rx + len, y0 + d, height);
        rack.row = r;
        w.racks.push_back(rack);
        rx += len + gap;
      }
    }
  }

  // Pallets, each drawn until one fits (or kTries are spent).
  FreeSpaceGrid grid(box(t, t, 0, W - t, D - t, h), c.clearance_m);
  for (const AlignedBox& b : w.wall_boxes_W) grid.block(b);
  for (const WarehouseRack& rack : w.racks) grid.block(rack.box_W);
  const double depth_max =
      std::min(kPalletMaxDepthM, a - 2 * kPalletGapM - 2 * c.clearance_m - kPassM);
  const bool room = grid.connected() && depth_max >= kPalletMinDepthM;
  for (int n = 0; n < c.pallets && room; ++n) {
    for (int attempt = 0; attempt < kTries; ++attempt) {
      const int aisle = static_cast<int>(uniformIndex(pallet_rng, w.aisles_W.size()));
      const bool north = uniformIndex(pallet_rng, 2) == 1;  // Against the aisle's north side.
      const auto [s0, s1] = segments[uniformIndex(pallet_rng, segments.size())];
      const double len =
          std::min(uniform(pallet_rng, kPalletMinLengthM, kPalletMaxLengthM), s1 - s0);
      const double depth = uniform(pallet_rng, kPalletMinDepthM, depth_max);
      const double height = uniform(pallet_rng, kPalletMinHeightM, kPalletMaxHeightM);
      const double x0 = uniform(pallet_rng, s0, s1 - len);
      const AlignedBox& in = w.aisles_W[aisle];
      const double y0 = north ? in.max.y() - kPalletGapM - depth : in.min.y() + kPalletGapM;
      const AlignedBox p = box(x0, y0, 0, x0 + len, y0 + depth, height);
      // At most one pallet narrows an aisle at any x (their spans 2 * clearance_m apart).
      bool crowded = false;
      for (const WarehousePallet& q : w.pallets) {
        crowded = crowded || (q.aisle == aisle && p.min.x() < q.box_W.max.x() + 2 * c.clearance_m &&
                              q.box_W.min.x() < p.max.x() + 2 * c.clearance_m);
      }
      if (crowded || !grid.staysConnectedWith(p)) continue;
      grid.block(p);
      w.pallets.push_back({p, aisle});
      break;
    }
  }

  for (const WarehouseRack& rack : w.racks) {
    w.wall_boxes_W.push_back(rack.box_W);
    appendStandingBox(rack.box_W, c.floor, &w.mesh_W);
  }
  for (const WarehousePallet& p : w.pallets) {
    w.wall_boxes_W.push_back(p.box_W);
    appendStandingBox(p.box_W, c.floor, &w.mesh_W);
  }
  return w;
}

}  // namespace ooe::worlds
