#pragma once
// Seeded randomness. One master seed per trial; every generator is derived from it by name and
// passed explicitly. Never seed from the clock.

#include <cstdint>
#include <random>
#include <string_view>

namespace ooe {

using Rng = std::mt19937_64;

// SplitMix64 finaliser: a well-mixed 64-bit hash step.
uint64_t splitMix64(uint64_t x);

// Seed of the named stream derived from a master seed ("planner", "detector", "depth_noise", ...).
// Stable across runs and platforms (FNV-1a of the name, mixed with the master seed).
uint64_t deriveSeed(uint64_t master_seed, std::string_view stream);

inline Rng makeRng(uint64_t master_seed, std::string_view stream) {
  return Rng(deriveSeed(master_seed, stream));
}

// Portable uniform double in [0, 1) from a generator (std::uniform_real_distribution's output is
// implementation-defined; this one is not, so results match across standard libraries).
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
// Portable standard normal (Box-Muller on uniform01).
double standardNormal(Rng& rng);
// Portable integer in [0, n).
inline uint64_t uniformIndex(Rng& rng, uint64_t n) { return n == 0 ? 0 : rng() % n; }

}  // namespace ooe
