#pragma once
// Statistics of time to find k objects (paper Fig. 3), per scenario and planner.
//
// Definitions (stated once, used everywhere):
//  - Time to find k objects in a trial = the k-th smallest found time; censored at the mission
//    length mission_s when fewer than k objects were found (paper §IV-A: "censored at 15 min").
//  - Quantiles: linear interpolation between order statistics, Hyndman & Fan type 7 (R's default,
//    numpy's "linear"): Q(p) = x[j] + (h - j) (x[j+1] - x[j]), h = (n - 1) p, j = floor(h), on
//    sorted values with censored values at mission_s.
//  - Mann–Whitney U, two-sided: censored values rank above every observed time and tie with each
//    other; ties get average ranks. U_a = R_a - n_a (n_a + 1) / 2 = #(a > b) + 0.5 #(a = b).
//    p-value: exact permutation distribution when there are no ties and n_a, n_b <= 30; otherwise
//    the normal approximation with tie-corrected variance
//      sigma^2 = n_a n_b / 12 ((n + 1) - sum(t^3 - t) / (n (n - 1)))
//    and continuity correction z = (|U_a - n_a n_b / 2| - 0.5) / sigma, p = 2 (1 - Phi(z)) <= 1.
//  - Cliff's delta(a, b) = (#(a > b) - #(a < b)) / (n_a n_b) = 2 U_a / (n_a n_b) - 1, with the
//    same ordering (censored largest). Positive: a takes longer than b.
//  - Coverage = observed fraction of the explorable free volume (trial.json "coverage"). Time to
//    50 % / 90 % coverage = first checkpoint time with coverage >= 0.5 / 0.9, censored at mission_s
//    when never reached, with the same type-7 quantiles.
//  - Object search (analysis/object_search.h): first detection time per object, latency = found
//    time - first detection (objects both detected and found), object precision per run; type-7
//    quantiles of plain values over the objects / runs that have them (none censored).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ooe/analysis/found_times.h"
#include "ooe/analysis/object_search.h"
#include "ooe/analysis/results.h"

