#pragma once
// Private to mapping/: the layers behind SemanticMap (see semantic_map.h for the choices).

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <set>
#include <unordered_map>
#include <vector>

#include "ooe/mapping/semantic_map.h"

namespace ooe::mapping {

using BlockIndex = Eigen::Vector3i;

struct TsdfVoxel {
  float distance = 0.f;
  float weight = 0.f;
};

inline constexpr uint8_t kNoParent = 255;
// A SemanticVoxel time that was never recorded.
inline constexpr float kNoTime = -1.f;

struct EsdfVoxel {
  float distance = 0.f;  // Signed: > 0 outside (free side), < 0 inside.
  float relay = 0.f;     // Band voxels: the path value passed on (<= |distance|; esdf.cc).
  uint8_t observed : 1 = 0;
  uint8_t fixed : 1 = 0;       // In the fixed band: copies the TSDF.
  uint8_t in_queue : 1 = 0;    // In the lower queue.
  uint8_t pending : 1 = 0;     // Its TSDF changed since the last ESDF update (esdf_pending).
  uint8_t parent = kNoParent;  // Neighbour (kNeighbours index) this value was derived from.
};
static_assert(sizeof(EsdfVoxel) == 12);

struct SemanticVoxel {
  uint16_t label = 0;  // class_id + 1.
  uint8_t frontier = 0;
  uint16_t detections = 0;  // Detections that labelled or updated it (saturating).
  float confidence = 0.f;
  float direction[3] = {0.f, 0.f, 0.f};
  float first_s = kNoTime;  // Simulated time of its first and last labelling (kNoTime: unknown,
  float last_s = kNoTime;   // e.g. a map read from a version 1-2 checkpoint).
  // x(t_det): where the labelling detection was made from, kept when Fig. 2 moves the label
  // (then c_m - direction is no longer on the ray). Version 1-3 checkpoints load c_m - direction.
  float origin[3] = {0.f, 0.f, 0.f};
};

struct Block {
  BlockIndex index;
  std::vector<TsdfVoxel> tsdf;
  std::vector<EsdfVoxel> esdf;
  std::vector<SemanticVoxel> semantic;  // Empty until the block's first label.
  std::vector<uint64_t> labelled_bits;  // Bit i: semantic[i] has a label (sized with semantic).
  int num_labelled = 0;
  uint64_t tsdf_scan = 0;  // Last scan (Impl::scan) that updated a TSDF voxel of this block.

  // Bookkeeping when semantic[lin] gets its first label / loses it.
  void markLabelled(int lin) {
    ++num_labelled;
    labelled_bits[lin >> 6] |= uint64_t{1} << (lin & 63);
  }
  void unmarkLabelled(int lin) {
    --num_labelled;
    labelled_bits[lin >> 6] &= ~(uint64_t{1} << (lin & 63));
  }
  // f(lin) for each labelled voxel in increasing linear index (the order of a full scan), without
  // touching the 20-byte semantic voxels of unlabelled ones (that scan was 4.5 % of a trial).
  template <class F>
  void forEachLabelled(F&& f) const {
    for (size_t w = 0; w < labelled_bits.size(); ++w)
      for (uint64_t bits = labelled_bits[w]; bits != 0; bits &= bits - 1)
        f(static_cast<int>(64 * w + static_cast<size_t>(__builtin_ctzll(bits))));
  }
};

// 21 bits per axis: indices in [-2^20, 2^20).
inline uint64_t packIndex(const Eigen::Vector3i& i) {
  constexpr int64_t kOff = 1 << 20;
  return (static_cast<uint64_t>(i.x() + kOff) << 42) | (static_cast<uint64_t>(i.y() + kOff) << 21) |
         static_cast<uint64_t>(i.z() + kOff);
}
inline Eigen::Vector3i unpackIndex(uint64_t k) {
  constexpr int64_t kOff = 1 << 20;
  constexpr uint64_t kMask = (1u << 21) - 1;
  return Eigen::Vector3i(static_cast<int>(static_cast<int64_t>((k >> 42) & kMask) - kOff),
                         static_cast<int>(static_cast<int64_t>((k >> 21) & kMask) - kOff),
                         static_cast<int>(static_cast<int64_t>(k & kMask) - kOff));
}

struct KeyHash {
  size_t operator()(uint64_t x) const {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return static_cast<size_t>(x ^ (x >> 31));
  }
};

// Open-addressing index (linear probing, power-of-two capacity, load <= 1/2) from packed block key
// to block, beside the owning unordered_map: a lookup is a hash and one or two probes of a flat
// array, where std::unordered_map's find (prime modulo, node chase) was ~8 % of a trial.
class BlockTable {
 public:
  Block* find(uint64_t key) const {
    if (slots_.empty()) return nullptr;
    for (size_t i = KeyHash{}(key)&mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return s.block;
      if (s.key == kEmpty) return nullptr;
    }
  }
  // key must not be present.
  void insert(uint64_t key, Block* block) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    place(key, block);
    ++size_;
  }
  size_t capacity() const { return slots_.size(); }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};  // packIndex never sets bit 63.
  struct Slot {
    uint64_t key = kEmpty;
    Block* block = nullptr;
  };
  void place(uint64_t key, Block* block) {
    size_t i = KeyHash{}(key)&mask_;
    while (slots_[i].key != kEmpty) i = (i + 1) & mask_;
    slots_[i] = Slot{key, block};
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
    mask_ = slots_.size() - 1;
    for (const Slot& s : old)
      if (s.key != kEmpty) place(s.key, s.block);
  }
  std::vector<Slot> slots_;
  size_t mask_ = 0, size_ = 0;
};

