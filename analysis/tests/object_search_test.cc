// The object-search measures (analysis/object_search.h) on hand-made trial folders with analytic
// answers: object precision from planner_steps.csv, first detections and latencies, the path to
// each find in time_to_k.csv, the summary.csv columns, the stats.json block, the figure; and older
// trial.json files without the keys, which read as before with the values absent.
#include "ooe/analysis/object_search.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/figures.h"
#include "ooe/analysis/io.h"
#include "ooe/analysis/report.h"
#include "ooe/analysis/tests/fixtures.h"
#include "ooe/common/status.h"
#include "ooe/mapping/semantic_map.h"

namespace ooe::analysis::object_search_test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const char* kStepsHeader =
    "time_s,samples,nodes,best_value,gain_expl,gain_obj,action,waypoints,goal_x,goal_y,goal_z,"
    "goal_yaw,time_ms\n";

// A planner_steps.csv row as the runner writes it, with gain_obj and the goal.
std::string step(double t, double gain_obj, double x, double y, double z = 1.2) {
  char line[256];
  std::snprintf(line, sizeof(line), "%.2f,30,140,2.5,1.5,%.6g,tree,3,%.4f,%.4f,%.4f,0.0000,4.2\n",
                t, gain_obj, x, y, z);
  return line;
}

// The fixture's objects: person_0 in [0,1]x[0,1]x[0,2], person_1 in [5,6]x[5,6]x[0,2]; found
// (found_checkpoints) at 30 s and 90 s.
//   t  10: g_obj 0.5, goal 2 m from person_0 (unfound)          -> counted, toward
//   t  20: g_obj 0                                               -> not counted
//   t  40: g_obj 1, goal inside person_0's box (found at 30 s),
//          6.36 m from person_1                                  -> counted, not toward
//   t  50: g_obj 2, goal far from both                           -> counted, not toward
//   t  60: g_obj 0.1, goal 4 m from person_1 (unfound)           -> counted, toward
//   t  95: g_obj 3, both found                                   -> not counted
// precision = 2 / 4 = 0.5.
std::string precisionSteps() {
  return std::string(kStepsHeader) + step(10, 0.5, 3.0, 0.5) + step(20, 0, 0.5, 0.5) +
         step(40, 1, 0.5, 0.5) + step(50, 2, 20, 20) + step(60, 0.1, 10, 5.5) +
         step(95, 3, 5.5, 5.5);
}

// Adds first_detections (null: never), path lengths at the finds and checkpoints every 30 s up to
// the mission with path_length_m = 0.5 m/s * t.
void addObjectSearch(json& j, std::vector<std::optional<double>> first) {
  json d = json::array();
  for (size_t i = 0; i < first.size(); ++i) {
    d.push_back({{"id", "person_" + std::to_string(i)},
                 {"class", "person"},
                 {"time_s", first[i] ? json(*first[i]) : json(nullptr)}});
  }
  j["first_detections"] = d;
  for (auto& f : j["found"]) {
    f["path_length_m"] =
        f["time_s"].is_null() ? json(nullptr) : json(0.5 * f["time_s"].get<double>());
  }
  json cps = json::array();
  const double mission = j["mission_s"].get<double>();
  for (int t = 30; t <= mission + 1e-9; t += 30) {
    char file[64];
    std::snprintf(file, sizeof(file), "checkpoints/%06d.map", t);
    cps.push_back({{"time_s", static_cast<double>(t)}, {"file", file}, {"path_length_m", 0.5 * t}});
  }
  j["checkpoints"] = cps;
  j["path_length_m"] = 0.5 * mission;
}

// Writes the trial and, where checkpoint maps are read, an empty map for each checkpoint it
// lists (the report's top view loads one).
void writeSearchTrial(const testing::TempDir& dir, const json& j) {
  const auto folder = testing::writeTrial(dir.path(), j);
  if (!canLoadCheckpointMaps()) return;
  fs::create_directories(folder / "checkpoints");
  const mapping::SemanticMap empty{mapping::MapConfig{}};
  for (const auto& c : j["checkpoints"]) {
    ASSERT_TRUE(empty.save((folder / c["file"].get<std::string>()).string()).ok());
  }
}

TEST(ObjectSearch, DistanceToBoxIsZeroInsideAndEuclideanOutside) {
  AlignedBox b;
  b.min = {0, 0, 0};
  b.max = {1, 1, 2};
  EXPECT_EQ(distanceToBox(b, {0.5, 0.5, 1}), 0.0);
  EXPECT_EQ(distanceToBox(b, {1, 1, 2}), 0.0);
  EXPECT_DOUBLE_EQ(distanceToBox(b, {3, 0.5, 1}), 2.0);
  EXPECT_DOUBLE_EQ(distanceToBox(b, {4, 5, 1}), 5.0);    // (3, 4, 0).
  EXPECT_DOUBLE_EQ(distanceToBox(b, {-1, -2, 4}), 3.0);  // (1, 2, 2).
}

