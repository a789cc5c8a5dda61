// The vehicle's safety layer (vehicle.brake_on_blocked_path, runner/trial.cc): a segment planned
// into unknown space that a surface mapped during the flight now blocks is cut short by a stop,
// and the planner plans again from there; without it the vehicle flies on into the surface.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ooe/planners/planner.h"
#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/tests/test_scenes.h"
#include "ooe/runner/trial.h"

namespace ooe::runner::brake_test {
namespace {

using testutil::TempDir;

// First step: the current viewpoint and then `waypoints`, one segment; then exhausted.
class OneSegmentPlanner : public planners::Planner {
 public:
  OneSegmentPlanner(std::string name, std::vector<planners::Viewpoint> waypoints)
      : name_(std::move(name)), waypoints_(std::move(waypoints)) {}
  std::string name() const override { return name_; }
  planners::PlanResult plan(const planners::PlannerInput& in) override {
    planners::PlanResult r;
    if (steps_++ > 0) {
      r.status = planners::PlanStatus::kExhausted;
      r.message = "done";
      return r;
    }
    r.status = planners::PlanStatus::kOk;
    r.segment.waypoints = {in.current};
    r.segment.waypoints.insert(r.segment.waypoints.end(), waypoints_.begin(), waypoints_.end());
    return r;
  }

 private:
  std::string name_;
  std::vector<planners::Viewpoint> waypoints_;
  int steps_ = 0;
};

void registerOneSegment(const std::string& name, std::vector<planners::Viewpoint> waypoints) {
  planners::registerPlanner(name, [name, waypoints](const auto&) {
    return std::make_unique<OneSegmentPlanner>(name, waypoints);
  });
}

TEST(Brake, ASegmentIntoAWallMappedDuringTheFlightStopsShortOfIt) {
  // Straight from the start to x = 12 m, through the corridor's end wall (x = 9.8 m; 8.5 m
  // ahead, beyond the 4 m depth range, so unknown when planned).
  registerOneSegment("brake_test_through_wall", {{Eigen::Vector3d(12.0, 1.25, 1.2), 0.0}});
  TempDir tmp("ooe_brake");
  for (const bool brake : {true, false}) {
    SCOPED_TRACE(brake ? "brake on" : "brake off");
    scenarios::Scenario sc = testutil::corridorScenario();
    sc.vehicle.brake_on_blocked_path = brake;
    const TrialResult r = Trial(sc, "brake_test_through_wall", 1).run(tmp / (brake ? "on" : "off"));
    if (brake) {
      EXPECT_EQ(r.status, TrialStatus::kExhausted) << r.message;
      EXPECT_FALSE(r.collided);
      EXPECT_EQ(r.brakes, 1);
      EXPECT_EQ(r.json["planner_stats"]["brakes"].get<int>(), 1);
      // Stopped where the wall, mapped from 4 m, was still ahead: at least the collision radius
      // short of it, and not before the wall came into range.
      const double x_stop = sc.start_m[0] + r.path_length_m;
      EXPECT_LT(x_stop, 9.8 - sc.vehicle.collision_radius_m);
      EXPECT_GT(x_stop, 9.8 - sc.camera.range_m - 1.0);
    } else {
      EXPECT_EQ(r.status, TrialStatus::kCollided) << r.message;
      EXPECT_EQ(r.brakes, 0);
      EXPECT_NEAR(r.collision_position_W.x(), 9.8 - sc.vehicle.collision_radius_m, 0.05);
    }
  }
}

TEST(Brake, ASegmentPastAPersonLabelledDuringTheFlightStopsOutsideTheKeepOut) {
  // Along the corridor 0.75 m beside a person's axis (its arms reach 0.55 m), planned when the
  // person was 5.75 m ahead, beyond the depth range and unlabelled.
  registerOneSegment("brake_test_past_person", {{Eigen::Vector3d(1.25, 1.65, 1.2), 0.0},
                                                {Eigen::Vector3d(9.0, 1.65, 1.2), 0.0}});
  TempDir tmp("ooe_brake");
  for (const bool brake : {true, false}) {
    SCOPED_TRACE(brake ? "brake on" : "brake off");
    scenarios::Scenario sc = testutil::corridorScenario();
    sc.vehicle.brake_on_blocked_path = brake;
    scenarios::ObjectSpec person = testutil::corridorPerson("person_0");
    person.position_m = {7.0, 0.9, 0.0};
    sc.objects.push_back(person);
    sc.detector.ground_truth.noise = false;
    const TrialResult r = Trial(sc, "brake_test_past_person", 1).run(tmp / (brake ? "on" : "off"));
    if (brake) {
      EXPECT_EQ(r.status, TrialStatus::kExhausted) << r.message;
      EXPECT_EQ(r.brakes, 1);
      EXPECT_FALSE(r.collided);
      // Less the 0.4 m sidestep: stopped before it reached the person.
      EXPECT_LT(sc.start_m[0] + r.path_length_m - 0.4, 7.0 - 0.8);
    } else {
      // Flown on, the sphere meets the person's arm.
      EXPECT_EQ(r.status, TrialStatus::kCollided) << r.message;
      EXPECT_EQ(r.brakes, 0);
      EXPECT_LT((r.collision_position_W.head<2>() - Eigen::Vector2d(7.0, 0.9)).norm(), 1.0);
    }
  }
}

}  // namespace
}  // namespace ooe::runner::brake_test
