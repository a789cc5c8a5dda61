#include "ooe/planners/visibility.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace ooe::planners {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
double deg(double d) { return d * kPi / 180.0; }

void add(VisCounts* a, const VisCounts& b, double w) {
  a->unknown += w * b.unknown;
  a->free += w * b.free;
  a->occupied += w * b.occupied;
  a->labelled_frontier += w * b.labelled_frontier;
  a->labelled += w * b.labelled;
  a->labelled_resolution += w * b.labelled_resolution;
}
}  // namespace

double focalFromFov(double fov_deg, int pixels) {
  return 0.5 * pixels / std::tan(0.5 * deg(fov_deg));
}

VisibilityCaster::VisibilityCaster(const PlannerConfig& config, const Region& bounds_W,
                                   double voxel_size_m)
    : bounds_(bounds_W), vs_(voxel_size_m), range_(config.camera_range_m) {
  h_fov_ = deg(config.camera_h_fov_deg);
  el_min_ = -0.5 * deg(config.camera_v_fov_deg);
  el_max_ = -el_min_;
  // One ray per voxel at max range, sub-sampled by f_sub.
  const double spacing = config.ray_subsampling * vs_ / range_;
  n_el_ = std::max(1, static_cast<int>(std::ceil((el_max_ - el_min_) / spacing - 1e-9)));
  d_el_ = (el_max_ - el_min_) / n_el_;
  n_az_full_ = std::max(1, static_cast<int>(std::ceil(kTwoPi / spacing - 1e-9)));
  d_az_full_ = kTwoPi / n_az_full_;
  n_az_fov_ = std::max(1, static_cast<int>(std::ceil(h_fov_ / spacing - 1e-9)));
  d_az_fov_ = h_fov_ / n_az_fov_;
  for (int k = 0; k < n_el_; ++k) {
    const double lo = el_min_ + k * d_el_;
    el_center_.push_back(lo + 0.5 * d_el_);
    el_omega_.push_back(std::sin(lo + d_el_) - std::sin(lo));
  }
  tan_el_min_ = std::tan(el_min_);
  tan_el_max_ = std::tan(el_max_);
  cos_half_h_ = std::cos(0.5 * h_fov_);
  half_ = static_cast<int>(std::ceil(range_ / vs_)) + 2;
  side_ = 2 * half_ + 1;
  stamps_.assign(static_cast<size_t>(side_) * side_ * side_, 0);
  labelled_stamps_.assign(stamps_.size(), 0);
}

bool VisibilityCaster::labelledFirstSeen(const VoxelIndex& v, const VoxelIndex& origin) {
  const VoxelIndex o = v - origin + VoxelIndex::Constant(half_);
  // Rays stop at the range, so every voxel they reach lies in the cube around the origin.
  assert((o.array() >= 0).all() && (o.array() < side_).all());
  uint32_t& s = labelled_stamps_[(static_cast<size_t>(o.z()) * side_ + o.y()) * side_ + o.x()];
  if (s == labelled_stamp_) return false;
  s = labelled_stamp_;
  return true;
}

void VisibilityCaster::castPanorama(const CachedMapView& map, const Eigen::Vector3d& p_W) {
  cast(map, p_W, -kPi, n_az_full_, d_az_full_, 0.0, 0.0);
}

VisCounts VisibilityCaster::castFov(const CachedMapView& map, const Eigen::Vector3d& p_W,
                                    double yaw_rad, double resolution_coeff) {
  cast(map, p_W, yaw_rad - 0.5 * h_fov_, n_az_fov_, d_az_fov_, yaw_rad, resolution_coeff);
  return totals_;
}

