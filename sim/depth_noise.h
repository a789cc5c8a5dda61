#pragma once
// Seeded depth noise of a stereo camera (Intel RealSense D435-like), off by default.
//
// Stereo depth comes from disparity D = f B / z; a disparity error of sigma_D pixels becomes a
// depth error sigma_z = z^2 sigma_D / (f B), i.e. it grows with z^2. We write it as
//     sigma(z) = sigma_at_1m_m * z^2          (z in metres)
// (D435 at 848 px: f ~ 430 px, B = 50 mm, sigma_D ~ 0.04-0.08 px gives 0.002-0.004 m at 1 m).
// Each valid pixel (z > 0), in row-major order, becomes z + sigma(z) n with n =
// standardNormal(rng); then, when dropout_probability > 0, it is dropped (set to 0, no return) with
// that probability (one uniform01 draw per valid pixel). A noisy z <= 0 is also reported as 0.
// Pixels with no return stay 0 and draw nothing, so the same seed and the same clean image give the
// same noisy image.

#include <cstddef>  // common/image.h uses size_t without including it.

#include "ooe/common/image.h"
#include "ooe/common/rng.h"
#include "ooe/sim/config.h"

namespace ooe::sim {

// Standard deviation of the depth noise at depth z (metres).
double depthSigmaM(const DepthNoiseConfig& config, double z_m);

// Applies the model in place; does nothing when config.enabled is false.
void applyDepthNoise(const DepthNoiseConfig& config, Rng& rng, DepthImage* depth);

}  // namespace ooe::sim
