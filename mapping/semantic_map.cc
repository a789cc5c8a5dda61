// Layers, queries and the TSDF integrators of SemanticMap (choices documented in semantic_map.h).

#include "ooe/mapping/semantic_map.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "ooe/mapping/map_impl.h"

namespace ooe::mapping {

namespace {

std::atomic<uint64_t> g_uid{1};

struct ReadCache {
  uint64_t uid = 0;
  uint64_t key = 0;
  const Block* block = nullptr;
};
thread_local ReadCache t_cache;

}  // namespace

const Neighbours& neighbours() {
  static const Neighbours kN;
  return kN;
}

SemanticMap::Impl::Impl(const MapConfig& c) : config(c) {
  std::string why;
  if (!config.isValid(&why)) throw std::invalid_argument("MapConfig: " + why);
  r = config.voxel_size_m;
  inv_r = 1.0 / r;
  n = config.voxels_per_side;
  shift = 0;
  while ((1 << shift) < n) ++shift;
  mask = n - 1;
  n3 = n * n * n;
  for (int k = 0; k < 26; ++k) {
    const Eigen::Vector3i& o = neighbours().offset[k];
    linear_delta[k] = o.x() + n * (o.y() + n * o.z());
    step_m[k] = neighbours().step[k] * static_cast<float>(r);
  }
  trunc = static_cast<float>(config.truncation_voxels * r);
  half_voxel = static_cast<float>(0.5 * r);
  band = static_cast<float>(config.esdf_fixed_band_voxels * r);
  max_dist = static_cast<float>(config.esdf_max_distance_m);
  uid = g_uid.fetch_add(1);
}

const Block* SemanticMap::Impl::find(const BlockIndex& b) const {
  const uint64_t key = packIndex(b);
  ReadCache& c = t_cache;
  if (c.uid == uid && c.key == key) return c.block;
  c.uid = uid;
  c.key = key;
  c.block = block_table.find(key);
  return c.block;
}

Block* SemanticMap::Impl::allocate(const BlockIndex& b) {
  if (Block* found = findW(b)) return found;
  auto block = std::make_unique<Block>();
  block->index = b;
  block->tsdf.resize(n3);
  block->esdf.resize(n3);
  Block* raw = block.get();
  block_table.insert(packIndex(b), raw);
  blocks.emplace(packIndex(b), std::move(block));
  uid = g_uid.fetch_add(1);  // Invalidates negative cache entries.
  return raw;
}

bool SemanticMap::Impl::hasFreeNeighbour(const Eigen::Vector3i& v) const {
  const Neighbours& nb = neighbours();
  for (int k = 0; k < 26; ++k)
    if (classOf(v + nb.offset[k]) == VoxelClass::kFree) return true;
  return false;
}

SemanticVoxel* SemanticMap::Impl::semanticW(const Eigen::Vector3i& v) {
  Block* b = allocate(blockOf(v));
  if (b->semantic.empty()) {
    b->semantic.resize(n3);
    b->labelled_bits.assign(static_cast<size_t>(n3 + 63) / 64, 0);
    semantic_blocks.insert(packIndex(b->index));
  }
  return &b->semantic[linearOf(v)];
}

void SemanticMap::Impl::resetLabel(const Eigen::Vector3i& v) {
  Block* b = findW(blockOf(v));
  if (b == nullptr || b->semantic.empty()) return;
  const int lin = linearOf(v);
  SemanticVoxel& s = b->semantic[lin];
  if (s.label != 0) b->unmarkLabelled(lin);
  s = SemanticVoxel{};
}

bool SemanticMap::Impl::gradientAt(const Eigen::Vector3i& v, Eigen::Vector3d* g) const {
  const EsdfVoxel* c = esdfAt(v);
  if (c == nullptr || !c->observed) return false;
  Eigen::Vector3d grad;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3i o = Eigen::Vector3i::Zero();
    o[i] = 1;
    const EsdfVoxel* p = esdfAt(v + o);
    const EsdfVoxel* m = esdfAt(v - o);
    const bool hp = p != nullptr && p->observed, hm = m != nullptr && m->observed;
    if (hp && hm) {
      grad[i] = (p->distance - m->distance) / (2 * r);
    } else if (hp) {
      grad[i] = (p->distance - c->distance) / r;
    } else if (hm) {
      grad[i] = (c->distance - m->distance) / r;
    } else {
      return false;
    }
  }
  const double norm = grad.norm();
  if (!(norm > 1e-9)) return false;
  *g = grad / norm;
  return true;
}

