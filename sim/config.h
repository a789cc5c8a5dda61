#pragma once
// Configs of the simulator (renderer, depth noise, vehicle). See common/config.h for conventions.

#include <string>

namespace ooe::sim {

struct DepthNoiseConfig {
  bool enabled = false;  // Off by default: the paper's simulator gives clean depth.
  double sigma_at_1m_m =
      0.002;  // Stereo-like sigma(z) = sigma_at_1m_m * z^2 (RealSense D435-like).
  double dropout_probability = 0.0;  // Probability that a pixel returns no depth.

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "add seeded depth noise");
    v("sigma_at_1m_m", sigma_at_1m_m, "depth noise sigma at 1 m; grows with z^2 [m]");
    v("dropout_probability", dropout_probability, "probability a pixel returns no depth");
  }
};

struct RendererConfig {
  int llvmpipe_threads = 0;  // LP_NUM_THREADS for Mesa's llvmpipe: 0 rasterises on the calling
                             // thread (in trials 25-35 % less render time than 1 worker).
  bool cull_objects_outside_view =
      true;              // Skip drawing objects whose bounds are out of the frustum.
  double ambient = 0.5;  // Ambient share of the Lambert shading (keeps shaded colours detectable).
  // The world is uploaded in square columns of this side [m] (by triangle centroid), each culled
  // against the view on its own: a frame draws the part of the world its frustum reaches (the
  // near pass within the depth range, the far pass within its rectangles). 0: one mesh.
  double world_chunk_m = 5.0;
  // Objects (not the world) are drawn from a vertex-clustered copy with this cell size [m]; 0
  // draws the full mesh. Software rasterising pays per triangle; 3 cm (the default person's
  // 28,800 triangles become 4,400; 6 px at 1 m, far below the 0.2 m map) keeps its shape.
  // Collisions and the ground-truth boxes use the full mesh.
  double object_lod_cell_m = 0.03;
  // Before an object (drawn after the world) is drawn, an occlusion query on its bounding box
  // (inflated 1 cm, nothing written) checks that some of it passes the depth test; a person hidden
  // behind a maze wall then costs 12 triangles instead of ~4,400. The image is unchanged (the box
  // covers the object and lies in front of it); boxes reaching in front of the near plane are not
  // queried.
  bool occlusion_queries = true;

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("llvmpipe_threads", llvmpipe_threads, "llvmpipe worker threads (LP_NUM_THREADS)");
    v("cull_objects_outside_view", cull_objects_outside_view, "skip objects out of the frustum");
    v("ambient", ambient, "ambient share of Lambert shading, in [0, 1]");
    v("world_chunk_m", world_chunk_m,
      "world drawn in columns of this side, culled each [m]; 0 = one");
    v("object_lod_cell_m", object_lod_cell_m,
      "objects drawn vertex-clustered at this cell size [m]; 0 = full mesh");
    v("occlusion_queries", occlusion_queries, "skip objects whose bounding box is hidden");
  }
};

struct VehicleConfig {
  double v_max_m_s = 1.0;             // Max. velocity (Table I).
  double a_max_m_s2 = 1.0;            // Max. acceleration (Table I).
  double yaw_rate_max_rad_s = 1.6;    // Max. yaw rate (Table I).
  double collision_radius_m = 0.4;    // Collision radius (Table I); true collisions use it too.
  double controller_rate_hz = 100.0;  // Rate at which the flown trajectory is sampled.
  std::string trajectory =
      "trapezoidal";  // "trapezoidal" or "min_snap" (Ceres-optimised duration).
  // Brake to rest and plan again when the rest of the segment comes closer to a surface mapped
  // during the flight than collision_radius_m (the runner's check after each map update).
  bool brake_on_blocked_path = true;

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("v_max_m_s", v_max_m_s, "max. velocity [m/s]");
    v("a_max_m_s2", a_max_m_s2, "max. acceleration [m/s^2]");
    v("yaw_rate_max_rad_s", yaw_rate_max_rad_s, "max. yaw rate [rad/s]");
    v("collision_radius_m", collision_radius_m, "vehicle collision sphere radius [m]");
    v("controller_rate_hz", controller_rate_hz, "trajectory sampling rate [Hz]");
    v("trajectory", trajectory, "trajectory generator: trapezoidal | min_snap");
    v("brake_on_blocked_path", brake_on_blocked_path,
      "brake and replan when the segment ahead meets newly mapped geometry");
  }
};

}  // namespace ooe::sim
