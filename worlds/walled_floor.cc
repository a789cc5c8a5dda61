#include "ooe/worlds/walled_floor.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "ooe/common/config.h"
#include "ooe/worlds/maze.h"

namespace ooe::worlds {

namespace {

// Face bits of sim::appendBox.
enum Face { kMinX = 0, kMaxX, kMinY, kMaxY, kMinZ, kMaxZ };
constexpr unsigned kAllFaces = 0x3f;

AlignedBox box(double x0, double y0, double z0, double x1, double y1, double z1) {
  AlignedBox b;
  b.min = Eigen::Vector3d(x0, y0, z0);
  b.max = Eigen::Vector3d(x1, y1, z1);
  return b;
}

double pointDistanceXy(const AlignedBox& b, double x, double y) {
  const double dx = std::max({0.0, b.min.x() - x, x - b.max.x()});
  const double dy = std::max({0.0, b.min.y() - y, y - b.max.y()});
  return std::hypot(dx, dy);
}

}  // namespace

void appendWalledFloor(double W, double D, double h, double t, bool floor,
                       sim::TriangleMesh* mesh_W, std::vector<AlignedBox>* wall_boxes_W,
                       AlignedBox* floor_box_W) {
  if (floor) {
    *floor_box_W = box(0, 0, -kFloorThicknessM, W, D, 0);
    sim::appendBox(*floor_box_W, mesh_W, kAllFaces);
  }
  const unsigned bottom = floor ? 0u : (1u << kMinZ);
  // South and north: full width; their inner faces only between the west and east walls.
  const AlignedBox south = box(0, 0, 0, W, t, h), north = box(0, D - t, 0, W, D, h);
  sim::appendBox(south, mesh_W,
                 (1u << kMinX) | (1u << kMaxX) | (1u << kMinY) | (1u << kMaxZ) | bottom);
  sim::appendBox(box(t, t, 0, W - t, t, h), mesh_W, 1u << kMaxY);
  sim::appendBox(north, mesh_W,
                 (1u << kMinX) | (1u << kMaxX) | (1u << kMaxY) | (1u << kMaxZ) | bottom);
  sim::appendBox(box(t, D - t, 0, W - t, D - t, h), mesh_W, 1u << kMinY);
  // West and east: between them, their ends against the south and north walls.
  const AlignedBox west = box(0, t, 0, t, D - t, h), east = box(W - t, t, 0, W, D - t, h);
  const unsigned sides = (1u << kMinX) | (1u << kMaxX) | (1u << kMaxZ) | bottom;
  sim::appendBox(west, mesh_W, sides);
  sim::appendBox(east, mesh_W, sides);
  wall_boxes_W->insert(wall_boxes_W->end(), {south, north, west, east});
}

bool walledFootprintValid(double width_m, double depth_m, double height_m, double wall_m,
                          double clearance_m, std::string* why) {
  if (!(width_m > 0 && width_m <= 1000)) return invalid(why, "width_m", "must be in (0, 1000] m");
  if (!(depth_m > 0 && depth_m <= 1000)) return invalid(why, "depth_m", "must be in (0, 1000] m");
  if (!(height_m > 0 && height_m <= 100)) return invalid(why, "height_m", "must be in (0, 100] m");
  if (!(wall_m > 0 && wall_m <= 1)) return invalid(why, "wall_m", "must be in (0, 1] m");
  if (!(clearance_m >= 0 && clearance_m <= 5))
    return invalid(why, "clearance_m", "must be in [0, 5] m");
  return true;
}

void appendStandingBox(const AlignedBox& box_W, bool floor, sim::TriangleMesh* mesh_W) {
  sim::appendBox(box_W, mesh_W, floor ? kAllFaces & ~(1u << kMinZ) : kAllFaces);
}

double distanceXy(const AlignedBox& a, const AlignedBox& b) {
  const double dx = std::max({0.0, a.min.x() - b.max.x(), b.min.x() - a.max.x()});
  const double dy = std::max({0.0, a.min.y() - b.max.y(), b.min.y() - a.max.y()});
  return std::hypot(dx, dy);
}

FreeSpaceGrid::FreeSpaceGrid(const AlignedBox& area_W, double clearance_m, double cell_m)
    : area_(area_W), clearance_(clearance_m) {
  const Eigen::Vector3d size = area_W.size();
  nx_ = std::max(1, static_cast<int>(std::floor(size.x() / cell_m)));
  ny_ = std::max(1, static_cast<int>(std::floor(size.y() / cell_m)));
  dx_ = size.x() / nx_;
  dy_ = size.y() / ny_;
  free_.assign(static_cast<size_t>(nx_) * ny_, 1);
}

void FreeSpaceGrid::block(const AlignedBox& solid_W) { blockInto(solid_W, &free_); }

bool FreeSpaceGrid::staysConnectedWith(const AlignedBox& solid_W) const {
  std::vector<uint8_t> f = free_;
  blockInto(solid_W, &f);
  return connected(f);
}

bool FreeSpaceGrid::isFree(double x, double y) const {
  const int i = static_cast<int>(std::floor((x - area_.min.x()) / dx_));
  const int j = static_cast<int>(std::floor((y - area_.min.y()) / dy_));
  return i >= 0 && j >= 0 && i < nx_ && j < ny_ && free_[j * nx_ + i];
}

int FreeSpaceGrid::freeCells() const {
  return static_cast<int>(std::count(free_.begin(), free_.end(), 1));
}

void FreeSpaceGrid::blockInto(const AlignedBox& s, std::vector<uint8_t>* f) const {
  const double x0 = area_.min.x(), y0 = area_.min.y();
  const int i0 = std::max(0, static_cast<int>(std::floor((s.min.x() - clearance_ - x0) / dx_)));
  const int i1 =
      std::min(nx_ - 1, static_cast<int>(std::ceil((s.max.x() + clearance_ - x0) / dx_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((s.min.y() - clearance_ - y0) / dy_)));
  const int j1 =
      std::min(ny_ - 1, static_cast<int>(std::ceil((s.max.y() + clearance_ - y0) / dy_)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      if (pointDistanceXy(s, x0 + (i + 0.5) * dx_, y0 + (j + 0.5) * dy_) < clearance_)
        (*f)[j * nx_ + i] = 0;
    }
  }
}

bool FreeSpaceGrid::connected(const std::vector<uint8_t>& f) const {
  const auto first = std::find(f.begin(), f.end(), 1);
  if (first == f.end()) return false;  // Nowhere to fly.
  std::vector<uint8_t> seen(f.size(), 0);
  std::deque<int> queue = {static_cast<int>(first - f.begin())};
  seen[queue.front()] = 1;
  size_t reached = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    const int i = c % nx_, j = c / nx_;
    const int next[4] = {i > 0 ? c - 1 : -1, i + 1 < nx_ ? c + 1 : -1, j > 0 ? c - nx_ : -1,
                         j + 1 < ny_ ? c + nx_ : -1};
    for (int n : next) {
      if (n >= 0 && f[n] && !seen[n]) seen[n] = 1, ++reached, queue.push_back(n);
    }
  }
  return reached == static_cast<size_t>(std::count(f.begin(), f.end(), 1));
}

}  // namespace ooe::worlds
