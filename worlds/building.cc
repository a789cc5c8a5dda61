#include "ooe/worlds/building.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

#include "ooe/common/config.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/walled_floor.h"

namespace ooe::worlds {

namespace {

// Face bits of sim::appendBox.
enum Face { kMinX = 0, kMaxX, kMinY, kMaxY, kMinZ, kMaxZ };
constexpr unsigned kAllFaces = 0x3f;

constexpr double kJambM = 0.2;           // Wall kept between a door and a room's corner.
constexpr double kRubbleMinSideM = 0.3;  // Rubble footprint sides.
constexpr double kRubbleMaxSideM = 0.8;
constexpr double kCheckCellM = 0.1;  // Grid of the free-space check (the flight space's voxels).
constexpr int kTries = 20;           // Candidate boxes drawn per piece before it is left out.

// An axis-aligned rectangle in x-y.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

double rectDistance(const Rect& a, const Rect& b) {
  const double dx = std::max({0.0, a.x0 - b.x1, b.x0 - a.x1});
  const double dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
  return std::hypot(dx, dy);
}

double pointDistance(const Rect& r, double x, double y) {
  const double dx = std::max({0.0, r.x0 - x, x - r.x1});
  const double dy = std::max({0.0, r.y0 - y, y - r.y1});
  return std::hypot(dx, dy);
}

Rect rectOf(const AlignedBox& b) { return {b.min.x(), b.min.y(), b.max.x(), b.max.y()}; }

AlignedBox boxOf(const Rect& r, double z0, double z1) {
  AlignedBox b;
  b.min = Eigen::Vector3d(r.x0, r.y0, z0);
  b.max = Eigen::Vector3d(r.x1, r.y1, z1);
  return b;
}

// Splits [x0, x1] along a strip into room extents, recursively at seeded positions; a room longer
// than max_room_m always splits, a shorter one that could split does so half of the time (sizes
// vary). Partition walls lie between consecutive extents.
void splitRooms(double x0, double x1, const BuildingConfig& c, Rng& rng,
                std::vector<std::pair<double, double>>* out) {
  const double len = x1 - x0;
  const bool can_split = len >= 2 * c.min_room_m + c.wall_m;
  const bool must_split = len > c.max_room_m;
  if (!can_split || (!must_split && uniform01(rng) < 0.5)) {
    out->emplace_back(x0, x1);
    return;
  }
  const double p = uniform(rng, x0 + c.min_room_m, x1 - c.min_room_m - c.wall_m);
  splitRooms(x0, p, c, rng, out);
  splitRooms(p + c.wall_m, x1, c, rng, out);
}

// The room's free space on a kCheckCellM grid: cells whose centre is clearance_m from every solid
// of walls and furniture (all counted as full height), connected, reaching every door.
class RoomCheck {
 public:
  RoomCheck(const Rect& room, const std::vector<Rect>& walls, const std::vector<Rect>& doors,
            double clearance_m)
      : room_(room), doors_(doors), clearance_(clearance_m) {
    nx_ = std::max(1, static_cast<int>(std::floor((room.x1 - room.x0) / kCheckCellM)));
    ny_ = std::max(1, static_cast<int>(std::floor((room.y1 - room.y0) / kCheckCellM)));
    dx_ = (room.x1 - room.x0) / nx_;
    dy_ = (room.y1 - room.y0) / ny_;
    free_.assign(static_cast<size_t>(nx_) * ny_, 1);
    Rect near = room;
    near.x0 -= clearance_m + 1.0;
    near.y0 -= clearance_m + 1.0;
    near.x1 += clearance_m + 1.0;
    near.y1 += clearance_m + 1.0;
    for (const Rect& w : walls)
      if (rectDistance(w, near) == 0.0) block(w);
  }

  // Whether the free space stays one connected piece reaching every door with `piece` added.
  bool acceptsPiece(const Rect& piece) const {
    std::vector<uint8_t> f = free_;
    blockInto(piece, &f);
    return connected(f);
  }
  bool connectedNow() const { return connected(free_); }
  void block(const Rect& r) { blockInto(r, &free_); }

 private:
  double cx(int i) const { return room_.x0 + (i + 0.5) * dx_; }
  double cy(int j) const { return room_.y0 + (j + 0.5) * dy_; }

