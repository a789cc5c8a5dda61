// What a trial records for the object-search measures (analysis/object_search.h): each object's
// first detection (the ground-truth detector's object_index; the colour detector's boxes matched
// by instance id, runner/trial.h detectedObject), the path flown when it was found and at each
// checkpoint; and that `ooe analyze` reads them, and reads a trial.json without them as before.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/results.h"
#include "ooe/common/frame.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/io.h"
#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/tests/test_scenes.h"
#include "ooe/runner/trial.h"

namespace ooe::runner::first_detection_test {
namespace {

namespace fs = std::filesystem;
using testutil::TempDir;

// Turns in place by 90 degrees per step: the person ahead is seen from the start.
class SpinPlanner : public planners::Planner {
 public:
  std::string name() const override { return "first_detection_spin"; }
  planners::PlanResult plan(const planners::PlannerInput& in) override {
    planners::PlanResult r;
    r.status = planners::PlanStatus::kOk;
    r.segment.waypoints = {in.current, {in.current.position, in.current.yaw_rad + M_PI / 2}};
    return r;
  }
};

// Flies 0.5 m along +x per step, then back: a path length that grows.
class ShuttlePlanner : public planners::Planner {
 public:
  std::string name() const override { return "first_detection_shuttle"; }
  planners::PlanResult plan(const planners::PlannerInput& in) override {
    planners::PlanResult r;
    r.status = planners::PlanStatus::kOk;
    const double dx = in.current.position.x() < 2.5 ? 0.5 : -1.0;
    r.segment.waypoints = {in.current, {in.current.position + Eigen::Vector3d(dx, 0, 0), 0.0}};
    return r;
  }
};

void registerPlanners() {
  planners::registerPlanner("first_detection_spin",
                            [](const auto&) { return std::make_unique<SpinPlanner>(); });
  planners::registerPlanner("first_detection_shuttle",
                            [](const auto&) { return std::make_unique<ShuttlePlanner>(); });
}

// The corridor of test_scenes.h, the person 3.75 m ahead of the start.
scenarios::Scenario corridor() {
  scenarios::Scenario s = testutil::corridorScenario();
  s.mission_s = 12;
  s.checkpoint_period_s = 3;
  s.objects.push_back(testutil::corridorPerson("person_0"));
  return s;
}

// Checks what trial.json records against the TrialResult: first detection at or before the
// online found time for every found object, the path at the find and at each checkpoint.
void expectConsistent(const TrialResult& r, const Json& j) {
  ASSERT_EQ(r.first_detection_s.size(), r.found_s.size());
  for (size_t i = 0; i < r.found_s.size(); ++i) {
    if (!r.found_s[i]) continue;
    ASSERT_TRUE(r.first_detection_s[i]) << "object " << i << " found but never detected";
    EXPECT_LE(*r.first_detection_s[i], *r.found_s[i]);
    ASSERT_TRUE(r.found_checkpoint_s[i]);
    EXPECT_LE(*r.found_s[i], *r.found_checkpoint_s[i]);
    ASSERT_TRUE(r.found_path_length_m[i]);
    EXPECT_LE(*r.found_path_length_m[i], r.path_length_m + 1e-12);
    EXPECT_EQ(j["first_detections"][i]["time_s"].get<double>(), *r.first_detection_s[i]);
    EXPECT_EQ(j["found"][i]["path_length_m"].get<double>(), *r.found_path_length_m[i]);
  }
  const Json& cps = j["checkpoints"];
  ASSERT_EQ(cps.size(), r.checkpoint_times_s.size());
  ASSERT_FALSE(cps.empty());
  double last = 0;
  for (const auto& c : cps) {
    EXPECT_GE(c["path_length_m"].get<double>(), last);
    last = c["path_length_m"].get<double>();
  }
  // The last checkpoint is the end state: the whole path.
  EXPECT_DOUBLE_EQ(last, r.path_length_m);
}

TEST(FirstDetection, GroundTruthTrialRecordsItAtOrBeforeTheFind) {
  registerPlanners();
  TempDir tmp("ooe_first_detection");
  const scenarios::Scenario sc = corridor();
  const TrialResult r = Trial(sc, "first_detection_spin", 1).run(tmp / "t");
  ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
  ASSERT_TRUE(r.found_s[0]) << "the person 3.75 m ahead should be found in 12 s";
  const Json j = readJson(tmp / "t/trial.json");
  expectConsistent(r, j);
  // Facing it from the first frame: the ground-truth detector reports it at once (or after a
  // seeded miss or two), and the spin planner flies no path.
  EXPECT_LE(*r.first_detection_s[0], 1.0);
  EXPECT_EQ(*r.found_path_length_m[0], 0.0);
  EXPECT_EQ(j["first_detections"][0]["id"], "person_0");
}

TEST(FirstDetection, ColourDetectorBoxesAreMatchedByInstanceId) {
  registerPlanners();
  TempDir tmp("ooe_first_detection");
  scenarios::Scenario sc = corridor();
  sc.detector.type = "color";  // No object_index: the instance ids attribute its boxes.
  sc.start_yaw_deg = 180;      // Back to the person: seen only once the shuttle turns to +x.
  const TrialResult r = Trial(sc, "first_detection_shuttle", 2).run(tmp / "t");
  ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
  ASSERT_TRUE(r.first_detection_s[0]) << "the orange person ahead should be detected";
  // Its boxes label the map: found, after (or at) the first matched box, on the way.
  ASSERT_TRUE(r.found_s[0]);
  EXPECT_GT(*r.first_detection_s[0], 0.0);
  EXPECT_GT(*r.found_path_length_m[0], 0.0);
  std::printf("colour: first detection %.1f s, found %.1f s (%.2f m flown)\n",
              *r.first_detection_s[0], *r.found_s[0], *r.found_path_length_m[0]);
  expectConsistent(r, readJson(tmp / "t/trial.json"));
  EXPECT_GT(r.path_length_m, 0.5);
}

TEST(FirstDetection, AnalyzeReadsTheKeysAndOldTrialJsonWithoutThem) {
  registerPlanners();
  TempDir tmp("ooe_first_detection");
  const scenarios::Scenario sc = corridor();
  const TrialResult r = Trial(sc, "first_detection_shuttle", 3).run(tmp / "new");
  ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
  {
    const auto a = analysis::analyzeDir(tmp / "new", {.from_checkpoints = false});
    ASSERT_EQ(a->outcomes.size(), 1u);
    const auto& o = a->outcomes[0];
    EXPECT_TRUE(o.trial->records_first_detections);
    ASSERT_EQ(o.first_detection_s.size(), 1u);
    EXPECT_EQ(o.first_detection_s[0], r.first_detection_s[0]);
    EXPECT_TRUE(o.has_planner_steps);
    const auto& os = a->stats.at(0).planners.at(0).object_search;
    EXPECT_EQ(os.runs, 1);
    EXPECT_EQ(os.objects, 1);
    EXPECT_EQ(os.detected, r.first_detection_s[0] ? 1 : 0);
    // time_to_k.csv: the path to the find is the checkpoint's.
    const std::string csv = analysis::timeToKCsv(*a);
    EXPECT_NE(csv.find(",path_length_m\n"), std::string::npos) << csv;
  }
  // The same trial as an older runner wrote it: no first_detections, no path lengths.
  Json j = readJson(tmp / "new/trial.json");
  j.erase("first_detections");
  for (auto& f : j["found"]) f.erase("path_length_m");
  for (auto& c : j["checkpoints"]) c.erase("path_length_m");
  fs::create_directories(tmp / "old");
  writeJsonAtomic(tmp / "old/trial.json", j);
  const auto a = analysis::analyzeDir(tmp / "old", {.from_checkpoints = false});
  const auto& o = a->outcomes.at(0);
  EXPECT_FALSE(o.trial->records_first_detections);
  EXPECT_FALSE(o.first_detection_s.at(0));
  EXPECT_FALSE(o.has_planner_steps);  // The folder has no planner_steps.csv either.
  EXPECT_FALSE(o.objectPrecision());
  const auto& os = a->stats.at(0).planners.at(0).object_search;
  EXPECT_EQ(os.runs, 0);
  EXPECT_EQ(os.first_detection.n, 0);
  EXPECT_EQ(os.object_precision.n, 0);
  const std::string csv = analysis::timeToKCsv(*a);
  EXPECT_EQ(csv.substr(csv.size() - 2), ",\n") << csv;  // path_length_m empty.
  const std::string summary = analysis::summaryCsv(*a);
  EXPECT_EQ(summary.substr(summary.size() - 3), ",,\n") << summary;
}

// detectedObject on a hand-made instance-id image: a 10 x 10 box over object 1's 4 x 10 pixels.
TEST(FirstDetection, DetectedObjectTakesTheMostFrequentObjectIdInTheBox) {
  InstanceImage ids(40, 20, kInstanceWorld);
  for (int r = 0; r < 10; ++r) {
    for (int c = 6; c < 10; ++c) ids.at(c, r) = instanceIdOfObject(1);  // 40 % of the box.
    ids.at(0, r) = instanceIdOfObject(0);                               // 10 %.
    ids.at(1, r) = kInstanceBackground;
  }
  const std::vector<int> classes = {0, 0, 3};
  Detection d;
  d.x = 0;
  d.y = 0;
  d.w = 10;
  d.h = 10;
  d.class_id = 0;
  EXPECT_EQ(detectedObject(d, ids, classes, false), 1);
  // The ground truth's false positives stay unattributed; a known object_index is taken as is.
  EXPECT_EQ(detectedObject(d, ids, classes, true), -1);
  d.object_index = 2;
  EXPECT_EQ(detectedObject(d, ids, classes, true), 2);
  d.object_index = 7;  // Out of range: unknown.
  EXPECT_EQ(detectedObject(d, ids, classes, false), 1);
  d.object_index = -1;
  // Another class than the object's: not a report of it.
  d.class_id = 3;
  EXPECT_EQ(detectedObject(d, ids, classes, false), -1);
  d.class_id = 0;
  // Below kDetectionMatchMinShare: a box 20 px wide holds 40 object pixels in 200 (20 %).
  d.w = 20;
  EXPECT_LT(40.0 / 200.0, kDetectionMatchMinShare);
  EXPECT_EQ(detectedObject(d, ids, classes, false), -1);
  // Half-pixel edges: [5.6, 10.4) holds the pixel centres 6.5 .. 9.5, object 1's four columns.
  d.x = 5.6;
  d.w = 4.8;
  EXPECT_EQ(detectedObject(d, ids, classes, false), 1);
  // Outside the image, or no instance ids: nothing.
  d.x = 50;
  EXPECT_EQ(detectedObject(d, ids, classes, false), -1);
  d.x = 0;
  d.w = 10;
  EXPECT_EQ(detectedObject(d, InstanceImage(), classes, false), -1);
  // A tie goes to the lower index.
  InstanceImage tie(4, 1, kInstanceWorld);
  tie.at(0, 0) = tie.at(1, 0) = instanceIdOfObject(1);
  tie.at(2, 0) = tie.at(3, 0) = instanceIdOfObject(0);
  Detection t;
  t.w = 4;
  t.h = 1;
  EXPECT_EQ(detectedObject(t, tie, classes, false), 0);
}

}  // namespace
}  // namespace ooe::runner::first_detection_test
