#include "ooe/planners/grid_map.h"

#include <algorithm>
#include <cmath>

namespace ooe::planners {

DenseGridMap::DenseGridMap(const Eigen::Vector3d& origin_W, const Eigen::Vector3i& dims,
                           double voxel_size_m, double max_distance_m)
    : dims_(dims), voxel_size_(voxel_size_m), max_distance_(max_distance_m) {
  origin_index_ = indexOf(origin_W + Eigen::Vector3d::Constant(0.5 * voxel_size_m));
  const size_t n = static_cast<size_t>(dims.x()) * dims.y() * dims.z();
  cls_.assign(n, static_cast<uint8_t>(VoxelClass::kUnknown));
  label_.assign(n, 0);
  confidence_.assign(n, 0.f);
  esdf_.assign(n, static_cast<float>(max_distance_m));
}

bool DenseGridMap::inGrid(const VoxelIndex& index) const {
  const VoxelIndex l = index - origin_index_;
  return (l.array() >= 0).all() && (l.array() < dims_.array()).all();
}

void DenseGridMap::fillBox(const AlignedBox& box_W, VoxelClass cls) {
  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y)
      for (int x = 0; x < dims_.x(); ++x) {
        const VoxelIndex l(x, y, z);
        if (!box_W.contains(centerOf(l + origin_index_))) continue;
        cls_[linear(l)] = static_cast<uint8_t>(cls);
        label_[linear(l)] = 0;
        direction_.erase(linear(l));
      }
}

void DenseGridMap::setClass(const VoxelIndex& index, VoxelClass cls) {
  if (inGrid(index)) cls_[linear(index - origin_index_)] = static_cast<uint8_t>(cls);
}

void DenseGridMap::setLabel(const VoxelIndex& index, int label, float confidence,
                            const Eigen::Vector3d& direction_W) {
  if (!inGrid(index)) return;
  const size_t i = linear(index - origin_index_);
  label_[i] = label;
  confidence_[i] = confidence;
  if (direction_W.isZero()) {
    direction_.erase(i);
  } else {
    direction_[i] = direction_W;
  }
}

std::vector<mapping::LabelledVoxel> DenseGridMap::labelledVoxels() const {
  std::vector<mapping::LabelledVoxel> out;
  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y)
      for (int x = 0; x < dims_.x(); ++x) {
        const size_t i = linear(VoxelIndex(x, y, z));
        if (label_[i] <= 0) continue;
        mapping::LabelledVoxel v;
        v.index = VoxelIndex(x, y, z) + origin_index_;
        v.center_W = centerOf(v.index);
        v.class_id = label_[i] - 1;
        v.confidence = confidence_[i];
        v.frontier = isMapFrontier(v.index);
        const auto d = direction_.find(i);
        if (d != direction_.end()) v.direction_W = d->second;
        v.detections = 1;
        out.push_back(v);
      }
  return out;
}

VoxelClass DenseGridMap::voxelClass(const VoxelIndex& index) const {
  if (!inGrid(index)) return VoxelClass::kUnknown;
  return static_cast<VoxelClass>(cls_[linear(index - origin_index_)]);
}

bool DenseGridMap::isMapFrontier(const VoxelIndex& index) const {
  if (voxelClass(index) != VoxelClass::kUnknown) return false;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        if (voxelClass(index + VoxelIndex(dx, dy, dz)) == VoxelClass::kFree) return true;
      }
  return false;
}

std::vector<VoxelIndex> DenseGridMap::labelledSurfaceVoxels(double min_confidence) const {
  std::vector<VoxelIndex> out;
  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y)
      for (int x = 0; x < dims_.x(); ++x) {
        const size_t i = linear(VoxelIndex(x, y, z));
        if (label_[i] > 0 && cls_[i] == static_cast<uint8_t>(VoxelClass::kOccupied) &&
            confidence_[i] >= min_confidence)
          out.push_back(VoxelIndex(x, y, z) + origin_index_);
      }
  return out;
}

int DenseGridMap::label(const VoxelIndex& index) const {
  return inGrid(index) ? label_[linear(index - origin_index_)] : 0;
}

void DenseGridMap::updateEsdf() {
  std::fill(esdf_.begin(), esdf_.end(), static_cast<float>(max_distance_));
  const int r = static_cast<int>(std::ceil(max_distance_ / voxel_size_));
  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y)
      for (int x = 0; x < dims_.x(); ++x) {
        if (cls_[linear(VoxelIndex(x, y, z))] != static_cast<uint8_t>(VoxelClass::kOccupied))
          continue;
        for (int dz = std::max(-r, -z); dz <= std::min(r, dims_.z() - 1 - z); ++dz)
          for (int dy = std::max(-r, -y); dy <= std::min(r, dims_.y() - 1 - y); ++dy)
            for (int dx = std::max(-r, -x); dx <= std::min(r, dims_.x() - 1 - x); ++dx) {
              const float d =
                  static_cast<float>(voxel_size_ * std::sqrt(double(dx * dx + dy * dy + dz * dz)));
              float& e = esdf_[linear(VoxelIndex(x + dx, y + dy, z + dz))];
              e = std::min(e, d);
            }
      }
}

bool DenseGridMap::distance(const Eigen::Vector3d& p_W, double* distance_m) const {
  const VoxelIndex index = indexOf(p_W);
  if (!inGrid(index)) return false;
  const size_t i = linear(index - origin_index_);
  if (cls_[i] == static_cast<uint8_t>(VoxelClass::kUnknown)) return false;
  *distance_m = esdf_[i];
  return true;
}

}  // namespace ooe::planners
