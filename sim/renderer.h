#pragma once
// Headless RGB-D + instance-id renderer on OSMesa (Mesa's llvmpipe: no display, no GPU).
//
// One off-screen GL 3.3 core context per Renderer (one per trial). Meshes are uploaded once into
// static indexed buffers; each render() draws them into an off-screen framebuffer with two colour
// attachments (RGBA8 Lambert-shaded colour, R16UI flat instance ids, no lighting, no blending)
// and a 32-bit float depth buffer (24-bit mantissa, i.e. at least the precision of a 24-bit
// depth buffer), then reads them back (colour and ids when requested: RenderChannels) and flips
// them to row 0 = top.
//
// Geometry of the image: the GL projection is built from PinholeCamera's K (non-square fx, fy,
// principal point, pixel centres at i + 0.5 as in common/camera.h), so a pixel's depth
// back-projected with K is the rasterised surface point. Depth is metric z along the optical axis,
// recovered exactly from the window depth d: z = n f / (f - d (f - n)) with n = camera near_m and
// f the frame's far plane; pixels beyond range_m, nearer than near_m or background are 0. The far
// plane (common/camera.h, sensor model) is camera visible_range_m, or by default just beyond the
// scene corner farthest from the camera: colour and instance ids see to the end of the world while
// depth stops at range_m (a float depth buffer: z stays exact to ~1e-5 relative at any f / n).
// Back-face culling is on: meshes must wind CCW seen from outside (sim/mesh.h). Objects (every mesh
// but the world) are uploaded vertex-clustered at RendererConfig::object_lod_cell_m (sim/mesh.h
// clusterVertices): what the camera sees of a person differs from its full mesh by less than a
// cell; collision checks and ground-truth boxes use the full mesh.
//
// Threads: llvmpipe reads LP_NUM_THREADS once, when the first context of the process is created;
// RendererConfig::llvmpipe_threads sets it then (later renderers asking for a different value log a
// warning and share the first value). Default 0: rasterise on the calling thread (1 = one worker
// thread). Either way a trial uses about one core, so parallel trials (one process or thread each)
// do not oversubscribe the machine the way llvmpipe's default (one thread per CPU, per context)
// would. 0 because a worker thread buys nothing once rendering is interleaved with mapping and
// planning (bench_sim --threads N measures it; docs/results.md has the figures).

#include <cstddef>  // common/image.h uses size_t without including it.
#include <cstdint>
#include <memory>
#include <vector>

#include "ooe/common/camera.h"
#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/common/image.h"
#include "ooe/sim/config.h"
#include "ooe/sim/mesh.h"

namespace ooe::sim {

struct SceneMesh {
  TriangleMesh mesh_W;       // World-frame mesh, CCW from outside.
  uint16_t instance_id = 1;  // Written to the id image: 1 world, instanceIdOfObject(k) object k.
  Rgb8 color;                // Base colour, Lambert-shaded in the RGB image.
};

struct Scene {
  std::vector<SceneMesh> meshes;
};

// Which images render() produces besides depth. Without rgb no fragment is shaded and the colour
// buffer is neither cleared nor read back (a trial whose detector reads only the instance ids
// skips it: Detector::usesRgb()).
//
// distant_world (ids only; ignored with rgb): false draws the world beyond the depth range only
// where an object reaching beyond it may be seen (the image rectangle of its bounds), so a frame
// without a distant object rasterises what it did before colour and ids saw farther than depth.
// Object pixels, and every pixel with depth, are the same as with true (depth to float rounding,
// ~1e-5 m); world pixels beyond the depth range elsewhere read background. What a detector that
// reads only object ids needs (the trial sets it for the ground-truth detector).
struct RenderChannels {
  bool rgb = true;            // Lambert-shaded colour image.
  bool instance_ids = true;   // Instance id image.
  bool distant_world = true;  // See above.
  // With distant_world = false: objects whose bounds lie wholly beyond this depth [m] are not
  // drawn again beyond the depth range (0: no limit); a detector that never reports them (its
  // maxDistanceM()) loses nothing, and the far pass is skipped where only they would need it.
  double distant_objects_max_m = 0.0;
};

// Statistics of the last render() call.
struct RenderStats {
  int meshes_drawn = 0;  // Meshes whose bounds intersect the view frustum.
  int64_t triangles_drawn =
      0;                     // Triangles submitted to GL (bounding boxes of queries not counted).
  int objects_occluded = 0;  // Objects in the frustum skipped by their occlusion query.
  double far_plane_m = 0;    // Far plane of the frame: how far colour and ids reached.
  int far_pass_pixels = 0;   // distant_world = false: pixels drawn again beyond the depth range.
};

class Renderer {
 public:
  // Creates the context and uploads the scene. Throws ooe::InputError for an invalid config and
  // std::runtime_error when OSMesa cannot create a context or GL setup fails.
  Renderer(const Scene& scene, const CameraConfig& camera, const RendererConfig& config);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders from camera pose T_W_C (optical frame): fills depth_m, T_W_C, camera and the
  // requested channels, rgb and instance_ids (left empty when not requested); time_s is left 0
  // for the caller.
  Frame render(const Transformation& T_W_C, RenderChannels channels = {});
  // Same, reusing the images already in *frame (no allocation when the size matches).
  void render(const Transformation& T_W_C, Frame* frame, RenderChannels channels = {});

  const PinholeCamera& camera() const;
  const RenderStats& lastStats() const;
  // The LP_NUM_THREADS value llvmpipe runs with in this process (set by the first renderer).
  static int llvmpipeThreadsInUse();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Builds the render scene of a world: world mesh with instance id 1, then one SceneMesh per object.
Scene makeScene(const TriangleMesh& world_W, Rgb8 world_color,
                const std::vector<std::pair<TriangleMesh, Rgb8>>& objects_W);

}  // namespace ooe::sim
