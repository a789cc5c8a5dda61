#include "ooe/runner/trial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include "ooe/analysis/found_times.h"
#include "ooe/analysis/results.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/tests/test_scenes.h"
#include "ooe/sim/collision.h"

namespace ooe::runner::trial_test {
namespace {
namespace fs = std::filesystem;
using planners::PlanResult;
using planners::PlanStatus;

using testutil::TempDir;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Test planners with known behaviour, so the loop is checked against analytic answers.
// "test_straight": one segment 30 m along +x (into the corridor's end wall).
class StraightPlanner : public planners::Planner {
 public:
  std::string name() const override { return "test_straight"; }
  PlanResult plan(const planners::PlannerInput& in) override {
    PlanResult r;
    r.status = PlanStatus::kOk;
    r.segment.waypoints = {in.current, {in.current.position + Eigen::Vector3d(30, 0, 0), 0.0}};
    return r;
  }
};
// "test_spin": turns in place by 90 degrees per step.
class SpinPlanner : public planners::Planner {
 public:
  std::string name() const override { return "test_spin"; }
  PlanResult plan(const planners::PlannerInput& in) override {
    PlanResult r;
    r.status = PlanStatus::kOk;
    r.segment.waypoints = {in.current, {in.current.position, in.current.yaw_rad + M_PI / 2}};
    return r;
  }
};
// "test_fail": never finds a plan.
class FailPlanner : public planners::Planner {
 public:
  std::string name() const override { return "test_fail"; }
  PlanResult plan(const planners::PlannerInput&) override {
    PlanResult r;
    r.status = PlanStatus::kFailed;
    r.message = "no sample";
    return r;
  }
};
// "test_walker": seeded random walk through observed free space (ESDF >= 0.7 m along the line).
class WalkerPlanner : public planners::Planner {
 public:
  explicit WalkerPlanner(uint64_t seed) : rng_(seed) {}
  std::string name() const override { return "test_walker"; }
  PlanResult plan(const planners::PlannerInput& in) override {
    PlanResult r;
    for (int attempt = 0; attempt < 30; ++attempt) {
      const double a = uniform(rng_, -M_PI, M_PI), d = uniform(rng_, 0.3, 1.5);
      const Eigen::Vector3d goal =
          in.current.position + d * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      bool free = true;
      for (double s = 0; s <= 1.0 && free; s += 0.05) {
        double dist = 0;
        free = in.map->distance(in.current.position + s * (goal - in.current.position), &dist) &&
               dist >= 0.7;
      }
      ++r.stats.samples_drawn;
      if (!free) continue;
      r.status = PlanStatus::kOk;
      r.segment.waypoints = {in.current, {goal, a}};
      return r;
    }
    // Nothing free in reach yet: turn in place, so the next step sees more of the map.
    r.status = PlanStatus::kOk;
    r.segment.waypoints = {in.current, {in.current.position, in.current.yaw_rad + 1.0}};
    return r;
  }