namespace ooe::analysis {

// A time to find, possibly censored (then value_s == mission_s).
struct CensoredTime {
  double value_s = 0;
  bool censored = false;
};

// Sorts ascending with censored values last (ties among them).
bool censoredLess(const CensoredTime& a, const CensoredTime& b);

// Time to find k (1-based) objects from one trial's per-object found times.
CensoredTime timeToFindK(const std::vector<std::optional<double>>& found_times_s, int k,
                         double mission_s);

// Type-7 quantile of values (need not be sorted); p in [0, 1]. values must not be empty.
double quantileType7(std::vector<double> values, double p);

struct BoxStats {
  int n = 0;
  int censored = 0;
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0, mean = 0;
};
BoxStats boxStats(const std::vector<CensoredTime>& times);

// Tukey's whiskers (as matplotlib's boxplot, whis = 1.5): each reaches the most extreme value
// within 1.5 IQR of its quartile (fences q1 - 1.5 IQR, q3 + 1.5 IQR); values beyond are outliers,
// drawn as points. Censored values take part at mission_s.
struct Whiskers {
  double low = 0, high = 0;
  std::vector<CensoredTime> outliers;  // Ascending.
};
Whiskers tukeyWhiskers(const std::vector<CensoredTime>& times, const BoxStats& box);

struct MannWhitney {
  double u_a = 0;  // U of sample a: #(a > b) + 0.5 #(a = b).
  double u_b = 0;  // n_a n_b - u_a.
  double z = 0;    // Normal-approximation z (continuity corrected, >= 0); 0 when exact.
  double p = 1;    // Two-sided p-value.
  bool exact = false;
  double cliffs_delta = 0;
  int n_a = 0, n_b = 0;
};
// Throws std::invalid_argument if a sample is empty.
MannWhitney mannWhitneyU(const std::vector<CensoredTime>& a, const std::vector<CensoredTime>& b);

// Wilcoxon signed-rank test, two-sided, on paired times (a[i] with b[i], the same seed: two
// variants of one planner draw the same random numbers, so a seed's runs differ only by the
// variant). Differences a - b with censored values at mission_s; zero differences dropped
// (Wilcoxon's method), |d| ranked with average ranks for ties. W+ = sum of the ranks of positive
// differences. p: exact (the distribution of W+ over the 2^n sign patterns) when no |d| ties and
// n <= 30; else the normal approximation with tie correction
//   sigma^2 = n (n + 1) (2n + 1) / 24 - sum(t^3 - t) / 48, z = (|W+ - n (n + 1) / 4| - 0.5) /
//   sigma.
// n = 0 (all pairs equal): p = 1.
struct WilcoxonSignedRank {
  int pairs = 0;    // Pairs compared.
  int nonzero = 0;  // n: pairs with a difference.
  double w_plus = 0, w_minus = 0;
  double z = 0;  // 0 when exact.
  double p = 1;
  bool exact = false;
};
// Throws std::invalid_argument if the samples differ in length.
WilcoxonSignedRank wilcoxonSignedRank(const std::vector<CensoredTime>& a,
                                      const std::vector<CensoredTime>& b);

// Type-7 box statistics of plain (uncensored) values; n = 0 for none.
BoxStats boxStatsOf(const std::vector<double>& values);

// Time to reach a coverage level over a planner's runs.
struct CoverageTimeStats {
  int n = 0;        // Runs whose trial.json states the time (a number or null = never).
  int reached = 0;  // Of those, runs that reached the level.
  BoxStats box;     // Never-reached runs counted at mission_s (box.censored of them).
  // The median is a lower bound: it rests on a run that never reached the level.
  bool medianCensored() const { return n > 0 && reached <= n / 2; }
};

// Coverage of the explorable free volume over a planner's non-failed runs; each statistic over the
// runs that record its value.
struct CoverageStats {
  int runs = 0;                     // Runs with coverage data (TrialRecord::hasCoverage).
  BoxStats final;                   // coverage.final.
  CoverageTimeStats t50, t90;       // coverage.time_to_50_s, time_to_90_s.
  BoxStats object_gain_share;       // planner_stats.object_gain_share.
  BoxStats labelled_surface_last;   // labelled_surface at the run's last checkpoint holding it.
  BoxStats labelled_frontier_last;  // labelled_frontier likewise.
  int exhausted = 0;                // status == exhausted among all non-failed runs.
};

// Median and quartiles of coverage over time, one planner: at each checkpoint time (of any run
// with checkpoint coverage) each such run contributes its coverage at its last checkpoint at or
// before that time (held after its last checkpoint: the map is final once the trial ends; 0 before
// its first checkpoint: nothing observed yet).
struct CoverageCurve {
  int runs = 0;  // Runs with checkpoint coverage.
  std::vector<double> time_s, q1, median, q3;
};

// One trial's outcome as the statistics see it.
struct TrialOutcome {
  const TrialRecord* trial = nullptr;
  TrialFoundTimes found;
  // Per trial.objects entry, its first detection (empty: never, or not recorded:
  // trial->records_first_detections says which).
  std::vector<std::optional<double>> first_detection_s;
  bool has_planner_steps = false;  // planner_steps.csv was read (precision below).
  ObjectPrecision precision;       // Over planner_steps.csv with the found times above.
  // precision.value() when planner_steps.csv was read; empty otherwise or without such steps.
  std::optional<double> objectPrecision() const {
    return has_planner_steps ? precision.value() : std::nullopt;
  }
};

// Object search over a planner's non-failed runs (definitions above).
struct ObjectSearchStats {
  int runs = 0;              // Runs whose trial.json records first detections.
  int objects = 0;           // Objects in those runs.
  int detected = 0;          // Of those, detected at least once.
  BoxStats first_detection;  // first_detection_s of the detected objects [s].
  int found_undetected = 0;  // Found objects with no detection recorded (runs above).
  BoxStats latency;          // found - first_detection over objects detected and found [s].
  double precision_radius_m = kObjectPrecisionRadiusM;
  BoxStats object_precision;  // Per run with a value.
  int precision_steps = 0;    // Pooled over the runs: ObjectPrecision::steps,
  int precision_toward = 0;   // and ::toward_unfound.
};

// One planner in one sweep variant (variant "" when the sweep has none).
struct PlannerStats {
  std::string planner;
  std::string variant;
  // "planner" or "planner [variant]": how figures and tables name the group.
  std::string label() const { return variant.empty() ? planner : planner + " [" + variant + "]"; }
  int trials = 0;                          // All trials, failed included.
  int failed = 0;                          // status == failed: excluded from the time statistics.
  std::vector<std::string> failed_trials;  // Their trial.json paths.
  int collided = 0, exhausted = 0;
  int found_all = 0;  // Runs that found all K objects.
  // times[k-1]: time to find k objects of each non-failed trial (order of trials).
  std::vector<std::vector<CensoredTime>> times;
  std::vector<long long> seeds;           // Seeds of the non-failed trials, same order.
  std::vector<const TrialOutcome*> runs;  // The non-failed trials, same order.
  std::vector<BoxStats> box;              // box[k-1].
  CoverageStats coverage;
  ObjectSearchStats object_search;
};

CoverageCurve coverageCurve(const PlannerStats& planner);

struct Comparison {
  std::string planner_a, planner_b;
  std::string variant_a, variant_b;
  std::string label_a, label_b;  // PlannerStats::label() of each side.
  int k = 0;
  MannWhitney test;
  // Two variants of one planner run on the same seeds: the paired test on those seeds (the
  // seeds both sides ran, matched); empty otherwise.
  std::optional<WilcoxonSignedRank> paired;
};

struct ScenarioStats {
  std::string scenario;
  int num_objects = 0;  // K.
  double mission_s = 0;
  std::vector<PlannerStats> planners;  // Sorted by variant, then planner name.
  // k = 1..K: every pair of planners of one variant (a < b by name), and every pair of variants of
  // one planner (a < b by variant name); not pairs that differ in both.
  std::vector<Comparison> comparisons;
};

// Groups outcomes by scenario, variant and planner. Variants come in `variant_order` (the sweep
// file's order, from manifest.json), those not in it after, by name; planners by name. Throws
// InputError when trials of one scenario disagree on the number of objects or the mission length.
// precision_radius_m: recorded in ObjectSearchStats (the outcomes' precision was computed with it).
std::vector<ScenarioStats> computeStats(const std::vector<TrialOutcome>& outcomes,
                                        const std::vector<std::string>& variant_order = {},
                                        double precision_radius_m = kObjectPrecisionRadiusM);

// stats.json content ("format": "ooe.stats/1").
nlohmann::json statsToJson(const std::vector<ScenarioStats>& stats,
                           const nlohmann::json& provenance);

}  // namespace ooe::analysis