// The 26 neighbour offsets in lexicographic order; the opposite of k is 25 - k.
struct Neighbours {
  std::array<Eigen::Vector3i, 26> offset;
  std::array<float, 26> step;  // Length in voxels: 1, sqrt2, sqrt3.
  Neighbours() {
    int k = 0;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z) {
          if (x == 0 && y == 0 && z == 0) continue;
          offset[k] = Eigen::Vector3i(x, y, z);
          step[k] = std::sqrt(static_cast<float>(x * x + y * y + z * z));
          ++k;
        }
  }
};
const Neighbours& neighbours();

struct SemanticMap::Impl {
  explicit Impl(const MapConfig& c);

  MapConfig config;
  double r = 0.2, inv_r = 5.0;
  int n = 16, shift = 4, mask = 15, n3 = 4096;
  std::array<int, 26> linear_delta{};  // linearOf(v + offset[k]) - linearOf(v) inside a block.
  float trunc = 0.6f;
  float half_voxel = 0.1f;
  float band = 0.2f;
  float max_dist = 2.f;
  uint64_t uid = 0;  // Changes whenever a block is allocated (invalidates lookup caches).

  std::unordered_map<uint64_t, std::unique_ptr<Block>, KeyHash> blocks;  // Owner.
  BlockTable block_table;                                                // Lookups.
  std::set<uint64_t> semantic_blocks;  // Blocks with a semantic layer, in key order.
  // Where labels may go (MapConfig::label_in_region; setLabelRegion()); unset: everywhere.
  bool has_label_region = false;
  Region label_region;
  bool mayLabel(const Eigen::Vector3i& v) const {
    return !(config.label_in_region && has_label_region) || label_region.contains(centerOf(v));
  }

  // Writer-side block cache.
  mutable uint64_t wc_uid = 0, wc_key = 0;
  mutable Block* wc_block = nullptr;

  // Per-scan stamp grid around the camera (fast integrator).
  // One byte per voxel (cleared every 255 scans): 104 kB for the paper camera instead of 415 kB
  // with 32-bit stamps, so more of it stays in cache.
  std::vector<uint8_t> stamp;
  uint8_t stamp_id = 0;
  uint64_t scan = 0;  // Integrations so far (Block::tsdf_scan).
  int stamp_half = 0, stamp_side = 0;
  Eigen::Vector3i stamp_origin = Eigen::Vector3i::Zero();
  // Projective integrator (projective.cc): the deepest point each 8 x 8 pixel tile can update, with
  // coarser levels of 2 x 2 maxima, and their sizes in cells.
  std::vector<std::vector<float>> reach_levels;
  std::vector<Eigen::Vector2i> reach_dims;
  std::vector<float> reach_half, reach_quarter;  // Reach over 2 x 2 and 4 x 4 pixels.
  // The nearest return over 2^l x 2^l pixels (level 0 unused: the depth image), and the sizes.
  std::vector<std::vector<float>> nearest_levels;
  std::vector<Eigen::Vector2i> nearest_dims;

