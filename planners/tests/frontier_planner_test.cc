// The nearest-frontier baseline on dense test maps whose answer is known: it looks around first,
// flies to the nearest frontier (not the larger one), ignores specks below the cluster size, and
// ends exhausted when no frontier is reachable.
#include "ooe/planners/frontier_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ooe/planners/grid_map.h"
#include "ooe/planners/planner.h"

namespace ooe::planners::frontier_planner_test {
namespace {

// A corridor along x in solid rock (y in [0.4, 2.4], z in [0.2, 2.5]) from x = 0.4 to 11.6, seen
// free except its two ends: the west end (x < 0.8) and the larger east end (x > 10.0). The vehicle
// is at x = 4: the west frontier is ~3 m away, the east one ~6 m.
struct Corridor {
  DenseGridMap map{Eigen::Vector3d(-0.4, -0.4, -0.4), Eigen::Vector3i(66, 20, 16), 0.2};
  AlignedBox bounds{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(12, 2.8, 2.5)};
  Viewpoint from{Eigen::Vector3d(4.0, 1.4, 1.2), 0.0};
  explicit Corridor(bool sealed = false) {
    map.fillBox({Eigen::Vector3d(-0.4, -0.4, -0.4), Eigen::Vector3d(13, 3.6, 3)},
                VoxelClass::kOccupied);
    map.fillBox({Eigen::Vector3d(0.4, 0.4, 0.2), Eigen::Vector3d(11.6, 2.4, 2.5)},
                VoxelClass::kFree);
    map.fillBox({Eigen::Vector3d(0.4, 0.4, 0.2), Eigen::Vector3d(0.8, 2.4, 2.5)},
                VoxelClass::kUnknown);
    map.fillBox({Eigen::Vector3d(10.0, 0.4, 0.2), Eigen::Vector3d(11.6, 2.4, 2.5)},
                VoxelClass::kUnknown);
    if (sealed) {  // Walls in front of both ends: nothing unknown is reachable.
      for (double x : {1.6, 9.0})
        map.fillBox({Eigen::Vector3d(x, 0.4, 0.2), Eigen::Vector3d(x + 0.4, 2.4, 2.5)},
                    VoxelClass::kOccupied);
    }
    map.updateEsdf();
  }
  // look_around "full" (four quarter turns at every goal) unless a test asks for "unknown", the
  // default: the turns these tests count do not depend on what the view holds.
  PlannerContext context(int min_cluster_voxels = 10) const {
    PlannerContext c;
    c.config.params.at("frontier").set("frontier_min_cluster_voxels", min_cluster_voxels);
    c.config.params.at("frontier").set("look_around", std::string("full"));
    c.bounds_W = bounds;
    c.start_W = from.position;
    c.seed = 3;
    return c;
  }
};

PlanResult step(Planner& p, const MapView& map, const Viewpoint& at) {
  PlannerInput in;
  in.view = &map;
  in.current = at;
  return p.plan(in);
}

// Four quarter turns, each from where the last ended, then the goal.
PlanResult afterLookingAround(Planner& p, const MapView& map, Viewpoint at) {
  for (int i = 0; i < 4; ++i) {
    const PlanResult r = step(p, map, at);
    EXPECT_EQ(r.status, PlanStatus::kOk);
    EXPECT_EQ(r.stats.action, "rotate") << "step " << i;
    EXPECT_EQ(r.segment.waypoints.back().position, at.position);
    EXPECT_NEAR(std::abs(wrapAngle(r.segment.waypoints.back().yaw_rad - at.yaw_rad)), M_PI / 2,
                1e-9);
    at = r.segment.waypoints.back();
  }
  return step(p, map, at);
}

TEST(FrontierPlanner, LooksAroundThenFliesToTheNearestFrontier) {
  Corridor w;
  const auto planner = makePlanner("frontier", w.context());
  const PlanResult r = afterLookingAround(*planner, w.map, w.from);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
  EXPECT_EQ(r.stats.action, "frontier");
  const Eigen::Vector3d goal = r.segment.waypoints.back().position;
  // At the west frontier (x < 0.8), within a metre of it: not the larger east end.
  EXPECT_LT(goal.x(), 0.8 + 1.0 + 0.2) << goal.transpose();
  EXPECT_GT(r.stats.best_gain_expl, 0.0);
  EXPECT_EQ(r.stats.best_gain_obj, 0.0);
  // Then it looks around there again.
  const PlanResult next = step(*planner, w.map, r.segment.waypoints.back());
  EXPECT_EQ(next.stats.action, "rotate");
}

// look_around "unknown": from x = 4 facing east, only the west quarter's view holds unknown
// voxels (the west end 3.2 - 3.6 m away, within the view's 4 m; the east end 6 m away, the side
// quarters face the corridor's walls 1 m off), so one half turn to it, then the goal, where "full"
// makes four quarter turns. With a threshold above any quarter's count: no turn at all.
TEST(FrontierPlanner, LooksOnlyWhereSomethingIsUnknownWhenAsked) {
  Corridor w;
  PlannerContext c = w.context();
  c.config.params.at("frontier").set("look_around", std::string("unknown"));
  const auto planner = makePlanner("frontier", c);
  const PlanResult turn = step(*planner, w.map, w.from);
  ASSERT_EQ(turn.status, PlanStatus::kOk) << turn.message;
  EXPECT_EQ(turn.stats.action, "rotate");
  EXPECT_EQ(turn.segment.waypoints.back().position, w.from.position);
  EXPECT_NEAR(std::abs(wrapAngle(turn.segment.waypoints.back().yaw_rad - w.from.yaw_rad)), M_PI,
              1e-9);
  const PlanResult r = step(*planner, w.map, turn.segment.waypoints.back());
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
  EXPECT_EQ(r.stats.action, "frontier");
  EXPECT_LT(r.segment.waypoints.back().position.x(), 0.8 + 1.0 + 0.2);

  c.config.params.at("frontier").set("look_around_min_unknown", 1e8);
  const auto blind = makePlanner("frontier", c);
  const PlanResult at_once = step(*blind, w.map, w.from);
  ASSERT_EQ(at_once.status, PlanStatus::kOk) << at_once.message;
  EXPECT_EQ(at_once.stats.action, "frontier");
  EXPECT_EQ(at_once.segment.waypoints.back().position, r.segment.waypoints.back().position);
}

// Unknown on every side (a cube of unknown space round the vehicle, beyond a shell seen free):
// "unknown" turns to each of the three other quarters, nearest first (+90, then 90 more, then
// the last), as "full" does, and then searches.
TEST(FrontierPlanner, LooksEveryWayWhereEveryQuarterHoldsUnknown) {
  DenseGridMap map(Eigen::Vector3d(-4.0, -4.0, -0.4), Eigen::Vector3i(40, 40, 16), 0.2);
  map.fillBox({Eigen::Vector3d(-4.0, -4.0, -0.4), Eigen::Vector3d(4.0, 4.0, 2.8)},
              VoxelClass::kUnknown);
  map.fillBox({Eigen::Vector3d(-1.2, -1.2, 0.2), Eigen::Vector3d(1.2, 1.2, 2.4)},
              VoxelClass::kFree);
  map.updateEsdf();
  PlannerContext c;
  c.config.params.at("frontier").set("look_around", std::string("unknown"));
  c.bounds_W = AlignedBox{Eigen::Vector3d(-4, -4, 0), Eigen::Vector3d(4, 4, 2.5)};
  c.start_W = Eigen::Vector3d(0, 0, 1.2);
  c.seed = 3;
  const auto planner = makePlanner("frontier", c);
  Viewpoint at{c.start_W, 0.0};
  for (int i = 0; i < 3; ++i) {
    const PlanResult r = step(*planner, map, at);
    ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
    ASSERT_EQ(r.stats.action, "rotate") << "turn " << i;
    EXPECT_NEAR(wrapAngle(r.segment.waypoints.back().yaw_rad - at.yaw_rad), M_PI / 2, 1e-9);
    at = r.segment.waypoints.back();
  }
  EXPECT_NE(step(*planner, map, at).stats.action, "rotate");
}

TEST(FrontierPlanner, IgnoresFrontierClustersBelowTheMinimumSize) {
  // A speck of 2 unknown voxels in the corridor's wall 1 m from the vehicle.
  Corridor w;
  w.map.fillBox({Eigen::Vector3d(4.8, 2.4, 1.0), Eigen::Vector3d(5.2, 2.6, 1.2)},
                VoxelClass::kUnknown);
  w.map.updateEsdf();
  for (const int min_cluster : {1, 10}) {
    const auto planner = makePlanner("frontier", w.context(min_cluster));
    const PlanResult r = afterLookingAround(*planner, w.map, w.from);
    ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
    const Eigen::Vector3d goal = r.segment.waypoints.back().position;
    if (min_cluster == 1) {
      EXPECT_GT(goal.x(), 3.0) << "min 1: the speck is the nearest frontier, " << goal.transpose();
      EXPECT_LT(goal.x(), 6.5) << goal.transpose();
    } else {
      EXPECT_LT(goal.x(), 2.0) << "min 10: the speck is ignored, " << goal.transpose();
    }
  }
}

TEST(FrontierPlanner, EndsExhaustedWhenNoFrontierIsReachable) {
  Corridor w(true);
  const auto planner = makePlanner("frontier", w.context());
  Viewpoint at = w.from;
  PlanResult r;
  int steps = 0;
  for (; steps < 20; ++steps) {
    r = step(*planner, w.map, at);
    if (r.status != PlanStatus::kOk) break;
    EXPECT_EQ(r.stats.action, "rotate");  // Never a flight: there is nowhere to go.
    at = r.segment.waypoints.back();
  }
  ASSERT_EQ(r.status, PlanStatus::kExhausted);
  EXPECT_NE(r.message.find("no reachable frontier"), std::string::npos) << r.message;
  EXPECT_EQ(steps, 4 + 4);  // The first look around, one more, then the verdict.
}

// On a map that never changes, each frontier stays unknown from the goal that sees it: the west
// goal, then the east one, are reached, chosen again at once and barred, and with nothing left on
// its lattice the planner ends exhausted, the finer lattice of its last search keeping those bars
// (a goal at the vehicle's own position, offered by a search after a look around there, is one
// it has looked from). Both look-around modes; without the bars on the finer lattice it would fly
// back and forth to the same goals for ever.
TEST(FrontierPlanner, GoalsLookedAroundFromStayBarredOnTheFinerLattice) {
  for (const char* look : {"full", "unknown"}) {
    Corridor w;
    PlannerContext c = w.context();
    c.config.params.at("frontier").set("look_around", std::string(look));
    const auto planner = makePlanner("frontier", c);
    Viewpoint at = w.from;
    PlanResult r;
    int flights = 0, steps = 0;
    for (; steps < 200; ++steps) {
      r = step(*planner, w.map, at);
      if (r.status != PlanStatus::kOk) break;
      if (r.stats.action == "frontier") ++flights;
      at = r.segment.waypoints.back();
    }
    EXPECT_EQ(r.status, PlanStatus::kExhausted) << look << ": " << steps << " steps";
    EXPECT_EQ(flights, 2) << look << ": to the west end and the east end, once each";
  }
}

// The corridor with its west end sealed and a wall across it at x = 7 with a gap of `gap_voxels`
// voxels at its middle: the east frontier lies past the gap.
struct GapCorridor : Corridor {
  explicit GapCorridor(int gap_voxels) : Corridor(false) {
    map.fillBox({Eigen::Vector3d(1.6, 0.4, 0.2), Eigen::Vector3d(2.0, 2.4, 2.5)},
                VoxelClass::kOccupied);
    const double half = 0.1 * gap_voxels;
    for (const auto& [y0, y1] : {std::pair{0.4, 1.4 - half}, std::pair{1.4 + half, 2.4}})
      map.fillBox({Eigen::Vector3d(7.0, y0, 0.2), Eigen::Vector3d(7.4, y1, 2.5)},
                  VoxelClass::kOccupied);
    map.updateEsdf();
  }
};

// Steps until a flight or the end; the flight's goal in *goal.
PlanResult untilFlight(Planner& p, const MapView& map, Viewpoint at, Eigen::Vector3d* goal) {
  PlanResult r;
  for (int i = 0; i < 20; ++i) {
    r = step(p, map, at);
    if (r.status != PlanStatus::kOk || r.stats.action == "frontier") break;
    at = r.segment.waypoints.back();
  }
  if (!r.segment.waypoints.empty()) *goal = r.segment.waypoints.back().position;
  return r;
}

TEST(FrontierPlanner, TheLastTryThreadsAGapWithTheSharedMargin) {
  // A gap of 8 voxels: 0.8 m from its middle to the wall's voxels. The margin the planner flies
  // with (0.5 here) needs 0.9 m; the last try's (0.2) needs 0.6 m.
  GapCorridor w(8);
  PlannerContext c = w.context();
  c.config.esdf_margin_m = 0.5;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  {
    PlannerContext same = c;
    same.config.params.at("frontier").set("last_try_esdf_margin_m", 0.5);  // no narrower try
    const auto planner = makePlanner("frontier", same);
    EXPECT_EQ(untilFlight(*planner, w.map, w.from, &goal).status, PlanStatus::kExhausted);
  }
  const auto planner = makePlanner("frontier", c);
  const PlanResult r = untilFlight(*planner, w.map, w.from, &goal);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
  EXPECT_EQ(r.stats.action, "frontier");
  EXPECT_GT(goal.x(), 7.4) << "past the gap: " << goal.transpose();
  // Every waypoint keeps the shared clearance from the map.
  for (const Viewpoint& v : r.segment.waypoints) {
    double d = 0;
    ASSERT_TRUE(w.map.distance(v.position, &d));
    EXPECT_GE(d, 0.4 + 0.2 - 1e-9) << v.position.transpose();
  }
}

TEST(FrontierPlanner, IsRegisteredWithoutTheObjectTerm) {
  PlannerConfig c;
  c.params.at("ours").set("object_gain_factor", 3000.0);
  EXPECT_EQ(plannerConfigFor("frontier", c).params.at("ours").getDouble("object_gain_factor"), 0.0);
  EXPECT_EQ(plannerConfigFor("frontier", c).object_clearance_min_confidence, 0.0);
  EXPECT_EQ(plannerConfigFor("frontier", c).esdf_margin_m, 0.3);
  // 0.1 m more than the scenario's margin, whatever it is (a small drone's 0.05 m: 0.15 m).
  PlannerConfig small = c;
  small.esdf_margin_m = 0.05;
  EXPECT_DOUBLE_EQ(plannerConfigFor("frontier", small).esdf_margin_m, 0.15);
  // A composition of the RRT* planner's parts: no tree, the nearest-frontier policy every step.
  const PlannerConfig frontier = plannerConfigFor("frontier", c);
  const Params& parts = frontier.params.at("ours");
  EXPECT_EQ(parts.getString("expansion"), "none");
  EXPECT_EQ(parts.getString("dead_end"), "nearest_frontier");
  EXPECT_EQ(parts.getString("gain"), "volumetric");
  EXPECT_EQ(plannerConfigFor("volumetric", c).params.at("ours").getString("gain"), "volumetric");
  const auto names = plannerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "frontier"), names.end());
}

}  // namespace
}  // namespace ooe::planners::frontier_planner_test
