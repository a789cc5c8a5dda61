#pragma once
// Config of the semantic volumetric map (paper §III-C, Table I and II). Conventions: common/config.h.

#include <string>

namespace ooe::mapping {

struct MapConfig {
  double voxel_size_m = 0.2;         // Voxel size r (Table I).
  int voxels_per_side = 16;          // Block edge in voxels (power of two; Voxblox uses 16).
  double truncation_voxels = 3.0;    // TSDF truncation distance, in voxels.
  double max_weight = 10000.0;       // TSDF weight cap.
  std::string integrator = "fast";   // "fast" or "merged" TSDF integrator.
  bool carve_no_return = false;      // Pixels with no return clear space up to max range.
  double esdf_max_distance_m = 2.0;  // ESDF propagation limit.
  double gradient_threshold = 0.4;   // g_TH of eq. (2) (Table II).
  double confidence_alpha = 0.4;     // Confidence update factor alpha (Table II).

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("voxel_size_m", voxel_size_m, "voxel size r [m]");
    v("voxels_per_side", voxels_per_side, "block edge length in voxels (power of two)");
    v("truncation_voxels", truncation_voxels, "TSDF truncation distance [voxels]");
    v("max_weight", max_weight, "TSDF weight cap");
    v("integrator", integrator, "TSDF integrator: fast | merged");
    v("carve_no_return", carve_no_return, "no-return pixels clear space up to range");
    v("esdf_max_distance_m", esdf_max_distance_m, "ESDF propagation limit [m]");
    v("gradient_threshold", gradient_threshold, "g_TH, eq. (2)");
    v("confidence_alpha", confidence_alpha, "confidence update factor alpha");
  }
};

}  // namespace ooe::mapping
