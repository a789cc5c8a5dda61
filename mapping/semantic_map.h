#pragma once
// The semantic volumetric map (paper §III-C; docs/mapping.md): Voxblox-style TSDF + incremental
// ESDF over hashed voxel blocks, plus a semantic layer (label, confidence, object direction) filled
// by the Wavefront Raycast (Algorithm 1).
//
// Other modules see only this header, config.h and ply.h (the planners through
// planners/map_view.h, the runner, the analysis); the layers behind them are private to mapping/
// (map_impl.h).
//
// Voxel classes (see voxelClass()):
//   unknown  : TSDF weight <= epsilon (never observed);
//   occupied : observed and TSDF distance <= half a voxel (definition documented in the .cc);
//   free     : observed and not occupied.
// Surface voxel: occupied with at least one free 26-neighbour. Map-frontier voxel: unknown with at
// least one free 26-neighbour (paper §III-C).
//
// Choices, used everywhere in this module:
//  - Layout: blocks of n^3 voxels (n = voxels_per_side) in one hash map keyed by block index; each
//    block holds the TSDF, ESDF and (allocated on first label) semantic layer as flat arrays in the
//    same voxel order. Blocks are never freed while the map lives. Queries cache the last block
//    (thread_local, so concurrent const queries from several threads are safe).
//  - Occupied: observed (weight > 1e-4) and TSDF distance d <= +r/2 (r = voxel size): the voxel
//    holding the zero crossing and every observed voxel behind it (inside the truncation band).
//  - TSDF: projective distance along the ray, weighted running average, clamped to +-truncation
//    (truncation_voxels * r), weight capped at max_weight, weight 1/z^2 (z = depth of the pixel) or
//    1, linear drop-off for d < -r down to 0 at -truncation. Integrator "fast": sampled pixels are
//    cast from truncation behind the surface back to the camera and stop at the first voxel already
//    updated in this scan (a stamp grid around the camera); "merged": sampled pixels whose end
//    point lies in the same voxel are bundled (mean point, summed weight) into one ray cast to the
//    camera. Pixels are sampled every pixel_stride pixels (auto: the largest stride whose rays are
//    still < r/2 apart at the camera's range). No-return pixels (depth 0) carve free space up to
//    range_m when carve_no_return is set (the default; off, they leave space unknown).
//  - ESDF: incremental (Voxblox-style) from the voxels the TSDF updated since the last update
//    (esdf_update = on_demand, the default: queued by integrate(), processed at the next ESDF
//    read, thread-safe for concurrent const readers; every_frame: inside integrate()): fixed band
//    |d| <= esdf_fixed_band_voxels * r copies the TSDF; raise (reset of the parent subtree) and
//    lower (bucketed label-correcting queue) wavefronts over 26 neighbours, quasi-Euclidean steps
//    r, sqrt2 r, sqrt3 r (at most 11.5 % longer than the straight line), up to
//    esdf_max_distance_m. Sources: band voxels (value |TSDF|) and, where a band voxel and a
//    neighbour outside the band have opposite signs (the TSDF jumps across the surface, e.g.
//    -0.19 -> +0.49 at a grazing view), half the step for the outside one. Band voxels relay a
//    smaller path value than their own, so the band does not block shortest paths. Positive
//    (free) and negative (inside) sides otherwise propagate separately. Only observed voxels carry
//    an ESDF value. rebuildEsdf() computes the same field from scratch (the tests compare the two).
//    distance() is the nearest voxel's value; gradient() central differences (one-sided where a
//    neighbour is unobserved), normalised.
//  - Eq. (2): the paper writes g_c . g_w < g_TH, which keeps *dissimilar* normals and would
//    propagate through the floor; its stated intent is "similar gradient". gradient_test =
//    "similar" (default) uses g_c . g_w >= g_TH; "as_written" uses the paper's literal '<'. Tests
//    check both on a box standing on a floor.
//  - Labels: one label per voxel (class_id + 1). Same class: conf += alpha (conf_det - conf). Other
//    class: the new detection replaces label, confidence and direction when conf_det > conf, else
//    the voxel is left unchanged. Labelling stores c_m - x_W and whether the voxel was a
//    map-frontier.
//  - Map growth (Fig. 2), after every integrate(): a labelled surface voxel that became free is
//    reset; a labelled frontier voxel that became occupied stays (it is now on the mapped object,
//    flagged surface); one that became free (or lost its free neighbours) is projected along its
//    stored direction, up to frontier_projection_max_m, onto the first surface or map-frontier
//    voxel, which inherits label, confidence and direction when it is unlabelled; then the old
//    voxel is reset.
//  - Checkpoint: magic "OOEMAP\r\n", version, voxel size, block size, config, then a zlib stream of
//    the TSDF blocks (sorted; version 2: observed voxels only, byte-planar floats) and the labelled
//    voxels, with a CRC-32. The ESDF is not stored: a loaded map rebuilds it (rebuildEsdf()) at its
//    first ESDF read.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ooe/common/detection_types.h"
#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/common/status.h"
#include "ooe/mapping/config.h"