  void blockInto(const Rect& r, std::vector<uint8_t>* f) const {
    const int i0 = std::max(0, static_cast<int>(std::floor((r.x0 - clearance_ - room_.x0) / dx_)));
    const int i1 =
        std::min(nx_ - 1, static_cast<int>(std::ceil((r.x1 + clearance_ - room_.x0) / dx_)));
    const int j0 = std::max(0, static_cast<int>(std::floor((r.y0 - clearance_ - room_.y0) / dy_)));
    const int j1 =
        std::min(ny_ - 1, static_cast<int>(std::ceil((r.y1 + clearance_ - room_.y0) / dy_)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (pointDistance(r, cx(i), cy(j)) < clearance_) (*f)[j * nx_ + i] = 0;
  }

  // Cells next to a door's opening (on the room's side that it touches, within its span).
  std::vector<int> doorCells(const Rect& d, const std::vector<uint8_t>& f) const {
    std::vector<int> out;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const bool edge = i == 0 || j == 0 || i == nx_ - 1 || j == ny_ - 1;
        if (edge && f[j * nx_ + i] && pointDistance(d, cx(i), cy(j)) <= std::max(dx_, dy_))
          out.push_back(j * nx_ + i);
      }
    }
    return out;
  }

  bool connected(const std::vector<uint8_t>& f) const {
    std::vector<uint8_t> seen(f.size(), 0);
    std::deque<int> queue;
    for (size_t k = 0; k < doors_.size(); ++k) {
      const std::vector<int> cells = doorCells(doors_[k], f);
      if (cells.empty()) return false;  // The door is blocked.
      if (k == 0) {
        for (int c : cells) seen[c] = 1, queue.push_back(c);
      }
    }
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      const int i = c % nx_, j = c / nx_;
      const int next[4] = {i > 0 ? c - 1 : -1, i + 1 < nx_ ? c + 1 : -1, j > 0 ? c - nx_ : -1,
                           j + 1 < ny_ ? c + nx_ : -1};
      for (int n : next) {
        if (n >= 0 && f[n] && !seen[n]) seen[n] = 1, queue.push_back(n);
      }
    }
    for (size_t k = 0; k < f.size(); ++k)
      if (f[k] && !seen[k]) return false;  // A pocket, or a door not reached.
    return true;
  }

  Rect room_;
  std::vector<Rect> doors_;
  double clearance_;
  int nx_ = 1, ny_ = 1;
  double dx_ = kCheckCellM, dy_ = kCheckCellM;
  std::vector<uint8_t> free_;
};

// Solid = union(walls) minus union(openings), on the grid of every rectangle's edges: each cell is
// wholly solid or free, so the solid's boxes and exposed faces follow from the cells exactly.
void buildWalls(const std::vector<Rect>& walls, const std::vector<Rect>& openings, double h,
                bool floor, Building* b) {
  std::vector<double> xs, ys;
  for (const auto* list : {&walls, &openings}) {
    for (const Rect& r : *list) {
      xs.insert(xs.end(), {r.x0, r.x1});
      ys.insert(ys.end(), {r.y0, r.y1});
    }
  }
  auto unique = [](std::vector<double>* v) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end(), [](double a, double c) { return c - a < 1e-9; }),
             v->end());
  };
  unique(&xs);
  unique(&ys);
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1;
  // Cell index range [lo, hi) of a rectangle's span on one axis.
  auto range = [](const std::vector<double>& v, double a0, double a1) {
    const auto lo = std::lower_bound(v.begin(), v.end(), a0 - 1e-9) - v.begin();
    const auto hi = std::lower_bound(v.begin(), v.end(), a1 - 1e-9) - v.begin();
    return std::pair<int, int>(static_cast<int>(lo), static_cast<int>(hi));
  };
  std::vector<uint8_t> solid(static_cast<size_t>(nx) * ny, 0);
  auto paint = [&](const std::vector<Rect>& list, uint8_t value) {
    for (const Rect& r : list) {
      const auto [i0, i1] = range(xs, r.x0, r.x1);
      const auto [j0, j1] = range(ys, r.y0, r.y1);
      for (int j = j0; j < j1; ++j)
        for (int i = i0; i < i1; ++i) solid[j * nx + i] = value;
    }
  };
  paint(walls, 1);
  paint(openings, 0);
  auto at = [&](int i, int j) { return i >= 0 && j >= 0 && i < nx && j < ny && solid[j * nx + i]; };

  // Boxes: runs along x, grown along y while the cells above are solid and not yet taken.
  std::vector<uint8_t> taken(solid.size(), 0);
  const unsigned caps = (1u << kMaxZ) | (floor ? 0u : (1u << kMinZ));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (!solid[j * nx + i] || taken[j * nx + i]) continue;
      int i1 = i;
      while (i1 < nx && solid[j * nx + i1] && !taken[j * nx + i1]) ++i1;
      int j1 = j + 1;
      for (; j1 < ny; ++j1) {
        bool row = true;
        for (int k = i; k < i1 && row; ++k) row = solid[j1 * nx + k] && !taken[j1 * nx + k];
        if (!row) break;
      }
      for (int jj = j; jj < j1; ++jj)
        for (int k = i; k < i1; ++k) taken[jj * nx + k] = 1;
      const AlignedBox box = boxOf({xs[i], ys[j], xs[i1], ys[j1]}, 0.0, h);
      b->wall_boxes_W.push_back(box);
      sim::appendBox(box, &b->mesh_W, caps);  // Sides follow, merged along each grid line.
    }
  }
  // Side faces: where a solid cell borders a free one (or the outside), merged along the line.
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j < ny;) {
      const int side = at(i - 1, j) == at(i, j) ? 0 : (at(i - 1, j) ? 1 : -1);
      int j1 = j + 1;
      while (j1 < ny && (at(i - 1, j1) == at(i, j1) ? 0 : (at(i - 1, j1) ? 1 : -1)) == side) ++j1;
      if (side != 0) {
        sim::appendBox(boxOf({xs[i], ys[j], xs[i], ys[j1]}, 0.0, h), &b->mesh_W,
                       1u << (side > 0 ? kMaxX : kMinX));
      }
      j = j1;
    }
  }
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i < nx;) {
      const int side = at(i, j - 1) == at(i, j) ? 0 : (at(i, j - 1) ? 1 : -1);
      int i1 = i + 1;
      while (i1 < nx && (at(i1, j - 1) == at(i1, j) ? 0 : (at(i1, j - 1) ? 1 : -1)) == side) ++i1;
      if (side != 0) {
        sim::appendBox(boxOf({xs[i], ys[j], xs[i1], ys[j]}, 0.0, h), &b->mesh_W,
                       1u << (side > 0 ? kMaxY : kMinY));
      }
      i = i1;
    }
  }
}

}  // namespace

