#include "ooe/planners/semantic_map_view.h"

namespace ooe::planners {

namespace {
class SemanticMapView : public MapView {
 public:
  explicit SemanticMapView(const mapping::SemanticMap& map) : map_(map), vs_(map.voxelSize()) {}
  double voxelSize() const override { return vs_; }
  VoxelClass voxelClass(const VoxelIndex& index) const override { return map_.voxelClass(index); }
  bool isMapFrontier(const VoxelIndex& index) const override { return map_.isMapFrontier(index); }
  int label(const VoxelIndex& index) const override { return map_.label(index); }
  bool distance(const Eigen::Vector3d& p_W, double* distance_m) const override {
    return map_.distance(p_W, distance_m);
  }
  void voxelClasses(const VoxelIndex& lo, const Eigen::Vector3i& dims,
                    uint8_t* out) const override {
    map_.voxelClasses(lo, dims, out);
  }
  std::vector<VoxelIndex> labelledSurfaceVoxels(double min_confidence) const override {
    std::vector<VoxelIndex> out;
    for (const mapping::LabelledVoxel& v : map_.labelledVoxels())
      if (!v.frontier && v.confidence >= min_confidence) out.push_back(v.index);
    return out;
  }
  std::vector<mapping::LabelledVoxel> labelledVoxels() const override {
    return map_.labelledVoxels();
  }

 private:
  const mapping::SemanticMap& map_;
  double vs_;
};
}  // namespace

std::unique_ptr<MapView> makeSemanticMapView(const mapping::SemanticMap& map) {
  return std::make_unique<SemanticMapView>(map);
}

}  // namespace ooe::planners