// ---------------------------------------------------------------------------------------------
// TSDF integration.

int SemanticMap::Impl::strideFor(const PinholeCamera& camera) const {
  if (config.pixel_stride > 0) return config.pixel_stride;
  // Rays of adjacent sampled pixels are stride * range / f apart at range: keep that <= r / 2 so
  // every voxel in the frustum is crossed by a ray.
  const double f = std::min(camera.fx(), camera.fy());
  const int s = static_cast<int>(std::floor(0.5 * r * f / std::max(camera.rangeM(), 1e-3)));
  return std::clamp(s, 1, 16);
}

void SemanticMap::Impl::beginScan(const Eigen::Vector3i& origin, double range_m) {
  const int half = static_cast<int>(std::ceil((range_m + trunc) * inv_r)) + 2;
  if (half != stamp_half) {
    stamp_half = half;
    stamp_side = 2 * half + 1;
    stamp.assign(static_cast<size_t>(stamp_side) * stamp_side * stamp_side, 0);
    stamp_id = 0;
  }
  if (++stamp_id == 0) {
    std::fill(stamp.begin(), stamp.end(), uint8_t{0});
    stamp_id = 1;
  }
  stamp_origin = origin;
  ++scan;
}

[[gnu::always_inline]] inline bool SemanticMap::Impl::stampVoxel(const Eigen::Vector3i& v,
                                                                 bool* inside) {
  const Eigen::Vector3i l = v - stamp_origin + Eigen::Vector3i::Constant(stamp_half);
  if (l.x() < 0 || l.y() < 0 || l.z() < 0 || l.x() >= stamp_side || l.y() >= stamp_side ||
      l.z() >= stamp_side) {
    *inside = false;
    return true;
  }
  *inside = true;
  uint8_t& s = stamp[(static_cast<size_t>(l.z()) * stamp_side + l.y()) * stamp_side + l.x()];
  if (s == stamp_id) return false;
  s = stamp_id;
  return true;
}

void SemanticMap::Impl::updateTsdf(const Eigen::Vector3i& v, float sdf, float w) {
  if (w <= 0.f) return;
  const BlockIndex bi = blockOf(v);
  Block* b = findW(bi);
  if (b == nullptr) b = allocate(bi);
  updateTsdfIn(b, linearOf(v), v, sdf, w);
}

void SemanticMap::Impl::updateTsdfIn(Block* b, int lin, const Eigen::Vector3i& v, float sdf,
                                     float w) {
  b->tsdf_scan = scan;
  TsdfVoxel& t = b->tsdf[lin];
  const float old_d = t.distance;
  const bool was_observed = t.weight > kWeightEpsilon;
  const float clamped = std::clamp(sdf, -trunc, trunc);
  const float new_w = t.weight + w;
  t.distance = std::clamp((t.distance * t.weight + clamped * w) / new_w, -trunc, trunc);
  t.weight = std::min(new_w, static_cast<float>(config.max_weight));
  ++stats.voxels_updated;
  // Queue the voxel for the ESDF (once until the next ESDF update), unless the ESDF cannot see
  // the change: an observed voxel outside the fixed band that stays outside it on the same side
  // (updateEsdf() does nothing for it; most updates are free space carved again). That test
  // comes first: it reads only the TSDF voxel, and most updates end there without touching the
  // ESDF's memory.
  if (was_observed && std::fabs(old_d) > band && std::fabs(t.distance) > band &&
      (old_d >= 0.f) == (t.distance >= 0.f))
    return;
  EsdfVoxel& e = b->esdf[lin];
  if (e.pending) return;
  e.pending = 1;
  esdf_pending.push_back(v);
}

