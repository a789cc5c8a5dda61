#include "ooe/planners/traversability.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace ooe::planners {

namespace {

// A grid of cells of edge cell_m over box grown by one cell on each side: its origin, dims and
// cell count (the keep-out's and the trail's buckets).
size_t cellGrid(const AlignedBox& box, double cell_m, Eigen::Vector3d* origin,
                Eigen::Vector3i* dims) {
  *origin = box.min - Eigen::Vector3d::Constant(cell_m);
  *dims = ((box.size() + Eigen::Vector3d::Constant(2 * cell_m)) / cell_m)
              .array()
              .ceil()
              .cast<int>()
              .max(1)
              .matrix();
  return static_cast<size_t>(dims->x()) * dims->y() * dims->z();
}

}  // namespace

Traversability::Traversability(const PlannerConfig& config, const Region& bounds_W,
                               const Eigen::Vector3d& start_W)
    : bounds_(bounds_W),
      start_(start_W),
      radius_(config.collision_radius_m + config.esdf_margin_m),
      bare_radius_(config.collision_radius_m),
      ceiling_(config.ceiling_m),
      floor_(config.floor_m),
      clearing_(config.clearing_radius_m),
      step_(config.check_step_m),
      probe_below_(config.probe_unknown_below),
      object_clearance_(config.object_clearance_m) {}

void Traversability::setKeepOut(std::vector<Eigen::Vector3d> centres_W,
                                std::vector<double> extra_m) {
  assert(extra_m.empty() || extra_m.size() == centres_W.size());
  if (object_clearance_ <= 0) centres_W.clear();
  if (centres_W.empty() ||
      std::all_of(extra_m.begin(), extra_m.end(), [](double e) { return e == 0.0; }))
    extra_m.clear();
  if (centres_W == keep_out_ && extra_m == ko_extra_) return;
  keep_out_ = std::move(centres_W);
  ko_extra_ = std::move(extra_m);
  ko_cells_.clear();
  if (keep_out_.empty()) return;
  double max_extra = 0.0;
  for (double e : ko_extra_) {
    assert(e >= 0.0);
    max_extra = std::max(max_extra, e);
  }
  const double c = object_clearance_ + max_extra;
  ko_cell_ = c;
  ko_cells_.assign(cellGrid(bounds_.box, c, &ko_origin_, &ko_dims_), {});
  for (int i = 0; i < static_cast<int>(keep_out_.size()); ++i) {
    const Eigen::Vector3i k = ((keep_out_[i] - ko_origin_) / c).array().floor().cast<int>();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i q = k + Eigen::Vector3i(dx, dy, dz);
          if ((q.array() < 0).any() || (q.array() >= ko_dims_.array()).any()) continue;
          ko_cells_[(static_cast<size_t>(q.z()) * ko_dims_.y() + q.y()) * ko_dims_.x() + q.x()]
              .push_back(i);
        }
  }
}

void Traversability::setTrail(const std::vector<Eigen::Vector3d>& trail_W, double radius_m,
                              double clearance_m) {
  trail_.clear();
  trail_cells_.clear();
  trail_radius_ = radius_m;
  trail_clearance_ = clearance_m;
  if (trail_W.empty() || !(radius_m > 0)) return;
  // Samples every half radius; a point counts within radius_m of a sample: every point within
  // 3/4 radius_m of the polyline does, none farther than radius_m from it.
  const double step = 0.5 * radius_m;
  trail_.push_back(trail_W.front());
  for (size_t i = 1; i < trail_W.size(); ++i) {
    const Eigen::Vector3d a = trail_W[i - 1], d = trail_W[i] - a;
    const int n = static_cast<int>(std::ceil(d.norm() / step));
    for (int k = 1; k <= n; ++k) trail_.push_back(a + d * (static_cast<double>(k) / n));
  }
  const double c = radius_m;
  trail_cells_.assign(cellGrid(bounds_.box, c, &trail_origin_, &trail_dims_), {});
  for (int i = 0; i < static_cast<int>(trail_.size()); ++i) {
    const Eigen::Vector3i k = ((trail_[i] - trail_origin_) / c).array().floor().cast<int>();
    if ((k.array() < 0).any() || (k.array() >= trail_dims_.array()).any()) continue;
    trail_cells_[(static_cast<size_t>(k.z()) * trail_dims_.y() + k.y()) * trail_dims_.x() + k.x()]
        .push_back(i);
  }
}

