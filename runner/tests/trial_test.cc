#include "runner/trial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "common/rng.h"
#include "common/status.h"
#include "mapping/semantic_map.h"
#include "planners/planner.h"
#include "sim/collision.h"

namespace ooe::runner {
namespace {
namespace fs = std::filesystem;
using planners::PlanResult;
using planners::PlanStatus;

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "ooe_trial_test_XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& sub) const { return path_ + "/" + sub; }

 private:
  std::string path_;
};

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

// A 1 x 4 cell maze: a straight 10 m x 2.5 m corridor (outer walls 0.2 m inside the footprint).
scenarios::Scenario corridor(bool with_person) {
  scenarios::Scenario s;
  s.name = "corridor";
  s.source_path = "/virtual/corridor.yaml";
  s.world.maze.rows = 1;
  s.world.maze.cols = 4;
  s.bounds_max_m = {10, 2.5, 2.5};
  s.start_m = {1.25, 1.25, 1.2};
  s.mission_s = 30;
  if (with_person) {
    scenarios::ObjectSpec o;
    o.id = "person_0";
    o.position_m = {5.0, 1.25, 0.0};
    s.objects.push_back(o);
  }
  return s;
}

TEST(Trial, CollisionEndsTheTrialWhereAndWhenTheSphereHitsTheWall) {
  registerTestPlanners();
  TempDir tmp;
  const scenarios::Scenario sc = corridor(false);
  const TrialResult r = Trial(sc, "test_straight", 1).run(tmp / "t");
  ASSERT_EQ(r.status, "collided") << r.message;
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
  TempDir tmp;
  const TrialResult r = Trial(corridor(false), "test_fail", 1).run(tmp / "t");
  EXPECT_EQ(r.status, "exhausted");
  EXPECT_NE(r.message.find("no sample"), std::string::npos);
  EXPECT_EQ(r.planner_failed_steps, kMaxConsecutivePlanFailures);
  EXPECT_NEAR(r.sim_time_s, (kMaxConsecutivePlanFailures - 1) * kPlanRetryWaitS, 1e-9);
  EXPECT_EQ(r.path_length_m, 0.0);
  EXPECT_EQ(r.frames, static_cast<int>(std::lround(r.sim_time_s * 10)) + 1);
}

TEST(Trial, StopsWhenAllFoundAndTheCheckpointAgreesOffline) {
  registerTestPlanners();
  TempDir tmp;
  scenarios::Scenario sc = corridor(true);
  sc.stop_when_all_found = true;
  const TrialResult r = Trial(sc, "test_spin", 3).run(tmp / "t");
  ASSERT_EQ(r.status, "completed") << r.message;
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
  TempDir tmp;
  scenarios::Scenario sc = corridor(true);
  sc.mission_s = 40;
  for (const std::string planner : {"test_walker", "ours"}) {
    const auto names = planners::plannerNames();
    if (std::find(names.begin(), names.end(), planner) == names.end()) continue;
    const std::string a = tmp / (planner + "_a"), b = tmp / (planner + "_b");
    const TrialResult ra = Trial(sc, planner, 11).run(a);
    const TrialResult rb = Trial(sc, planner, 11).run(b);
    EXPECT_NE(ra.status, "failed") << ra.message;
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
      EXPECT_EQ(ra.status, "completed") << ra.message;
    }
    EXPECT_TRUE(ra.status == "completed" || ra.status == "collided" || ra.status == "exhausted")
        << planner << ": " << ra.status << " " << ra.message;
    if (ra.sim_time_s >= 30) {
      EXPECT_EQ(ra.checkpoint_files.front(), "checkpoints/000030.map");
    }
    for (const auto& f : ra.checkpoint_files) {
      EXPECT_EQ(readAll(a + "/" + f), readAll(b + "/" + f)) << planner << " " << f;
    }
    // trajectory.csv: header + 10 Hz rows over the mission.
    const std::string csv = readAll(a + "/trajectory.csv");
    if (ra.status == "completed") {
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
  TempDir tmp;
  scenarios::Scenario sc = corridor(false);
  sc.mission_s = 2;
  sc.planner.object_gain_factor = 1234;
  for (const std::string planner : {"ours", "volumetric"}) {
    Trial(sc, planner, 1).run(tmp / planner);
    const Json j = readJson(tmp / (planner + "/trial.json"));
    EXPECT_DOUBLE_EQ(j["config"]["planner"]["object_gain_factor"].get<double>(),
                     planner == "ours" ? 1234.0 : 0.0)
        << planner;
    EXPECT_DOUBLE_EQ(j["config"]["planner"]["v_max_m_s"].get<double>(), sc.planner.v_max_m_s);
  }
}

TEST(Trial, UnknownPlannerIsAnInputError) {
  EXPECT_THROW(Trial(corridor(false), "no_such_planner", 1), InputError);
}

}  // namespace
}  // namespace ooe::runner
