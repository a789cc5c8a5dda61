#pragma once
// Config of the semantic volumetric map (paper §III-C, Table I and II). Conventions:
// common/config.h.

#include <string>

namespace ooe::mapping {

// Size of the fixed pattern MapConfig::wavefront_seed_pixels draws from.
inline constexpr int kMaxWavefrontSeedPixels = 9;

struct MapConfig {
  double voxel_size_m = 0.2;       // Voxel size r (Table I), in [0.01, 5] m.
  int voxels_per_side = 16;        // Block edge in voxels (power of two; Voxblox uses 16).
  double truncation_voxels = 3.0;  // TSDF truncation distance, in voxels.
  double max_weight = 10000.0;     // TSDF weight cap.
  // TSDF integrator: "projective" (voxel-centric), "fast" or "merged" (ray casters);
  // docs/mapping.md.
  std::string integrator = "projective";
  // Pixels with no return clear space up to max range (voxblox allow_clear): on by default, since
  // in the simulator (and a stereo camera in the open) no return means nothing within range;
  // without it corridors longer than the camera range are never carved and the planner sees no free
  // space.
  bool carve_no_return = true;
  // Projective integrator: a voxel whose cube reaches into the frustum but whose centre does not
  // reads the border pixel nearest its projection; that pixel's ray passes up to a voxel from the
  // centre, and where it grazes a wall whose face halves the voxel it sees past the wall and
  // carves it (docs/mapping.md). When > 0, such a voxel is updated only where the ray passes within
  // this distance of its centre [m]; 0 = always (the default).
  double border_ray_max_offset_m = 0.0;
  // Projective integrator: a border-pixel update that would clear space (sdf > r/2) leaves a
  // voxel whose TSDF reads occupied as it is; only views of the voxel's centre clear it. The
  // border ray may graze the surface the voxel holds (above), but it also corrects voxels beside a
  // wall that a first view read occupied: with the rule walls map thicker (docs/mapping.md).
  bool border_keeps_occupied = false;
  double esdf_max_distance_m = 2.0;          // ESDF propagation limit.
  double gradient_threshold = 0.4;           // g_TH of eq. (2) (Table II).
  double confidence_alpha = 0.4;             // Confidence update factor alpha (Table II).
  std::string weighting = "inverse_square";  // TSDF ray weight: inverse_square (1/z^2) | constant.
  int max_ray_collisions = 2;  // Fast integrator: stop after this many stamped voxels in a row.
  int pixel_stride = 0;  // Ray casters: every k-th pixel in u and v; 0: auto from r, f, range.
  // ESDF copies the TSDF where |d| <= this many voxels. Two, not one: with one, the free-side voxel
  // next to a wall can lie just outside the band (its centre up to a voxel from the surface) and
  // then no positive site exists near the wall: free voxels read the distance to a farther surface.
  double esdf_fixed_band_voxels = 2.0;
  double esdf_min_diff_m = 0.01;  // Band changes smaller than this do not update the ESDF.
  // When the ESDF catches up with the TSDF: "on_demand" (default) queues the voxels each
  // integrate() updated and processes them all at the next ESDF read (distance(), gradient(),
  // esdfDistance(), a label() with detections, updateEsdf()), as Voxblox updates its ESDF at a
  // lower rate than its TSDF; "every_frame" updates it inside integrate(). Same field either way,
  // up to esdf_min_diff_m (a band change is compared with the value at the last update).
  std::string esdf_update = "on_demand";
  std::string gradient_test = "similar";    // Eq. (2): similar (g_c.g_w >= g_TH) | as_written (<).
  double frontier_projection_max_m = 10.0;  // Fig. 2: how far a frontier label is projected [m].
  // Fig. 2 moves a frontier label along its detection's own ray, from x(t_det) (true), or along a
  // line through the voxel's centre with the ray's direction (false: the behaviour the paper's
  // results here were made with). From a voxel's centre the first voxel crossed is the neighbour
  // on the direction's largest axis, so a label the growing map moves voxel by voxel walks along
  // that axis, away from the ray (docs/mapping.md, "Moving labels along their ray").
  bool frontier_projection_along_ray = false;
  int wavefront_max_voxels = 20000;  // Safety cap on the voxels one detection's BFS may label.
  // Label hygiene (docs/mapping.md); the defaults are the paper's Algorithm 1.
  // Label only voxels inside the region the runner sets (SemanticMap::setLabelRegion: the bounds,
  // from the floor up to where the camera sees from the flight ceiling): a label the planners'
  // gain rays never reach, above the bounds or under the floor, steers nowhere.
  bool label_in_region = false;
  // Pixels of the box tried for v_center: 1 = the box centre only (the paper); more adds points
  // of a fixed pattern along the box's centre lines, and the hit nearest the camera wins (a centre
  // ray that passes a thin body or a gap between legs would label the wall behind).
  int wavefront_seed_pixels = 1;
  // With the frame's depth given to label(): a seed ray skips the voxels its own pixel saw past
  // (nearer than that pixel's depth less the truncation distance; all within range for a pixel
  // with no return). The map's voxels inflate geometry by up to a voxel, so the ray from a person
  // beyond the depth range grazes a block's corner that the pixel saw past, and the paper's ray
  // labels that corner instead of the frontier toward the person.
  bool wavefront_depth_gate = false;

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("voxel_size_m", voxel_size_m, "voxel size r [m]");
    v("voxels_per_side", voxels_per_side, "block edge length in voxels (power of two)");
    v("truncation_voxels", truncation_voxels, "TSDF truncation distance [voxels]");
    v("max_weight", max_weight, "TSDF weight cap");
    v("integrator", integrator, "TSDF integrator: projective | fast | merged");
    v("carve_no_return", carve_no_return, "no-return pixels clear space up to range");
    v("border_ray_max_offset_m", border_ray_max_offset_m,
      "projective: a voxel off the image reads a border pixel whose ray passes this close [m]; "
      "0 = any");
    v("border_keeps_occupied", border_keeps_occupied,
      "projective: a border-pixel ray clears no voxel that reads occupied");
    v("esdf_max_distance_m", esdf_max_distance_m, "ESDF propagation limit [m]");
    v("gradient_threshold", gradient_threshold, "g_TH, eq. (2)");
    v("confidence_alpha", confidence_alpha, "confidence update factor alpha");
    v("weighting", weighting, "TSDF ray weight: inverse_square | constant");
    v("max_ray_collisions", max_ray_collisions,
      "fast integrator: stop after N updated voxels in a row");
    v("pixel_stride", pixel_stride, "ray casters: integrate every k-th pixel; 0 = auto");
    v("esdf_fixed_band_voxels", esdf_fixed_band_voxels, "ESDF fixed band half-width [voxels]");
    v("esdf_min_diff_m", esdf_min_diff_m, "smallest TSDF change that updates the ESDF band [m]");
    v("esdf_update", esdf_update, "ESDF update: on_demand (at the next read) | every_frame");
    v("gradient_test", gradient_test, "eq. (2) test: similar | as_written");
    v("frontier_projection_max_m", frontier_projection_max_m,
      "max projection distance of frontier labels [m]");
    v("frontier_projection_along_ray", frontier_projection_along_ray,
      "move frontier labels along their detection ray, not a line through the voxel centre");
    v("wavefront_max_voxels", wavefront_max_voxels, "cap on voxels labelled per detection");
    v("label_in_region", label_in_region,
      "label only inside the bounds, floor to the camera's reach over the ceiling (false: paper)");
    v("wavefront_seed_pixels", wavefront_seed_pixels,
      "box pixels tried for v_center, nearest hit wins (1: the centre, the paper)");
    v("wavefront_depth_gate", wavefront_depth_gate,
      "seed rays skip voxels their pixel's depth saw past (false: the paper)");
  }
};

}  // namespace ooe::mapping
