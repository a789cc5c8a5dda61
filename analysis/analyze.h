#pragma once
// `ooe analyze DIR`: read the trials, recompute found times from the checkpoints, compute the
// statistics, write DIR/summary.csv and DIR/stats.json (atomically).

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ooe/analysis/results.h"
#include "ooe/analysis/stats.h"

namespace ooe::analysis {

struct AnalyzeOptions {
  bool from_checkpoints = true;  // Recompute from the checkpoint maps (false: trial.json times).
  // Object precision (analysis/object_search.h): goals within this of an unfound object [m].
  double object_precision_radius_m = kObjectPrecisionRadiusM;
};

struct Analysis {
  std::string dir;
  std::vector<TrialRecord> trials;     // Sorted by trial.json path.
  std::vector<TrialOutcome> outcomes;  // One per trial, same order (points into trials).
  std::vector<ScenarioStats> stats;
  nlohmann::json manifest;  // DIR/manifest.json or null.
  int planned = 0;          // Trials the manifest plans (its grid); 0 without a manifest.
  // Planned trials with no trial.json under DIR (a shard not run or not merged), in grid order.
  std::vector<std::string> missing;
  std::vector<std::string> warnings;

  Analysis() = default;
  Analysis(const Analysis&) = delete;  // outcomes point into trials.
  Analysis& operator=(const Analysis&) = delete;
};

// Throws InputError for a folder without trials or with malformed trial.json / checkpoints.
std::unique_ptr<Analysis> analyzeDir(const std::string& dir, const AnalyzeOptions& options = {});

// summary.csv text: scenario,planner,seed,status,object_id,class,found,time_s (time_s empty when
// not found; failed trials get found=false rows), then the trial's mission_s,coverage_final,
// coverage_t50_s,coverage_t90_s,object_gain_share on each of its rows (empty when absent or null),
// then first_detection_s (the object's) and object_precision (the trial's; empty when none).
std::string summaryCsv(const Analysis& a);

// time_to_k.csv text, one row per non-failed trial and k = 1..K (a box plot per k straight into
// pandas or R): scenario,planner,seed,k,time_s,censored (time_s = mission_s when censored),
// path_length_m (flown by time_s: the checkpoint's path_length_m; censored: the whole path;
// empty when trial.json records no checkpoint path lengths).
std::string timeToKCsv(const Analysis& a);

// The provenance block of stats.json: the sweep's manifest provenance when present, else the first
// trial's, plus `analysis` (given by the caller: the ooe that ran the analysis).
nlohmann::json analysisProvenance(const Analysis& a, const nlohmann::json& analysis_provenance);

// Writes DIR/summary.csv, DIR/time_to_k.csv and DIR/stats.json.
void writeAnalysis(const Analysis& a, const nlohmann::json& analysis_provenance);

}  // namespace ooe::analysis