TEST(ObjectSearch, PrecisionOfFourCountedStepsTwoTowardAnUnfoundObject) {
  testing::TempDir dir("precision");
  const auto folder =
      testing::writeTrial(dir.path(), testing::trialJson("ours", 1, "completed", {30.0, 90.0}));
  testing::writeText(folder / "planner_steps.csv", precisionSteps());
  const auto rows = readPlannerSteps((folder / "planner_steps.csv").string());
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_DOUBLE_EQ(rows[4].time_s, 60.0);
  EXPECT_DOUBLE_EQ(rows[4].gain_obj, 0.1);
  EXPECT_EQ(rows[4].goal_W, Eigen::Vector3d(10, 5.5, 1.2));

  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  const TrialOutcome& o = a->outcomes.at(0);
  EXPECT_TRUE(o.has_planner_steps);
  EXPECT_EQ(o.precision.steps, 4);
  EXPECT_EQ(o.precision.toward_unfound, 2);
  ASSERT_TRUE(o.objectPrecision());
  EXPECT_DOUBLE_EQ(*o.objectPrecision(), 0.5);
  const auto& os = a->stats.at(0).planners.at(0).object_search;
  EXPECT_EQ(os.object_precision.n, 1);
  EXPECT_DOUBLE_EQ(os.object_precision.median, 0.5);
  EXPECT_EQ(os.precision_steps, 4);
  EXPECT_EQ(os.precision_toward, 2);
  EXPECT_EQ(os.precision_radius_m, kObjectPrecisionRadiusM);

  // A radius of 3 m keeps the 2 m goal only (the 4 m one drops): 1 / 4.
  const auto r3 =
      analyzeDir(dir.str(), {.from_checkpoints = false, .object_precision_radius_m = 3.0});
  EXPECT_DOUBLE_EQ(*r3->outcomes.at(0).objectPrecision(), 0.25);
  EXPECT_EQ(r3->stats.at(0).planners.at(0).object_search.precision_radius_m, 3.0);

  // Found at a step's own time: found already (the step at 30 s counts person_1 only, 6.36 m).
  const auto& objects = a->trials.at(0).objects;
  const std::vector<std::optional<double>> found = {30.0, 90.0};
  const ObjectPrecision at30 = objectPrecision({{30.0, 1.0, {0.5, 0.5, 1.0}}}, objects, found);
  EXPECT_EQ(at30.steps, 1);
  EXPECT_EQ(at30.toward_unfound, 0);
  // Never found objects stay unfound to the end; with every object found no step counts.
  EXPECT_EQ(objectPrecision({{500.0, 1.0, {5.5, 5.5, 1.0}}}, objects, {30.0, {}}).toward_unfound,
            1);
  EXPECT_EQ(objectPrecision({{500.0, 1.0, {5.5, 5.5, 1.0}}}, objects, found).steps, 0);
}