namespace {

struct PixelRay {
  Eigen::Vector3d end_W;  // Surface point (or max-range point for clearing rays).
  float weight;
  bool clearing;  // No return: carves free space up to range, no surface.
};

// The ray of pixel (col, row), shared by both integrators: false when the pixel says nothing (a
// NaN or inf depth is a sensor fault; nearer than near_m; no return while carve_no_return is off).
// Weight 1/z^2 (or 1 when constant), at range for no-return pixels.
[[gnu::always_inline]] inline bool pixelRay(const Frame& frame, int col, int row,
                                            bool carve_no_return, bool constant, PixelRay* ray) {
  const PinholeCamera& cam = frame.camera;
  const Transformation& T = frame.T_W_C;
  const double range = cam.rangeM();
  const float z = frame.depth_m.at(col, row);
  if (!std::isfinite(z)) return false;
  ray->clearing = !(z > 0.f) || z > range;
  if (ray->clearing && !carve_no_return) return false;
  if (!ray->clearing && z < cam.nearM()) return false;
  if (ray->clearing) {
    const Eigen::Vector3d d_C = cam.rayDirection(Eigen::Vector2d(col + 0.5, row + 0.5));
    ray->end_W = T.translation() + T.linear() * (d_C * range);
    ray->weight = constant ? 1.f : static_cast<float>(1.0 / (range * range));
  } else {
    ray->end_W = T * cam.backProjectPixel(col, row, z);
    ray->weight = constant ? 1.f : 1.f / (z * z);
  }
  return true;
}

}  // namespace

void SemanticMap::Impl::integrateFast(const Frame& frame) {
  const PinholeCamera& cam = frame.camera;
  const Transformation& T = frame.T_W_C;
  const Eigen::Vector3d o = T.translation();
  const int stride = strideFor(cam);
  stats.pixel_stride = stride;
  const double range = cam.rangeM();
  beginScan(indexOf(o), range);
  const bool constant = config.weighting == "constant";
  const int max_collisions = config.max_ray_collisions;
  const int w_px = std::min(cam.width(), frame.depth_m.width());
  const int h_px = std::min(cam.height(), frame.depth_m.height());
  for (int row = stride / 2; row < h_px; row += stride) {
    for (int col = stride / 2; col < w_px; col += stride) {
      PixelRay ray;
      if (!pixelRay(frame, col, row, config.carve_no_return, constant, &ray)) continue;
      const Eigen::Vector3d& p_W = ray.end_W;
      const float w = ray.weight;
      const bool no_return = ray.clearing;
      const Eigen::Vector3d diff = p_W - o;
      const double dist = diff.norm();
      if (dist < 1e-6) continue;
      const Eigen::Vector3d dir = diff / dist;
      // Fast style: from truncation behind the surface back to the camera, stop at the first voxel
      // already updated in this scan. Clearing rays start at max range and only carve.
      const Eigen::Vector3d start = no_return ? p_W : p_W + dir * trunc;
      ++stats.rays_cast;
      int collisions = 0;
      // Projective distance of the voxel centre (scalar: a Vector3d centre went through memory).
      const double dx = dir.x(), dy = dir.y(), dz = dir.z();
      traverseVoxels(start, o, inv_r, [&](const Eigen::Vector3i& v) {
        const double cx = (v.x() + 0.5) * r - o.x(), cy = (v.y() + 0.5) * r - o.y(),
                     cz = (v.z() + 0.5) * r - o.z();
        float sdf = static_cast<float>(dist - (cx * dx + cy * dy + cz * dz));
        if (no_return) sdf = trunc;
        if (sdf < -trunc) return true;  // Beyond the band: skip, do not stamp.
        bool inside = true;
        if (!stampVoxel(v, &inside)) return ++collisions <= max_collisions;
        collisions = 0;
        updateTsdf(v, sdf, dropoffWeight(sdf, w));
        return true;
      });
    }
  }
}

