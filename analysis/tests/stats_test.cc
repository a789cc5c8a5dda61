#include "ooe/analysis/stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ooe::analysis {
namespace {

CensoredTime obs(double t) { return {t, false}; }
CensoredTime cens(double mission_s) { return {mission_s, true}; }

TEST(Stats, TimeToFindKIsKthSmallestCensoredAtMission) {
  const std::vector<std::optional<double>> f = {90.0, std::nullopt, 30.0};
  EXPECT_DOUBLE_EQ(timeToFindK(f, 1, 900).value_s, 30.0);
  EXPECT_FALSE(timeToFindK(f, 1, 900).censored);
  EXPECT_DOUBLE_EQ(timeToFindK(f, 2, 900).value_s, 90.0);
  const auto k3 = timeToFindK(f, 3, 900);
  EXPECT_TRUE(k3.censored);
  EXPECT_DOUBLE_EQ(k3.value_s, 900.0);
}

TEST(Stats, QuantilesType7ByHand) {
  // {1,2,3,4}: h = 3p; Q(.25) = 1 + .75 = 1.75, Q(.5) = 2.5, Q(.75) = 3 + .25 = 3.25.
  EXPECT_DOUBLE_EQ(quantileType7({4, 1, 3, 2}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantileType7({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantileType7({4, 1, 3, 2}, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantileType7({7}, 0.75), 7.0);
  const auto b = boxStats({obs(60), cens(900), obs(30)});
  EXPECT_EQ(b.n, 3);
  EXPECT_EQ(b.censored, 1);
  EXPECT_DOUBLE_EQ(b.min, 30);
  EXPECT_DOUBLE_EQ(b.median, 60);
  EXPECT_DOUBLE_EQ(b.q1, 45);   // h = 0.5.
  EXPECT_DOUBLE_EQ(b.q3, 480);  // h = 1.5: 60 + 0.5 (900 - 60).
  EXPECT_DOUBLE_EQ(b.max, 900);
}

// Tukey's rule on values worked by hand: 1..9 and 30: Q1 = 3.25, Q3 = 7.75, IQR = 4.5, fences
// -3.5 and 14.5: whiskers 1 and 9, 30 an outlier (matplotlib draws the same).
TEST(Stats, TukeyWhiskersByHand) {
  std::vector<CensoredTime> t;
  for (int i = 1; i <= 9; ++i) t.push_back({static_cast<double>(i), false});
  t.push_back({30.0, true});
  const BoxStats b = boxStats(t);
  EXPECT_DOUBLE_EQ(b.q1, 3.25);
  EXPECT_DOUBLE_EQ(b.q3, 7.75);
  const Whiskers w = tukeyWhiskers(t, b);
  EXPECT_DOUBLE_EQ(w.low, 1.0);
  EXPECT_DOUBLE_EQ(w.high, 9.0);
  ASSERT_EQ(w.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(w.outliers[0].value_s, 30.0);
  EXPECT_TRUE(w.outliers[0].censored);
  // All equal: no spread, no outliers, whiskers on the box.
  const std::vector<CensoredTime> same(5, {60.0, false});
  const Whiskers ws = tukeyWhiskers(same, boxStats(same));
  EXPECT_DOUBLE_EQ(ws.low, 60.0);
  EXPECT_DOUBLE_EQ(ws.high, 60.0);
  EXPECT_TRUE(ws.outliers.empty());
  // A low outlier: 100, 101, 102, 103 and 10.
  const std::vector<CensoredTime> low = {
      {100, false}, {101, false}, {102, false}, {103, false}, {10, false}};
  const Whiskers wl = tukeyWhiskers(low, boxStats(low));
  EXPECT_DOUBLE_EQ(wl.low, 100.0);
  EXPECT_DOUBLE_EQ(wl.high, 103.0);
  ASSERT_EQ(wl.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(wl.outliers[0].value_s, 10.0);
}

// Wilcoxon signed-rank by hand. d = 1..5 (all a > b): W+ = 15, exact two-sided p = 2/32.
// d = -1, 2, 3, -4, 5, 6: W+ = 16, W- = 5; sign patterns of 1..6 with W+ <= 5 are 10 of 64, so
// p = 20/64 = 0.3125 (scipy.stats.wilcoxon gives the same). Zero differences are dropped; ties
// take the normal approximation.
TEST(Stats, WilcoxonSignedRankByHand) {
  const auto times = [](std::vector<double> v) {
    std::vector<CensoredTime> t;
    for (double x : v) t.push_back({x, false});
    return t;
  };
  const auto zeros = times({100, 100, 100, 100, 100});
  const WilcoxonSignedRank all = wilcoxonSignedRank(times({101, 102, 103, 104, 105}), zeros);
  EXPECT_EQ(all.nonzero, 5);
  EXPECT_DOUBLE_EQ(all.w_plus, 15.0);
  EXPECT_DOUBLE_EQ(all.w_minus, 0.0);
  EXPECT_TRUE(all.exact);
  EXPECT_DOUBLE_EQ(all.p, 2.0 / 32.0);
  const auto base = times({10, 10, 10, 10, 10, 10, 10});
  const WilcoxonSignedRank mixed = wilcoxonSignedRank(times({9, 12, 13, 6, 15, 16, 10}), base);
  EXPECT_EQ(mixed.pairs, 7);
  EXPECT_EQ(mixed.nonzero, 6);  // The 10 - 10 pair is dropped.
  EXPECT_DOUBLE_EQ(mixed.w_plus, 16.0);
  EXPECT_DOUBLE_EQ(mixed.w_minus, 5.0);
  EXPECT_DOUBLE_EQ(mixed.p, 20.0 / 64.0);
  // Swapping the sides swaps W+ and W-, not p.
  const WilcoxonSignedRank swapped = wilcoxonSignedRank(base, times({9, 12, 13, 6, 15, 16, 10}));
  EXPECT_DOUBLE_EQ(swapped.w_plus, 5.0);
  EXPECT_DOUBLE_EQ(swapped.p, mixed.p);
  // Ties in |d| (1, 1, 2, 3): normal approximation; average ranks 1.5, 1.5, 3, 4, W+ = 10,
  // mean 5, sigma^2 = 4*5*9/24 - (8 - 2)/48 = 7.375, z = (5 - 0.5) / sqrt(7.375).
  const WilcoxonSignedRank tied = wilcoxonSignedRank(times({1, 1, 2, 3}), times({0, 0, 0, 0}));
  EXPECT_FALSE(tied.exact);
  EXPECT_DOUBLE_EQ(tied.w_plus, 10.0);
  EXPECT_NEAR(tied.z, 4.5 / std::sqrt(7.375), 1e-12);
  EXPECT_NEAR(tied.p, std::erfc(tied.z / std::sqrt(2.0)), 1e-12);
  // All equal: nothing to test.
  EXPECT_DOUBLE_EQ(wilcoxonSignedRank(base, base).p, 1.0);
  EXPECT_THROW(wilcoxonSignedRank(base, zeros), std::invalid_argument);
}

TEST(Stats, MannWhitneyExactNoTies) {
  // a = {1,2,3}, b = {4,5}: U_a = 0; P(U <= 0) = 1 / C(5,2) = 0.1; two-sided p = 0.2.
  const auto r = mannWhitneyU({obs(1), obs(2), obs(3)}, {obs(4), obs(5)});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u_a, 0);
  EXPECT_DOUBLE_EQ(r.u_b, 6);
  EXPECT_NEAR(r.p, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(r.cliffs_delta, -1.0);
  // a = {1,3}, b = {2,4}: U_a = 1; U over 6 arrangements = {0,1,2,2,3,4}; p = 2 * 2/6.
  const auto s = mannWhitneyU({obs(1), obs(3)}, {obs(2), obs(4)});
  EXPECT_DOUBLE_EQ(s.u_a, 1);
  EXPECT_NEAR(s.p, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.cliffs_delta, -0.5);
  // Symmetric: swapping the samples swaps U and flips delta, same p.
  const auto t = mannWhitneyU({obs(2), obs(4)}, {obs(1), obs(3)});
  EXPECT_DOUBLE_EQ(t.u_a, 3);
  EXPECT_NEAR(t.p, s.p, 1e-12);
  EXPECT_DOUBLE_EQ(t.cliffs_delta, 0.5);
}

TEST(Stats, MannWhitneyTiesAndCensoredByHand) {
  // a = {10, 20, 20, C}, b = {20, 30, C, C} (C censored at 900, ranked last, tied).
  // Pooled ranks: 10 -> 1; 20,20,20 -> 3; 30 -> 5; C,C,C -> 7. R_a = 1+3+3+7 = 14,
  // U_a = 14 - 4*5/2 = 4, U_b = 12. Ties: two groups of 3 -> sum(t^3 - t) = 48.
  // sigma^2 = 16/12 (9 - 48/56) = 10.857142857; z = (|4 - 8| - 0.5) / sigma = 1.0622097127;
  // p = erfc(z / sqrt 2) = 0.2881404915. delta = (2 - 10) / 16 = -0.5.
  const auto r = mannWhitneyU({obs(10), obs(20), obs(20), cens(900)},
                              {obs(20), obs(30), cens(900), cens(900)});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.u_a, 4);
  EXPECT_DOUBLE_EQ(r.u_b, 12);
  EXPECT_NEAR(r.z, 1.0622097127, 1e-9);
  EXPECT_NEAR(r.p, 0.2881404915, 1e-9);
  EXPECT_DOUBLE_EQ(r.cliffs_delta, -0.5);
}

TEST(Stats, CensoredRanksAboveAnObservedTimeAtMissionLength) {
  // An object found exactly at the mission end beats one never found.
  const auto r = mannWhitneyU({obs(900)}, {cens(900)});
  EXPECT_DOUBLE_EQ(r.u_a, 0);
  EXPECT_DOUBLE_EQ(r.cliffs_delta, -1);
  // All values tied: no evidence, p = 1.
  const auto all = mannWhitneyU({cens(900), cens(900)}, {cens(900)});
  EXPECT_DOUBLE_EQ(all.u_a, 1);
  EXPECT_DOUBLE_EQ(all.p, 1.0);
  EXPECT_DOUBLE_EQ(all.cliffs_delta, 0);
}

TEST(Stats, LargeSeparatedSamplesAreSignificant) {
  std::vector<CensoredTime> fast, slow;
  for (int i = 0; i < 30; ++i) {
    fast.push_back(obs(100 + i));
    slow.push_back(i < 20 ? cens(900) : obs(600 + i));
  }
  const auto r = mannWhitneyU(fast, slow);
  EXPECT_FALSE(r.exact);  // Ties among the censored.
  EXPECT_DOUBLE_EQ(r.u_a, 0);
  EXPECT_LT(r.p, 1e-6);
  EXPECT_DOUBLE_EQ(r.cliffs_delta, -1);
  const auto e = mannWhitneyU({obs(1), obs(2), obs(3), obs(4), obs(5)},
                              {obs(6), obs(7), obs(8), obs(9), obs(10)});
  EXPECT_TRUE(e.exact);
  EXPECT_NEAR(e.p, 2.0 / 252.0, 1e-12);  // 2 / C(10,5).
}

}  // namespace
}  // namespace ooe::analysis