bool BuildingConfig::isValid(std::string* why) const {
  if (!walledFootprintValid(width_m, depth_m, height_m, wall_m, clearance_m, why)) return false;
  if (!(corridor_width_m >= 2 * clearance_m + 0.2 && corridor_width_m <= 50)) {
    return invalid(why, "corridor_width_m",
                   "must be in [2 * clearance_m + 0.2, 50] m (the vehicle passes), got " +
                       std::to_string(corridor_width_m));
  }
  // The door's middle is a cell's width more than clearance_m from its jambs.
  if (!(door_width_m >= 2 * clearance_m + 0.1 && door_width_m <= corridor_width_m)) {
    return invalid(why, "door_width_m",
                   "must be in [2 * clearance_m + 0.1, corridor_width_m] m, got " +
                       std::to_string(door_width_m));
  }
  if (!(door_width_max_m == 0 ||
        (door_width_max_m >= door_width_m && door_width_max_m <= corridor_width_m))) {
    return invalid(why, "door_width_max_m",
                   "must be 0 or in [door_width_m, corridor_width_m] m, got " +
                       std::to_string(door_width_max_m));
  }
  const double widest_door_m = std::max(door_width_m, door_width_max_m);
  if (!(min_room_m >= widest_door_m + 2 * kJambM && min_room_m <= 100)) {
    return invalid(why, "min_room_m",
                   "must be in [widest door + 0.4, 100] m (a door and its jambs fit), got " +
                       std::to_string(min_room_m));
  }
  // A room too long for max_room_m splits into two of at least min_room_m.
  if (!(max_room_m >= 2 * min_room_m + wall_m && max_room_m <= 1000)) {
    return invalid(
        why, "max_room_m",
        "must be in [2 * min_room_m + wall_m, 1000] m, got " + std::to_string(max_room_m));
  }
  if (cross_corridors < 0 || cross_corridors > 50)
    return invalid(why, "cross_corridors", "must be in [0, 50]");
  const double need_depth = 4 * wall_m + corridor_width_m + 2 * min_room_m;
  if (depth_m < need_depth) {
    return invalid(why, "depth_m",
                   "must be >= " + std::to_string(need_depth) +
                       " m: rooms of min_room_m on both sides of the corridor, and walls");
  }
  const double need_width = 2 * wall_m + (cross_corridors + 1) * min_room_m +
                            cross_corridors * (corridor_width_m + 2 * wall_m);
  if (width_m < need_width) {
    return invalid(why, "width_m",
                   "must be >= " + std::to_string(need_width) +
                       " m: rooms of min_room_m between cross_corridors, and walls");
  }
  if (!(connecting_doors >= 0 && connecting_doors <= 1))
    return invalid(why, "connecting_doors", "must be in [0, 1]");
  if (furniture_per_room < 0 || furniture_per_room > 100)
    return invalid(why, "furniture_per_room", "must be in [0, 100]");
  if (counters_per_room < 0 || counters_per_room > 100)
    return invalid(why, "counters_per_room", "must be in [0, 100]");
  if (!(furniture_min_m > 0 && furniture_min_m <= 10))
    return invalid(why, "furniture_min_m", "must be in (0, 10] m");
  if (!(furniture_max_m >= furniture_min_m && furniture_max_m <= 10))
    return invalid(why, "furniture_max_m", "must be in [furniture_min_m, 10] m");
  if (rubble < 0 || rubble > 10000) return invalid(why, "rubble", "must be in [0, 10000]");
  if (!(door_clear_m >= 0 && door_clear_m <= 10))
    return invalid(why, "door_clear_m", "must be in [0, 10] m");
  return true;
}