 private:
  Rng rng_;
};

void registerTestPlanners() {
  static bool done = false;
  if (done) return;
  done = true;
  planners::registerPlanner("test_straight",
                            [](const auto&) { return std::make_unique<StraightPlanner>(); });
  planners::registerPlanner("test_spin",
                            [](const auto&) { return std::make_unique<SpinPlanner>(); });
  planners::registerPlanner("test_fail",
                            [](const auto&) { return std::make_unique<FailPlanner>(); });
  planners::registerPlanner("test_walker", [](const planners::PlannerContext& c) {
    return std::make_unique<WalkerPlanner>(c.seed);
  });
}

// The corridor of test_scenes.h, with or without its person (person_0).
scenarios::Scenario corridor(bool with_person) {
  scenarios::Scenario s = testutil::corridorScenario();
  if (with_person) s.objects.push_back(testutil::corridorPerson("person_0"));
  return s;
}

TEST(Trial, CollisionEndsTheTrialWhereAndWhenTheSphereHitsTheWall) {
  registerTestPlanners();
  TempDir tmp("ooe_trial_test");
  scenarios::Scenario sc = corridor(false);
  sc.vehicle.brake_on_blocked_path = false;  // Flown to the wall (brake_test.cc: the brake).
  const TrialResult r = Trial(sc, "test_straight", 1).run(tmp / "t");
  ASSERT_EQ(r.status, TrialStatus::kCollided) << r.message;
  // End wall face at x = 10 - 0.2; sphere radius 0.4: contact centre at x = 9.4.
  EXPECT_NEAR(r.collision_position_W.x(), 9.4, 0.01);
  EXPECT_NEAR(r.collision_position_W.y(), 1.25, 1e-6);
  EXPECT_NEAR(r.collision_position_W.z(), 1.2, 1e-6);
  // Trapezoidal profile from rest, v_max = a_max = 1: 0.5 s + distance / v_max.
  EXPECT_NEAR(r.collision_time_s, 0.5 + (r.collision_position_W.x() - 1.25), 0.02);
  EXPECT_DOUBLE_EQ(r.sim_time_s, r.collision_time_s);
  EXPECT_NEAR(r.path_length_m, r.collision_position_W.x() - 1.25, 1e-6);
  const Json j = readJson(tmp / "t/trial.json");
  EXPECT_EQ(j["status"], "collided");
  EXPECT_EQ(j["collision"]["position"][0], r.collision_position_W.x());
  // The end state is a checkpoint.
  ASSERT_FALSE(r.checkpoint_files.empty());
  EXPECT_DOUBLE_EQ(r.checkpoint_times_s.back(), r.sim_time_s);
  EXPECT_TRUE(fs::exists(tmp / ("t/" + r.checkpoint_files.back())));
}

TEST(Trial, RepeatedPlanFailuresEndAsExhaustedAfterTheCap) {
  registerTestPlanners();
  TempDir tmp("ooe_trial_test");
  const TrialResult r = Trial(corridor(false), "test_fail", 1).run(tmp / "t");
  EXPECT_EQ(r.status, TrialStatus::kExhausted);
  EXPECT_NE(r.message.find("no sample"), std::string::npos);
  EXPECT_EQ(r.planner_failed_steps, kMaxConsecutivePlanFailures);
  EXPECT_NEAR(r.sim_time_s, (kMaxConsecutivePlanFailures - 1) * kPlanRetryWaitS, 1e-9);
  EXPECT_EQ(r.path_length_m, 0.0);
  EXPECT_EQ(r.frames, static_cast<int>(std::lround(r.sim_time_s * 10)) + 1);
}

TEST(Trial, StopsWhenAllFoundAndTheCheckpointAgreesOffline) {
  registerTestPlanners();
  TempDir tmp("ooe_trial_test");
  scenarios::Scenario sc = corridor(true);
  sc.stop_when_all_found = true;
  const TrialResult r = Trial(sc, "test_spin", 3).run(tmp / "t");
  ASSERT_EQ(r.status, TrialStatus::kCompleted) << r.message;
  EXPECT_EQ(r.message, "all objects found");
  ASSERT_EQ(r.found_s.size(), 1u);
  ASSERT_TRUE(r.found_s[0].has_value());
  EXPECT_DOUBLE_EQ(*r.found_s[0], r.sim_time_s);
  EXPECT_LT(r.sim_time_s, sc.mission_s);
  // The offline criterion on the last checkpoint file gives the same answer.
  ASSERT_TRUE(r.found_checkpoint_s[0].has_value());
  const mapping::SemanticMap map =
      mapping::SemanticMap::load(tmp / ("t/" + r.checkpoint_files.back()));
  const Json j = readJson(tmp / "t/trial.json");
  AlignedBox box;
  for (int i = 0; i < 3; ++i) {
    box.min[i] = j["objects"][0]["gt_box_min"][i];
    box.max[i] = j["objects"][0]["gt_box_max"][i];
  }
  EXPECT_GE(map.countLabelled(box, 0), sc.found_min_voxels);
}

TEST(Trial, SameSeedTwiceGivesByteIdenticalResults) {
  registerTestPlanners();
  TempDir tmp("ooe_trial_test");
  scenarios::Scenario sc = corridor(true);
  sc.mission_s = 40;
  for (const std::string planner : {"test_walker", "ours"}) {
    const auto names = planners::plannerNames();
    if (std::find(names.begin(), names.end(), planner) == names.end()) continue;
    const std::string a = tmp / (planner + "_a"), b = tmp / (planner + "_b");
    const TrialResult ra = Trial(sc, planner, 11).run(a);
    const TrialResult rb = Trial(sc, planner, 11).run(b);
    EXPECT_NE(ra.status, TrialStatus::kFailed) << ra.message;
    EXPECT_GT(ra.path_length_m, 0.5) << planner;
    EXPECT_LE(ra.path_length_m, ra.sim_time_s * sc.vehicle.v_max_m_s + 1e-6);
    Json ja = readJson(a + "/trial.json"), jb = readJson(b + "/trial.json");
    ja.erase("timing");
    jb.erase("timing");
    for (Json* j : {&ja, &jb}) {
      for (const char* k : {"date_utc", "host"}) (*j)["provenance"].erase(k);
    }
    EXPECT_EQ(ja.dump(2), jb.dump(2)) << planner;
    EXPECT_EQ(readAll(a + "/trajectory.csv"), readAll(b + "/trajectory.csv")) << planner;
    ASSERT_FALSE(ra.checkpoint_files.empty());
    EXPECT_EQ(ra.checkpoint_files, rb.checkpoint_files);
    // The walker keeps 0.7 m from observed surfaces: it must fly the whole mission. (A real
    // planner may collide: that is a result, recorded as such, and still deterministic.)
    if (planner == "test_walker") {
      EXPECT_EQ(ra.status, TrialStatus::kCompleted) << ra.message;
    }
    EXPECT_TRUE(ra.status == TrialStatus::kCompleted || ra.status == TrialStatus::kCollided ||
                ra.status == TrialStatus::kExhausted)
        << planner << ": " << ra.status << " " << ra.message;
    if (ra.sim_time_s >= 30) {
      EXPECT_EQ(ra.checkpoint_files.front(), "checkpoints/000030.map");
    }
    for (const auto& f : ra.checkpoint_files) {
      EXPECT_EQ(readAll(a + "/" + f), readAll(b + "/" + f)) << planner << " " << f;
    }
    // trajectory.csv: header + 10 Hz rows over the mission.
    const std::string csv = readAll(a + "/trajectory.csv");
    if (ra.status == TrialStatus::kCompleted) {
      EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 401);
    }
    // A different seed flies differently.
    const TrialResult rc = Trial(sc, planner, 12).run(tmp / (planner + "_c"));
    EXPECT_NE(readAll(a + "/trajectory.csv"), readAll(tmp / (planner + "_c/trajectory.csv")))
        << planner;
  }
}

// trial.json's config is what the planner ran with: volumetric records beta = 0, ours the
// scenario's beta.
TEST(Trial, ConfigRecordsThePlannersPresetApplied) {
  TempDir tmp("ooe_trial_test");
  scenarios::Scenario sc = corridor(false);
  sc.mission_s = 2;
  sc.planner.params.at("ours").set("object_gain_factor", 1234.0);
  for (const std::string planner : {"ours", "volumetric"}) {
    Trial(sc, planner, 1).run(tmp / planner);
    const Json j = readJson(tmp / (planner + "/trial.json"));
    EXPECT_DOUBLE_EQ(j["config"]["planner"]["ours"]["object_gain_factor"].get<double>(),
                     planner == "ours" ? 1234.0 : 0.0)
        << planner;
    // The vehicle limits are recorded once, as the vehicle's.
    EXPECT_FALSE(j["config"]["planner"].contains("v_max_m_s"));
    EXPECT_DOUBLE_EQ(j["config"]["vehicle"]["v_max_m_s"].get<double>(), sc.vehicle.v_max_m_s);
  }
}

TEST(Trial, StatusStringsAreTrialJsons) {
  EXPECT_STREQ(toString(TrialStatus::kCompleted), "completed");
  EXPECT_STREQ(toString(TrialStatus::kCollided), "collided");
  EXPECT_STREQ(toString(TrialStatus::kExhausted), "exhausted");
  EXPECT_STREQ(toString(TrialStatus::kFailed), "failed");
  EXPECT_EQ(TrialResult{}.status, TrialStatus::kCompleted);
}

TEST(Trial, CheckpointNamesAreMillisecondsSortedAndNeverRepeat) {
  long last = -1;
  std::vector<std::string> names;
  const auto name = [&](double t) { return names.emplace_back(checkpointName(t, &last)); };
  EXPECT_EQ(name(0.5), "checkpoints/000000_500.map");
  EXPECT_EQ(name(1.0 - 1e-12), "checkpoints/000001.map");  // A step time's rounding error.
  EXPECT_EQ(name(1.5), "checkpoints/000001_500.map");
  EXPECT_EQ(name(2.1), "checkpoints/000002_100.map");
  EXPECT_EQ(name(30.000000000004), "checkpoints/000030.map");  // The usual 30 s name.
  // An early end 0.2 ms after a periodic checkpoint, then one in that same millisecond.
  EXPECT_EQ(name(30.0002), "checkpoints/000030_001.map");
  EXPECT_EQ(name(30.0004), "checkpoints/000030_002.map");
  EXPECT_EQ(name(1234.5678), "checkpoints/001234_568.map");
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

// Checkpoints every 0.5 s (whole-second names gave t = 0.5 and t = 1.0 one file, holding t = 1.0):
// every trial.json entry names its own file, which holds the map of its time: the labels counted
// then, a TSDF weight that grows with every frame, and the analysis (reading the files through the
// entries) finds the objects when the trial did.
TEST(Trial, HalfSecondCheckpointsEachHoldTheirOwnTimesMap) {
  registerTestPlanners();
  TempDir tmp("ooe_trial_test");
  // Spinning completes the mission; flying straight ends in a collision (with the person) between
  // checkpoints.
  for (const std::string planner : {"test_spin", "test_straight"}) {
    SCOPED_TRACE(planner);
    scenarios::Scenario sc = corridor(true);
    sc.checkpoint_period_s = 0.5;
    sc.mission_s = 12;
    const TrialResult r = Trial(sc, planner, 5).run(tmp / planner);
    ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
    const std::string dir = tmp / planner;
    const Json j = readJson(dir + "/trial.json");
    const Json& cps = j["checkpoints"];
    ASSERT_GE(cps.size(), 6u);
    std::set<std::string> files;
    std::vector<std::string> in_order;
    double last_weight = -1;
    for (size_t i = 0; i < cps.size(); ++i) {
      const double time_s = cps[i]["time_s"].get<double>();
      const std::string file = cps[i]["file"].get<std::string>();
      SCOPED_TRACE(file);
      EXPECT_TRUE(files.insert(file).second) << "shared by two checkpoints";
      in_order.push_back(file);
      if (i + 1 < cps.size() || r.status == TrialStatus::kCompleted)
        EXPECT_NEAR(time_s, 0.5 * static_cast<double>(i + 1), 1e-6);
      else
        EXPECT_DOUBLE_EQ(time_s, r.sim_time_s);  // The collision's own checkpoint.
      const mapping::SemanticMap map = mapping::SemanticMap::load(dir + "/" + file);
      int surface = 0, frontier = 0;
      for (const mapping::LabelledVoxel& v : map.labelledVoxels())
        (v.frontier ? frontier : surface)++;
      EXPECT_EQ(surface, cps[i]["labelled_surface"].get<int>());
      EXPECT_EQ(frontier, cps[i]["labelled_frontier"].get<int>());
      double weight = 0;
      for (const mapping::VoxelIndex& v : map.observedVoxels()) {
        double d = 0, w = 0;
        ASSERT_TRUE(map.tsdf(v, &d, &w));
        weight += w;
      }
      EXPECT_GT(weight, last_weight);  // Five frames more than the checkpoint before.
      last_weight = weight;
    }
    EXPECT_TRUE(std::is_sorted(in_order.begin(), in_order.end()));
    EXPECT_EQ(in_order[1], "checkpoints/000001.map");  // Whole seconds keep their name.
    EXPECT_EQ(in_order[0], "checkpoints/000000_500.map");

    const analysis::TrialRecord trial = analysis::readTrial(dir + "/trial.json");
    analysis::MapCheckpoints maps(trial);
    const auto offline = analysis::foundTimes(maps, trial.objects, trial.found_min_voxels);
    ASSERT_EQ(offline.size(), r.found_checkpoint_s.size());
    for (size_t i = 0; i < offline.size(); ++i) EXPECT_EQ(offline[i], r.found_checkpoint_s[i]);
    if (planner == "test_spin") {
      ASSERT_TRUE(r.found_checkpoint_s[0].has_value());  // The person is found, at a checkpoint.
      EXPECT_GT(*r.found_checkpoint_s[0], 0);
    }
  }
}

TEST(Trial, UnknownPlannerIsAnInputError) {
  EXPECT_THROW(Trial(corridor(false), "no_such_planner", 1), InputError);
}

}  // namespace
}  // namespace ooe::runner::trial_test
