#include "ooe/sim/depth_noise.h"

namespace ooe::sim {

double depthSigmaM(const DepthNoiseConfig& config, double z_m) {
  return config.sigma_at_1m_m * z_m * z_m;
}

void applyDepthNoise(const DepthNoiseConfig& config, Rng& rng, DepthImage* depth) {
  if (!config.enabled || depth == nullptr) return;
  const bool dropout = config.dropout_probability > 0;
  for (float& z : depth->pixels()) {
    if (!(z > 0.f)) continue;
    const double noisy = z + depthSigmaM(config, z) * standardNormal(rng);
    const bool dropped = dropout && uniform01(rng) < config.dropout_probability;
    z = (dropped || noisy <= 0) ? 0.f : static_cast<float>(noisy);
  }
}

}  // namespace ooe::sim
