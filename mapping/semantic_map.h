#pragma once
// The semantic volumetric map (paper §III-C; spec/mapping.md): Voxblox-style TSDF + incremental ESDF
// over hashed voxel blocks, plus a semantic layer (label, confidence, object direction) filled by the
// Wavefront Raycast (Algorithm 1).
//
// CONTRACT (written by the lead before implementation; the mapping issue fills it in and may add):
// other modules (planners, runner, analysis) rely on exactly these declarations.
//
// Voxel classes (see voxelClass()):
//   unknown  : TSDF weight <= epsilon (never observed);
//   occupied : observed and TSDF distance <= half a voxel (definition documented in the .cc);
//   free     : observed and not occupied.
// Surface voxel: occupied with at least one free 26-neighbour. Map-frontier voxel: unknown with at
// least one free 26-neighbour (paper §III-C).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/detection_types.h"
#include "common/frame.h"
#include "common/geometry.h"
#include "common/status.h"
#include "mapping/config.h"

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
};

struct LabelStats {
  int detections_used = 0;      // Detections whose ray found a v_center.
  int detections_dropped = 0;   // No surface / frontier voxel within range.
  int voxels_labelled = 0;      // Voxels labelled or updated this call.
};

class SemanticMap {
 public:
  explicit SemanticMap(const MapConfig& config);
  ~SemanticMap();
  SemanticMap(SemanticMap&&) noexcept;
  SemanticMap& operator=(SemanticMap&&) noexcept;

  const MapConfig& config() const;
  double voxelSize() const;

  // TSDF integration of the frame's depth at T_W_C, then the incremental ESDF update, then the
  // Fig. 2 re-projection of labelled map-frontier voxels that stopped being frontier.
  void integrate(const Frame& frame);
  // Wavefront Raycast (Algorithm 1) for each detection seen from camera pose T_W_C while the vehicle
  // was at x_W (the direction vector stored is c_m - x_W).
  LabelStats label(const Detections& detections, const PinholeCamera& camera,
                   const Transformation& T_W_C, const Eigen::Vector3d& x_W);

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

  // Checkpoints: versioned, compressed binary file (issue 4 item 7). Written atomically.
  Status save(const std::string& path) const;
  // Throws InputError naming the file for a corrupt, truncated or future-version file.
  static SemanticMap load(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ooe::mapping
