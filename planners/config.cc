#include "planners/config.h"

#include "common/config.h"

namespace ooe::planners {

bool PlannerConfig::isValid(std::string* why) const {
  if (!(v_max_m_s > 0)) return invalid(why, "v_max_m_s", "must be > 0");
  if (!(a_max_m_s2 > 0)) return invalid(why, "a_max_m_s2", "must be > 0");
  if (!(yaw_rate_max_rad_s > 0)) return invalid(why, "yaw_rate_max_rad_s", "must be > 0");
  if (!(collision_radius_m > 0)) return invalid(why, "collision_radius_m", "must be > 0");
  if (!(ceiling_m > floor_m)) return invalid(why, "ceiling_m", "must be above floor_m");
  if (!(clearing_radius_m >= 0)) return invalid(why, "clearing_radius_m", "must be >= 0");
  if (!(camera_range_m > 0)) return invalid(why, "camera_range_m", "must be > 0");
  if (!(edge_length_m > 0)) return invalid(why, "edge_length_m", "must be > 0");
  if (!(ray_subsampling >= 1)) return invalid(why, "ray_subsampling", "must be >= 1");
  if (samples_per_step < 1) return invalid(why, "samples_per_step", "must be >= 1");
  if (local_sampling_count < 0) return invalid(why, "local_sampling_count", "must be >= 0");
  if (!(local_sampling_radius_m > 0)) return invalid(why, "local_sampling_radius_m", "must be > 0");
  if (!(updating_radius_m >= 0)) return invalid(why, "updating_radius_m", "must be >= 0");
  if (!(object_gain_factor >= 0)) return invalid(why, "object_gain_factor", "must be >= 0");
  if (value != "relative" && value != "exponential")
    return invalid(why, "value", "must be relative or exponential, got '" + value + "'");
  if (!(discount_lambda >= 0)) return invalid(why, "discount_lambda", "must be >= 0");
  if (!(aeos_lambda >= 0)) return invalid(why, "aeos_lambda", "must be >= 0");
  if (!(aeos_gamma >= 0)) return invalid(why, "aeos_gamma", "must be >= 0");
  if (!(aeos_tau >= 0)) return invalid(why, "aeos_tau", "must be >= 0");
  if (aeos_n_init < 1) return invalid(why, "aeos_n_init", "must be >= 1");
  if (aeos_n_max < aeos_n_init) return invalid(why, "aeos_n_max", "must be >= aeos_n_init");
  return true;
}

}  // namespace ooe::planners