TEST(ObjectSearch, TrialsWithoutACountedStepHaveNoPrecisionNotZero) {
  testing::TempDir dir("no_precision");
  // ours 1: steps, none with g_obj > 0; ours 2: no planner_steps.csv; ours 3: 0 of 1 toward.
  auto f1 =
      testing::writeTrial(dir.path(), testing::trialJson("ours", 1, "completed", {30.0, 90.0}));
  testing::writeText(f1 / "planner_steps.csv",
                     std::string(kStepsHeader) + step(10, 0, 3, 0.5) + step(20, 0, 3, 0.5));
  testing::writeTrial(dir.path(), testing::trialJson("ours", 2, "completed", {30.0, 90.0}));
  auto f3 =
      testing::writeTrial(dir.path(), testing::trialJson("ours", 3, "completed", {30.0, 90.0}));
  testing::writeText(f3 / "planner_steps.csv", std::string(kStepsHeader) + step(10, 1, 30, 30));
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  EXPECT_FALSE(a->outcomes[0].objectPrecision());
  EXPECT_FALSE(a->outcomes[1].objectPrecision());
  ASSERT_TRUE(a->outcomes[2].objectPrecision());
  EXPECT_EQ(*a->outcomes[2].objectPrecision(), 0.0);
  const auto& os = a->stats.at(0).planners.at(0).object_search;
  EXPECT_EQ(os.object_precision.n, 1);  // Only ours 3.
  EXPECT_EQ(os.object_precision.median, 0.0);
  // summary.csv: empty for 1 and 2, 0 for 3.
  const std::string csv = summaryCsv(*a);
  EXPECT_NE(csv.find("tiny,,ours,1,completed,person_0,person,true,30,300,,,,,,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("tiny,,ours,2,completed,person_0,person,true,30,300,,,,,,\n"),
            std::string::npos);
  EXPECT_NE(csv.find("tiny,,ours,3,completed,person_0,person,true,30,300,,,,,,0\n"),
            std::string::npos);
  writeAnalysis(*a, json{{"version", "test"}});
  const auto stats = json::parse(std::ifstream(dir.path() / "stats.json"));
  const auto& p = stats["scenarios"][0]["planners"][0]["object_search"]["object_precision"];
  EXPECT_EQ(p["n"], 1);
  EXPECT_EQ(p["pooled"], 0.0);
  EXPECT_EQ(p["steps"], 1);
}

TEST(ObjectSearch, FirstDetectionsLatenciesAndThePathToEachFind) {
  testing::TempDir dir("first_detection");
  // ours 1: detected at 12 and 70 s, found at 30 and 90 s (latency 18, 20).
  auto t1 = testing::trialJson("ours", 1, "completed", {30.0, 90.0});
  addObjectSearch(t1, {12.0, 70.0});
  writeSearchTrial(dir, t1);
  // ours 2: person_0 detected at 5, found at 60 (55); person_1 detected at 100, never found.
  auto t2 = testing::trialJson("ours", 2, "completed", {60.0, std::nullopt});
  addObjectSearch(t2, {5.0, 100.0});
  writeSearchTrial(dir, t2);
  // ours 3: an older trial.json, without the keys: counted nowhere.
  testing::writeTrial(dir.path(), testing::trialJson("ours", 3, "completed", {30.0, 60.0}));
  // aeos 1: person_1 found (at 120) without a recorded detection.
  auto t4 = testing::trialJson("aeos", 1, "completed", {std::nullopt, 120.0});
  addObjectSearch(t4, {std::nullopt, std::nullopt});
  writeSearchTrial(dir, t4);

  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  ASSERT_EQ(a->stats.at(0).planners.size(), 2u);
  const auto& aeos = a->stats[0].planners[0].object_search;
  const auto& ours = a->stats[0].planners[1].object_search;
  EXPECT_EQ(ours.runs, 2);
  EXPECT_EQ(ours.objects, 4);
  EXPECT_EQ(ours.detected, 4);
  EXPECT_EQ(ours.found_undetected, 0);
  // {5, 12, 70, 100}, type 7: q1 = 5 + 0.75 * 7, median 41, q3 = 70 + 0.25 * 30.
  EXPECT_EQ(ours.first_detection.n, 4);
  EXPECT_DOUBLE_EQ(ours.first_detection.q1, 10.25);
  EXPECT_DOUBLE_EQ(ours.first_detection.median, 41.0);
  EXPECT_DOUBLE_EQ(ours.first_detection.q3, 77.5);
  // Latencies {18, 20, 55}: q1 19, median 20, q3 37.5.
  EXPECT_EQ(ours.latency.n, 3);
  EXPECT_DOUBLE_EQ(ours.latency.q1, 19.0);
  EXPECT_DOUBLE_EQ(ours.latency.median, 20.0);
  EXPECT_DOUBLE_EQ(ours.latency.q3, 37.5);
  EXPECT_EQ(aeos.runs, 1);
  EXPECT_EQ(aeos.detected, 0);
  EXPECT_EQ(aeos.found_undetected, 1);
  EXPECT_EQ(aeos.first_detection.n, 0);

  // time_to_k.csv: the checkpoint's path at each find (0.5 m/s), the whole path when censored,
  // empty for the older trial.json.
  EXPECT_EQ(timeToKCsv(*a),
            "scenario,variant,planner,seed,k,time_s,censored,path_length_m\n"
            "tiny,,aeos,1,1,120,false,60\n"
            "tiny,,aeos,1,2,300,true,150\n"
            "tiny,,ours,1,1,30,false,15\n"
            "tiny,,ours,1,2,90,false,45\n"
            "tiny,,ours,2,1,60,false,30\n"
            "tiny,,ours,2,2,300,true,150\n"
            "tiny,,ours,3,1,30,false,\n"
            "tiny,,ours,3,2,60,false,\n");
  const std::string summary = summaryCsv(*a);
  EXPECT_NE(summary.find("tiny,,ours,2,completed,person_1,person,false,,300,,,,,100,\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("tiny,,ours,3,completed,person_1,person,true,60,300,,,,,,\n"),
            std::string::npos);
  const auto& rec = a->trials.at(1);  // ours 1 (sorted by path: aeos first).
  ASSERT_EQ(rec.planner, "ours");
  EXPECT_TRUE(rec.records_first_detections);
  ASSERT_EQ(rec.found.size(), 2u);
  EXPECT_EQ(rec.found[1].path_length_m, 45.0);
  EXPECT_EQ(rec.checkpoints.at(2).path_length_m, 45.0);

  writeAnalysis(*a, json{{"version", "test"}});
  const auto stats = json::parse(std::ifstream(dir.path() / "stats.json"));
  const auto& js = stats["scenarios"][0]["planners"][1]["object_search"];
  EXPECT_EQ(js["runs"], 2);
  EXPECT_EQ(js["detected"], 4);
  EXPECT_EQ(js["first_detection_s"]["median"], 41.0);
  EXPECT_EQ(js["latency_s"]["median"], 20.0);
  EXPECT_TRUE(js["object_precision"]["median"].is_null());  // No planner_steps.csv.
  EXPECT_TRUE(js["object_precision"]["pooled"].is_null());
  EXPECT_EQ(js["object_precision"]["radius_m"], kObjectPrecisionRadiusM);
  EXPECT_TRUE(stats["definitions"].contains("object_precision"));

  // The figure and the report section.
  const auto files = writeReport(*a, {{"version", "test"}}, (dir.path() / "report").string());
  EXPECT_TRUE(fs::exists(dir.path() / "report" / "tiny_detection_vs_found.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "report" / "tiny_detection_vs_found.svg"));
  EXPECT_TRUE(fs::exists(dir.path() / "report" / "tiny_detection_vs_found.pdf"));
  const std::string html = readFile(files.index_html);
  EXPECT_NE(html.find("Detection and object search"), std::string::npos);
  EXPECT_NE(html.find("tiny_detection_vs_found.png"), std::string::npos);
}

TEST(ObjectSearch, OlderTrialJsonWithoutTheKeysHasNoFigureAndNoValues) {
  testing::TempDir dir("old");
  testing::writeTrial(dir.path(), testing::trialJson("ours", 1, "completed", {30.0, 90.0}));
  testing::writeTrial(dir.path(), testing::trialJson("ours", 2, "failed", {}));
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  EXPECT_FALSE(a->trials[0].records_first_detections);
  const auto& os = a->stats.at(0).planners.at(0).object_search;
  EXPECT_EQ(os.runs, 0);
  EXPECT_EQ(os.first_detection.n, 0);
  EXPECT_EQ(os.latency.n, 0);
  EXPECT_EQ(os.object_precision.n, 0);
  EXPECT_EQ(summaryCsv(*a),
            "scenario,variant,planner,seed,status,object_id,class,found,time_s,mission_s,"
            "coverage_final,coverage_t50_s,coverage_t90_s,object_gain_share,first_detection_s,"
            "object_precision\n"
            "tiny,,ours,1,completed,person_0,person,true,30,300,,,,,,\n"
            "tiny,,ours,1,completed,person_1,person,true,90,300,,,,,,\n"
            "tiny,,ours,2,failed,,,false,,,,,,,,\n");
  const auto files = writeReport(*a, {{"version", "test"}}, (dir.path() / "report").string());
  EXPECT_FALSE(fs::exists(dir.path() / "report" / "tiny_detection_vs_found.png"));
  EXPECT_NE(readFile(files.index_html).find("No run records first detections"), std::string::npos);
}

TEST(ObjectSearch, MalformedKeysAndStepsAreErrorsNamingTheField) {
  testing::TempDir dir("bad");
  const auto expectError = [&](json j, const std::string& field) {
    const auto folder = testing::writeTrial(dir.path(), j);
    try {
      readTrial((folder / "trial.json").string());
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  auto j = testing::trialJson("ours", 1, "completed", {30.0, 90.0});
  addObjectSearch(j, {12.0, 70.0});
  auto neg = j;
  neg["first_detections"][1]["time_s"] = -1.0;
  expectError(neg, "first_detections[1].time_s");
  auto str = j;
  str["checkpoints"][0]["path_length_m"] = "far";
  expectError(str, "checkpoints[0].path_length_m");
  auto found = j;
  found["found"][0]["path_length_m"] = -2.0;
  expectError(found, "found[0].path_length_m");
  auto arr = j;
  arr["first_detections"] = 3;
  expectError(arr, "first_detections");

  const auto folder = testing::writeTrial(dir.path(), j);
  testing::writeText(folder / "planner_steps.csv", "time_s,goal_x,goal_y,goal_z\n1,2,3,4\n");
  try {
    readPlannerSteps((folder / "planner_steps.csv").string());
    ADD_FAILURE() << "missing gain_obj accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner_steps.csv:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gain_obj"), std::string::npos) << e.what();
  }
  testing::writeText(folder / "planner_steps.csv", std::string(kStepsHeader) + step(1, 1, 0, 0) +
                                                       "2.00,30,140,2.5,1.5,x,tree,3,0,0,0,0,1\n");
  try {
    analyzeDir(dir.str(), {.from_checkpoints = false});
    ADD_FAILURE() << "bad gain_obj accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner_steps.csv:3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ooe::analysis::object_search_test
