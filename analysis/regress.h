#pragma once
// `ooe regress`: compare a sweep's time to find k objects with a committed baseline
// (results/baselines/*.json, "format": "ooe.baseline/1", written by --write-baseline).
//
// A (scenario, planner, k) got worse when all of:
//   median_new > median_base * (1 + tolerance)           (default tolerance 10 %),
//   median_new - median_base > min_increase_s            (default: one checkpoint period, since
//                                                          found times are quantised to it),
//   two-sided Mann-Whitney U p < alpha                    (default 0.05; censored ranked last).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ooe/analysis/analyze.h"

namespace ooe::analysis {

struct RegressOptions {
  double tolerance = 0.10;     // Relative growth of the median allowed.
  double min_increase_s = -1;  // Absolute growth allowed [s]; < 0: the checkpoint period.
  double alpha = 0.05;         // Significance level of the Mann-Whitney test.
};

// Checkpoint period of the trials [s]: the largest config.checkpoint_period_s they record; else
// the smallest spacing of consecutive checkpoints, the closing checkpoint of a trial that ended
// early left out (it falls between two periods); 30 if none.
double checkpointPeriod(const Analysis& a);

// The baseline JSON of an analysed sweep.
nlohmann::json makeBaseline(const Analysis& a, const nlohmann::json& provenance);

struct RegressRow {
  std::string scenario, planner;
  std::string variant;  // "" when the sweep has none.
  int k = 0;
  double base_median_s = 0, new_median_s = 0;
  MannWhitney test;  // a = new, b = baseline.
  bool worse = false;
};

struct RegressResult {
  std::vector<RegressRow> rows;
  std::vector<std::string> notes;  // Baseline entries missing from the sweep and vice versa.
  double min_increase_s = 0;       // Absolute threshold used.
  bool anyWorse() const;
};

// Throws InputError (naming `baseline_name`) for a malformed baseline or when nothing is
// comparable.
RegressResult compareToBaseline(const Analysis& a, const nlohmann::json& baseline,
                                const RegressOptions& options,
                                const std::string& baseline_name = "baseline");

}  // namespace ooe::analysis
