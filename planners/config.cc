#include "ooe/planners/config.h"

#include <algorithm>

#include "ooe/common/config.h"
#include "ooe/planners/parts.h"

namespace ooe::planners {

namespace {

// A part's name (parts.h) must be registered.
bool knownPart(const std::vector<std::string>& names, const std::string& name, const char* key,
               std::string* why) {
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  return invalid(why, key, "must be one of " + known + ", got '" + name + "'");
}

}  // namespace

bool RrtStarConfig::isValid(std::string* why) const {
  if (!knownPart(treeExpansionNames(), expansion, "expansion", why)) return false;
  if (samples_per_step < 1 || samples_per_step > 100000)
    return invalid(why, "samples_per_step", "must be in [1, 100000]");
  if (!(min_edge_length_m >= 0)) return invalid(why, "min_edge_length_m", "must be >= 0");
  if (!(crop_margin_m >= 0 && crop_margin_m <= 100))
    return invalid(why, "crop_margin_m", "must be in [0, 100] m");
  if (!(min_node_distance_m >= 0 && min_node_distance_m <= 100))
    return invalid(why, "min_node_distance_m", "must be in [0, 100] m");
  if (!(rewire_radius_m > 0 && rewire_radius_m <= 100))
    return invalid(why, "rewire_radius_m", "must be in (0, 100] m");
  if (rewire_max_neighbours < 1 || rewire_max_neighbours > 10000)
    return invalid(why, "rewire_max_neighbours", "must be in [1, 10000]");
  if (local_sampling_count < 0 || local_sampling_count > 10000)
    return invalid(why, "local_sampling_count", "must be in [0, 10000]");
  if (!(local_sampling_radius_m > 0 && local_sampling_radius_m <= 100))
    return invalid(why, "local_sampling_radius_m", "must be in (0, 100] m");
  if (!(updating_radius_m >= 0 && updating_radius_m <= 100))
    return invalid(why, "updating_radius_m", "must be in [0, 100] m");
  if (!knownPart(gainFunctionNames(), gain, "gain", why)) return false;
  if (!(object_gain_factor >= 0)) return invalid(why, "object_gain_factor", "must be >= 0");
  if (!knownPart(valueFunctionNames(), value, "value", why)) return false;
  if (!(discount_lambda >= 0)) return invalid(why, "discount_lambda", "must be >= 0");
  if (!knownPart(deadEndPolicyNames(), dead_end, "dead_end", why)) return false;
  return true;
}

bool AeosConfig::isValid(std::string* why) const {
  if (!(aeos_lambda >= 0)) return invalid(why, "aeos_lambda", "must be >= 0");
  if (!(aeos_gamma >= 0)) return invalid(why, "aeos_gamma", "must be >= 0");
  if (!(aeos_tau >= 0)) return invalid(why, "aeos_tau", "must be >= 0");
  if (aeos_n_init < 1) return invalid(why, "aeos_n_init", "must be >= 1");
  if (aeos_n_max < aeos_n_init) return invalid(why, "aeos_n_max", "must be >= aeos_n_init");
  if (aeos_max_samples < aeos_n_max)
    return invalid(why, "aeos_max_samples", "must be >= aeos_n_max");
  return true;
}

bool FrontierExplorerConfig::isValid(std::string* why) const {
  if (frontier_min_cluster_voxels < 1 || frontier_min_cluster_voxels > 1000000)
    return invalid(why, "frontier_min_cluster_voxels", "must be in [1, 1000000]");
  if (!(last_try_esdf_margin_m >= 0 && last_try_esdf_margin_m <= 2))
    return invalid(why, "last_try_esdf_margin_m", "must be in [0, 2] m");
  if (look_around != "full" && look_around != "unknown")
    return invalid(why, "look_around", "must be full or unknown");
  if (!(look_around_min_unknown >= 0 && look_around_min_unknown <= 1e9))
    return invalid(why, "look_around_min_unknown", "must be in [0, 1e9] voxels");
  return true;
}

bool PlannerConfig::isValid(std::string* why) const {
  if (!(v_max_m_s > 0)) return invalid(why, "v_max_m_s", "must be > 0");
  if (!(a_max_m_s2 > 0)) return invalid(why, "a_max_m_s2", "must be > 0");
  if (!(yaw_rate_max_rad_s > 0)) return invalid(why, "yaw_rate_max_rad_s", "must be > 0");
  if (!(collision_radius_m > 0)) return invalid(why, "collision_radius_m", "must be > 0");
  if (!(esdf_margin_m >= 0)) return invalid(why, "esdf_margin_m", "must be >= 0");
  if (!(trail_esdf_margin_m <= 2))
    return invalid(why, "trail_esdf_margin_m", "must be at most 2 m (negative: off)");
  if (!(ceiling_m > floor_m)) return invalid(why, "ceiling_m", "must be above floor_m");
  if (!(clearing_radius_m >= 0 && clearing_radius_m <= 100))
    return invalid(why, "clearing_radius_m", "must be in [0, 100] m");
  if (!(camera_range_m > 0 && camera_range_m <= 100))
    return invalid(why, "camera_range_m", "must be in (0, 100] m");
  if (!(edge_length_m > 0 && edge_length_m <= 100))
    return invalid(why, "edge_length_m", "must be in (0, 100] m");
  if (!(ray_subsampling >= 1)) return invalid(why, "ray_subsampling", "must be >= 1");
  if (!(camera_h_fov_deg > 0 && camera_h_fov_deg <= 360))
    return invalid(why, "camera_h_fov_deg", "must be in (0, 360]");
  if (!(camera_v_fov_deg > 0 && camera_v_fov_deg < 180))
    return invalid(why, "camera_v_fov_deg", "must be in (0, 180)");
  if (camera_width_px < 1) return invalid(why, "camera_width_px", "must be >= 1");
  if (camera_height_px < 1) return invalid(why, "camera_height_px", "must be >= 1");
  if (!(check_step_m >= 0.001 && check_step_m <= 10))
    return invalid(why, "check_step_m", "must be in [0.001, 10] m");
  if (yaw_directions < 1 || yaw_directions > 360)
    return invalid(why, "yaw_directions", "must be in [1, 360]");
  if (!(object_clearance_m >= 0 && object_clearance_m < 100))
    return invalid(why, "object_clearance_m", "must be in [0, 100)");
  if (!(object_clearance_min_confidence >= 0 && object_clearance_min_confidence <= 1))
    return invalid(why, "object_clearance_min_confidence", "must be in [0, 1]");
  if (!(frontier_lattice_m >= 0.05 && frontier_lattice_m <= 5))
    return invalid(why, "frontier_lattice_m", "must be in [0.05, 5]");
  if (!(frontier_view_distance_m > 0 && frontier_view_distance_m <= 100))
    return invalid(why, "frontier_view_distance_m", "must be in (0, 100]");
  if (frontier_max_candidates < 1) return invalid(why, "frontier_max_candidates", "must be >= 1");
  if (!(frontier_min_gain > 0)) return invalid(why, "frontier_min_gain", "must be > 0");
  if (!(frontier_blacklist_radius_m >= 0 && frontier_blacklist_radius_m <= 100))
    return invalid(why, "frontier_blacklist_radius_m", "must be in [0, 100]");
  if (!sectionsValid(params, why)) return false;
  const auto ours = params.find("ours");
  if (ours != params.end() && ours->second.has("min_edge_length_m") &&
      !(ours->second.getDouble("min_edge_length_m") < edge_length_m))
    return invalid(why, "ours.min_edge_length_m", "must be below edge_length_m");
  return true;
}

}  // namespace ooe::planners