namespace ooe::mapping {

using VoxelIndex = Eigen::Vector3i;  // Global integer voxel index: floor(p / voxel_size).

enum class VoxelClass : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

// A labelled voxel as the analysis and the figures see it.
struct LabelledVoxel {
  VoxelIndex index;
  Eigen::Vector3d center_W;
  int class_id = 0;
  float confidence = 0;
  bool frontier = false;  // True: a labelled map-frontier voxel; false: a labelled surface voxel.
  Eigen::Vector3d direction_W = Eigen::Vector3d::Zero();  // c_m - x(t_det) (Fig. 2).
  // x(t_det), the detection ray's start (Fig. 2 moves a label along the ray, so it may lie off
  // center_W - direction_W); unset: center_W - direction_W.
  std::optional<Eigen::Vector3d> origin_W;
  int detections = 0;  // Detections that labelled or updated it (0: not recorded, old file).
  double first_s = -1, last_s = -1;  // Simulated time of its first / last labelling; -1 unknown.
};

// What a label() call found for one voxel.
struct VoxelLabel {
  int label = 0;  // class_id + 1, 0 unlabelled.
  float confidence = 0;
  Eigen::Vector3d direction_W = Eigen::Vector3d::Zero();  // c_m - x(t_det).
  bool frontier = false;  // Labelled as map-frontier voxel (else surface).
};

struct IntegrateStats {
  int pixel_stride = 1;         // Pixel sub-sampling used.
  int rays_cast = 0;            // Rays actually traversed.
  int voxels_updated = 0;       // TSDF voxel updates this frame.
  int voxels_projected = 0;     // Projective integrator: voxels projected into the image.
  int esdf_voxels_changed = 0;  // ESDF voxels lowered or raised in this call (every_frame only).
  int labels_moved = 0;         // Fig. 2 frontier labels projected.
  int labels_reset = 0;         // Labelled voxels reset.
  double tsdf_ms = 0, esdf_ms = 0, labels_ms = 0;  // Wall time of the three stages (esdf_ms:
                                                   // every_frame; see esdfUpdateStats()).
};

// Work of the incremental ESDF since the map was made (with esdf_update = on_demand it runs when
// the ESDF is read, not inside integrate()).
struct EsdfUpdateStats {
  int64_t updates = 0;         // Incremental updates run.
  int64_t voxels_queued = 0;   // Voxels processed (each once per update).
  int64_t voxels_changed = 0;  // ESDF voxels lowered or raised.
  double ms = 0;               // Wall time of the updates.
};

struct LabelStats {
  int detections_used = 0;     // Detections whose ray found a v_center.
  int detections_dropped = 0;  // No surface / frontier voxel within range.
  int voxels_labelled = 0;     // Voxels labelled or updated this call.
};

class SemanticMap {
 public:
  explicit SemanticMap(const MapConfig& config);
  ~SemanticMap();
  SemanticMap(SemanticMap&&) noexcept;
  SemanticMap& operator=(SemanticMap&&) noexcept;

  const MapConfig& config() const;
  double voxelSize() const;

  // TSDF integration of the frame's depth at T_W_C, then the incremental ESDF update (queued until
  // the next ESDF read with esdf_update = on_demand), then the Fig. 2 re-projection of labelled
  // map-frontier voxels that stopped being frontier.
  void integrate(const Frame& frame);
  // Wavefront Raycast (Algorithm 1) for each detection seen from camera pose T_W_C while the
  // vehicle was at x_W (the direction vector stored is c_m - x_W) at simulated time t_s (stored
  // as each voxel's first / last labelling time; < 0: not recorded). depth_m: the frame's depth
  // image (the camera's size), read by MapConfig::wavefront_depth_gate (nullptr: the gate is off).
  LabelStats label(const Detections& detections, const PinholeCamera& camera,
                   const Transformation& T_W_C, const Eigen::Vector3d& x_W, double t_s = -1.0,
                   const DepthImage* depth_m = nullptr);
  // Where labels may go when MapConfig::label_in_region is set (the runner passes the exploration
  // bounds, from the floor to the camera's reach above the flight ceiling). Not saved in
  // checkpoints: it limits labelling, not what a map holds.
  void setLabelRegion(const Region& region_W);

