#pragma once
// Vis(xi): the voxels visible from a viewpoint (paper §III-D, eq. 3-4), whose counts are the gains.
//
// Rays fan out on an azimuth x elevation grid over the 50 deg vertical FoV (pitch 0) and either the
// full circle (one cast serves all 12 candidate yaws, binned by azimuth) or one 80 deg FoV. Angular
// ray spacing is f_sub * r / d_max, i.e. f_sub times sparser than one ray per voxel at max range.
// Each ray steps voxel by voxel (Amanatides-Woo), stops at the first occupied voxel (counted), at
// d_max, or when it leaves the exploration bounds (voxels outside the bounds are not counted).
//
// Counting, per voxel class: where rays are denser than voxels (r^2 * ray solid angle < r_vox^2),
// every voxel is counted once (a per-cast stamp grid deduplicates); farther out, where sub-sampled
// rays leave gaps, each ray-voxel crossing counts for the volume of the ray's solid-angle tube,
// r^2 * Omega_ray * chord / r_vox^3 voxels. So f_sub cuts rays without biasing the count (an
// estimate of |Vis|), and with f_sub = 1 the count is the plain deduplicated voxel count.
// Labelled voxels (g_obj, AEOS's object term) are few and not estimated: each distinct labelled
// voxel a ray reaches counts once, so a small cluster counts more from closer, where rays are
// dense.

#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/planners/config.h"
#include "ooe/planners/map_view.h"

namespace ooe::planners {

// Per-class counts of Vis(xi) (weighted as above: real numbers).
struct VisCounts {
  double unknown = 0;  // g_expl, eq. (3).
  double free = 0;
  double occupied = 0;
  double labelled_frontier = 0;    // g_obj, eq. (4): labelled map-frontier voxels.
  double labelled = 0;             // Any labelled voxel (surface or frontier).
  double labelled_resolution = 0;  // AEOS: sum over labelled voxels of exp(-tau z^2 / (fx fy)).
  int rays = 0;
  int voxels_visited = 0;  // Ray-voxel steps taken (work measure).
};

// Which labelled voxels the object term g_obj counts.
enum class ObjectTerm {
  kLabelledFrontier,  // Eq. (4): labelled map-frontier voxels (the paper).
  kLabelled,          // Every labelled voxel the view's labels show (surface and frontier):
                      // with a view that shows only objects not yet localized (ours_tracked).
};

class VisibilityCaster {
 public:
  VisibilityCaster(const PlannerConfig& config, const Region& bounds_W, double voxel_size_m);

  // Full-circle cast from p_W; afterwards window(yaw) gives the counts of the FoV at any yaw.
  void castPanorama(const CachedMapView& map, const Eigen::Vector3d& p_W);
  // Counts of the h-FoV centred at yaw, from the last castPanorama (partial rays weighted by
  // overlap).
  VisCounts window(double yaw_rad) const;
  // Best of `num_yaws` yaws evenly spaced from 0 for the given gain weights:
  // gain = unknown + beta * objectCount(counts). Returns the yaw; *counts gets its window.
  double bestYaw(int num_yaws, double beta, VisCounts* counts) const;
  // g_obj of a count: labelled_frontier (eq. 4) or labelled, as setObjectTerm() chose.
  double objectCount(const VisCounts& c) const {
    return object_term_ == ObjectTerm::kLabelled ? c.labelled : c.labelled_frontier;
  }
  void setObjectTerm(ObjectTerm term) { object_term_ = term; }
  const VisCounts& panoramaTotals() const { return totals_; }

  // One FoV at yaw (AEOS). resolution_coeff = tau / (fx fy): labelled voxels at camera depth z add
  // exp(-resolution_coeff * z^2) to labelled_resolution.
  VisCounts castFov(const CachedMapView& map, const Eigen::Vector3d& p_W, double yaw_rad,
                    double resolution_coeff);

  int raysPerPanorama() const { return n_az_full_ * n_el_; }
  int raysPerFov() const { return n_az_fov_ * n_el_; }

 private:
  // Casts rays over azimuth [az0, az0 + n_az * d_az); per-column counts into columns_.
  void cast(const CachedMapView& map, const Eigen::Vector3d& p_W, double az0, int n_az, double d_az,
            double yaw_axis, double resolution_coeff);

  ObjectTerm object_term_ = ObjectTerm::kLabelledFrontier;
  Region bounds_;
  double vs_;
  double range_;
  double h_fov_;
  double el_min_, el_max_;
  double tan_el_min_ = 0, tan_el_max_ = 0, cos_half_h_ = 0;
  int n_el_ = 1, n_az_full_ = 1, n_az_fov_ = 1;
  double d_el_ = 0, d_az_full_ = 0, d_az_fov_ = 0;
  std::vector<double> el_center_, el_omega_;  // Per elevation row: centre and sin-band width.
  std::vector<VisCounts> columns_;
  double col_az0_ = 0, col_d_az_ = 0;
  VisCounts totals_;
  // Dedup stamp cube centred on the cast origin.
  int half_ = 0, side_ = 0;
  uint32_t stamp_ = 0;
  std::vector<uint32_t> stamps_;
  // Distinct labelled voxels of a cast: a second stamp cube (a linear search over the voxels seen
  // cost 0.4 ms per cast in a map with hundreds of labels).
  uint32_t labelled_stamp_ = 0;
  std::vector<uint32_t> labelled_stamps_;
  bool labelledFirstSeen(const VoxelIndex& v, const VoxelIndex& origin);
};

// Camera focal lengths from FoV and image size (pinhole, principal point centred).
double focalFromFov(double fov_deg, int pixels);

}  // namespace ooe::planners