void SemanticMap::Impl::integrateMerged(const Frame& frame) {
  const PinholeCamera& cam = frame.camera;
  const Transformation& T = frame.T_W_C;
  const Eigen::Vector3d o = T.translation();
  const int stride = strideFor(cam);
  stats.pixel_stride = stride;
  ++scan;  // No stamps: every bundled ray updates every voxel it crosses.
  const bool constant = config.weighting == "constant";
  const int w_px = std::min(cam.width(), frame.depth_m.width());
  const int h_px = std::min(cam.height(), frame.depth_m.height());
  // Bundle sampled pixels by the voxel of their end point (sorted: deterministic).
  struct Entry {
    uint64_t key;
    int order;
    Eigen::Vector3d p_W;
    float w;
    bool clearing;
  };
  std::vector<Entry> entries;
  entries.reserve(static_cast<size_t>(w_px / stride + 1) * (h_px / stride + 1));
  int order = 0;
  for (int row = stride / 2; row < h_px; row += stride) {
    for (int col = stride / 2; col < w_px; col += stride) {
      PixelRay ray;
      if (!pixelRay(frame, col, row, config.carve_no_return, constant, &ray)) continue;
      entries.push_back({packIndex(indexOf(ray.end_W)) * 2 + (ray.clearing ? 1 : 0), order++,
                         ray.end_W, ray.weight, ray.clearing});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.order < b.order;
  });
  for (size_t i = 0; i < entries.size();) {
    size_t j = i;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    float w_sum = 0.f;
    while (j < entries.size() && entries[j].key == entries[i].key) {
      sum += entries[j].p_W;
      w_sum += entries[j].w;
      ++j;
    }
    const bool clearing = entries[i].clearing;
    const Eigen::Vector3d p_W = sum / static_cast<double>(j - i);
    i = j;
    const Eigen::Vector3d diff = p_W - o;
    const double dist = diff.norm();
    if (dist < 1e-6) continue;
    const Eigen::Vector3d dir = diff / dist;
    const Eigen::Vector3d start = clearing ? p_W : p_W + dir * trunc;
    ++stats.rays_cast;
    traverseVoxels(start, o, inv_r, [&](const Eigen::Vector3i& v) {
      const Eigen::Vector3d c = centerOf(v);
      float sdf = clearing ? trunc : static_cast<float>(dist - (c - o).dot(dir));
      if (sdf < -trunc) return true;
      updateTsdf(v, sdf, dropoffWeight(sdf, w_sum));
      return true;
    });
  }
}

// ---------------------------------------------------------------------------------------------
// SemanticMap.

SemanticMap::SemanticMap(const MapConfig& config) : impl_(std::make_unique<Impl>(config)) {}
SemanticMap::~SemanticMap() = default;
SemanticMap::SemanticMap(SemanticMap&&) noexcept = default;
SemanticMap& SemanticMap::operator=(SemanticMap&&) noexcept = default;

const MapConfig& SemanticMap::config() const { return impl_->config; }
double SemanticMap::voxelSize() const { return impl_->r; }

void SemanticMap::integrate(const Frame& frame) {
  Impl& m = *impl_;
  m.stats = IntegrateStats{};
  if (frame.depth_m.empty() || frame.camera.width() <= 0) return;
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const auto t0 = Clock::now();
  if (m.config.integrator == "projective") {
    m.integrateProjective(frame);
  } else if (m.config.integrator == "merged") {
    m.integrateMerged(frame);
  } else {
    m.integrateFast(frame);
  }
  const auto t1 = Clock::now();
  if (!m.esdf_pending.empty()) m.esdf_stale.store(true, std::memory_order_release);
  if (m.config.esdf_update == "every_frame") {
    m.updateEsdf();
    m.stats.esdf_voxels_changed = m.esdf_changed;
  }
  const auto t2 = Clock::now();
  m.updateLabelsAfterGrowth();
  const auto t3 = Clock::now();
  m.stats.tsdf_ms = ms(t0, t1);
  m.stats.esdf_ms = ms(t1, t2);
  m.stats.labels_ms = ms(t2, t3);
}

VoxelIndex SemanticMap::indexOf(const Eigen::Vector3d& p_W) const { return impl_->indexOf(p_W); }
Eigen::Vector3d SemanticMap::centerOf(const VoxelIndex& index) const {
  return impl_->centerOf(index);
}
VoxelClass SemanticMap::voxelClass(const VoxelIndex& index) const { return impl_->classOf(index); }

