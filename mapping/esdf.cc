// Incremental ESDF (Voxblox-style raise / lower wavefronts, 26-connectivity, quasi-Euclidean steps)
// and its batch rebuild. See semantic_map.h for the definition of the field.
//
// The field is a shortest path over the 26-neighbour graph (steps r, sqrt2 r, sqrt3 r), so it has
// one value whatever the order of updates: the incremental field equals a batch rebuild exactly.
// Sources: band voxels (value |TSDF|) and, across a sign change between a band voxel and a voxel
// outside the band, half the step (the surface crosses that segment; the TSDF jumps there, e.g.
// -0.19 -> +0.49 at a grazing view, and without this source the outside voxel's side reads the
// distance to a farther surface). Band voxels keep their TSDF as value but relay a smaller path
// value ("relay"), so a two-voxel band does not block the shortest path to the surface.

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ooe/mapping/map_impl.h"

namespace ooe::mapping {

namespace {

inline float signOf(float d) { return d >= 0.f ? 1.f : -1.f; }

}  // namespace

void SemanticMap::Impl::setFixed(EsdfVoxel* e, float tsdf) const {
  e->fixed = 1;
  e->distance = tsdf;
  e->relay = std::fabs(tsdf);
  e->parent = kNoParent;
}

void SemanticMap::Impl::resetEsdf(EsdfVoxel* e) const {
  e->distance = signOf(e->distance) * max_dist;
  e->relay = max_dist;
  e->parent = kNoParent;
}

void SemanticMap::Impl::pushOpen(const Eigen::Vector3i& v, EsdfVoxel* e) {
  if (e->in_queue) return;
  if (buckets.empty()) {
    // Bucket width r / 2 over [0, max]: near-Dijkstra order; correctness does not depend on it
    // (label-correcting: a voxel is re-queued whenever its value drops).
    const int nb = static_cast<int>(std::ceil(max_dist / (0.5 * r))) + 2;
    buckets.resize(nb);
  }
  int k = static_cast<int>(propValue(*e) / (0.5f * static_cast<float>(r)));
  k = std::clamp(k, 0, static_cast<int>(buckets.size()) - 1);
  e->in_queue = 1;
  buckets[k].push_back(v);
}

void SemanticMap::Impl::processRaise() {
  // Reset the parent subtree of every raised voxel; neighbours that keep a valid value go to the
  // lower queue so that they flow back into the reset region.
  const Neighbours& nb = neighbours();
  size_t head = 0;
  while (head < raise.size()) {
    const Eigen::Vector3i v = raise[head++];
    const bool interior = isInterior(v);
    Block* bv = findW(blockOf(v));
    const int lin_v = linearOf(v);
    for (int k = 0; k < 26; ++k) {
      const Eigen::Vector3i u = v + nb.offset[k];
      EsdfVoxel* pe = esdfNeighbour(bv, lin_v, interior, u, k);
      if (pe == nullptr) continue;
      EsdfVoxel& e = *pe;
      if (!e.observed) continue;
      if (e.parent == 25 - k) {
        // Derived from v: reset (a band voxel falls back to its own value and stays a source).
        if (e.fixed) {
          setFixed(&e, e.distance);
          pushOpen(u, &e);
        } else {
          resetEsdf(&e);
        }
        raise.push_back(u);
        ++esdf_changed;
      } else {
        pushOpen(u, &e);
      }
    }
  }
  raise.clear();
}

int SemanticMap::Impl::processOpen() {
  const Neighbours& nb = neighbours();
  int changed = 0;
  for (;;) {
    // Lowest non-empty bucket first. A voxel lowered while queued stays in its old (higher) bucket,
    // so its neighbours may land below the current bucket: always rescan from the bottom.
    size_t bi = 0;
    while (bi < buckets.size() && buckets[bi].empty()) ++bi;
    if (bi == buckets.size()) break;
    {
      // Swap the bucket out for the (empty) scratch vector, so capacities are recycled instead of
      // every processed bucket growing a fresh vector.
      std::vector<Eigen::Vector3i>& cur = open_scratch;
      cur.clear();
      cur.swap(buckets[bi]);
      for (const Eigen::Vector3i& v : cur) {
        Block* bv = findW(blockOf(v));
        const int lin_v = linearOf(v);
        EsdfVoxel& ev = bv->esdf[lin_v];
        ev.in_queue = 0;
        if (propValue(ev) >= max_dist) continue;
        // Two thirds of the voxels of a 16^3 block have all 26 neighbours in the same block: no
        // block lookups for them.
        const bool interior = isInterior(v);
        for (int k = 0; k < 26; ++k) {
          const Eigen::Vector3i u = v + nb.offset[k];
          EsdfVoxel* pe = esdfNeighbour(bv, lin_v, interior, u, k);
          if (pe == nullptr) continue;
          EsdfVoxel& e = *pe;
          if (!e.observed) continue;
          if (relax(ev, step_m[k], &e)) {
            e.parent = static_cast<uint8_t>(25 - k);
            ++changed;
            pushOpen(u, &e);
          }
        }
      }
    }
  }
  return changed;
}

void SemanticMap::Impl::syncEsdf() {
  if (!esdf_stale.load(std::memory_order_acquire)) return;
  std::lock_guard<std::mutex> lock(esdf_mutex);
  if (!esdf_stale.load(std::memory_order_relaxed)) return;  // Another reader did it.
  if (esdf_rebuild) {
    batchEsdf();
  } else {
    updateEsdf();
  }
}

void SemanticMap::Impl::updateEsdf() {
  const auto t0 = std::chrono::steady_clock::now();
  const Neighbours& nb = neighbours();
  // Voxblox's min_diff: small band changes (the running average settling) are not propagated.
  const float min_diff = static_cast<float>(config.esdf_min_diff_m);
  esdf_changed = 0;
  for (const Eigen::Vector3i& v : esdf_pending) {
    Block* b = findW(blockOf(v));
    const int lin = linearOf(v);
    EsdfVoxel& e = b->esdf[lin];
    e.pending = 0;
    const TsdfVoxel& t = b->tsdf[lin];
    if (t.weight <= kWeightEpsilon) continue;
    const float d = t.distance;
    const float s = signOf(d);
    if (std::fabs(d) <= band) {
      // Fixed band: copies the TSDF.
      if (!e.observed) {
        e.observed = 1;
        setFixed(&e, d);
        pushOpen(v, &e);
        ++esdf_changed;
      } else if (!e.fixed || (signOf(e.distance) != s) || std::fabs(e.distance - d) > min_diff) {
        const float old_prop = propValue(e);
        const bool sign_changed = signOf(e.distance) != s;
        const bool relayed =
            e.fixed && !sign_changed && e.parent != kNoParent && old_prop < std::fabs(d);
        if (relayed) {
          // Still relays a smaller path value (kept valid by the raise wavefront).
          e.distance = d;
        } else {
          setFixed(&e, d);
        }
        if (sign_changed || propValue(e) > old_prop + 1e-6f) raise.push_back(v);
        pushOpen(v, &e);
        ++esdf_changed;
      }
      continue;
    }
    if (!e.observed) {
      // Newly observed outside the band: take the best value from its neighbours, then spread.
      e.observed = 1;
      e.fixed = 0;
      e.distance = s;
      resetEsdf(&e);
      const bool interior = isInterior(v);
      for (int k = 0; k < 26; ++k) {
        const Eigen::Vector3i u = v + nb.offset[k];
        const EsdfVoxel* pn = esdfNeighbour(b, lin, interior, u, k);
        if (pn == nullptr) continue;
        const EsdfVoxel& n = *pn;
        if (!n.observed || propValue(n) >= max_dist) continue;
        if (relax(n, step_m[25 - k], &e)) e.parent = static_cast<uint8_t>(k);
      }
      pushOpen(v, &e);
      ++esdf_changed;
    } else if (e.fixed || signOf(e.distance) != s) {
      // Left the band or changed side: reset it and the values derived from it.
      e.fixed = 0;
      e.distance = s;
      resetEsdf(&e);
      raise.push_back(v);
      ++esdf_changed;
    }
  }
  processRaise();
  esdf_changed += processOpen();
  ++esdf_stats.updates;
  esdf_stats.voxels_queued += static_cast<int64_t>(esdf_pending.size());
  esdf_stats.voxels_changed += esdf_changed;
  esdf_stats.ms +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  esdf_pending.clear();
  esdf_stale.store(false, std::memory_order_release);
}

void SemanticMap::Impl::batchEsdf() {
  esdf_pending.clear();  // The rebuild below resets every voxel's pending flag.
  raise.clear();
  for (auto& q : buckets) q.clear();
  std::vector<const Block*> sorted;
  for (auto& [key, b] : blocks) sorted.push_back(b.get());
  std::sort(sorted.begin(), sorted.end(), [](const Block* a, const Block* b) {
    return packIndex(a->index) < packIndex(b->index);
  });
  for (const Block* cb : sorted) {
    Block* b = const_cast<Block*>(cb);
    for (int i = 0; i < n3; ++i) {
      const TsdfVoxel& t = b->tsdf[i];
      EsdfVoxel& e = b->esdf[i];
      e = EsdfVoxel{};
      if (t.weight <= kWeightEpsilon) continue;
      e.observed = 1;
      if (std::fabs(t.distance) <= band) {
        setFixed(&e, t.distance);
        pushOpen(voxelOf(b->index, i), &e);
      } else {
        e.distance = signOf(t.distance);
        resetEsdf(&e);
      }
    }
  }
  processOpen();
  esdf_rebuild = false;
  esdf_stale.store(false, std::memory_order_release);
}

}  // namespace ooe::mapping
