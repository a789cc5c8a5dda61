#include "ooe/sim/depth_noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ooe::sim {
namespace {

DepthImage rampImage() {
  DepthImage d(200, 100);
  for (int r = 0; r < d.height(); ++r)
    for (int c = 0; c < d.width(); ++c) d.at(c, r) = (c % 10 == 0) ? 0.f : 1.f + 3.f * r / 100;
  return d;
}

TEST(DepthNoise, OffByDefaultLeavesDepthUntouched) {
  DepthImage d = rampImage();
  const DepthImage before = d;
  Rng rng = makeRng(1, "depth_noise");
  applyDepthNoise(DepthNoiseConfig{}, rng, &d);
  EXPECT_EQ(d, before);
}

TEST(DepthNoise, SameSeedSameNoiseDifferentSeedDifferent) {
  DepthNoiseConfig c;
  c.enabled = true;
  c.dropout_probability = 0.1;
  DepthImage a = rampImage(), b = rampImage(), e = rampImage();
  Rng ra = makeRng(42, "depth_noise"), rb = makeRng(42, "depth_noise"),
      re = makeRng(43, "depth_noise");
  applyDepthNoise(c, ra, &a);
  applyDepthNoise(c, rb, &b);
  applyDepthNoise(c, re, &e);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, e);
}

TEST(DepthNoise, SigmaGrowsWithZSquaredAndNoReturnStaysZero) {
  DepthNoiseConfig c;
  c.enabled = true;
  c.sigma_at_1m_m = 0.01;
  EXPECT_DOUBLE_EQ(depthSigmaM(c, 2.0), 0.04);
  for (double z : {1.0, 3.0}) {
    DepthImage d(400, 250, static_cast<float>(z));
    Rng rng = makeRng(5, "depth_noise");
    applyDepthNoise(c, rng, &d);
    double sum = 0, sum2 = 0;
    for (float v : d.pixels()) {
      sum += v - z;
      sum2 += (v - z) * (v - z);
    }
    const double n = d.pixels().size();
    const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    EXPECT_NEAR(sigma, 0.01 * z * z, 0.01 * z * z * 0.02);  // 100k samples: ~0.2 % std error.
    EXPECT_NEAR(sum / n, 0.0, 4 * 0.01 * z * z / std::sqrt(n));
  }
  DepthImage zero(50, 50, 0.f);
  Rng rng = makeRng(5, "depth_noise");
  applyDepthNoise(c, rng, &zero);
  for (float v : zero.pixels()) EXPECT_EQ(v, 0.f);
}

TEST(DepthNoise, DropoutRemovesTheConfiguredFraction) {
  DepthNoiseConfig c;
  c.enabled = true;
  c.sigma_at_1m_m = 0.0;
  c.dropout_probability = 0.25;
  DepthImage d(400, 250, 2.f);
  Rng rng = makeRng(9, "depth_noise");
  applyDepthNoise(c, rng, &d);
  int dropped = 0;
  for (float v : d.pixels()) {
    if (v == 0.f)
      ++dropped;
    else
      EXPECT_EQ(v, 2.f);
  }
  EXPECT_NEAR(dropped / 100000.0, 0.25, 0.006);  // 4.4 sigma of a binomial at n = 1e5.
}

}  // namespace
}  // namespace ooe::sim