void SemanticMap::voxelClasses(const VoxelIndex& lo, const Eigen::Vector3i& dims,
                               uint8_t* out) const {
  const Impl& m = *impl_;
  const size_t total = static_cast<size_t>(dims.x()) * dims.y() * dims.z();
  std::fill(out, out + total, static_cast<uint8_t>(VoxelClass::kUnknown));
  if (total == 0) return;
  const Eigen::Vector3i hi = lo + dims - Eigen::Vector3i::Ones();
  const BlockIndex b_lo = m.blockOf(lo), b_hi = m.blockOf(hi);
  for (int bz = b_lo.z(); bz <= b_hi.z(); ++bz)
    for (int by = b_lo.y(); by <= b_hi.y(); ++by)
      for (int bx = b_lo.x(); bx <= b_hi.x(); ++bx) {
        const Block* b = m.find(BlockIndex(bx, by, bz));
        if (b == nullptr) continue;  // Unobserved: unknown.
        const Eigen::Vector3i v0 = (BlockIndex(bx, by, bz) * m.n).cwiseMax(lo);
        const Eigen::Vector3i v1 =
            (BlockIndex(bx, by, bz) * m.n + Eigen::Vector3i::Constant(m.n - 1)).cwiseMin(hi);
        for (int z = v0.z(); z <= v1.z(); ++z)
          for (int y = v0.y(); y <= v1.y(); ++y) {
            uint8_t* row =
                out + (static_cast<size_t>(z - lo.z()) * dims.y() + (y - lo.y())) * dims.x();
            for (int x = v0.x(); x <= v1.x(); ++x) {
              const VoxelClass c = m.classOf(b->tsdf[m.linearOf(Eigen::Vector3i(x, y, z))]);
              if (c != VoxelClass::kUnknown) row[x - lo.x()] = static_cast<uint8_t>(c);
            }
          }
      }
}
bool SemanticMap::isSurface(const VoxelIndex& index) const { return impl_->isSurface(index); }
bool SemanticMap::isMapFrontier(const VoxelIndex& index) const { return impl_->isFrontier(index); }
int SemanticMap::label(const VoxelIndex& index) const {
  const SemanticVoxel* s = impl_->semanticAt(index);
  return s ? s->label : 0;
}

bool SemanticMap::distance(const Eigen::Vector3d& p_W, double* distance_m) const {
  impl_->syncEsdf();
  const EsdfVoxel* e = impl_->esdfAt(impl_->indexOf(p_W));
  if (e == nullptr || !e->observed) return false;
  *distance_m = e->distance;
  return true;
}

bool SemanticMap::gradient(const Eigen::Vector3d& p_W, Eigen::Vector3d* gradient) const {
  impl_->syncEsdf();
  return impl_->gradientAt(impl_->indexOf(p_W), gradient);
}

bool SemanticMap::tsdf(const VoxelIndex& index, double* distance_m, double* weight) const {
  const TsdfVoxel* t = impl_->tsdfAt(index);
  if (t == nullptr || t->weight <= Impl::kWeightEpsilon) return false;
  if (distance_m) *distance_m = t->distance;
  if (weight) *weight = t->weight;
  return true;
}

bool SemanticMap::esdfDistance(const VoxelIndex& index, double* distance_m) const {
  impl_->syncEsdf();
  const EsdfVoxel* e = impl_->esdfAt(index);
  if (e == nullptr || !e->observed) return false;
  *distance_m = e->distance;
  return true;
}

bool SemanticMap::voxelLabel(const VoxelIndex& index, VoxelLabel* out) const {
  const SemanticVoxel* s = impl_->semanticAt(index);
  if (s == nullptr || s->label == 0) return false;
  out->label = s->label;
  out->confidence = s->confidence;
  out->direction_W = Eigen::Vector3d(s->direction[0], s->direction[1], s->direction[2]);
  out->frontier = s->frontier != 0;
  return true;
}

void SemanticMap::rebuildEsdf() { impl_->batchEsdf(); }
void SemanticMap::updateEsdf() { impl_->syncEsdf(); }
bool SemanticMap::esdfPending() const { return impl_->esdf_stale.load(std::memory_order_acquire); }
const EsdfUpdateStats& SemanticMap::esdfUpdateStats() const { return impl_->esdf_stats; }

const IntegrateStats& SemanticMap::lastIntegrateStats() const { return impl_->stats; }
int SemanticMap::pixelStride(const PinholeCamera& camera) const { return impl_->strideFor(camera); }