  // ESDF: voxels whose TSDF changed since the last update (each once: EsdfVoxel::pending), and
  // whether that list is non-empty (read by const queries, which bring the ESDF up to date first).
  std::vector<Eigen::Vector3i> esdf_pending;
  std::atomic<bool> esdf_stale{false};
  bool esdf_rebuild = false;  // The next sync rebuilds the whole field (a loaded map).
  std::mutex esdf_mutex;
  EsdfUpdateStats esdf_stats;
  int esdf_changed = 0;           // ESDF voxels lowered or raised by the running update.
  mutable std::mutex save_mutex;  // Serialises saves (save() is const).
  // ESDF queues.
  std::vector<std::vector<Eigen::Vector3i>> buckets;
  std::vector<Eigen::Vector3i> raise;
  std::vector<Eigen::Vector3i> open_scratch;  // processOpen's current bucket.
  IntegrateStats stats;

  // Indexing.
  BlockIndex blockOf(const Eigen::Vector3i& v) const {
    return BlockIndex(v.x() >> shift, v.y() >> shift, v.z() >> shift);
  }
  int linearOf(const Eigen::Vector3i& v) const {
    return (v.x() & mask) + n * ((v.y() & mask) + n * (v.z() & mask));
  }
  // How labelledVoxels() (and a labels-only checkpoint read) report voxel v with label s.
  LabelledVoxel labelledOf(const Eigen::Vector3i& v, const SemanticVoxel& s) const {
    LabelledVoxel lv;
    lv.index = v;
    lv.center_W = centerOf(v);
    lv.class_id = s.label - 1;
    lv.confidence = s.confidence;
    lv.frontier = s.frontier != 0;
    lv.direction_W = Eigen::Vector3d(s.direction[0], s.direction[1], s.direction[2]);
    lv.origin_W = Eigen::Vector3d(s.origin[0], s.origin[1], s.origin[2]);
    lv.detections = s.detections;
    lv.first_s = s.first_s >= 0.f ? s.first_s : -1.0;
    lv.last_s = s.last_s >= 0.f ? s.last_s : -1.0;
    return lv;
  }
  // Global index of voxel `lin` (linearOf order) of block b.
  Eigen::Vector3i voxelOf(const BlockIndex& b, int lin) const {
    return b * n + Eigen::Vector3i(lin & mask, (lin >> shift) & mask, lin >> (2 * shift));
  }
  // True when all 26 neighbours of v lie in v's block; their linear index is then
  // linearOf(v) + linear_delta[k].
  bool isInterior(const Eigen::Vector3i& v) const {
    const unsigned x = static_cast<unsigned>((v.x() & mask) - 1);
    const unsigned y = static_cast<unsigned>((v.y() & mask) - 1);
    const unsigned z = static_cast<unsigned>((v.z() & mask) - 1);
    const unsigned lim = static_cast<unsigned>(n - 2);
    return x < lim && y < lim && z < lim;
  }
  // The ESDF voxel of u = v + offset[k]; bv and lin_v are v's (existing) block and linear index.
  // nullptr where u's block does not exist. A neighbour in v's own block
  // needs no lookup: looking it up would also evict the other block from findW()'s cache, and a
  // voxel on a block's face alternates between the two.
  EsdfVoxel* esdfNeighbour(Block* bv, int lin_v, bool interior, const Eigen::Vector3i& u,
                           int k) const {
    assert(bv != nullptr);
    if (interior) return &bv->esdf[lin_v + linear_delta[k]];
    const BlockIndex bu = blockOf(u);
    if (bu == bv->index) return &bv->esdf[linearOf(u)];
    Block* b = findW(bu);
    return b ? &b->esdf[linearOf(u)] : nullptr;
  }
  Eigen::Vector3i indexOf(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() * inv_r)),
                           static_cast<int>(std::floor(p.y() * inv_r)),
                           static_cast<int>(std::floor(p.z() * inv_r)));
  }
  Eigen::Vector3d centerOf(const Eigen::Vector3i& v) const {
    return (v.cast<double>() + Eigen::Vector3d::Constant(0.5)) * r;
  }

  // Lookups. find() uses a thread_local cache (const readers); findW() the writer cache.
  const Block* find(const BlockIndex& b) const;
  Block* findW(const BlockIndex& b) const {
    const uint64_t key = packIndex(b);
    if (wc_uid == uid && wc_key == key) return wc_block;
    wc_uid = uid;
    wc_key = key;
    wc_block = block_table.find(key);
    return wc_block;
  }
  Block* allocate(const BlockIndex& b);

  const TsdfVoxel* tsdfAt(const Eigen::Vector3i& v) const {
    const Block* b = find(blockOf(v));
    return b ? &b->tsdf[linearOf(v)] : nullptr;
  }
  // Unknown until observed; occupied within half a voxel of a surface or behind it.
  VoxelClass classOf(const TsdfVoxel& t) const {
    if (t.weight <= kWeightEpsilon) return VoxelClass::kUnknown;
    return t.distance <= half_voxel ? VoxelClass::kOccupied : VoxelClass::kFree;
  }
  VoxelClass classOf(const Eigen::Vector3i& v) const {
    const TsdfVoxel* t = tsdfAt(v);
    return t == nullptr ? VoxelClass::kUnknown : classOf(*t);
  }
  bool hasFreeNeighbour(const Eigen::Vector3i& v) const;
  bool isSurface(const Eigen::Vector3i& v) const {
    return classOf(v) == VoxelClass::kOccupied && hasFreeNeighbour(v);
  }
  bool isFrontier(const Eigen::Vector3i& v) const {
    return classOf(v) == VoxelClass::kUnknown && hasFreeNeighbour(v);
  }
  const EsdfVoxel* esdfAt(const Eigen::Vector3i& v) const {
    const Block* b = find(blockOf(v));
    return b ? &b->esdf[linearOf(v)] : nullptr;
  }
  const SemanticVoxel* semanticAt(const Eigen::Vector3i& v) const {
    const Block* b = find(blockOf(v));
    if (b == nullptr || b->semantic.empty()) return nullptr;
    return &b->semantic[linearOf(v)];
  }
  SemanticVoxel* semanticW(const Eigen::Vector3i& v);  // Allocates the semantic layer.
  void resetLabel(const Eigen::Vector3i& v);
  bool gradientAt(const Eigen::Vector3i& v, Eigen::Vector3d* g) const;

  // TSDF.
  int strideFor(const PinholeCamera& camera) const;
  // Fast integrator: a new scan (stamp grid around origin, scan counter).
  void beginScan(const Eigen::Vector3i& origin, double range_m);
  // Returns true if v was not yet stamped this scan (and stamps it).
  bool stampVoxel(const Eigen::Vector3i& v, bool* inside);
  void updateTsdf(const Eigen::Vector3i& v, float sdf, float w);
  // updateTsdf() on voxel v at linear index lin of its (existing) block b.
  // Out of line on purpose: inlined into the projective integrator's voxel loop it made the
  // integration 8 % slower on bench_trial (fewer instructions, a worse loop).
  void updateTsdfIn(Block* b, int lin, const Eigen::Vector3i& v, float sdf, float w);
  void integrateFast(const Frame& frame);
  void integrateProjective(const Frame& frame);  // mapping/projective.cc.
  void integrateMerged(const Frame& frame);
  float dropoffWeight(float sdf, float w) const {
    // Linear drop-off behind the surface: full weight down to -r, zero at -truncation.
    const float eps = static_cast<float>(r);
    if (sdf < -eps && trunc > eps) w *= (trunc + sdf) / (trunc - eps);
    return std::max(w, 0.f);
  }

  // ESDF.
  void pushOpen(const Eigen::Vector3i& v, EsdfVoxel* e);
  // Relaxes u = v + offset[k] (ESDF eu) from v (ESDF ev), step_m = |offset[k]| r: true when eu
  // got a smaller value. Inline: the ESDF's innermost operation (esdf.cc explains the field).
  bool relax(const EsdfVoxel& ev, float step_m, EsdfVoxel* eu) const {
    const bool same_side = (ev.distance >= 0.f) == (eu->distance >= 0.f);
    float cand;
    if (same_side) {
      cand = propValue(ev) + step_m;
    } else if (ev.fixed && !eu->fixed) {
      cand = 0.5f * step_m;  // Sign change across the segment u-v: its midpoint.
    } else {
      return false;
    }
    if (!(cand < propValue(*eu) - 1e-6f) || cand > max_dist) return false;
    if (eu->fixed)
      eu->relay = cand;  // A band voxel keeps its TSDF as its value.
    else
      eu->distance = eu->distance >= 0.f ? cand : -cand;
    return true;
  }
  void resetEsdf(EsdfVoxel* e) const;             // Keeps the sign; max distance, no parent.
  void setFixed(EsdfVoxel* e, float tsdf) const;  // A band voxel: relays its own |TSDF|.
  // Value a voxel passes on: |distance|, or for a band voxel its relay.
  float propValue(const EsdfVoxel& e) const { return e.fixed ? e.relay : std::fabs(e.distance); }
  std::array<float, 26> step_m{};  // |offset[k]| r.
  void processRaise();
  int processOpen();
  // Processes the queued voxels (the incremental update proper).
  void updateEsdf();
  // Brings the ESDF up to date if voxels are queued; safe from concurrent const readers.
  void syncEsdf();
  void batchEsdf();

  // Semantic.
  void updateLabelsAfterGrowth();

  static constexpr float kWeightEpsilon = 1e-4f;
};

