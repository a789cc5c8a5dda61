// docs/results-format.md names every key that ooe writes: a short real trial, its sweep manifest
// and its analysis are written, and every JSON key in them (and every CSV column) must appear in
// the document. Values that are names (scenarios, planners, actions, stages) are not keys.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "ooe/analysis/analyze.h"
#include "ooe/runner/io.h"
#include "ooe/runner/provenance.h"
#include "ooe/runner/sweep.h"
#include "ooe/runner/sweep_plan.h"

namespace ooe::runner {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Keys of `j` with their dotted paths; the subtrees at `opaque` paths (arrays by "[]") are skipped
// below their own key, and at `named` paths the member names are values, not keys.
void collectKeys(const Json& j, const std::string& path, const std::set<std::string>& opaque,
                 const std::set<std::string>& named,
                 std::set<std::pair<std::string, std::string>>* out) {
  if (j.is_array()) {
    for (const auto& e : j) collectKeys(e, path + "[]", opaque, named, out);
    return;
  }
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string child = path.empty() ? it.key() : path + "." + it.key();
    if (!named.count(path)) out->insert({it.key(), child});
    if (opaque.count(child)) continue;
    collectKeys(*it, named.count(path) ? path + ".*" : child, opaque, named, out);
  }
}

TEST(ResultsDoc, EveryKeyAndColumnWrittenIsDocumented) {
  const fs::path tmp =
      fs::temp_directory_path() / ("ooe_results_doc_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  // A 1 x 3 corridor with a person, 20 simulated seconds (a checkpoint every 10 s).
  const fs::path sc = tmp / "doc.yaml";
  std::ofstream(sc) << "name: doc\nclasses: [person]\nworld:\n  maze: {rows: 1, cols: 3}\n"
                       "objects:\n  - {id: person_1, class: person, position_m: [5.0, 1.25, 0]}\n"
                       "bounds_max_m: [7.5, 2.5, 2.5]\nstart_m: [1.25, 1.25, 1.2]\n"
                       "mission_s: 20\ncheckpoint_period_s: 10\n";
  const LoadedSweep loaded = singleTrialPlan(sc.string(), "ours", 1, std::nullopt);
  SweepOptions opt;
  opt.out_dir = (tmp / "out").string();
  opt.progress = 0;
  runSweep(loaded.plan, scenarioTrialFunction(loaded.scenarios), opt);
  const auto a = analysis::analyzeDir(opt.out_dir);
  analysis::writeAnalysis(*a, Json(provenanceJson()));

  const std::string doc = readText(fs::path(OOE_SOURCE_DIR) / "docs" / "results-format.md");
  const fs::path trial_dir = fs::path(opt.out_dir) / "trials" / "doc" / "ours" / "1";
  std::set<std::pair<std::string, std::string>> keys;
  // config: the scenario's keys (ooe validate lists them); sweep: the sweep file's own keys.
  collectKeys(readJson((trial_dir / "trial.json").string()), "trial", {"trial.config"},
              {"trial.planner_stats.actions", "trial.timing.stages_s"}, &keys);
  collectKeys(readJson(opt.out_dir + "/manifest.json"), "manifest", {"manifest.sweep"},
              {"manifest.scenarios"}, &keys);
  collectKeys(readJson(opt.out_dir + "/stats.json"), "stats", {},
              {"stats.provenance.found_time_sources"}, &keys);
  ASSERT_GT(keys.size(), 60u);
  for (const auto& [key, path] : keys) {
    // Quoted as in the JSON examples, or in backticks in the prose.
    EXPECT_TRUE(doc.find("\"" + key + "\"") != std::string::npos ||
                doc.find("`" + key + "`") != std::string::npos)
        << path << ": key \"" << key << "\" is not in docs/results-format.md";
  }
  // CSV headers: every column is named in the document.
  for (const fs::path& csv :
       {fs::path(opt.out_dir) / "summary.csv", fs::path(opt.out_dir) / "time_to_k.csv",
        trial_dir / "trajectory.csv", trial_dir / "planner_steps.csv"}) {
    std::ifstream in(csv);
    std::string header;
    ASSERT_TRUE(std::getline(in, header)) << csv;
    std::stringstream cols(header);
    for (std::string col; std::getline(cols, col, ',');) {
      EXPECT_NE(doc.find(col), std::string::npos)
          << csv.filename() << ": column " << col << " is not in docs/results-format.md";
    }
  }
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace ooe::runner
