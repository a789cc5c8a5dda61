#include "ooe/planners/frontier_search.h"

#include <gtest/gtest.h>

#include "ooe/planners/grid_map.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/rrt_star_planner.h"

namespace ooe::planners {
namespace {

// An L of corridors in solid rock, floor at z < 0.2: corridor A along x (y in [0.4, 2.4]) from the
// start to x = 11.6, corridor B along y (x in [9.6, 11.6]) up to y = 7.6. Everything is observed
// except the far end of corridor B (y > 6.0): the only frontier, about 12 m of travel from the
// start and out of sight round the corner.
struct Ell {
  DenseGridMap map{Eigen::Vector3d(-0.4, -0.4, -0.4), Eigen::Vector3i(66, 46, 16), 0.2};
  AlignedBox bounds{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(12, 8, 2.5)};
  Viewpoint start{Eigen::Vector3d(1.5, 1.4, 1.2), 0.0};
  AlignedBox unknown{Eigen::Vector3d(9.6, 6.0, 0.2), Eigen::Vector3d(11.6, 7.6, 2.5)};
  explicit Ell(bool sealed = false) {
    map.fillBox({Eigen::Vector3d(-0.4, -0.4, -0.4), Eigen::Vector3d(13, 9, 3)},
                VoxelClass::kOccupied);
    map.fillBox({Eigen::Vector3d(0.4, 0.4, 0.2), Eigen::Vector3d(11.6, 2.4, 2.5)},
                VoxelClass::kFree);
    map.fillBox({Eigen::Vector3d(9.6, 0.4, 0.2), Eigen::Vector3d(11.6, 7.6, 2.5)},
                VoxelClass::kFree);
    map.fillBox(unknown, VoxelClass::kUnknown);
    // Open sky above the walls is out of the bounds; inside them, z up to 2.5 is free.
    if (sealed)
      map.fillBox({Eigen::Vector3d(9.6, 4.4, 0.2), Eigen::Vector3d(11.6, 4.6, 2.5)},
                  VoxelClass::kOccupied);
    map.updateEsdf();
  }
  PlannerContext context(double beta) const {
    PlannerContext c;
    c.config.params.at("ours").set("object_gain_factor", beta);
    c.bounds_W = bounds;
    c.start_W = start.position;
    c.seed = 5;
    return c;
  }
};

struct Search {
  PlannerConfig config;
  AlignedBox bounds;
  FrontierSearch search;
  VisibilityCaster caster;
  Traversability trav;
  Search(const PlannerConfig& c, const AlignedBox& b, const MapView& map, const Eigen::Vector3d& s)
      : config(c), bounds(b), search(c, b), caster(c, b, map.voxelSize()), trav(c, b, s) {}
  bool run(const MapView& map, const Viewpoint& from, double beta, FrontierGoal* g,
           FrontierSearchStats* st) {
    PlanStats ps;
    return search.search(map, &caster, trav, from, beta, g, st, &ps);
  }
};

void expectTraversablePath(const Traversability& trav, const MapView& map,
                           const std::vector<Viewpoint>& w) {
  ASSERT_GE(w.size(), 2u);
  for (size_t i = 1; i < w.size(); ++i)
    EXPECT_TRUE(trav.isSegmentTraversable(map, w[i - 1].position, w[i].position)) << "leg " << i;
}

TEST(FrontierSearch, FindsTheFrontierRoundTheCorner) {
  Ell w;
  Search s(w.context(3000).config, w.bounds, w.map, w.start.position);
  FrontierGoal g;
  FrontierSearchStats st;
  ASSERT_TRUE(s.run(w.map, w.start, 3000, &g, &st));
  EXPECT_GT(st.frontier_voxels, 0);
  EXPECT_GT(st.reached, 100);
  EXPECT_GT(st.candidates, 0);
  expectTraversablePath(s.trav, w.map, g.waypoints);
  EXPECT_EQ(g.waypoints.front().position, w.start.position);
  // Round the corner (a straight line would cross rock), ending in corridor B near the frontier.
  EXPECT_GE(g.waypoints.size(), 3u);
  const Eigen::Vector3d end = g.waypoints.back().position;
  EXPECT_GT(end.x(), 9.6);
  EXPECT_GT(end.y(), 6.0 - PlannerConfig{}.frontier_view_distance_m - 0.2);
  EXPECT_GT(g.gain_expl, PlannerConfig{}.frontier_min_gain);
  EXPECT_EQ(g.gain_obj, 0.0);
  // The goal yaw faces the frontier (+y).
  EXPECT_LT(std::abs(wrapAngle(g.waypoints.back().yaw_rad - M_PI / 2)), M_PI / 3);
  // Flight time at least the path length at v_max.
  double length = 0;
  for (size_t i = 1; i < g.waypoints.size(); ++i)
    length += (g.waypoints[i].position - g.waypoints[i - 1].position).norm();
  EXPECT_GT(length, 8.0);
  EXPECT_GE(g.travel_s, length / PlannerConfig{}.v_max_m_s);
}

TEST(FrontierSearch, NoneWhenTheFrontierIsSealedOff) {
  Ell w(true);
  Search s(w.context(3000).config, w.bounds, w.map, w.start.position);
  FrontierGoal g;
  FrontierSearchStats st;
  EXPECT_FALSE(s.run(w.map, w.start, 3000, &g, &st));
  EXPECT_GT(st.frontier_voxels, 0);  // Still there, behind the wall.
  EXPECT_GT(st.reached, 100);
  EXPECT_EQ(st.candidates, 0);
}

TEST(FrontierSearch, LabelledFrontierFirstWhenBetaWeighsIt) {
  // A second, nearer frontier: the west end of corridor A. A labelled cluster on the far one.
  Ell w;
  w.map.fillBox({Eigen::Vector3d(0.4, 0.4, 0.2), Eigen::Vector3d(0.8, 2.4, 2.5)},
                VoxelClass::kUnknown);
  for (double x = 10.3; x < 11.0; x += 0.2)
    for (double z = 0.9; z < 1.6; z += 0.2) {
      const VoxelIndex v = w.map.indexOf(Eigen::Vector3d(x, 6.1, z));
      ASSERT_TRUE(w.map.isMapFrontier(v));
      w.map.setLabel(v, 1);
    }
  w.map.updateEsdf();
  const Viewpoint from{Eigen::Vector3d(5.0, 1.4, 1.2), 0.0};
  for (double beta : {0.0, 3000.0}) {
    Search s(w.context(beta).config, w.bounds, w.map, w.start.position);
    FrontierGoal g;
    FrontierSearchStats st;
    ASSERT_TRUE(s.run(w.map, from, beta, &g, &st));
    expectTraversablePath(s.trav, w.map, g.waypoints);
    if (beta == 0) {
      EXPECT_LT(g.waypoints.back().position.x(), 5.0) << "volumetric: the nearer frontier";
    } else {
      EXPECT_GT(g.waypoints.back().position.y(), 3.0) << "ours: the labelled one";
      EXPECT_GT(g.gain_obj, 0.0);
    }
  }
}

TEST(FrontierSearch, BarredGoalsAreNotChosenAgain) {
  Ell w;
  Search s(w.context(0).config, w.bounds, w.map, w.start.position);
  FrontierGoal g1, g2;
  FrontierSearchStats st;
  ASSERT_TRUE(s.run(w.map, w.start, 0, &g1, &st));
  s.search.bar(g1.waypoints.back().position);
  ASSERT_TRUE(s.run(w.map, w.start, 0, &g2, &st));
  EXPECT_EQ(st.barred, 1);
  EXPECT_GT((g2.waypoints.back().position - g1.waypoints.back().position).norm(),
            PlannerConfig{}.frontier_blacklist_radius_m);
}

// A search whose goals must keep clear of some centres (a released keep-out: the labels of a
// person the planner localized) picks another goal, though its path may pass them.
TEST(FrontierSearch, GoalsKeepClearOfTheGivenCentresThoughPathsPass) {
  Ell w;
  Search s(w.context(0).config, w.bounds, w.map, w.start.position);
  FrontierGoal g1, g2;
  FrontierSearchStats st;
  PlanStats ps;
  ASSERT_TRUE(s.run(w.map, w.start, 0, &g1, &st));
  const Eigen::Vector3d first = g1.waypoints.back().position;
  // A "person" at the first goal: goals keep 0.8 m from it.
  const std::vector<Eigen::Vector3d> person = {first};
  FrontierSearchMode mode;
  mode.goals_clear_of = &person;
  ASSERT_TRUE(s.search.search(w.map, &s.caster, s.trav, w.start, 0, &g2, &st, &ps, mode));
  EXPECT_GE((g2.waypoints.back().position - first).norm(), PlannerConfig{}.object_clearance_m);
  // Every goal the frontier has lies within 0.8 m of one of these: none.
  std::vector<Eigen::Vector3d> everywhere;
  for (double x = 9.0; x <= 12.0; x += 0.4)
    for (double y = 0.0; y <= 8.0; y += 0.4)
      for (double z = 0.0; z <= 2.6; z += 0.4) everywhere.emplace_back(x, y, z);
  mode.goals_clear_of = &everywhere;
  EXPECT_FALSE(s.search.search(w.map, &s.caster, s.trav, w.start, 0, &g2, &st, &ps, mode));
}

// The planner at a dead end: the frontier is 12 m of travel away, out of the tree's sight (a small
// sample budget keeps the tree from growing there by itself). With dead_end = frontier it turns
// in place, then flies there through seen free space; dead_end = backtrack (the earlier
// behaviour) never makes a frontier flight and does not get there. Every segment is traversable.
TEST(Ours, FliesToTheReachableFrontierAtADeadEnd) {
  for (const std::string mode : {"frontier", "backtrack"}) {
    Ell w;
    PlannerContext c = w.context(3000);
    c.config.params.at("ours").set("dead_end", mode);
    c.config.params.at("ours").set("samples_per_step", 4);
    RrtStarPlanner p("ours", c);
    Traversability trav(c.config, w.bounds, w.start.position);
    PlannerInput in;
    in.view = &w.map;
    in.current = w.start;
    int frontier_flights = 0, rotations = 0, step = 0;
    for (; step < 40 && in.current.position.y() < 3.0; ++step) {
      const PlanResult r = p.plan(in);
      if (r.status != PlanStatus::kOk) break;
      expectTraversablePath(trav, w.map, r.segment.waypoints);
      frontier_flights += r.stats.action == "frontier";
      rotations += r.stats.action == "rotate";
      if (r.stats.action == "frontier") {
        EXPECT_GT(r.stats.best_gain_expl, 0.0);
        EXPECT_GT(r.segment.waypoints.back().position.y(), 3.0);
      }
      in.current = r.segment.waypoints.back();
    }
    if (mode == "frontier") {
      EXPECT_GE(rotations, 4);
      EXPECT_EQ(frontier_flights, 1);
      EXPECT_GE(in.current.position.y(), 3.0) << "reached corridor B in " << step << " steps";
    } else {
      EXPECT_EQ(frontier_flights, 0);
      EXPECT_LT(in.current.position.y(), 3.0);
    }
  }
}

// Labels on both walls of corridor A (where a detector's ray missed a person and hit the walls) put
// every way to the frontier inside a keep-out: after turning in place and one more look, the
// planner does not end the mission but flies on the ESDF's clearance alone.
TEST(Ours, BoxedInByKeepOutsItMovesOnTheEsdfClearance) {
  Ell w;
  for (double z = 0.3; z < 2.4; z += 0.2)
    for (const double y : {0.3, 2.5}) {
      const VoxelIndex v = w.map.indexOf(Eigen::Vector3d(3.1, y, z));
      ASSERT_EQ(w.map.voxelClass(v), VoxelClass::kOccupied);
      w.map.setLabel(v, 1, 0.9f);
    }
  PlannerContext c = w.context(3000);
  c.config.object_clearance_m = 1.2;  // The corridor centre lies 1.1 m from either wall voxel.
  c.config.params.at("ours").set("samples_per_step", 4);
  RrtStarPlanner p("ours", c);
  PlannerInput in;
  in.view = &w.map;
  in.current = w.start;
  bool flew = false;
  for (int i = 0; i < 12 && !flew; ++i) {
    const PlanResult r = p.plan(in);
    ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
    flew = r.stats.action == "frontier";
    in.current = r.segment.waypoints.back();
  }
  EXPECT_TRUE(flew);
  EXPECT_GT(in.current.position.x(), 3.1) << "past the labelled walls";
}

TEST(Ours, ExhaustedOnlyWhenNoFrontierIsReachable) {
  Ell w(true);
  RrtStarPlanner p("ours", w.context(3000));
  PlannerInput in;
  in.view = &w.map;
  in.current = w.start;
  PlanResult r;
  for (int i = 0; i < 8; ++i) {
    r = p.plan(in);
    if (r.status != PlanStatus::kOk) break;
    EXPECT_EQ(r.stats.action, "rotate");
    in.current = r.segment.waypoints.back();
  }
  EXPECT_EQ(r.status, PlanStatus::kExhausted);
  EXPECT_NE(r.message.find("no reachable frontier"), std::string::npos) << r.message;
  EXPECT_GT(p.lastFrontierStats().frontier_voxels, 0);
}

}  // namespace
}  // namespace ooe::planners

