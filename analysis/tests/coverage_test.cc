// Coverage of the explorable free volume and the planner's object-gain share: reading the new
// trial.json keys (and old files without them), the summary.csv columns, the stats.json block, the
// coverage figure and the report table.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/io.h"
#include "ooe/analysis/report.h"
#include "ooe/analysis/results.h"
#include "ooe/analysis/stats.h"
#include "ooe/analysis/tests/fixtures.h"
#include "ooe/common/status.h"
#include "ooe/mapping/semantic_map.h"

namespace ooe::analysis {
namespace {

using nlohmann::json;

TEST(Coverage, ReadsCheckpointCoverageSummaryAndPlannerStats) {
  testing::TempDir dir("cov_read");
  auto j = testing::trialJson("ours", 1, "completed", {30.0, 60.0});
  testing::addCoverage(j, {0.3, 0.6, 0.95}, 0.25);
  const auto t = readTrial((testing::writeTrial(dir.path(), j) / "trial.json").string());
  ASSERT_EQ(t.checkpoints.size(), 3u);
  EXPECT_DOUBLE_EQ(t.checkpoints[1].time_s, 60.0);
  EXPECT_EQ(t.checkpoints[1].file, "checkpoints/000060.map");
  ASSERT_TRUE(t.checkpoints[1].coverage);
  EXPECT_DOUBLE_EQ(*t.checkpoints[1].coverage, 0.6);
  EXPECT_EQ(t.checkpoints[2].labelled_surface, 950);
  EXPECT_EQ(t.checkpoints[2].labelled_frontier, 2);
  ASSERT_TRUE(t.coverage);
  EXPECT_EQ(t.coverage->explorable_voxels, 108234);
  EXPECT_EQ(t.coverage->voxel_size_m, 0.2);
  EXPECT_EQ(t.coverage->ceiling_m, 2.25);
  EXPECT_EQ(t.coverage->final, 0.95);
  EXPECT_TRUE(t.coverage->time_to_50.known);
  EXPECT_EQ(t.coverage->time_to_50.time_s, 60.0);
  EXPECT_EQ(t.coverage->time_to_90.time_s, 90.0);
  EXPECT_EQ(t.planner_stats.steps, 100);
  EXPECT_EQ(t.planner_stats.steps_with_object_gain, 25);
  EXPECT_EQ(t.planner_stats.object_gain_share, 0.25);
  const std::map<std::string, long long> actions = {
      {"backtrack", 0}, {"frontier", 4}, {"rotate", 6}, {"tree", 90}};
  EXPECT_EQ(t.planner_stats.actions, actions);
  EXPECT_TRUE(t.hasCoverage());

  // Never reaching 90 %: null is known and empty; an absent key is not known.
  j["coverage"]["time_to_90_s"] = nullptr;
  j["coverage"].erase("time_to_50_s");
  const auto n = readTrial((testing::writeTrial(dir.path(), j) / "trial.json").string());
  EXPECT_TRUE(n.coverage->time_to_90.known);
  EXPECT_FALSE(n.coverage->time_to_90.time_s);
  EXPECT_FALSE(n.coverage->time_to_50.known);
}

TEST(Coverage, OldTrialWithoutTheKeysReadsWithValuesAbsent) {
  testing::TempDir dir("cov_old");
  auto j = testing::trialJson("ours", 1, "completed", {30.0, {}});
  j["checkpoints"] = json::array({{{"time_s", 30.0}, {"file", "checkpoints/000030.map"}}});
  j["planner_stats"] = {{"steps", 812}, {"mean_samples", 30.0}, {"exhausted", false}};
  const auto t = readTrial((testing::writeTrial(dir.path(), j) / "trial.json").string());
  ASSERT_EQ(t.checkpoints.size(), 1u);
  EXPECT_FALSE(t.checkpoints[0].coverage);
  EXPECT_FALSE(t.checkpoints[0].labelled_surface);
  EXPECT_FALSE(t.checkpoints[0].labelled_frontier);
  EXPECT_FALSE(t.coverage);
  EXPECT_EQ(t.planner_stats.steps, 812);
  EXPECT_FALSE(t.planner_stats.object_gain_share);
  EXPECT_FALSE(t.planner_stats.steps_with_object_gain);
  EXPECT_TRUE(t.planner_stats.actions.empty());
  EXPECT_FALSE(t.hasCoverage());
}

TEST(Coverage, MalformedValuesAreInputErrorsNamingFileAndField) {
  testing::TempDir dir("cov_bad");
  auto good = testing::trialJson("ours", 1, "completed", {30.0, 60.0});
  testing::addCoverage(good, {0.3, 0.6}, 0.25);
  struct Case {
    std::string field;
    std::function<void(json&)> edit;
  };
  const std::vector<Case> cases = {
      {"checkpoints[1].coverage", [](json& j) { j["checkpoints"][1]["coverage"] = 1.5; }},
      {"checkpoints[0].coverage", [](json& j) { j["checkpoints"][0]["coverage"] = -0.01; }},
      {"checkpoints[0].coverage", [](json& j) { j["checkpoints"][0]["coverage"] = "half"; }},
      {"checkpoints[1].labelled_surface",
       [](json& j) { j["checkpoints"][1]["labelled_surface"] = -1; }},
      {"checkpoints[0].labelled_frontier",
       [](json& j) { j["checkpoints"][0]["labelled_frontier"] = 2.5; }},
      {"coverage", [](json& j) { j["coverage"] = json::array({0.5}); }},
      {"coverage.final", [](json& j) { j["coverage"]["final"] = 1.01; }},
      {"coverage.explorable_voxels", [](json& j) { j["coverage"]["explorable_voxels"] = -5; }},
      {"coverage.voxel_size_m", [](json& j) { j["coverage"]["voxel_size_m"] = 0.0; }},
      {"coverage.time_to_50_s", [](json& j) { j["coverage"]["time_to_50_s"] = "soon"; }},
      {"coverage.time_to_90_s", [](json& j) { j["coverage"]["time_to_90_s"] = -30.0; }},
      {"planner_stats.object_gain_share",
       [](json& j) { j["planner_stats"]["object_gain_share"] = 1.2; }},
      {"planner_stats.steps_with_object_gain",
       [](json& j) { j["planner_stats"]["steps_with_object_gain"] = -2; }},
      {"planner_stats.actions.tree", [](json& j) { j["planner_stats"]["actions"]["tree"] = -3; }},
      {"planner_stats.actions.rotate",
       [](json& j) { j["planner_stats"]["actions"]["rotate"] = "many"; }},
      {"planner_stats.actions", [](json& j) { j["planner_stats"]["actions"] = 7; }},
  };
  for (const auto& c : cases) {
    json j = good;
    c.edit(j);
    const auto path = testing::writeTrial(dir.path(), j) / "trial.json";
    try {
      readTrial(path.string());
      ADD_FAILURE() << c.field << ": accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find("'" + c.field + "'"), std::string::npos) << what;
    }
  }
  // A number out of double range is bad input too, named by file (the parser rejects it).
  std::string text = good.dump();
  const std::string key = "\"final\":";
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at + key.size(), text.find_first_of(",}", at) - at - key.size(), "1e999");
  const auto path = dir.path() / "inf" / "trial.json";
  testing::writeText(path, text);
  try {
    readTrial(path.string());
    ADD_FAILURE() << "1e999 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(Coverage, SummaryCsvAppendsTrialColumns) {
  testing::TempDir dir("cov_csv");
  auto ours = testing::trialJson("ours", 1, "completed", {30.0, 60.0});
  testing::addCoverage(ours, {0.3, 0.6, 0.8}, 0.25);
  testing::writeTrial(dir.path(), ours);
  testing::writeTrial(dir.path(), testing::trialJson("aeos", 1, "completed", {150.0, {}}));
  testing::writeTrial(dir.path(), testing::trialJson("aeos", 2, "failed", {}));
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  EXPECT_EQ(
      summaryCsv(*a),
      "scenario,variant,planner,seed,status,object_id,class,found,time_s,mission_s,coverage_final,"
      "coverage_t50_s,coverage_t90_s,object_gain_share,first_detection_s,object_precision\n"
      "tiny,,aeos,1,completed,person_0,person,true,150,300,,,,,,\n"
      "tiny,,aeos,1,completed,person_1,person,false,,300,,,,,,\n"
      "tiny,,aeos,2,failed,,,false,,,,,,,,\n"
      "tiny,,ours,1,completed,person_0,person,true,30,300,0.8,60,,0.25,,\n"
      "tiny,,ours,1,completed,person_1,person,true,60,300,0.8,60,,0.25,,\n");
}

// A hand-made record (no objects: the coverage statistics do not need them).
TrialRecord record(const std::string& planner, long long seed, const std::string& status) {
  TrialRecord t;
  t.path = planner + "/" + std::to_string(seed) + "/trial.json";
  t.scenario = "tiny";
  t.planner = planner;
  t.seed = seed;
  t.status = status;
  t.mission_s = 300;
  t.sim_time_s = 300;
  return t;
}

CoverageTime at(std::optional<double> t) { return {true, t}; }

CheckpointRef checkpoint(double t, std::optional<double> coverage,
                         std::optional<long long> surface = {},
                         std::optional<long long> frontier = {}) {
  CheckpointRef c;
  c.time_s = t;
  c.file = "checkpoints/x.map";
  c.coverage = coverage;
  c.labelled_surface = surface;
  c.labelled_frontier = frontier;
  return c;
}

// computeStats over hand-made records; the outcomes live as long as the statistics point to them.
struct Computed {
  std::vector<TrialOutcome> outcomes;
  std::vector<ScenarioStats> stats;
};
std::unique_ptr<Computed> statsOf(const std::vector<TrialRecord>& trials) {
  auto c = std::make_unique<Computed>();
  for (const auto& t : trials) {
    TrialOutcome o;
    o.trial = &t;
    c->outcomes.push_back(std::move(o));
  }
  c->stats = computeStats(c->outcomes);
  return c;
}

TEST(Coverage, StatsMediansCensoredAtMissionOnAnalyticData) {
  std::vector<TrialRecord> trials;
  // ours: final {0.2, 0.4, 0.6, 0.8}; time to 50 % {100, 200, never, never}; time to 90 %
  // {250, 280, never} (the fourth run does not state it); share {0.1, 0.3, 0.2}.
  const double finals[] = {0.2, 0.4, 0.6, 0.8};
  const std::optional<double> t50[] = {100.0, 200.0, std::nullopt, std::nullopt};
  const std::optional<double> t90[] = {250.0, 280.0, std::nullopt};
  const std::optional<double> share[] = {0.1, 0.3, std::nullopt, 0.2};
  for (int i = 0; i < 4; ++i) {
    auto t = record("ours", i, i == 1 ? "exhausted" : "completed");
    CoverageSummary c;
    c.final = finals[i];
    c.time_to_50 = at(t50[i]);
    if (i < 3) c.time_to_90 = at(t90[i]);
    t.coverage = c;
    t.planner_stats.object_gain_share = share[i];
    trials.push_back(t);
  }
  // Labelled counts at the last checkpoint holding them: {20, 40, 60}; frontier {5}.
  trials[0].checkpoints = {checkpoint(30, 0.1, 10, 1), checkpoint(60, 0.2, 20, 5)};
  trials[1].checkpoints = {checkpoint(30, 0.4, 40), checkpoint(60, 0.4)};
  trials[2].checkpoints = {checkpoint(30, 0.6, 60)};
  trials.push_back(record("ours", 9, "failed"));  // Not a run.
  trials.push_back(record("old", 1, "completed"));
  trials.push_back(record("old", 2, "exhausted"));

  const auto computed = statsOf(trials);
  const auto& stats = computed->stats;
  ASSERT_EQ(stats.size(), 1u);
  ASSERT_EQ(stats[0].planners.size(), 2u);
  const auto& old = stats[0].planners[0].coverage;
  const auto& c = stats[0].planners[1].coverage;
  ASSERT_EQ(stats[0].planners[1].planner, "ours");
  EXPECT_EQ(c.runs, 4);
  EXPECT_EQ(c.final.n, 4);
  EXPECT_NEAR(c.final.q1, 0.35, 1e-12);  // h = 0.75: 0.2 + 0.75 (0.4 - 0.2).
  EXPECT_NEAR(c.final.median, 0.5, 1e-12);
  EXPECT_NEAR(c.final.q3, 0.65, 1e-12);
  // {100, 200, 300*, 300*}: median (200 + 300) / 2, resting on a censored run.
  EXPECT_EQ(c.t50.n, 4);
  EXPECT_EQ(c.t50.reached, 2);
  EXPECT_EQ(c.t50.box.censored, 2);
  EXPECT_DOUBLE_EQ(c.t50.box.median, 250);
  EXPECT_DOUBLE_EQ(c.t50.box.q1, 175);
  EXPECT_TRUE(c.t50.medianCensored());
  // {250, 280, 300*}: median 280, observed.
  EXPECT_EQ(c.t90.n, 3);
  EXPECT_EQ(c.t90.reached, 2);
  EXPECT_DOUBLE_EQ(c.t90.box.median, 280);
  EXPECT_FALSE(c.t90.medianCensored());
  EXPECT_EQ(c.object_gain_share.n, 3);
  EXPECT_NEAR(c.object_gain_share.median, 0.2, 1e-12);
  EXPECT_EQ(c.labelled_surface_last.n, 3);
  EXPECT_DOUBLE_EQ(c.labelled_surface_last.median, 40);
  EXPECT_EQ(c.labelled_frontier_last.n, 1);
  EXPECT_DOUBLE_EQ(c.labelled_frontier_last.median, 5);
  EXPECT_EQ(c.exhausted, 1);
  EXPECT_EQ(old.runs, 0);
  EXPECT_EQ(old.final.n, 0);
  EXPECT_EQ(old.t50.n, 0);
  EXPECT_EQ(old.exhausted, 1);

  const json j = statsToJson(stats, json::object());
  const json& jc = j["scenarios"][0]["planners"][1]["coverage"];
  EXPECT_EQ(jc["runs"], 4);
  EXPECT_NEAR(jc["final"]["median"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(jc["final"]["q1"].get<double>(), 0.35, 1e-12);
  EXPECT_NEAR(jc["final"]["q3"].get<double>(), 0.65, 1e-12);
  EXPECT_EQ(jc["time_to_50"]["median_s"], 250.0);
  EXPECT_EQ(jc["time_to_50"]["reached"], 2);
  EXPECT_EQ(jc["time_to_50"]["n"], 4);
  EXPECT_EQ(jc["time_to_50"]["median_censored"], true);
  EXPECT_EQ(jc["time_to_90"]["median_s"], 280.0);
  EXPECT_EQ(jc["time_to_90"]["reached"], 2);
  EXPECT_NEAR(jc["object_gain_share"]["median"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(jc["labelled_surface_last"]["median"], 40.0);
  EXPECT_EQ(jc["exhausted"], 1);
  // No data: counts 0, medians null (not a made-up 0).
  const json& jo = j["scenarios"][0]["planners"][0]["coverage"];
  EXPECT_EQ(jo["runs"], 0);
  EXPECT_TRUE(jo["final"]["median"].is_null());
  EXPECT_TRUE(jo["time_to_50"]["median_s"].is_null());
  EXPECT_TRUE(jo["object_gain_share"]["median"].is_null());
  EXPECT_EQ(jo["exhausted"], 1);
  // Deterministic: the same input gives the same text.
  EXPECT_EQ(j.dump(), statsToJson(statsOf(trials)->stats, json::object()).dump());
}

TEST(Coverage, CurveIsQuantilesAtEachCheckpointHeldAfterTheEnd) {
  std::vector<TrialRecord> trials;
  trials.push_back(record("ours", 1, "completed"));
  trials.back().checkpoints = {checkpoint(30, 0.2), checkpoint(60, 0.4), checkpoint(90, 0.6)};
  trials.push_back(record("ours", 2, "exhausted"));  // Ends at 60 s: 0.8 held at 90 s.
  trials.back().checkpoints = {checkpoint(30, 0.4), checkpoint(60, 0.8)};
  trials.push_back(record("ours", 3, "completed"));
  trials.back().checkpoints = {checkpoint(30, 0.6), checkpoint(60, 0.6), checkpoint(90, 1.0)};
  trials.push_back(record("ours", 4, "completed"));  // No checkpoint coverage: left out.
  trials.back().checkpoints = {checkpoint(30, std::nullopt), checkpoint(120, std::nullopt)};
  const auto computed = statsOf(trials);
  const auto c = coverageCurve(computed->stats.at(0).planners.at(0));
  EXPECT_EQ(c.runs, 3);
  ASSERT_EQ(c.time_s, (std::vector<double>{30, 60, 90}));
  const double q1[] = {0.3, 0.5, 0.7}, med[] = {0.4, 0.6, 0.8}, q3[] = {0.5, 0.7, 0.9};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.q1[i], q1[i], 1e-12) << i;
    EXPECT_NEAR(c.median[i], med[i], 1e-12) << i;
    EXPECT_NEAR(c.q3[i], q3[i], 1e-12) << i;
  }
  // A run whose first checkpoint comes later counts 0 until then.
  std::vector<TrialRecord> late = {record("ours", 1, "completed"), record("ours", 2, "completed")};
  late[0].checkpoints = {checkpoint(30, 0.2)};
  late[1].checkpoints = {checkpoint(60, 0.4)};
  const auto late_stats = statsOf(late);
  const auto l = coverageCurve(late_stats->stats.at(0).planners.at(0));
  ASSERT_EQ(l.time_s, (std::vector<double>{30, 60}));
  EXPECT_NEAR(l.median[0], 0.1, 1e-12);
  EXPECT_NEAR(l.median[1], 0.3, 1e-12);
}

// Occurrences of needle in haystack.
int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) {
    ++n;
  }
  return n;
}

// Writes the trial with coverage and, where checkpoint maps are read, an empty map for each
// checkpoint it lists (the report's top view loads one).
void writeCoverageTrial(const testing::TempDir& dir, json j) {
  const auto folder = testing::writeTrial(dir.path(), j);
  if (!canLoadCheckpointMaps()) return;
  std::filesystem::create_directories(folder / "checkpoints");
  const mapping::SemanticMap empty{mapping::MapConfig{}};
  for (const auto& c : j["checkpoints"]) {
    ASSERT_TRUE(empty.save((folder / c["file"].get<std::string>()).string()).ok());
  }
}

TEST(Coverage, ReportDrawsOneMedianPathPerPlannerWithDataAndTheTable) {
  testing::TempDir dir("cov_report");
  // aeos, ours: coverage recorded; zeta: an old trial (no coverage), skipped in the figure.
  const std::vector<std::vector<double>> aeos = {
      {0.1, 0.2, 0.3}, {0.1, 0.4, 0.6}, {0.1, 0.6, 0.95}};
  const std::vector<std::vector<double>> ours = {{0.3, 0.6, 0.8}, {0.3, 0.6, 0.9}, {0.3, 0.6, 1.0}};
  const double share[] = {0.1, 0.2, 0.3};
  for (int seed = 1; seed <= 3; ++seed) {
    auto a = testing::trialJson("aeos", seed, "completed", {150.0, {}});
    testing::addCoverage(a, aeos[seed - 1], 0.0);
    writeCoverageTrial(dir, a);
    auto o = testing::trialJson("ours", seed, seed == 3 ? "exhausted" : "completed", {30.0, 60.0});
    testing::addCoverage(o, ours[seed - 1], share[seed - 1]);
    writeCoverageTrial(dir, o);
  }
  testing::writeTrial(dir.path(), testing::trialJson("zeta", 1, "completed", {90.0, {}}));
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  const std::string out = (dir.path() / "report").string();
  ReportOptions opt;
  opt.figure = {.width_pt = 400, .height_pt = 300, .png_scale = 1.0};
  const auto files = writeReport(*a, {{"version", "test"}}, out, opt);
  for (const char* ext : {".png", ".svg", ".pdf"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/tiny_coverage" + ext)) << ext;
  }
  EXPECT_EQ(readFile(out + "/tiny_coverage.pdf").substr(0, 5), "%PDF-");

  // The median lines are the only round-joined strokes in the planner colours (Okabe-Ito, in
  // name order; each planner its own width: 3.4, 2.7, 2 pt) besides their legend swatches: one
  // path per planner with data, none for zeta.
  const std::string svg = readFile(out + "/tiny_coverage.svg");
  const auto strokes = [&](const std::string& width, const std::string& rgb) {
    return count(
        svg, "stroke-width:" + width + ";stroke-linecap:butt;stroke-linejoin:round;stroke:" + rgb);
  };
  EXPECT_EQ(strokes("3.4", "rgb(0%,44.7%,69.8%)"), 1);  // aeos.
  EXPECT_EQ(strokes("2.7", "rgb(90.2%,62.4%,0%)"), 1);  // ours.
  EXPECT_EQ(strokes("2", "rgb(0%,62%,45.1%)"), 0);      // zeta: no coverage data.

  const std::string html = readFile(files.index_html);
  EXPECT_NE(html.find("<h3>Coverage of the explorable free volume</h3>"), std::string::npos);
  EXPECT_NE(html.find("tiny_coverage.svg"), std::string::npos);
  // ours: final {0.8, 0.9, 1.0} -> 0.900; time to 50 % 60 s in all 3; time to 90 % {never, 90,
  // 90} -> 90.0 (2/3); share {0.1, 0.2, 0.3} -> 20.0 %; labelled surface {800, 900, 1000} -> 900;
  // frontier 2 in each; one exhausted run.
  EXPECT_NE(html.find("<td class=\"l\">ours</td><td>3/3</td><td>0.900</td><td>60.0 (3/3)</td>"
                      "<td>90.0 (2/3)</td><td>20.0 %</td><td>900</td><td>2</td><td>1</td>"),
            std::string::npos);
  // aeos: time to 50 % {300*, 90, 60} -> 90.0; to 90 % only seed 3: {90, 300*, 300*} -> &ge; 300.
  EXPECT_NE(html.find("<td>90.0 (2/3)</td><td>&ge; 300.0 (1/3)</td><td>0.0 %</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td class=\"l\">zeta</td><td>0/1</td><td>&ndash;</td>"), std::string::npos);
}

TEST(Coverage, ReportWithoutCoverageDataSaysSoAndDrawsNoFigure) {
  testing::TempDir dir("cov_none");
  testing::writeTrial(dir.path(), testing::trialJson("ours", 1, "completed", {30.0, 60.0}));
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  const std::string out = (dir.path() / "report").string();
  const auto files = writeReport(*a, {{"version", "test"}}, out);
  const std::string html = readFile(files.index_html);
  EXPECT_NE(html.find("No coverage data in these trials"), std::string::npos);
  EXPECT_EQ(html.find("<th>final coverage</th>"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out + "/tiny_coverage.svg"));
}

}  // namespace
}  // namespace ooe::analysis
