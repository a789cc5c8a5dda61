#include "ooe/analysis/regress.h"

#include <gtest/gtest.h>

#include "ooe/analysis/tests/fixtures.h"
#include "ooe/common/status.h"

namespace ooe::analysis {
namespace {

// A sweep of `n` ours trials whose first object is found at t0 + 30 i and second at 2 t0 + 30 i.
std::unique_ptr<Analysis> sweep(const testing::TempDir& dir, double t0, int n) {
  for (int i = 0; i < n; ++i) {
    testing::writeTrial(dir.path(), testing::trialJson("ours", i, "completed",
                                                       {t0 + 30.0 * i, 2 * t0 + 30.0 * i}, 900));
  }
  return analyzeDir(dir.str(), {.from_checkpoints = false});
}

TEST(Regress, SameSweepPassesMuchSlowerFailsNamingPlannerAndK) {
  testing::TempDir base_dir("base"), same_dir("same"), slow_dir("slow"), bit_dir("bit");
  const auto base = sweep(base_dir, 60, 8);
  const auto baseline = makeBaseline(*base, {{"version", "test"}});
  EXPECT_EQ(baseline["format"], "ooe.baseline/1");
  EXPECT_DOUBLE_EQ(baseline["checkpoint_period_s"].get<double>(), 30.0);  // No checkpoints listed.

  const auto same = compareToBaseline(*sweep(same_dir, 60, 8), baseline, {});
  ASSERT_EQ(same.rows.size(), 2u);
  EXPECT_FALSE(same.anyWorse());
  EXPECT_DOUBLE_EQ(same.rows[0].test.p, 1.0);

  // Every time 300 s later: medians 165 -> 465 (k=1) and 225 -> 525 (k=2), samples disjoint.
  const auto slow = compareToBaseline(*sweep(slow_dir, 360, 8), baseline, {});
  ASSERT_EQ(slow.rows.size(), 2u);
  EXPECT_TRUE(slow.anyWorse());
  EXPECT_TRUE(slow.rows[0].worse);
  EXPECT_EQ(slow.rows[0].planner, "ours");
  EXPECT_EQ(slow.rows[0].k, 1);
  EXPECT_DOUBLE_EQ(slow.rows[0].base_median_s, 165.0);
  EXPECT_DOUBLE_EQ(slow.rows[0].new_median_s, 465.0);
  EXPECT_LT(slow.rows[0].test.p, 0.01);

  // 15 s later: significant? The samples overlap heavily; and +15 s is below one checkpoint period.
  const auto bit = compareToBaseline(*sweep(bit_dir, 75, 8), baseline, {});
  EXPECT_FALSE(bit.anyWorse());
}

// A trial that ends early writes a closing checkpoint off the period grid (30, 60, 66.61 s): the
// period is what the trials were configured with, else the regular spacing, never 6.61 s.
TEST(Regress, CheckpointPeriodIgnoresTheClosingCheckpointOfAnEarlyEnd) {
  for (const bool configured : {false, true}) {
    testing::TempDir dir(configured ? "period_cfg" : "period_gap");
    for (int i = 0; i < 3; ++i) {
      nlohmann::json j = testing::trialJson("ours", i, "exhausted", {30.0, 60.0}, 120);
      j["sim_time_s"] = 66.61 + i;
      for (const double t : {30.0, 60.0, 66.61 + i})
        j["checkpoints"].push_back({{"time_s", t}, {"file", "checkpoints/x.map"}});
      if (configured) j["config"] = {{"checkpoint_period_s", 20.0}};
      testing::writeTrial(dir.path(), j);
    }
    const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
    EXPECT_DOUBLE_EQ(checkpointPeriod(*a), configured ? 20.0 : 30.0);
    EXPECT_DOUBLE_EQ(makeBaseline(*a, {})["checkpoint_period_s"].get<double>(),
                     configured ? 20.0 : 30.0);
  }
}

TEST(Regress, ToleranceAndMinIncreaseGateTheVerdict) {
  testing::TempDir base_dir("base2"), slow_dir("slow2");
  const auto baseline = makeBaseline(*sweep(base_dir, 60, 8), {});
  const auto slow = sweep(slow_dir, 360, 8);
  RegressOptions lax;
  lax.tolerance = 5.0;  // 500 %: 165 -> 465 s is within it.
  EXPECT_FALSE(compareToBaseline(*slow, baseline, lax).anyWorse());
  RegressOptions big_abs;
  big_abs.min_increase_s = 600;
  EXPECT_FALSE(compareToBaseline(*slow, baseline, big_abs).anyWorse());
}

TEST(Regress, BadBaselineIsInputError) {
  testing::TempDir dir("bad");
  const auto a = sweep(dir, 60, 3);
  EXPECT_THROW(compareToBaseline(*a, nlohmann::json{{"format", "nope"}}, {}), InputError);
  auto b = makeBaseline(*a, {});
  b["scenarios"][0]["planners"][0]["planner"] = "other";
  EXPECT_THROW(compareToBaseline(*a, b, {}), InputError);  // Nothing comparable.
  b = makeBaseline(*a, {});
  b["scenarios"][0]["planners"][0]["k"][0].erase("times_s");
  EXPECT_THROW(compareToBaseline(*a, b, {}), InputError);
}

}  // namespace
}  // namespace ooe::analysis
