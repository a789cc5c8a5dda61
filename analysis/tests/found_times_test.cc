#include "ooe/analysis/found_times.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/tests/fixtures.h"
#include "ooe/common/status.h"

namespace ooe::analysis {
namespace {

// n voxels of class_id with centres on a 0.1 m grid inside [0,1]x[0,1]x[0,2] (strictly inside).
std::vector<mapping::LabelledVoxel> voxelsInBox(int n, int class_id, bool frontier = false) {
  std::vector<mapping::LabelledVoxel> out;
  for (int i = 0; i < n; ++i) {
    mapping::LabelledVoxel v;
    v.index = {i % 5, (i / 5) % 5, i / 25};
    v.center_W = {0.1 + 0.2 * (i % 5), 0.1 + 0.2 * ((i / 5) % 5), 0.1 + 0.2 * (i / 25)};
    v.class_id = class_id;
    v.frontier = frontier;
    out.push_back(v);
  }
  return out;
}

mapping::LabelledVoxel voxelAt(const Eigen::Vector3d& c, int class_id) {
  mapping::LabelledVoxel v;
  v.index = (c / 0.1).array().floor().cast<int>();
  v.center_W = c;
  v.class_id = class_id;
  return v;
}

ObjectInfo boxObject() {
  ObjectInfo o;
  o.id = "person_0";
  o.cls = "person";
  o.class_id = 0;
  o.gt_box_W.min = {0, 0, 0};
  o.gt_box_W.max = {1, 1, 2};
  return o;
}

TEST(FoundTimes, NineteenVoxelsNotFoundTwentyFound) {
  VoxelListCheckpoints cps;
  cps.add(30.0, voxelsInBox(19, 0));
  cps.add(60.0, voxelsInBox(20, 0));
  cps.add(90.0, voxelsInBox(25, 0));
  const auto t = foundTimes(cps, {boxObject()}, 20);
  ASSERT_EQ(t.size(), 1u);
  ASSERT_TRUE(t[0].has_value());
  EXPECT_DOUBLE_EQ(*t[0], 60.0);  // First checkpoint with >= 20, not 30 (19) nor 90.
}

TEST(FoundTimes, NineteenEverywhereIsNeverFound) {
  VoxelListCheckpoints cps;
  cps.add(30.0, voxelsInBox(19, 0));
  cps.add(60.0, voxelsInBox(19, 0));
  const auto t = foundTimes(cps, {boxObject()}, 20);
  EXPECT_FALSE(t[0].has_value());
}

TEST(FoundTimes, OtherClassAndOutsideBoxDoNotCount) {
  auto voxels = voxelsInBox(19, 0);
  // 10 voxels of another class inside the box.
  for (auto v : voxelsInBox(10, 1)) voxels.push_back(v);
  // 10 voxels of the right class just outside the box (x = 1.05 > 1.0), and one far above.
  for (int i = 0; i < 10; ++i) {
    voxels.push_back(voxelAt({1.05, 0.1 * i + 0.05, 1.0}, 0));
  }
  voxels.push_back(voxelAt({0.5, 0.5, 2.05}, 0));
  EXPECT_EQ(countLabelledInBox(voxels, boxObject().gt_box_W, 0), 19);
  EXPECT_EQ(countLabelledInBox(voxels, boxObject().gt_box_W, 1), 10);
  VoxelListCheckpoints cps;
  cps.add(30.0, voxels);
  EXPECT_FALSE(foundTimes(cps, {boxObject()}, 20)[0].has_value());
  // One more voxel of the class inside: found.
  voxels.push_back(voxelsInBox(20, 0).back());
  cps.add(60.0, voxels);
  const auto t = foundTimes(cps, {boxObject()}, 20);
  ASSERT_TRUE(t[0].has_value());
  EXPECT_DOUBLE_EQ(*t[0], 60.0);
}

TEST(FoundTimes, FrontierLabelledVoxelsCountAndBoundsAreInclusive) {
  auto voxels = voxelsInBox(18, 0);
  for (auto v : voxelsInBox(1, 0, /*frontier=*/true)) voxels.push_back(v);
  // On the box's max corner: inside (AlignedBox::contains is inclusive).
  voxels.push_back(voxelAt({1.0, 1.0, 2.0}, 0));
  EXPECT_EQ(countLabelledInBox(voxels, boxObject().gt_box_W, 0), 20);
}

TEST(FoundTimes, ObjectsAreIndependentAndMinVoxelsIsRespected) {
  ObjectInfo far = boxObject();
  far.id = "person_1";
  far.gt_box_W.min = {5, 5, 0};
  far.gt_box_W.max = {6, 6, 2};
  VoxelListCheckpoints cps;
  cps.add(30.0, voxelsInBox(5, 0));
  cps.add(60.0, voxelsInBox(5, 0));
  const auto t = foundTimes(cps, {boxObject(), far}, 5);
  ASSERT_TRUE(t[0].has_value());
  EXPECT_DOUBLE_EQ(*t[0], 30.0);
  EXPECT_FALSE(t[1].has_value());
}

TEST(Results, ReadsTrialJsonAndRejectsBadFields) {
  testing::TempDir dir("read");
  const auto folder = testing::writeTrial(
      dir.path(), testing::trialJson("ours", 3, "completed", {30.0, std::nullopt}));
  const auto t = readTrial((folder / "trial.json").string());
  EXPECT_EQ(t.planner, "ours");
  EXPECT_EQ(t.seed, 3);
  ASSERT_EQ(t.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(t.objects[1].gt_box_W.max.x(), 6.0);
  ASSERT_EQ(t.found_checkpoints.size(), 2u);
  EXPECT_FALSE(t.found_checkpoints[1].time_s.has_value());

  auto j = testing::trialJson("ours", 4, "completed", {});
  j["objects"][0]["gt_box_min"] = {0.0, 0.0};
  const auto bad = testing::writeTrial(dir.path(), j);
  try {
    readTrial((bad / "trial.json").string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("objects[0].gt_box_min"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("trial.json"), std::string::npos);
  }
  testing::writeText(dir.path() / "x" / "trial.json", "{not json");
  EXPECT_THROW(readTrial((dir.path() / "x" / "trial.json").string()), InputError);
}

TEST(Analyze, SummaryCsvOneRowPerTrialAndObjectFailedListed) {
  testing::TempDir dir("summary");
  testing::writeTrial(dir.path(), testing::trialJson("ours", 1, "completed", {30.0, 90.0}));
  testing::writeTrial(dir.path(), testing::trialJson("ours", 2, "collided", {60.0, std::nullopt}));
  testing::writeTrial(dir.path(), testing::trialJson("ours", 3, "failed", {}));
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  EXPECT_EQ(
      summaryCsv(*a),
      "scenario,variant,planner,seed,status,object_id,class,found,time_s,mission_s,coverage_final,"
      "coverage_t50_s,coverage_t90_s,object_gain_share,first_detection_s,object_precision\n"
      "tiny,,ours,1,completed,person_0,person,true,30,300,,,,,,\n"
      "tiny,,ours,1,completed,person_1,person,true,90,300,,,,,,\n"
      "tiny,,ours,2,collided,person_0,person,true,60,300,,,,,,\n"
      "tiny,,ours,2,collided,person_1,person,false,,300,,,,,,\n"
      "tiny,,ours,3,failed,,,false,,,,,,,,\n");
  ASSERT_EQ(a->stats.size(), 1u);
  const auto& p = a->stats[0].planners.at(0);
  EXPECT_EQ(p.trials, 3);
  EXPECT_EQ(p.failed, 1);
  EXPECT_EQ(p.collided, 1);
  EXPECT_EQ(p.found_all, 1);
  ASSERT_EQ(p.times.size(), 2u);
  ASSERT_EQ(p.times[1].size(), 2u);  // Failed trial excluded.
  EXPECT_DOUBLE_EQ(p.times[1][0].value_s, 90.0);
  EXPECT_TRUE(p.times[1][1].censored);
  EXPECT_DOUBLE_EQ(p.times[1][1].value_s, 300.0);

  writeAnalysis(*a, nlohmann::json{{"version", "test"}});
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "summary.csv"));
  const auto stats = nlohmann::json::parse(std::ifstream(dir.path() / "stats.json"));
  EXPECT_EQ(stats["format"], "ooe.stats/1");
  EXPECT_EQ(stats["scenarios"][0]["planners"][0]["failed_trials"].size(), 1u);
  EXPECT_EQ(stats["provenance"]["results"]["git_hash"], "abc123");
}

// time_to_k.csv: the k-th found time per trial, censored at the mission when fewer were found;
// failed trials have no rows.
TEST(Analyze, TimeToKCsvOneRowPerTrialAndK) {
  testing::TempDir dir("time_to_k");
  testing::writeTrial(dir.path(), testing::trialJson("ours", 1, "completed", {90.0, 30.0}));
  testing::writeTrial(dir.path(), testing::trialJson("ours", 2, "collided", {60.0, std::nullopt}));
  testing::writeTrial(dir.path(), testing::trialJson("ours", 3, "failed", {}));
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  EXPECT_EQ(timeToKCsv(*a),
            "scenario,variant,planner,seed,k,time_s,censored,path_length_m\n"
            "tiny,,ours,1,1,30,false,\n"
            "tiny,,ours,1,2,90,false,\n"
            "tiny,,ours,2,1,60,false,\n"
            "tiny,,ours,2,2,300,true,\n");
  writeAnalysis(*a, nlohmann::json{{"version", "test"}});
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "time_to_k.csv"));
}

