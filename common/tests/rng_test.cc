#include "ooe/common/rng.h"

#include <gtest/gtest.h>

namespace ooe {
namespace {

TEST(Rng, DerivedStreamsAreStableAndDistinct) {
  EXPECT_EQ(deriveSeed(7, "planner"), deriveSeed(7, "planner"));
  EXPECT_NE(deriveSeed(7, "planner"), deriveSeed(7, "detector"));
  EXPECT_NE(deriveSeed(7, "planner"), deriveSeed(8, "planner"));
  Rng a = makeRng(3, "x"), b = makeRng(3, "x");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a(), b());
}

TEST(Rng, UniformAndNormalMoments) {
  Rng rng = makeRng(1, "moments");
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double z = standardNormal(rng);
    nsum += z;
    nsum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12, 0.003);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsum2 / n, 1.0, 0.02);
}

}  // namespace
}  // namespace ooe