Building generateBuilding(const BuildingConfig& c) {
  std::string why;
  if (!c.isValid(&why)) throw InputError("building: " + why);
  Building b;
  b.config = c;
  const double W = c.width_m, D = c.depth_m, h = c.height_m, t = c.wall_m;
  const double cw = c.corridor_width_m, dw = c.door_width_m;
  // Streams per stage: more furniture leaves the rooms and doors as they were.
  Rng layout_rng = makeRng(c.seed, "building.layout");
  Rng door_rng = makeRng(c.seed, "building.doors");
  Rng furniture_rng = makeRng(c.seed, "building.furniture");
  Rng door_width_rng = makeRng(c.seed, "building.door_widths");
  Rng counter_rng = makeRng(c.seed, "building.counters");

  std::vector<Rect> walls = {{0, 0, W, t}, {0, D - t, W, D}, {0, 0, t, D}, {W - t, 0, W, D}};
  std::vector<Rect> openings;
  // The main corridor, centred in y.
  const double cy0 = 0.5 * (D - cw), cy1 = cy0 + cw;
  walls.push_back({t, cy0 - t, W - t, cy0});
  walls.push_back({t, cy1, W - t, cy1 + t});
  b.corridors_W.push_back(boxOf({t, cy0, W - t, cy1}, 0.0, h));

  // Cross corridors at seeded x: segments of at least min_room_m between them share the slack.
  const int k = c.cross_corridors;
  const double slack = std::max(0.0, W - 2 * t - (k + 1) * c.min_room_m - k * (cw + 2 * t));
  std::vector<double> weights(k + 1);
  double total = 0.0;
  for (double& w : weights) total += (w = 0.5 + uniform01(layout_rng));
  std::vector<std::pair<double, double>> segments;
  double x = t;
  for (int i = 0; i <= k; ++i) {
    const double end = i == k ? W - t : x + c.min_room_m + slack * weights[i] / total;
    segments.emplace_back(x, end);
    if (i == k) break;
    walls.push_back({end, t, end + t, D - t});
    walls.push_back({end + t + cw, t, end + 2 * t + cw, D - t});
    openings.push_back({end, cy0, end + 2 * t + cw, cy1});          // Crossing the main corridor.
    openings.push_back({end + t, cy0 - t, end + t + cw, cy1 + t});  // The main corridor's walls.
    b.corridors_W.push_back(boxOf({end + t, t, end + t + cw, D - t}, 0.0, h));
    x = end + 2 * t + cw;
  }

  // Rooms: each segment's south and north strips, split along x.
  struct Strip {
    double y0, y1;    // Room interiors in y.
    double wy0, wy1;  // The corridor wall the doors go through.
  };
  const Strip strips[2] = {{t, cy0 - t, cy0 - t, cy0}, {cy1 + t, D - t, cy1, cy1 + t}};
  auto addDoor = [&](const Rect& opening, int room, int other) {
    openings.push_back(opening);
    BuildingDoor d;
    d.opening_W = boxOf(opening, 0.0, h);
    d.room = room;
    d.other_room = other;
    b.doors.push_back(d);
    if (room >= 0) b.rooms[room].doors.push_back(static_cast<int>(b.doors.size()) - 1);
    if (other >= 0) b.rooms[other].doors.push_back(static_cast<int>(b.doors.size()) - 1);
  };
  // A door's width: door_width_m, or drawn up to door_width_max_m from a stream of its own (the
  // layout and door places stay those of the same seed with one width).
  auto doorWidth = [&]() {
    return c.door_width_max_m > dw ? uniform(door_width_rng, dw, c.door_width_max_m) : dw;
  };
  // A door's start along a wall spanning [a0, a1] of room interior, jambs kept.
  auto doorStart = [&](double a0, double a1, double w) {
    return uniform(door_rng, a0 + kJambM, a1 - kJambM - w);
  };
  for (size_t s = 0; s < segments.size(); ++s) {
    for (const Strip& st : strips) {
      std::vector<std::pair<double, double>> extents;
      splitRooms(segments[s].first, segments[s].second, c, layout_rng, &extents);
      const int first = static_cast<int>(b.rooms.size());
      for (const auto& [x0, x1] : extents) {
        BuildingRoom room;
        room.box_W = boxOf({x0, st.y0, x1, st.y1}, 0.0, h);
        b.rooms.push_back(room);
      }
      for (size_t r = 0; r < extents.size(); ++r) {
        const int id = first + static_cast<int>(r);
        const auto [x0, x1] = extents[r];
        const double w = doorWidth();
        const double g = doorStart(x0, x1, w);
        addDoor({g, st.wy0, g + w, st.wy1}, id, -1);
        if (r + 1 < extents.size()) {
          walls.push_back({x1, st.y0, extents[r + 1].first, st.y1});  // Partition.
          if (uniform01(door_rng) < c.connecting_doors) {
            const double w = doorWidth();
            const double gy = doorStart(st.y0, st.y1, w);
            addDoor({x1, gy, extents[r + 1].first, gy + w}, id, id + 1);
          }
        }
      }
      // The end rooms' walls onto cross corridors.
      if (s > 0 && uniform01(door_rng) < c.connecting_doors) {
        const double w = doorWidth();
        const double gy = doorStart(st.y0, st.y1, w), x0 = extents.front().first;
        addDoor({x0 - t, gy, x0, gy + w}, first, -1);
      }
      if (s + 1 < segments.size() && uniform01(door_rng) < c.connecting_doors) {
        const double w = doorWidth();
        const double gy = doorStart(st.y0, st.y1, w), x1 = extents.back().second;
        addDoor({x1, gy, x1 + t, gy + w}, static_cast<int>(b.rooms.size()) - 1, -1);
      }
    }
  }
  if (c.entrance) {
    addDoor({0, 0.5 * (D - dw), t, 0.5 * (D + dw)}, -1, -1);
    b.doors.back().entrance = true;
  }

  if (c.floor) {
    b.floor_box_W = boxOf({0, 0, W, D}, -kFloorThicknessM, 0.0);
    sim::appendBox(b.floor_box_W, &b.mesh_W, kAllFaces);
  }
  buildWalls(walls, openings, h, c.floor, &b);

  // Furniture, then rubble, each piece drawn until one fits (or kTries are spent).
  std::vector<Rect> wall_rects;
  for (const AlignedBox& w : b.wall_boxes_W) wall_rects.push_back(rectOf(w));
  std::vector<RoomCheck> checks;
  for (const BuildingRoom& room : b.rooms) {
    std::vector<Rect> doors;
    for (int d : room.doors) doors.push_back(rectOf(b.doors[d].opening_W));
    checks.emplace_back(rectOf(room.box_W), wall_rects, doors, c.clearance_m);
  }
  std::vector<std::vector<Rect>> placed(b.rooms.size());
  auto fits = [&](int room, const Rect& p) {
    const Rect in = rectOf(b.rooms[room].box_W);
    if (p.x0 < in.x0 + kFurnitureGapM - 1e-9 || p.y0 < in.y0 + kFurnitureGapM - 1e-9 ||
        p.x1 > in.x1 - kFurnitureGapM + 1e-9 || p.y1 > in.y1 - kFurnitureGapM + 1e-9)
      return false;
    for (const BuildingDoor& d : b.doors)
      if (rectDistance(rectOf(d.opening_W), p) < c.door_clear_m) return false;
    for (const Rect& q : placed[room])
      if (rectDistance(q, p) < kFurnitureGapM) return false;
    return checks[room].acceptsPiece(p);
  };
  auto place = [&](int room, const Rect& p, FurnitureKind kind, double height) {
    checks[room].block(p);
    placed[room].push_back(p);
    FurniturePiece piece;
    piece.kind = kind;
    piece.box_W = boxOf(p, 0.0, height);
    piece.room = room;
    b.furniture.push_back(piece);
  };
  const double g = kFurnitureGapM;
  // A piece depth deep along one of the room's four walls, its back kFurnitureGapM from it.
  auto alongAWall = [&](const Rect& in, double depth, Rng& rng) {
    const int side = static_cast<int>(uniformIndex(rng, 4));
    const bool along_x = side < 2;
    const double span = along_x ? in.x1 - in.x0 : in.y1 - in.y0;
    const double len = std::min(uniform(rng, c.furniture_min_m, c.furniture_max_m), span - 2 * g);
    const double a = uniform(rng, 0.0, span - 2 * g - len) + g;
    if (along_x) {
      const double y0 = side == 0 ? in.y0 + g : in.y1 - g - depth;
      return Rect{in.x0 + a, y0, in.x0 + a + len, y0 + depth};
    }
    const double x0 = side == 2 ? in.x0 + g : in.x1 - g - depth;
    return Rect{x0, in.y0 + a, x0 + depth, in.y0 + a + len};
  };
  for (int r = 0; r < static_cast<int>(b.rooms.size()); ++r) {
    if (!checks[r].connectedNow()) continue;  // Nothing to keep connected (a tiny room).
    const Rect in = rectOf(b.rooms[r].box_W);
    for (int n = 0; n < c.furniture_per_room; ++n) {
      const bool shelf = uniform01(furniture_rng) < 0.4;
      for (int attempt = 0; attempt < kTries; ++attempt) {
        Rect p;
        if (shelf) {
          p = alongAWall(in, kShelfDepthM, furniture_rng);
        } else {
          const double sx = uniform(furniture_rng, c.furniture_min_m, c.furniture_max_m);
          const double sy = uniform(furniture_rng, c.furniture_min_m, c.furniture_max_m);
          const double x0 = uniform(furniture_rng, in.x0 + g, in.x1 - g - sx);
          const double y0 = uniform(furniture_rng, in.y0 + g, in.y1 - g - sy);
          p = {x0, y0, x0 + sx, y0 + sy};
        }
        if (fits(r, p)) {
          place(r, p, shelf ? FurnitureKind::kShelf : FurnitureKind::kTable,
                shelf ? kShelfHeightM : kTableHeightM);
          break;
        }
      }
    }
  }
  // Counters after tables and shelves, from a stream of their own: a floor without them keeps
  // the same furniture.
  for (int r = 0; r < static_cast<int>(b.rooms.size()); ++r) {
    if (!checks[r].connectedNow()) continue;
    const Rect in = rectOf(b.rooms[r].box_W);
    for (int n = 0; n < c.counters_per_room; ++n) {
      for (int attempt = 0; attempt < kTries; ++attempt) {
        const Rect p = alongAWall(in, kCounterDepthM, counter_rng);
        if (fits(r, p)) {
          place(r, p, FurnitureKind::kCounter, kCounterHeightM);
          break;
        }
      }
    }
  }
  for (int n = 0; n < c.rubble && !b.rooms.empty(); ++n) {
    for (int attempt = 0; attempt < kTries; ++attempt) {
      const int r = static_cast<int>(uniformIndex(furniture_rng, b.rooms.size()));
      const Rect in = rectOf(b.rooms[r].box_W);
      const double sx = uniform(furniture_rng, kRubbleMinSideM, kRubbleMaxSideM);
      const double sy = uniform(furniture_rng, kRubbleMinSideM, kRubbleMaxSideM);
      const double hz = uniform(furniture_rng, kRubbleMinHeightM, kRubbleMaxHeightM);
      const double x0 = uniform(furniture_rng, in.x0 + g, in.x1 - g - sx);
      const double y0 = uniform(furniture_rng, in.y0 + g, in.y1 - g - sy);
      const Rect p = {x0, y0, x0 + sx, y0 + sy};
      if (checks[r].connectedNow() && fits(r, p)) {
        place(r, p, FurnitureKind::kRubble, hz);
        break;
      }
    }
  }
  // Furniture stands on the floor: its bottom face would lie on the floor's top face.
  const unsigned faces = c.floor ? kAllFaces & ~(1u << kMinZ) : kAllFaces;
  for (const FurniturePiece& p : b.furniture) {
    b.wall_boxes_W.push_back(p.box_W);
    sim::appendBox(p.box_W, &b.mesh_W, faces);
  }
  return b;
}

}  // namespace ooe::worlds
