#include "ooe/planners/map_view.h"

#include <algorithm>

namespace ooe::planners {

namespace {
uint8_t encode(const VoxelInfo& v) {
  return static_cast<uint8_t>(static_cast<uint8_t>(v.cls) | (v.labelled ? 4 : 0) |
                              (v.labelled_frontier ? 8 : 0));
}
VoxelInfo decode(uint8_t b) {
  VoxelInfo v;
  v.cls = static_cast<VoxelClass>(b & 3);
  v.labelled = (b & 4) != 0;
  v.labelled_frontier = (b & 8) != 0;
  return v;
}
VoxelInfo query(const MapView& view, const VoxelIndex& index) {
  VoxelInfo v;
  v.cls = view.voxelClass(index);
  if (v.cls == VoxelClass::kFree) return v;  // Labels live on surface and frontier voxels only.
  v.labelled = view.label(index) > 0;
  v.labelled_frontier = v.labelled && v.cls == VoxelClass::kUnknown && view.isMapFrontier(index);
  return v;
}
}  // namespace

void CachedMapView::reset(const MapView* view, const AlignedBox& bounds_W) {
  view_ = view;
  lo_ = view->indexOf(bounds_W.min) - VoxelIndex::Ones();
  const VoxelIndex hi = view->indexOf(bounds_W.max) + VoxelIndex::Ones();
  dims_ = (hi - lo_ + VoxelIndex::Ones()).cwiseMax(VoxelIndex::Ones());
  const size_t n = static_cast<size_t>(dims_.x()) * dims_.y() * dims_.z();
  stamps_.assign(n, 0);
  values_.assign(n, 0);
  stamp_ = 1;
}

void CachedMapView::beginStep(const MapView* view) {
  view_ = view;
  if (++stamp_ == 0) {  // Wrapped: clear once every 2^32 steps.
    std::fill(stamps_.begin(), stamps_.end(), 0);
    stamp_ = 1;
  }
}

VoxelInfo CachedMapView::info(const VoxelIndex& index) const {
  const VoxelIndex o = index - lo_;
  if ((o.array() < 0).any() || (o.array() >= dims_.array()).any()) return query(*view_, index);
  const size_t i = (static_cast<size_t>(o.z()) * dims_.y() + o.y()) * dims_.x() + o.x();
  if (stamps_[i] != stamp_) {
    stamps_[i] = stamp_;
    values_[i] = encode(query(*view_, index));
  }
  return decode(values_[i]);
}

}  // namespace ooe::planners
