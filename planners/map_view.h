#pragma once
// The planners' narrow view of the map: voxel classes, map-frontier voxels, labels and the ESDF
// distance. The algorithms are written against this interface so they can be tested on a dense
// grid (grid_map.h) and run on the real mapping::SemanticMap through SemanticMapView
// (semantic_map_view.h). Index convention as in mapping/semantic_map.h: index = floor(p /
// voxel_size), centre = (index + 0.5) * voxel_size.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/mapping/semantic_map.h"

namespace ooe::planners {

using mapping::VoxelClass;
using mapping::VoxelIndex;

class MapView {
 public:
  virtual ~MapView() = default;
  virtual double voxelSize() const = 0;
  virtual VoxelClass voxelClass(const VoxelIndex& index) const = 0;
  // Unknown voxel with at least one free 26-neighbour.
  virtual bool isMapFrontier(const VoxelIndex& index) const = 0;
  // class_id + 1, or 0 when unlabelled.
  virtual int label(const VoxelIndex& index) const = 0;
  // ESDF distance [m] at p; false where unobserved / outside the ESDF.
  virtual bool distance(const Eigen::Vector3d& p_W, double* distance_m) const = 0;
  // voxelClass() of every voxel of the box lo .. lo + dims - 1 (x fastest, then y, then z) into
  // out (dims.prod() bytes); a view may read its storage a block at a time.
  virtual void voxelClasses(const VoxelIndex& lo, const Eigen::Vector3i& dims, uint8_t* out) const {
    size_t i = 0;
    for (int z = 0; z < dims.z(); ++z)
      for (int y = 0; y < dims.y(); ++y)
        for (int x = 0; x < dims.x(); ++x)
          out[i++] = static_cast<uint8_t>(voxelClass(lo + VoxelIndex(x, y, z)));
  }
  // Labelled voxels on mapped surfaces (not map-frontier) whose confidence is at least
  // min_confidence: objects of interest the vehicle keeps PlannerConfig::object_clearance_m from. A
  // view that cannot list them returns none.
  virtual std::vector<VoxelIndex> labelledSurfaceVoxels(double min_confidence) const {
    (void)min_confidence;
    return {};
  }

  // Every labelled voxel with its semantic data (SemanticMap::labelledVoxels()), for object
  // hypotheses (mapping/object_hypotheses.h). A view that cannot list them returns none.
  virtual std::vector<mapping::LabelledVoxel> labelledVoxels() const { return {}; }

  VoxelIndex indexOf(const Eigen::Vector3d& p_W) const {
    const double inv = 1.0 / voxelSize();
    return VoxelIndex(static_cast<int>(std::floor(p_W.x() * inv)),
                      static_cast<int>(std::floor(p_W.y() * inv)),
                      static_cast<int>(std::floor(p_W.z() * inv)));
  }
  Eigen::Vector3d centerOf(const VoxelIndex& index) const {
    return (index.cast<double>().array() + 0.5).matrix() * voxelSize();
  }
};

// What a gain evaluation needs of one voxel, in one byte (see CachedMapView).
struct VoxelInfo {
  VoxelClass cls = VoxelClass::kUnknown;
  bool labelled = false;           // label() > 0.
  bool labelled_frontier = false;  // labelled and map-frontier (eq. 4 counts these).
};

// Per-planning-step memo over the exploration bounds: a visibility cast asks the same voxels many
// times (overlapping frusta of nearby nodes); the real map answers each from a hash of blocks.
// Valid for one plan() call (beginStep() invalidates in O(1) by bumping a stamp).
class CachedMapView {
 public:
  CachedMapView() = default;
  // Sizes the memo to the voxels of `bounds_W` (+1 voxel margin).
  void reset(const MapView* view, const AlignedBox& bounds_W);
  void beginStep(const MapView* view);
  const MapView& view() const { return *view_; }
  VoxelInfo info(const VoxelIndex& index) const;

 private:
  const MapView* view_ = nullptr;
  VoxelIndex lo_ = VoxelIndex::Zero();
  VoxelIndex dims_ = VoxelIndex::Zero();
  uint32_t stamp_ = 0;
  mutable std::vector<uint32_t> stamps_;
  mutable std::vector<uint8_t> values_;
};

}  // namespace ooe::planners