bool Traversability::onTrail(const Eigen::Vector3d& p) const {
  if (trail_cells_.empty()) return false;
  const Eigen::Vector3i k = ((p - trail_origin_) / trail_radius_).array().floor().cast<int>();
  const double r2 = trail_radius_ * trail_radius_;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector3i q = k + Eigen::Vector3i(dx, dy, dz);
        if ((q.array() < 0).any() || (q.array() >= trail_dims_.array()).any()) continue;
        for (int i :
             trail_cells_[(static_cast<size_t>(q.z()) * trail_dims_.y() + q.y()) * trail_dims_.x() +
                          q.x()])
          if ((trail_[i] - p).squaredNorm() <= r2) return true;
      }
  return false;
}

std::vector<Eigen::Vector3d> Traversability::releasedKeepOut() const {
  std::vector<Eigen::Vector3d> kept;
  for (size_t i = 0; i < ko_extra_.size(); ++i)
    if (ko_extra_[i] > 0) kept.push_back(keep_out_[i]);
  return kept;
}

double Traversability::keepOutDistance(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (keep_out_.empty()) return best;
  const Eigen::Vector3i k = ((p - ko_origin_) / ko_cell_).array().floor().cast<int>();
  if ((k.array() < 0).any() || (k.array() >= ko_dims_.array()).any()) return best;
  // A cell lists every centre in its 27-neighbourhood: all centres within one cell side of p,
  // which is at least the clearance each centre asks for.
  const std::vector<int>& cell =
      ko_cells_[(static_cast<size_t>(k.z()) * ko_dims_.y() + k.y()) * ko_dims_.x() + k.x()];
  if (ko_extra_.empty()) {
    for (int i : cell) best = std::min(best, (keep_out_[i] - p).norm());
  } else {
    for (int i : cell) best = std::min(best, (keep_out_[i] - p).norm() - ko_extra_[i]);
  }
  return best <= object_clearance_ ? best : std::numeric_limits<double>::infinity();
}

namespace {

// Unit directions to the 8 horizontal neighbours of a voxel: probes for unseen walls around a
// point, at the vehicle's height. Upward probes are left out: the space straight above the vehicle
// is rarely in its 50 deg vertical FoV, and with the flight ceiling below the wall tops walls are
// met sideways (downward ones: downDirections()).
const std::array<Eigen::Vector3d, 8>& neighbourDirections() {
  static const std::array<Eigen::Vector3d, 8> dirs = [] {
    std::array<Eigen::Vector3d, 8> d;
    int n = 0;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        if (x || y) d[n++] = Eigen::Vector3d(x, y, 0).normalized();
    return d;
  }();
  return dirs;
}

// Unit directions straight down and 45 deg down towards the 8 horizontal neighbours.
const std::array<Eigen::Vector3d, 9>& downDirections() {
  static const std::array<Eigen::Vector3d, 9> dirs = [] {
    std::array<Eigen::Vector3d, 9> d;
    d[0] = -Eigen::Vector3d::UnitZ();
    for (int k = 0; k < 8; ++k)
      d[k + 1] = (neighbourDirections()[k] - Eigen::Vector3d::UnitZ()).normalized();
    return d;
  }();
  return dirs;
}

}  // namespace