// Amanatides-Woo traversal of the voxels from a to b (world points), inclusive. f(VoxelIndex)
// returns false to stop. The state lives in scalars and the axis choice is spelled out, so it
// stays in registers: an indexed store to cur[axis] followed by a vector load of cur stalled store
// forwarding (12 % of integrateFast).
template <class F>
void traverseVoxels(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double inv_r, F&& f) {
  const Eigen::Vector3d s = a * inv_r, e = b * inv_r;
  struct Axis {
    int cur, end, step;
    double t_max, t_delta;
  };
  const auto setup = [](double s_i, double e_i) {
    Axis ax;
    ax.cur = static_cast<int>(std::floor(s_i));
    ax.end = static_cast<int>(std::floor(e_i));
    const double d = e_i - s_i;
    if (d > 0) {
      ax.step = 1;
      ax.t_delta = 1.0 / d;
      ax.t_max = (ax.cur + 1 - s_i) * ax.t_delta;
    } else if (d < 0) {
      ax.step = -1;
      ax.t_delta = -1.0 / d;
      ax.t_max = (s_i - ax.cur) * ax.t_delta;
    } else {
      ax.step = 0;
      ax.t_delta = 0;
      ax.t_max = 2.0;  // Never.
    }
    return ax;
  };
  const Axis ax = setup(s.x(), e.x()), ay = setup(s.y(), e.y()), az = setup(s.z(), e.z());
  int x = ax.cur, y = ay.cur, z = az.cur;
  double tx = ax.t_max, ty = ay.t_max, tz = az.t_max;
  const int max_steps = std::abs(ax.end - x) + std::abs(ay.end - y) + std::abs(az.end - z) + 1;
  for (int k = 0; k <= max_steps; ++k) {
    if (!f(Eigen::Vector3i(x, y, z))) return;
    if (x == ax.end && y == ay.end && z == az.end) return;
    // Smallest t_max; ties go to the lower axis.
    if (ty < tx ? tz < ty : tz < tx) {
      if (tz > 1.0) return;
      z += az.step;
      tz += az.t_delta;
    } else if (ty < tx) {
      if (ty > 1.0) return;
      y += ay.step;
      ty += ay.t_delta;
    } else {
      if (tx > 1.0) return;
      x += ax.step;
      tx += ax.t_delta;
    }
  }
}

}  // namespace ooe::mapping
