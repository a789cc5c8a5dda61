#include "ooe/sim/config.h"

#include "ooe/common/config.h"

namespace ooe::sim {

bool DepthNoiseConfig::isValid(std::string* why) const {
  if (!(sigma_at_1m_m >= 0)) return invalid(why, "sigma_at_1m_m", "must be >= 0");
  if (!(dropout_probability >= 0 && dropout_probability <= 1))
    return invalid(why, "dropout_probability", "must be in [0, 1]");
  return true;
}

bool RendererConfig::isValid(std::string* why) const {
  if (llvmpipe_threads < 0 || llvmpipe_threads > 64)
    return invalid(why, "llvmpipe_threads", "must be in [0, 64]");
  if (!(ambient >= 0 && ambient <= 1)) return invalid(why, "ambient", "must be in [0, 1]");
  if (!(object_lod_cell_m >= 0 && object_lod_cell_m <= 0.5))
    return invalid(why, "object_lod_cell_m", "must be in [0, 0.5]");
  if (!(world_chunk_m == 0 || (world_chunk_m >= 0.5 && world_chunk_m <= 1e4)))
    return invalid(why, "world_chunk_m", "must be 0 (one mesh) or in [0.5, 1e4]");
  return true;
}

bool VehicleConfig::isValid(std::string* why) const {
  if (!(v_max_m_s > 0)) return invalid(why, "v_max_m_s", "must be > 0");
  if (!(a_max_m_s2 > 0)) return invalid(why, "a_max_m_s2", "must be > 0");
  if (!(yaw_rate_max_rad_s > 0)) return invalid(why, "yaw_rate_max_rad_s", "must be > 0");
  if (!(collision_radius_m > 0)) return invalid(why, "collision_radius_m", "must be > 0");
  // Steps are counted in a long: 1e6 s of mission at 10 kHz is 1e10 of them.
  if (!(controller_rate_hz >= 1 && controller_rate_hz <= 10000))
    return invalid(why, "controller_rate_hz", "must be in [1, 10000] Hz");
  if (trajectory != "trapezoidal" && trajectory != "min_snap")
    return invalid(why, "trajectory", "must be trapezoidal or min_snap, got '" + trajectory + "'");
  return true;
}

}  // namespace ooe::sim