double Traversability::clearance(const MapView& map, const Eigen::Vector3d& p, bool* ok) const {
  // Trilinear interpolation of the ESDF between the 8 voxel centres around p: exact on planar
  // walls, where the nearest voxel's value reads up to half a voxel diagonal (0.17 m at r = 0.2 m)
  // too far and lets the vehicle graze walls.
  const double r = map.voxelSize();
  const Eigen::Vector3d q = p / r - Eigen::Vector3d::Constant(0.5);
  const Eigen::Vector3d base = q.array().floor().matrix();
  const Eigen::Vector3d f = q - base;
  double sum = 0.0;
  bool all = true;
  for (int c = 0; c < 8 && all; ++c) {
    const Eigen::Vector3d corner(base.x() + (c & 1), base.y() + ((c >> 1) & 1),
                                 base.z() + ((c >> 2) & 1));
    double d = 0.0;
    if (!map.distance((corner + Eigen::Vector3d::Constant(0.5)) * r, &d)) {
      all = false;
      break;
    }
    const double w = ((c & 1) ? f.x() : 1 - f.x()) * (((c >> 1) & 1) ? f.y() : 1 - f.y()) *
                     (((c >> 2) & 1) ? f.z() : 1 - f.z());
    sum += w * d;
  }
  if (all) {
    *ok = true;
    return sum;
  }
  // Some corner unobserved: the voxel's own value, lowered by |p - c| (the ESDF is 1-Lipschitz).
  double d = 0.0;
  if (!map.distance(p, &d)) {
    *ok = false;
    return 0.0;
  }
  const Eigen::Vector3d c = ((p / r).array().floor() + 0.5).matrix() * r;
  *ok = true;
  return d - (p - c).norm();
}

bool Traversability::isTraversable(const MapView& map, const Eigen::Vector3d& p,
                                   double* clearance_m) const {
  ++checks_;
  if (clearance_m != nullptr) *clearance_m = 0.0;
  if (!bounds_.contains(p)) return false;
  if (p.z() > ceiling_ || p.z() < floor_) return false;
  const bool clearing = (p - start_).norm() <= clearing_;
  bool observed = false;
  const double d = clearance(map, p, &observed);
  if (clearance_m != nullptr && observed) *clearance_m = d;
  if (!observed) return clearing && clearOfObjects(p);  // Unobserved: only inside the clearing.
  // The trail's test only where one is set: this is every planner's hottest check.
  const bool trail = !trail_cells_.empty();
  if (d <= radius_) return trail && d > trail_clearance_ && onTrail(p) && clearOfObjects(p);
  if (!clearOfObjects(p)) return false;
  if (clearing) return true;
  if (trail && onTrail(p)) return true;
  // The ESDF measures distance to observed surfaces only: an unseen wall behind unknown voxels is
  // not in it. Unknown or occupied space within the collision radius (probed along the 8
  // horizontal neighbour directions at half and full radius) makes the point non-traversable.
  for (const double rho : {0.5 * radius_, radius_}) {
    for (const Eigen::Vector3d& u : neighbourDirections()) {
      const Eigen::Vector3d probe = p + rho * u;
      // Unknown: a wall may hide there. Occupied: a wall the ESDF misreads (where the TSDF jumps
      // from inside to well outside a surface across one voxel, no positive band site exists and
      // free voxels next to the wall read the distance to a farther surface).
      if (map.voxelClass(map.indexOf(probe)) != VoxelClass::kFree) return false;
    }
  }
  // Below (probe_unknown_below): the top of a box lower than the flight ceiling plus the radius
  // (a container, a counter, a table) is seen only at grazing angles from beside it, so behind its
  // front edge it stays unknown, out of the ESDF, while the vehicle flies over it. Unknown space
  // straight below and 45 deg down within the bare collision radius makes the point
  // non-traversable; observed space there is in the ESDF already (the floor under a vehicle at
  // floor_m is observed).
  if (!probe_below_) return true;
  for (const Eigen::Vector3d& u : downDirections()) {
    if (map.voxelClass(map.indexOf(p + bare_radius_ * u)) == VoxelClass::kUnknown) return false;
  }
  return true;
}

