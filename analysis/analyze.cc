#include "ooe/analysis/analyze.h"

#include <filesystem>
#include <set>
#include <sstream>

#include "ooe/analysis/io.h"
#include "ooe/analysis/object_search.h"
#include "ooe/common/trial_key.h"

namespace ooe::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

std::unique_ptr<Analysis> analyzeDir(const std::string& dir, const AnalyzeOptions& options) {
  auto a = std::make_unique<Analysis>();
  a->dir = dir;
  a->trials = readResults(dir);
  a->manifest = readManifest(dir);
  a->outcomes.reserve(a->trials.size());
  for (const auto& t : a->trials) {
    TrialOutcome o;
    o.trial = &t;
    if (!t.failed()) {
      o.found = trialFoundTimes(t, options.from_checkpoints);
      for (const auto& w : o.found.warnings) a->warnings.push_back(w);
      o.first_detection_s = firstDetectionTimes(t);
      // Older or hand-made folders may lack planner_steps.csv: no precision then.
      const fs::path steps = fs::path(t.dir) / "planner_steps.csv";
      std::error_code ec;
      if (fs::is_regular_file(steps, ec)) {
        o.has_planner_steps = true;
        o.precision = objectPrecision(readPlannerSteps(steps.string()), t.objects, o.found.times_s,
                                      options.object_precision_radius_m);
      }
    }
    a->outcomes.push_back(std::move(o));
  }
  // The sweep file's variant order, for tables and figures.
  std::vector<std::string> variant_order;
  if (a->manifest.is_object() && a->manifest.contains("sweep") &&
      a->manifest["sweep"].is_object()) {
    const json& s = a->manifest["sweep"];
    if (s.contains("variants") && s["variants"].is_array()) {
      for (const auto& v : s["variants"]) {
        if (v.is_object() && v.contains("name") && v["name"].is_string())
          variant_order.push_back(v["name"].get<std::string>());
      }
    }
  }
  a->stats = computeStats(a->outcomes, variant_order, options.object_precision_radius_m);
  // Planned but absent: the manifest's grid against the trial folders present.
  if (a->manifest.is_object() && a->manifest.contains("grid") && a->manifest["grid"].is_array()) {
    std::set<std::string> present;
    for (const auto& t : a->trials)
      present.insert(trialKey(t.scenario, t.variant, t.planner, static_cast<uint64_t>(t.seed)));
    for (const auto& key : a->manifest["grid"]) {
      if (!key.is_string()) continue;
      ++a->planned;
      if (!present.count(key.get<std::string>())) a->missing.push_back(key.get<std::string>());
    }
    if (!a->missing.empty()) {
      a->warnings.insert(a->warnings.begin(),
                         std::to_string(a->missing.size()) + " of " + std::to_string(a->planned) +
                             " planned trials (manifest.json) have no trial.json, first " +
                             a->missing.front() + ": the statistics cover only the trials present");
    }
  }
  return a;
}

namespace {

std::string optCell(const std::optional<double>& v) { return v ? formatDouble(*v) : std::string(); }

// The trial-level columns after time_s (same on each of the trial's rows).
std::string trialColumns(const TrialRecord& t) {
  const auto& c = t.coverage;
  return (t.mission_s > 0 ? formatDouble(t.mission_s) : std::string()) + "," +
         optCell(c ? c->final : std::nullopt) + "," +
         optCell(c ? c->time_to_50.time_s : std::nullopt) + "," +
         optCell(c ? c->time_to_90.time_s : std::nullopt) + "," +
         optCell(t.planner_stats.object_gain_share);
}

}  // namespace

std::string summaryCsv(const Analysis& a) {
  std::ostringstream out;
  out << "scenario,variant,planner,seed,status,object_id,class,found,time_s,mission_s,coverage_"
         "final,coverage_t50_s,coverage_t90_s,object_gain_share,first_detection_s,object_"
         "precision\n";
  for (const auto& o : a.outcomes) {
    const TrialRecord& t = *o.trial;
    const std::string head = csvField(t.scenario) + "," + csvField(t.variant) + "," +
                             csvField(t.planner) + "," + std::to_string(t.seed) + "," +
                             csvField(t.status) + ",";
    const std::string tail = trialColumns(t);
    const std::string precision = optCell(o.objectPrecision());
    if (t.objects.empty()) {
      // A failed trial that did not get as far as its objects.
      out << head << ",,false,," << tail << ",," << precision << "\n";
      continue;
    }
    for (size_t i = 0; i < t.objects.size(); ++i) {
      const bool found = !t.failed() && i < o.found.times_s.size() && o.found.times_s[i];
      const bool detected = i < o.first_detection_s.size() && o.first_detection_s[i];
      out << head << csvField(t.objects[i].id) << "," << csvField(t.objects[i].cls) << ","
          << (found ? "true" : "false") << ","
          << (found ? formatDouble(*o.found.times_s[i]) : std::string()) << "," << tail << ","
          << (detected ? formatDouble(*o.first_detection_s[i]) : std::string()) << "," << precision
          << "\n";
    }
  }
  return out.str();
}

std::string timeToKCsv(const Analysis& a) {
  std::ostringstream out;
  out << "scenario,variant,planner,seed,k,time_s,censored,path_length_m\n";
  for (const auto& o : a.outcomes) {
    const TrialRecord& t = *o.trial;
    if (t.failed()) continue;
    const bool paths = recordsCheckpointPathLength(t);
    for (size_t k = 1; k <= t.objects.size(); ++k) {
      const CensoredTime c = timeToFindK(o.found.times_s, static_cast<int>(k), t.mission_s);
      std::optional<double> path;
      if (paths) path = c.censored ? t.path_length_m : pathLengthAtCheckpoint(t, c.value_s);
      out << csvField(t.scenario) << "," << csvField(t.variant) << "," << csvField(t.planner) << ","
          << t.seed << "," << k << "," << formatDouble(c.value_s) << ","
          << (c.censored ? "true" : "false") << "," << optCell(path) << "\n";
    }
  }
  return out.str();
}

json analysisProvenance(const Analysis& a, const json& analysis_provenance) {
  json p = json::object();
  if (a.manifest.is_object() && a.manifest.contains("provenance")) {
    p["results"] = a.manifest["provenance"];
    p["results_source"] = "manifest.json";
  } else {
    for (const auto& t : a.trials) {
      if (!t.provenance.is_null()) {
        p["results"] = t.provenance;
        p["results_source"] = t.path;
        break;
      }
    }
  }
  p["analysis"] = analysis_provenance;
  json sources = json::object();
  for (const auto& o : a.outcomes) {
    if (o.trial->failed()) continue;
    const std::string s = foundSourceName(o.found.source);
    sources[s] = sources.value(s, 0) + 1;
  }
  p["found_time_sources"] = sources;
  if (a.planned > 0) {
    p["planned_trials"] = a.planned;
    p["missing_trials"] = a.missing;
  }
  return p;
}

void writeAnalysis(const Analysis& a, const json& analysis_provenance) {
  writeFileAtomic((fs::path(a.dir) / "summary.csv").string(), summaryCsv(a));
  writeFileAtomic((fs::path(a.dir) / "time_to_k.csv").string(), timeToKCsv(a));
  const json stats = statsToJson(a.stats, analysisProvenance(a, analysis_provenance));
  writeFileAtomic((fs::path(a.dir) / "stats.json").string(), stats.dump(2) + "\n");
}

}  // namespace ooe::analysis