// A manifest that plans more trials than the folder holds: counted, named, warned about first,
// written to stats.json; a complete folder has none missing.
TEST(Analyze, PlannedTrialsMissingAreCountedAndWarnedAbout) {
  testing::TempDir dir("missing");
  testing::writeTrial(dir.path(), testing::trialJson("ours", 1, "completed", {30.0, 90.0}));
  testing::writeTrial(dir.path(), testing::trialJson("ours", 2, "completed", {60.0, 90.0}));
  nlohmann::json manifest = {
      {"grid", {"tiny/ours/1", "tiny/ours/2", "tiny/ours/3", "tiny/aeos/1"}}};
  testing::writeText(dir.path() / "manifest.json", manifest.dump());
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  EXPECT_EQ(a->planned, 4);
  EXPECT_EQ(a->missing, (std::vector<std::string>{"tiny/ours/3", "tiny/aeos/1"}));
  ASSERT_FALSE(a->warnings.empty());
  EXPECT_NE(a->warnings.front().find("2 of 4 planned trials"), std::string::npos)
      << a->warnings.front();
  writeAnalysis(*a, nlohmann::json{{"version", "test"}});
  const auto stats = nlohmann::json::parse(std::ifstream(dir.path() / "stats.json"));
  EXPECT_EQ(stats["provenance"]["planned_trials"], 4);
  EXPECT_EQ(stats["provenance"]["missing_trials"].size(), 2u);

  manifest["grid"] = {"tiny/ours/1", "tiny/ours/2"};
  testing::writeText(dir.path() / "manifest.json", manifest.dump());
  const auto complete = analyzeDir(dir.str(), {.from_checkpoints = false});
  EXPECT_EQ(complete->planned, 2);
  EXPECT_TRUE(complete->missing.empty());
  EXPECT_TRUE(complete->warnings.empty());
}

TEST(Analyze, SingleTrialFolderAndEmptyFolder) {
  testing::TempDir dir("single");
  testing::writeText(dir.path() / "trial.json",
                     testing::trialJson("ours", 7, "completed", {10.0, 20.0}).dump());
  const auto a = analyzeDir(dir.str(), {.from_checkpoints = false});
  ASSERT_EQ(a->trials.size(), 1u);
  EXPECT_EQ(a->stats[0].planners[0].found_all, 1);
  testing::TempDir empty("empty");
  EXPECT_THROW(analyzeDir(empty.str()), InputError);
  EXPECT_THROW(analyzeDir(empty.str() + "/nope"), InputError);
}

}  // namespace
}  // namespace ooe::analysis