double Traversability::firstBlocked(const MapView& map, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b) const {
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
  // Escape: a vehicle that sits inside the margin (tracking error, or the map grew a wall next to
  // it) must still be able to leave, or every segment from it is blocked and the planner gives up
  // (`exhausted` at ~75 s in the paper maze). While the walk has not yet reached a traversable
  // point, a point is accepted when it is observed, clear of the bare collision radius, and no
  // closer to obstacles than the point before (moving away); at most one margin-radius long.
  // Decided only when the first point is blocked: a itself is then checked (not on every segment).
  // The same holds for a vehicle inside the keep-out of an object labelled next to it: points no
  // closer to the nearest labelled voxel than the point before, within object_clearance_m.
  bool escaping = false;
  bool observed = false;
  double last = 0.0, last_object = 0.0, escape_length = radius_;
  bool object_escape = false;  // a lies inside an object's keep-out.
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const Eigen::Vector3d p = a + f * (b - a);
    if (isTraversable(map, p)) {
      escaping = false;
      continue;
    }
    if (i == 1) {
      last = clearance(map, a, &observed);
      last_object = keepOutDistance(a);
      escaping = observed && last > bare_radius_ && !isTraversable(map, a);
      object_escape = !clearOfObjects(a);
      if (object_escape) escape_length = std::max(radius_, ko_cell_);
    }
    if (escaping && f * length <= escape_length) {
      const double d = clearance(map, p, &observed);
      const double d_object = keepOutDistance(p);
      if (observed && d > bare_radius_ && (d >= last - 1e-3 || (object_escape && d > radius_)) &&
          d_object >= last_object - 1e-3 && bounds_.contains(p) && p.z() <= ceiling_ &&
          p.z() >= floor_) {
        last = d;
        last_object = d_object;
        continue;
      }
    }
    return (i - 1) / static_cast<double>(n);
  }
  // A segment that never left the margin is no escape.
  return escaping ? (n - 1) / static_cast<double>(n) : 1.0;
}

bool Traversability::isSegmentTraversable(const MapView& map, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b) const {
  return firstBlocked(map, a, b) >= 1.0;
}

void FlownTrail::note(const Eigen::Vector3d& p) {
  if (segment_.size() > 1) {
    // The segment's point nearest to p: its leg and the fraction along it.
    size_t best_leg = 0;
    double best_d = std::numeric_limits<double>::infinity(), best_f = 0;
    for (size_t i = 0; i + 1 < segment_.size(); ++i) {
      const Eigen::Vector3d a = segment_[i], d = segment_[i + 1] - a;
      const double l2 = d.squaredNorm();
      const double f = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
      const double dist = (a + f * d - p).norm();
      if (dist < best_d) {
        best_d = dist;
        best_leg = i;
        best_f = f;
      }
    }
    for (size_t i = 0; i <= best_leg; ++i) points_.push_back(segment_[i]);
    points_.push_back(segment_[best_leg] + best_f * (segment_[best_leg + 1] - segment_[best_leg]));
  }
  segment_.clear();
  if (points_.empty() || (points_.back() - p).norm() > 1e-6) points_.push_back(p);
}

void FlownTrail::setSegment(const std::vector<Viewpoint>& waypoints) {
  segment_.clear();
  for (const Viewpoint& w : waypoints) segment_.push_back(w.position);
}

double segmentTime(const PlannerConfig& c, double length_m, double dyaw_rad) {
  const double v = c.v_max_m_s, a = c.a_max_m_s2;
  double t_move = 0.0;
  if (length_m >= v * v / a) {
    t_move = length_m / v + v / a;  // Accelerate to v, cruise, decelerate.
  } else {
    t_move = 2.0 * std::sqrt(length_m / a);  // Triangle profile.
  }
  const double t_yaw = std::abs(dyaw_rad) / c.yaw_rate_max_rad_s;
  return std::max(t_move, t_yaw);
}

}  // namespace ooe::planners