void VisibilityCaster::cast(const CachedMapView& map, const Eigen::Vector3d& p_W, double az0,
                            int n_az, double d_az, double yaw_axis, double resolution_coeff) {
  columns_.assign(n_az, VisCounts{});
  if (++labelled_stamp_ == 0) {
    std::fill(labelled_stamps_.begin(), labelled_stamps_.end(), 0);
    labelled_stamp_ = 1;
  }
  col_az0_ = az0;
  col_d_az_ = d_az;
  totals_ = VisCounts{};
  if (++stamp_ == 0) {
    std::fill(stamps_.begin(), stamps_.end(), 0);
    stamp_ = 1;
  }
  const double inv_vs = 1.0 / vs_;
  const double inv_vs2 = inv_vs * inv_vs;
  const VoxelIndex origin = map.view().indexOf(p_W);
  const Eigen::Vector3d axis(std::cos(yaw_axis), std::sin(yaw_axis), 0.0);
  const Eigen::Vector3d lo = bounds_.box.min, hi = bounds_.box.max;
  const auto prism_inside = [this](const Eigen::Vector3d& c) {
    return bounds_.isBox() || pointInPolygon(bounds_.polygon_W, c.x(), c.y());
  };
  const bool fov_only = n_az * d_az < kTwoPi - 1e-9;
  int visited = 0;

  for (int j = 0; j < n_az; ++j) {
    const double az = az0 + (j + 0.5) * d_az;
    const double ca = std::cos(az), sa = std::sin(az);
    VisCounts& col = columns_[j];
    for (int k = 0; k < n_el_; ++k) {
      const double el = el_center_[k];
      const double ce = std::cos(el);
      const Eigen::Vector3d dir(ca * ce, sa * ce, std::sin(el));
      const double omega = d_az * el_omega_[k];  // Solid angle of this ray's cell.
      // Amanatides-Woo traversal.
      VoxelIndex v = origin;
      int step[3];
      double t_max[3], t_delta[3];
      for (int a = 0; a < 3; ++a) {
        if (dir[a] > 1e-12) {
          step[a] = 1;
          t_max[a] = ((v[a] + 1) * vs_ - p_W[a]) / dir[a];
          t_delta[a] = vs_ / dir[a];
        } else if (dir[a] < -1e-12) {
          step[a] = -1;
          t_max[a] = (v[a] * vs_ - p_W[a]) / dir[a];
          t_delta[a] = -vs_ / dir[a];
        } else {
          step[a] = 0;
          t_max[a] = std::numeric_limits<double>::infinity();
          t_delta[a] = std::numeric_limits<double>::infinity();
        }
      }
      double t_enter = 0.0;
      while (t_enter < range_) {
        int a = 0;
        if (t_max[1] < t_max[a]) a = 1;
        if (t_max[2] < t_max[a]) a = 2;
        const double t_exit = std::min(t_max[a], range_);
        // Stop when the voxel centre leaves the exploration bounds (a convex box: no way back).
        const Eigen::Vector3d c = (v.cast<double>().array() + 0.5).matrix() * vs_;
        if ((c.array() < lo.array()).any() || (c.array() > hi.array()).any()) break;
        ++visited;
        const VoxelInfo info = map.info(v);
        // A prism's outside within its box (outdoors beyond a window) has nothing to gain, but a
        // ray may come back in: it goes on, stopped only by what it hits.
        if (!prism_inside(c)) {
          if (info.cls == VoxelClass::kOccupied) break;
          v[a] += step[a];
          t_enter = t_max[a];
          t_max[a] += t_delta[a];
          continue;
        }
        const double r = 0.5 * (t_enter + t_exit);
        const double lateral = r * r * omega * inv_vs2;  // Tube cross-section, in voxel faces.
        double w = 0.0;
        if (lateral <= 1.0) {
          // Rays denser than voxels: count each voxel once, if its centre lies in the frustum (the
          // voxels a dense fan touches at the frustum's faces would otherwise add a surface term).
          const VoxelIndex o = v - origin + VoxelIndex::Constant(half_);
          assert((o.array() >= 0).all() && (o.array() < side_).all());
          uint32_t& s = stamps_[(static_cast<size_t>(o.z()) * side_ + o.y()) * side_ + o.x()];
          if (s != stamp_) {
            s = stamp_;
            const Eigen::Vector3d dc = c - p_W;
            const double h = std::hypot(dc.x(), dc.y());
            const bool inside =
                dc.squaredNorm() <= range_ * range_ && dc.z() <= tan_el_max_ * h &&
                dc.z() >= tan_el_min_ * h &&
                (!fov_only || dc.x() * axis.x() + dc.y() * axis.y() >= cos_half_h_ * h);
            if (inside || info.cls == VoxelClass::kOccupied) w = 1.0;
          }
        } else {
          w = lateral * (t_exit - t_enter) * inv_vs;
        }
        if (w > 0.0) {
          switch (info.cls) {
            case VoxelClass::kUnknown:
              col.unknown += w;
              break;
            case VoxelClass::kFree:
              col.free += w;
              break;
            case VoxelClass::kOccupied:
              col.occupied += w;
              break;
          }
        }
        // Labelled voxels are few: counted exactly, each distinct voxel a ray reaches once (an
        // estimate would make small far clusters look as big as near ones, at random).
        if (info.labelled && labelledFirstSeen(v, origin)) {
          col.labelled += 1.0;
          if (info.labelled_frontier) col.labelled_frontier += 1.0;
          if (resolution_coeff > 0.0) {
            const double z = (c - p_W).dot(axis);
            col.labelled_resolution += std::exp(-resolution_coeff * z * z);
          }
        }
        if (info.cls == VoxelClass::kOccupied) break;  // First occupied voxel ends the ray.
        v[a] += step[a];
        t_enter = t_max[a];
        t_max[a] += t_delta[a];
      }
    }
    add(&totals_, col, 1.0);
  }
  totals_.rays = n_az * n_el_;
  totals_.voxels_visited = visited;
}

VisCounts VisibilityCaster::window(double yaw_rad) const {
  VisCounts out;
  const int n = static_cast<int>(columns_.size());
  const double w_lo = yaw_rad - 0.5 * h_fov_;
  const double w_hi = yaw_rad + 0.5 * h_fov_;
  for (int j = 0; j < n; ++j) {
    const double c_lo = col_az0_ + j * col_d_az_;
    double overlap = 0.0;
    // The window may wrap: test the column at its angle shifted by -2pi, 0, +2pi.
    for (int s = -1; s <= 1; ++s) {
      const double a = c_lo + s * kTwoPi;
      overlap += std::max(0.0, std::min(a + col_d_az_, w_hi) - std::max(a, w_lo));
    }
    if (overlap > 0.0) add(&out, columns_[j], std::min(1.0, overlap / col_d_az_));
  }
  out.rays = totals_.rays;
  out.voxels_visited = totals_.voxels_visited;
  return out;
}

double VisibilityCaster::bestYaw(int num_yaws, double beta, VisCounts* counts) const {
  double best_yaw = 0.0, best = -1.0;
  VisCounts best_counts;
  for (int i = 0; i < num_yaws; ++i) {
    const double yaw = wrapAngle(i * kTwoPi / num_yaws);
    const VisCounts c = window(yaw);
    const double g = c.unknown + beta * objectCount(c);
    if (g > best + 1e-12) {
      best = g;
      best_yaw = yaw;
      best_counts = c;
    }
  }
  if (counts != nullptr) *counts = best_counts;
  return best_yaw;
}

}  // namespace ooe::planners
