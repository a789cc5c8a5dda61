#pragma once
// A dense voxel grid implementing MapView: the planners' unit tests and benchmark build worlds on
// it without the TSDF pipeline. Classes and labels are set directly; map-frontier is derived
// exactly as mapping/semantic_map.h defines it (unknown with a free 26-neighbour); the ESDF is the
// Euclidean distance from a voxel's centre to the nearest occupied voxel centre (as Voxblox's ESDF
// between voxel centres), capped at max_distance_m, defined only at observed voxels.

#include <map>
#include <vector>

#include "ooe/planners/map_view.h"

namespace ooe::planners {

class DenseGridMap : public MapView {
 public:
  // Grid covering [origin, origin + dims * voxel_size); everything starts unknown.
  DenseGridMap(const Eigen::Vector3d& origin_W, const Eigen::Vector3i& dims, double voxel_size_m,
               double max_distance_m = 2.0);

  // Sets every voxel whose centre lies in box to `cls` (and clears its label).
  void fillBox(const AlignedBox& box_W, VoxelClass cls);
  void setClass(const VoxelIndex& index, VoxelClass cls);
  // direction_W: the object direction c_m - x(t_det) a map-frontier label carries (Fig. 2).
  void setLabel(const VoxelIndex& index, int label, float confidence = 1.0f,
                const Eigen::Vector3d& direction_W = Eigen::Vector3d::Zero());
  // Recomputes the ESDF; call after edits and before planning.
  void updateEsdf();

  double voxelSize() const override { return voxel_size_; }
  VoxelClass voxelClass(const VoxelIndex& index) const override;
  bool isMapFrontier(const VoxelIndex& index) const override;
  int label(const VoxelIndex& index) const override;
  bool distance(const Eigen::Vector3d& p_W, double* distance_m) const override;
  // Labelled occupied voxels of at least that confidence.
  std::vector<VoxelIndex> labelledSurfaceVoxels(double min_confidence) const override;
  // Every labelled voxel, index order: frontier when it is a map-frontier voxel, one detection,
  // no times.
  std::vector<mapping::LabelledVoxel> labelledVoxels() const override;

  const Eigen::Vector3i& dims() const { return dims_; }
  bool inGrid(const VoxelIndex& index) const;

 private:
  size_t linear(const VoxelIndex& local) const {
    return (static_cast<size_t>(local.z()) * dims_.y() + local.y()) * dims_.x() + local.x();
  }
  VoxelIndex origin_index_;
  Eigen::Vector3i dims_;
  double voxel_size_;
  double max_distance_;
  std::vector<uint8_t> cls_;
  std::vector<int> label_;
  std::vector<float> confidence_;
  std::vector<float> esdf_;
  std::map<size_t, Eigen::Vector3d> direction_;  // Of labels given one, by linear index.
};

}  // namespace ooe::planners