  // Queries.
  VoxelIndex indexOf(const Eigen::Vector3d& p_W) const;
  Eigen::Vector3d centerOf(const VoxelIndex& index) const;
  VoxelClass voxelClass(const VoxelIndex& index) const;
  VoxelClass voxelClass(const Eigen::Vector3d& p_W) const { return voxelClass(indexOf(p_W)); }
  bool isSurface(const VoxelIndex& index) const;
  bool isMapFrontier(const VoxelIndex& index) const;
  // Label of a voxel: class_id + 1, or 0 when unlabelled.
  int label(const VoxelIndex& index) const;
  // ESDF distance [m] at p (trilinear or nearest voxel); false if unobserved / outside the ESDF.
  bool distance(const Eigen::Vector3d& p_W, double* distance_m) const;
  // Normalised ESDF gradient at p; false where it cannot be computed.
  bool gradient(const Eigen::Vector3d& p_W, Eigen::Vector3d* gradient) const;
  // Number of voxels of class class_id labelled (surface or frontier) whose centre lies in box
  // (the paper's "found" test: >= n_vox in the ground-truth box).
  int countLabelled(const AlignedBox& box_W, int class_id) const;
  std::vector<LabelledVoxel> labelledVoxels() const;
  // Centres of occupied voxels (for figures and PLY export).
  std::vector<Eigen::Vector3d> occupiedVoxelCenters() const;
  size_t numBlocks() const;
  size_t memoryBytes() const;

  // Per-voxel access to the layers, control of the ESDF update, statistics (used by the runner,
  // the planners' map view, tests and benchmarks).
  // TSDF of a voxel; false when unobserved.
  bool tsdf(const VoxelIndex& index, double* distance_m, double* weight) const;
  // ESDF value stored in a voxel; false when it carries none.
  bool esdfDistance(const VoxelIndex& index, double* distance_m) const;
  // Semantic data of a voxel; false when unlabelled.
  bool voxelLabel(const VoxelIndex& index, VoxelLabel* out) const;
  // Recomputes the whole ESDF from the TSDF (batch), discarding the incremental state.
  void rebuildEsdf();
  // Brings the ESDF up to date with the TSDF now (esdf_update = on_demand: the ESDF reads do it
  // themselves; calling it first puts the cost where a caller wants it measured).
  void updateEsdf();
  // True when TSDF changes wait for the ESDF.
  bool esdfPending() const;
  const EsdfUpdateStats& esdfUpdateStats() const;
  // voxelClass() of every voxel of the box lo .. lo + dims - 1, x fastest then y then z, into out
  // (dims.prod() bytes, VoxelClass values): a block at a time, for callers that scan a region.
  void voxelClasses(const VoxelIndex& lo, const Eigen::Vector3i& dims, uint8_t* out) const;
  // Indices of all observed voxels, sorted (z, y, x) — for tests and analysis.
  std::vector<VoxelIndex> observedVoxels() const;
  const IntegrateStats& lastIntegrateStats() const;
  // Pixel stride integrate() uses for this camera.
  int pixelStride(const PinholeCamera& camera) const;

  // Checkpoints (a trial saves one every checkpoint_period_s, 30 s as in paper §IV-A): versioned,
  // compressed binary file, format in checkpoint.cc. Written atomically.
  Status save(const std::string& path) const;
  // Throws InputError naming the file for a corrupt, truncated or future-version file.
  static SemanticMap load(const std::string& path);
  // Only the labelled voxels of a checkpoint, as labelledVoxels() lists them (same checks as
  // load(), no TSDF built): what the analysis counts, several times faster than load().
  static std::vector<LabelledVoxel> loadLabelledVoxels(const std::string& path);

 private:
  // load() and loadLabelledVoxels(): with labels_only, fills it and builds no blocks (both check
  // the whole file alike).
  static SemanticMap read(const std::string& path, std::vector<LabelledVoxel>* labels_only);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ooe::mapping
