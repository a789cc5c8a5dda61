#include "ooe/mapping/config.h"

#include "ooe/common/config.h"

namespace ooe::mapping {

bool MapConfig::isValid(std::string* why) const {
  // A voxel finer than 1 cm or coarser than 5 m is no map of a room (and 1e-300 overflowed the
  // voxel indices).
  if (!(voxel_size_m >= 0.01 && voxel_size_m <= 5.0))
    return invalid(why, "voxel_size_m", "must be in [0.01, 5] m");
  if (voxels_per_side < 2 || voxels_per_side > 64 || (voxels_per_side & (voxels_per_side - 1)))
    return invalid(why, "voxels_per_side", "must be a power of two in [2, 64]");
  // Beyond 20 voxels a ray updates a band wider than any wall is thick; 1e300 never ends.
  if (!(truncation_voxels >= 1 && truncation_voxels <= 20))
    return invalid(why, "truncation_voxels", "must be in [1, 20]");
  if (!(max_weight > 0)) return invalid(why, "max_weight", "must be > 0");
  if (!(border_ray_max_offset_m >= 0 && border_ray_max_offset_m <= 10))
    return invalid(why, "border_ray_max_offset_m", "must be in [0, 10] m");
  if (integrator != "projective" && integrator != "fast" && integrator != "merged")
    return invalid(why, "integrator",
                   "must be projective, fast or merged, got '" + integrator + "'");
  if (!(esdf_max_distance_m > 0 && esdf_max_distance_m <= 20))
    return invalid(why, "esdf_max_distance_m", "must be in (0, 20] m");
  if (!(gradient_threshold >= -1 && gradient_threshold <= 1))
    return invalid(why, "gradient_threshold", "must be in [-1, 1]");
  if (!(confidence_alpha >= 0 && confidence_alpha <= 1))
    return invalid(why, "confidence_alpha", "must be in [0, 1]");
  if (weighting != "inverse_square" && weighting != "constant")
    return invalid(why, "weighting", "must be inverse_square or constant, got '" + weighting + "'");
  if (max_ray_collisions < 0) return invalid(why, "max_ray_collisions", "must be >= 0");
  if (pixel_stride < 0 || pixel_stride > 64)
    return invalid(why, "pixel_stride", "must be in [0, 64]");
  if (!(esdf_fixed_band_voxels >= 0.5 && esdf_fixed_band_voxels <= truncation_voxels))
    return invalid(why, "esdf_fixed_band_voxels", "must be in [0.5, truncation_voxels]");
  if (!(esdf_min_diff_m >= 0)) return invalid(why, "esdf_min_diff_m", "must be >= 0");
  if (esdf_update != "on_demand" && esdf_update != "every_frame")
    return invalid(why, "esdf_update",
                   "must be on_demand or every_frame, got '" + esdf_update + "'");
  if (gradient_test != "similar" && gradient_test != "as_written")
    return invalid(why, "gradient_test",
                   "must be similar or as_written, got '" + gradient_test + "'");
  if (!(frontier_projection_max_m >= 0))
    return invalid(why, "frontier_projection_max_m", "must be >= 0");
  if (wavefront_max_voxels < 1) return invalid(why, "wavefront_max_voxels", "must be >= 1");
  if (wavefront_seed_pixels < 1 || wavefront_seed_pixels > kMaxWavefrontSeedPixels)
    return invalid(why, "wavefront_seed_pixels",
                   "must be in [1, " + std::to_string(kMaxWavefrontSeedPixels) + "]");
  return true;
}

}  // namespace ooe::mapping
