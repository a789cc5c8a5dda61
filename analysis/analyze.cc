#include "analysis/analyze.h"

#include <filesystem>
#include <sstream>

#include "analysis/io.h"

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
    }
    a->outcomes.push_back(std::move(o));
  }
  a->stats = computeStats(a->outcomes);
  return a;
}

std::string summaryCsv(const Analysis& a) {
  std::ostringstream out;
  out << "scenario,planner,seed,status,object_id,class,found,time_s\n";
  for (const auto& o : a.outcomes) {
    const TrialRecord& t = *o.trial;
    const std::string head = csvField(t.scenario) + "," + csvField(t.planner) + "," +
                             std::to_string(t.seed) + "," + csvField(t.status) + ",";
    if (t.objects.empty()) {
      out << head << ",,false,\n";  // A failed trial that did not get as far as its objects.
      continue;
    }
    for (size_t i = 0; i < t.objects.size(); ++i) {
      const bool found = !t.failed() && i < o.found.times_s.size() && o.found.times_s[i];
      out << head << csvField(t.objects[i].id) << "," << csvField(t.objects[i].cls) << ","
          << (found ? "true" : "false") << ","
          << (found ? formatDouble(*o.found.times_s[i]) : std::string()) << "\n";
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
  return p;
}

void writeAnalysis(const Analysis& a, const json& analysis_provenance) {
  writeFileAtomic((fs::path(a.dir) / "summary.csv").string(), summaryCsv(a));
  const json stats = statsToJson(a.stats, analysisProvenance(a, analysis_provenance));
  writeFileAtomic((fs::path(a.dir) / "stats.json").string(), stats.dump(2) + "\n");
}

}  // namespace ooe::analysis