namespace {
bool indexLess(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  if (a.z() != b.z()) return a.z() < b.z();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.x() < b.x();
}
}  // namespace

std::vector<VoxelIndex> SemanticMap::observedVoxels() const {
  std::vector<VoxelIndex> out;
  const Impl& m = *impl_;
  for (const auto& [key, b] : m.blocks) {
    for (int i = 0; i < m.n3; ++i) {
      if (b->tsdf[i].weight <= Impl::kWeightEpsilon) continue;
      out.push_back(m.voxelOf(b->index, i));
    }
  }
  std::sort(out.begin(), out.end(), indexLess);
  return out;
}

void SemanticMap::setLabelRegion(const Region& region_W) {
  impl_->label_region = region_W;
  impl_->has_label_region = true;
}

int SemanticMap::countLabelled(const AlignedBox& box_W, int class_id) const {
  const Impl& m = *impl_;
  int count = 0;
  for (uint64_t key : m.semantic_blocks) {
    const Block* b = m.blocks.at(key).get();
    if (b->num_labelled == 0) continue;
    const Eigen::Vector3i base = b->index * m.n;
    // Only blocks that overlap the box (a person's box touches a few of the map's blocks).
    const Eigen::Vector3d lo = base.cast<double>() * m.r,
                          hi = lo + Eigen::Vector3d::Constant(m.n * m.r);
    if ((hi.array() < box_W.min.array()).any() || (lo.array() > box_W.max.array()).any()) continue;
    b->forEachLabelled([&](int i) {
      if (b->semantic[i].label != class_id + 1) return;
      if (box_W.contains(m.centerOf(m.voxelOf(b->index, i)))) ++count;
    });
  }
  return count;
}

std::vector<LabelledVoxel> SemanticMap::labelledVoxels() const {
  const Impl& m = *impl_;
  std::vector<LabelledVoxel> out;
  for (uint64_t key : m.semantic_blocks) {
    const Block* b = m.blocks.at(key).get();
    if (b->num_labelled == 0) continue;
    b->forEachLabelled(
        [&](int i) { out.push_back(m.labelledOf(m.voxelOf(b->index, i), b->semantic[i])); });
  }
  std::sort(out.begin(), out.end(), [](const LabelledVoxel& a, const LabelledVoxel& b) {
    return indexLess(a.index, b.index);
  });
  return out;
}

std::vector<Eigen::Vector3d> SemanticMap::occupiedVoxelCenters() const {
  std::vector<Eigen::Vector3d> out;
  const Impl& m = *impl_;
  for (const VoxelIndex& v : observedVoxels())
    if (m.classOf(v) == VoxelClass::kOccupied) out.push_back(m.centerOf(v));
  return out;
}

size_t SemanticMap::numBlocks() const { return impl_->blocks.size(); }

size_t SemanticMap::memoryBytes() const {
  const Impl& m = *impl_;
  size_t bytes = sizeof(Impl);
  for (const auto& [key, b] : m.blocks) {
    bytes += sizeof(Block) + sizeof(key) + 2 * sizeof(void*);  // Node overhead, approximately.
    bytes += b->tsdf.capacity() * sizeof(TsdfVoxel) + b->esdf.capacity() * sizeof(EsdfVoxel) +
             b->semantic.capacity() * sizeof(SemanticVoxel) + b->labelled_bits.capacity() * 8;
  }
  bytes += m.blocks.bucket_count() * sizeof(void*) + m.block_table.capacity() * 16;
  bytes += m.stamp.capacity();
  for (const auto& l : m.reach_levels) bytes += l.capacity() * sizeof(float);
  for (const auto& l : m.nearest_levels) bytes += l.capacity() * sizeof(float);
  bytes += (m.reach_half.capacity() + m.reach_quarter.capacity()) * sizeof(float);
  for (const auto& q : m.buckets) bytes += q.capacity() * sizeof(Eigen::Vector3i);
  bytes += m.raise.capacity() * sizeof(Eigen::Vector3i);
  bytes += m.esdf_pending.capacity() * sizeof(Eigen::Vector3i);
  return bytes;
}

}  // namespace ooe::mapping
