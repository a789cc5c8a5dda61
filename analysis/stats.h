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

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/found_times.h"
#include "analysis/results.h"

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

// One trial's outcome as the statistics see it.
struct TrialOutcome {
  const TrialRecord* trial = nullptr;
  TrialFoundTimes found;
};

struct PlannerStats {
  std::string planner;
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
};

struct Comparison {
  std::string planner_a, planner_b;
  int k = 0;
  MannWhitney test;
};

struct ScenarioStats {
  std::string scenario;
  int num_objects = 0;  // K.
  double mission_s = 0;
  std::vector<PlannerStats> planners;   // Sorted by name.
  std::vector<Comparison> comparisons;  // Every planner pair (a < b by name), k = 1..K.
};

// Groups outcomes by scenario and planner (sorted by name). Throws InputError when trials of one
// scenario disagree on the number of objects or the mission length.
std::vector<ScenarioStats> computeStats(const std::vector<TrialOutcome>& outcomes);

// stats.json content ("format": "ooe.stats/1").
nlohmann::json statsToJson(const std::vector<ScenarioStats>& stats,
                           const nlohmann::json& provenance);

}  // namespace ooe::analysis