namespace ooe::planners {
namespace {

// The evaluation budget: with one candidate evaluated, a gain the nearest goal does not reach
// finds nothing and says candidates were left; every candidate evaluated finds a farther one.
TEST(FrontierSearch, EveryCandidateEvaluatedFindsWhatTheBudgetLeftOut) {
  Ell w;
  PlannerConfig c = w.context(0).config;
  c.frontier_max_candidates = 1;
  FrontierGoal nearest;
  FrontierSearchStats st;
  {
    Search s(c, w.bounds, w.map, w.start.position);
    ASSERT_TRUE(s.run(w.map, w.start, 0.0, &nearest, &st));
  }
  c.frontier_min_gain = nearest.gain + 1.0;  // More than the nearest candidate sees.
  Search s(c, w.bounds, w.map, w.start.position);
  FrontierGoal g;
  PlanStats ps;
  ASSERT_FALSE(s.search.search(w.map, &s.caster, s.trav, w.start, 0.0, &g, &st, &ps));
  EXPECT_EQ(st.evaluated, 1);
  EXPECT_GT(st.candidates, st.evaluated);
  FrontierSearchMode every;
  every.max_candidates = -1;
  ASSERT_TRUE(s.search.search(w.map, &s.caster, s.trav, w.start, 0.0, &g, &st, &ps, every));
  EXPECT_GT(st.evaluated, 1);
  EXPECT_GE(g.gain, c.frontier_min_gain);
  expectTraversablePath(s.trav, w.map, g.waypoints);
}

}  // namespace
}  // namespace ooe::planners
