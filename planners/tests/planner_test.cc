#include "ooe/planners/planner.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "ooe/common/status.h"
#include "ooe/planners/aeos_planner.h"
#include "ooe/planners/grid_map.h"
#include "ooe/planners/parts.h"
#include "ooe/planners/rrt_star_planner.h"
#include "ooe/planners/traversability.h"

namespace ooe::planners {
namespace {

// Corridor along x (bounds x in [2.6, 14], |y| <= 2.2, z in [0, 2.5]), walls at |y| in [2.0, 2.2],
// floor at z < 0.2. Free for x in [3, 9]; unknown beyond on both ends. The -x end is a shallow
// unknown pocket (0.4 m to the bounds) whose frontier layer holds a labelled cluster; the +x end is
// 5 m of unknown corridor.
struct Corridor {
  DenseGridMap map{Eigen::Vector3d(1.6, -2.6, -0.2), Eigen::Vector3i(96, 26, 16), 0.2};
  AlignedBox bounds{Eigen::Vector3d(2.6, -2.2, 0), Eigen::Vector3d(14, 2.2, 2.5)};
  Viewpoint start{Eigen::Vector3d(6.0, 0.0, 1.2), 0.5};
  int cluster_voxels = 0;
  explicit Corridor(bool label_cluster = true) {
    map.fillBox({Eigen::Vector3d(3.0, -1.0, 0.2), Eigen::Vector3d(9.0, 1.0, 2.5)},
                VoxelClass::kFree);
    for (double s : {-1.0, 1.0}) {
      const double y0 = s < 0 ? -1.2 : 1.0;
      map.fillBox({Eigen::Vector3d(1.6, y0, -0.2), Eigen::Vector3d(20.6, y0 + 0.2, 2.8)},
                  VoxelClass::kOccupied);
    }
    map.fillBox({Eigen::Vector3d(3.0, -2.0, -0.2), Eigen::Vector3d(9.0, 2.0, 0.2)},
                VoxelClass::kOccupied);
    if (label_cluster) {
      // Unknown voxels at x in [2.8, 3.0) border the free space: map-frontier voxels.
      for (double y = -0.3; y < 0.4; y += 0.2)
        for (double z = 0.9; z < 1.6; z += 0.2) {
          const VoxelIndex v = map.indexOf(Eigen::Vector3d(2.9, y, z));
          EXPECT_TRUE(map.isMapFrontier(v));
          map.setLabel(v, 1);
          ++cluster_voxels;
        }
    }
    map.updateEsdf();
  }
  PlannerContext context(double beta) const {
    PlannerContext c;
    c.config.params.at("ours").set("object_gain_factor", beta);
    // The 2 m corridor was laid out for a 0.5 m clearance (0.4 m + 0.1 m margin); the default
    // 0.2 m margin, tuned on the maze, leaves too thin a traversable band here.
    c.config.esdf_margin_m = 0.1;
    c.bounds_W = bounds;
    c.start_W = start.position;
    c.seed = 42;
    return c;
  }
  PlannerInput input() const {
    PlannerInput in;
    in.view = &map;
    in.current = start;
    return in;
  }
};

double firstStepDx(Planner& planner, const PlannerInput& in) {
  const PlanResult r = planner.plan(in);
  EXPECT_EQ(r.status, PlanStatus::kOk) << r.message;
  EXPECT_EQ(r.stats.action, "tree");
  EXPECT_EQ(r.segment.waypoints.size(), 2u);
  if (r.segment.waypoints.size() != 2) return 0.0;
  return r.segment.waypoints.back().position.x() - r.segment.waypoints.front().position.x();
}

TEST(Factory, KnowsTheBuiltinsAndRejectsUnknownNames) {
  const std::vector<std::string> names = plannerNames();
  for (const char* n : {"ours", "volumetric", "aeos"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  Corridor w;
  for (const char* n : {"ours", "volumetric", "aeos"}) {
    auto p = makePlanner(n, w.context(3000));
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->name(), n);
  }
  try {
    makePlanner("nope", w.context(3000));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ours"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos);
  }
  PlannerContext bad = w.context(3000);
  bad.config.params.at("ours").set("value", std::string("median"));
  EXPECT_THROW(makePlanner("ours", bad), InputError);
}

TEST(Factory, AUserPlannerIsOneRegistrationLine) {
  struct Still : Planner {
    std::string name() const override { return "still"; }
    PlanResult plan(const PlannerInput&) override { return {PlanStatus::kExhausted, "", {}, {}}; }
  };
  registerPlanner("still", [](const PlannerContext&) { return std::make_unique<Still>(); });
  Corridor w;
  EXPECT_EQ(makePlanner("still", w.context(0))->plan(w.input()).status, PlanStatus::kExhausted);
}

// A preset is configuration: the factory sees the changed config, and plannerConfigFor() says so.
TEST(Factory, PresetsChangeTheConfigTheFactorySeesAndSayWhat) {
  PlannerConfig given;
  given.params.at("ours").set("object_gain_factor", 3000.0);
  EXPECT_DOUBLE_EQ(
      plannerConfigFor("volumetric", given).params.at("ours").getDouble("object_gain_factor"), 0.0);
  EXPECT_DOUBLE_EQ(
      plannerConfigFor("ours", given).params.at("ours").getDouble("object_gain_factor"), 3000.0);
  EXPECT_DOUBLE_EQ(
      plannerConfigFor("aeos", given).params.at("ours").getDouble("object_gain_factor"), 3000.0);
  EXPECT_THROW(plannerConfigFor("no_such_planner", given), InputError);

  double seen_beta = -1, seen_v = -1;
  registerPlanner(
      "slow_volumetric",
      [&](const PlannerContext& c) {
        seen_beta = c.config.params.at("ours").getDouble("object_gain_factor");
        seen_v = c.config.v_max_m_s;
        return makePlanner("ours", c);
      },
      [](PlannerConfig* c) {
        c->params.at("ours").set("object_gain_factor", 0.0);
        c->v_max_m_s = 0.5;
      });
  Corridor w;
  makePlanner("slow_volumetric", w.context(3000));
  EXPECT_DOUBLE_EQ(seen_beta, 0.0);
  EXPECT_DOUBLE_EQ(seen_v, 0.5);
  const PlannerConfig c = plannerConfigFor("slow_volumetric", w.context(3000).config);
  EXPECT_DOUBLE_EQ(c.params.at("ours").getDouble("object_gain_factor"), 0.0);
  EXPECT_DOUBLE_EQ(c.v_max_m_s, 0.5);
  // A preset that breaks the config is caught like a bad scenario config.
  registerPlanner(
      "broken_preset", [](const PlannerContext& c) { return makePlanner("ours", c); },
      [](PlannerConfig* c) { c->v_max_m_s = -1; });
  EXPECT_THROW(makePlanner("broken_preset", w.context(3000)), InputError);
}

TEST(Ours, ObjectGainSteersTowardTheLabelledCluster) {
  Corridor w;
  for (uint64_t seed : {1u, 2u, 3u}) {
    PlannerContext c = w.context(3000);
    c.seed = seed;
    auto ours = makePlanner("ours", c);
    EXPECT_LT(firstStepDx(*ours, w.input()), 0.0) << "seed " << seed;
    PlannerContext v = w.context(0);
    v.seed = seed;
    auto vol = makePlanner("volumetric", v);
    EXPECT_GT(firstStepDx(*vol, w.input()), 0.0) << "seed " << seed;
  }
}

TEST(Ours, ExponentialValueAlsoSteers) {
  Corridor w;
  PlannerContext c = w.context(3000);
  c.config.params.at("ours").set("value", std::string("exponential"));
  auto ours = makePlanner("ours", c);
  EXPECT_LT(firstStepDx(*ours, w.input()), 0.0);
}

// Parts of one's own (parts.h), registered by name and chosen in planner.ours: a value that no
// branch passes makes the planner turn in place kTurnsBeforeDeadEnd times and then ask the
// dead-end policy, here one that ends the mission.
TEST(Ours, UsesRegisteredParts) {
  struct NoValue : ValueFunction {
    double value(double, double) const override { return 0.0; }
  };
  struct GiveUp : DeadEndPolicy {
    int* asked;
    explicit GiveUp(int* a) : asked(a) {}
    void plan(DeadEndStep& step) override {
      ++*asked;
      step.result.status = PlanStatus::kExhausted;
      step.result.message = "given up after " + std::to_string(step.turns) + " turns";
    }
  };
  int asked = 0;
  registerValueFunction("no_value", [](const PlannerConfig&, const Params&) {
    return std::unique_ptr<ValueFunction>(new NoValue());
  });
  registerDeadEndPolicy("give_up", [&asked](const PlannerConfig&, const Params&) {
    return std::unique_ptr<DeadEndPolicy>(new GiveUp(&asked));
  });
  Corridor w;
  PlannerContext c = w.context(3000);
  c.config.params.at("ours").set("value", std::string("no_value"));
  c.config.params.at("ours").set("dead_end", std::string("give_up"));
  auto ours = makePlanner("ours", c);
  PlannerInput in = w.input();
  for (int i = 0; i < kTurnsBeforeDeadEnd; ++i) {
    const PlanResult r = ours->plan(in);
    ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
    EXPECT_EQ(r.stats.action, "rotate");
    in.current = r.segment.waypoints.back();
  }
  EXPECT_EQ(asked, 0);
  const PlanResult r = ours->plan(in);
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(r.status, PlanStatus::kExhausted);
  EXPECT_EQ(r.message, "given up after 4 turns");
  // The built-in value on the same corridor flies a tree segment at once.
  EXPECT_LT(firstStepDx(*makePlanner("ours", w.context(3000)), w.input()), 0.0);
  // Parts by name: unknown ones are invalid, naming the known ones.
  PlannerConfig bad;
  bad.params.at("ours").set("dead_end", std::string("fly_home"));
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_NE(why.find("ours.dead_end: must be one of backtrack, frontier, give_up, "
                     "nearest_frontier, got 'fly_home'"),
            std::string::npos)
      << why;
}

TEST(Ours, GrowsItsTreeWithARegisteredExpansionAndGain) {
  // One node per step 1.5 m along +x of the root (the built-in expansion flies -x here, toward
  // the labels), and a gain of 1 at yaw 0.25 wherever a node stands.
  struct AheadOnly : TreeExpansion {
    int samplesPerStep() const override { return 3; }
    bool propose(ExpansionStep& s, int* from, Eigen::Vector3d* p) override {
      double d2 = 0;
      *p = s.root_W + Eigen::Vector3d(1.5, 0, 0);
      *from = s.nearest(s.root_W, nullptr);
      s.nearest(*p, &d2);
      return d2 > 0.25;  // Once: the second and third samples find the node there.
    }
  };
  struct Constant : GainFunction {
    int* calls;
    explicit Constant(int* c) : calls(c) {}
    NodeGain evaluate(GainStep&, const Eigen::Vector3d&) override {
      ++*calls;
      return {.yaw_rad = 0.25, .gain = 1.0, .gain_expl = 1.0, .gain_obj = 0.0};
    }
    double objectWeight() const override { return 0.0; }
  };
  int calls = 0;
  registerTreeExpansion("ahead_only", [](const PlannerConfig&, const Params&) {
    return std::unique_ptr<TreeExpansion>(new AheadOnly());
  });
  registerGainFunction("constant", [&calls](const PlannerConfig&, const Params&) {
    return std::unique_ptr<GainFunction>(new Constant(&calls));
  });
  Corridor w;
  PlannerContext c = w.context(3000);
  c.config.params.at("ours").set("expansion", std::string("ahead_only"));
  c.config.params.at("ours").set("gain", std::string("constant"));
  auto ours = makePlanner("ours", c);
  const PlanResult r = ours->plan(w.input());
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
  EXPECT_EQ(r.stats.action, "tree");
  EXPECT_EQ(r.stats.samples_drawn, 3);
  EXPECT_EQ(r.stats.nodes_in_tree, 2);
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(r.segment.waypoints.size(), 2u);
  EXPECT_TRUE(
      r.segment.waypoints.back().position.isApprox(w.start.position + Eigen::Vector3d(1.5, 0, 0)));
  EXPECT_DOUBLE_EQ(r.segment.waypoints.back().yaw_rad, 0.25);
  EXPECT_DOUBLE_EQ(r.stats.best_gain_expl, 1.0);
  PlannerConfig bad;
  bad.params.at("ours").set("gain", std::string("oracle"));
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_NE(why.find("ours.gain: must be one of constant, paper, volumetric, got 'oracle'"),
            std::string::npos)
      << why;
}

TEST(Ours, ReportsStepStatistics) {
  Corridor w;
  auto ours = makePlanner("ours", w.context(3000));
  const PlanResult r = ours->plan(w.input());
  EXPECT_EQ(r.stats.samples_drawn, RrtStarConfig{}.samples_per_step);
  EXPECT_GT(r.stats.nodes_in_tree, 1);
  EXPECT_GT(r.stats.best_value, 0.0);
  EXPECT_GT(r.stats.best_gain_obj, 0.0);
  EXPECT_GT(r.stats.gain_evaluations, 0);
  EXPECT_GT(r.stats.collision_checks, 0);
  EXPECT_GE(r.stats.time_ms, r.stats.gain_ms);
  EXPECT_GT(r.segment.cost_s, 0.0);
}

TEST(Aeos, ObjectTermSteersWhenWeighted) {
  // With Table III's gamma = 0.3 the object term is tiny next to the volumetric one (its resolution
  // factor exp(-tau z^2 / (fx fy)) is 0.09 at 1 m); a large gamma shows the term's direction. AEOS
  // draws yaws at random, so the preference is counted over seeds.
  Corridor w;
  int toward_with = 0, toward_without = 0;
  const int n = 20;
  for (int seed = 1; seed <= n; ++seed) {
    PlannerContext c = w.context(0);
    c.seed = seed;
    c.config.params.at("aeos").set("aeos_gamma", 1e6);
    auto obj = makePlanner("aeos", c);
    toward_with += firstStepDx(*obj, w.input()) < 0.0;
    c.config.params.at("aeos").set("aeos_gamma", 0.0);
    auto vol = makePlanner("aeos", c);
    toward_without += firstStepDx(*vol, w.input()) < 0.0;
  }
  // Random yaws: a 15-node tree does not always hold a node facing the cluster.
  EXPECT_GE(toward_with, 12) << toward_without;
  EXPECT_LE(toward_without, 4) << toward_with;
}

TEST(Aeos, StopsAtNMaxWithoutGainAndReinsertsTheBranch) {
  Corridor w;
  auto aeos = std::make_unique<AeosPlanner>(w.context(0));
  const PlanResult r = aeos->plan(w.input());
  ASSERT_EQ(r.status, PlanStatus::kOk);
  EXPECT_GE(r.stats.nodes_in_tree, AeosConfig{}.aeos_n_init + 1);
  // Fully observed world: no gain anywhere.
  Corridor known(false);
  known.map.fillBox(known.bounds, VoxelClass::kFree);
  known.map.updateEsdf();
  AeosPlanner a2(known.context(0));
  // It looks around first (a full turn in quarter turns, in place), then gives up.
  PlannerInput in = known.input();
  PlanResult e;
  int rotations = 0;
  for (int i = 0; i < 10; ++i) {
    e = a2.plan(in);
    EXPECT_EQ(e.stats.nodes_in_tree, AeosConfig{}.aeos_n_max + 1);
    if (e.status != PlanStatus::kOk) break;
    EXPECT_EQ(e.stats.action, "rotate");
    ASSERT_EQ(e.segment.waypoints.size(), 2u);
    EXPECT_EQ(e.segment.waypoints.back().position, in.current.position);
    EXPECT_NEAR(std::abs(wrapAngle(e.segment.waypoints.back().yaw_rad - in.current.yaw_rad)),
                0.5 * M_PI, 1e-9);
    ++rotations;
    in.current = e.segment.waypoints.back();
  }
  EXPECT_EQ(e.status, PlanStatus::kExhausted) << e.message;
  EXPECT_EQ(rotations, 4);
}

std::set<std::tuple<double, double, double>> positions(const std::vector<TreeNodeInfo>& t) {
  std::set<std::tuple<double, double, double>> s;
  for (const auto& n : t)
    s.insert({n.viewpoint.position.x(), n.viewpoint.position.y(), n.viewpoint.position.z()});
  return s;
}

TEST(Ours, TreePersistsAcrossSteps) {
  Corridor w;
  RrtStarPlanner p("ours", w.context(3000));
  const PlanResult r1 = p.plan(w.input());
  ASSERT_EQ(r1.status, PlanStatus::kOk);
  const auto t1 = p.tree();
  // After the root change the executed node is the root and the old root is gone.
  EXPECT_EQ(static_cast<int>(t1.size()), r1.stats.nodes_in_tree - 1);
  const auto kept = positions(t1);
  PlannerInput in = w.input();
  in.current = r1.segment.waypoints.back();  // The vehicle flew the segment.
  const PlanResult r2 = p.plan(in);
  ASSERT_EQ(r2.status, PlanStatus::kOk);
  const auto t2_all_before_root_change = r2.stats.nodes_in_tree;
  // Same map: every kept node is still in the tree after the second expansion.
  EXPECT_GE(t2_all_before_root_change, static_cast<int>(t1.size()));
  const auto after = positions(p.tree());
  int missing = 0;
  for (const auto& k : kept) missing += after.count(k) == 0;
  // Only the step-2 root (the old root, dropped at its root change) may be gone.
  EXPECT_LE(missing, 1);
}

TEST(Ours, KeptSegmentsNeverCollideWithTheUpdatedMap) {
  Corridor w;
  // No extra ESDF margin: the corridor is narrow, and this test is about re-checking kept edges.
  PlannerContext ctx = w.context(3000);
  ctx.config.esdf_margin_m = 0.0;
  RrtStarPlanner p("ours", ctx);
  PlannerInput in = w.input();
  const PlanResult r1 = p.plan(in);
  ASSERT_EQ(r1.status, PlanStatus::kOk);
  const auto t1 = p.tree();
  // An obstacle appears on a kept edge away from the new root.
  const Eigen::Vector3d root = t1[0].viewpoint.position;
  int blocked = -1;
  for (size_t i = 1; i < t1.size() && blocked < 0; ++i) {
    const Eigen::Vector3d m =
        0.5 * (t1[i].viewpoint.position + t1[t1[i].parent].viewpoint.position);
    if ((m - root).norm() > 1.5) blocked = static_cast<int>(i);
  }
  ASSERT_GE(blocked, 0) << "tree too small for the test";
  const Eigen::Vector3d m =
      0.5 * (t1[blocked].viewpoint.position + t1[t1[blocked].parent].viewpoint.position);
  w.map.setClass(w.map.indexOf(m), VoxelClass::kOccupied);
  w.map.updateEsdf();
  Traversability trav(ctx.config, w.bounds, w.start.position);
  ASSERT_FALSE(trav.isSegmentTraversable(w.map, t1[t1[blocked].parent].viewpoint.position,
                                         t1[blocked].viewpoint.position));
  in.current = r1.segment.waypoints.back();
  const PlanResult r2 = p.plan(in);
  ASSERT_EQ(r2.status, PlanStatus::kOk);
  const auto t = p.tree();
  int edges = 0;
  for (const auto& n : t) {
    if (n.parent < 0) continue;
    ++edges;
    EXPECT_TRUE(
        trav.isSegmentTraversable(w.map, t[n.parent].viewpoint.position, n.viewpoint.position));
  }
  EXPECT_GT(edges, 0);
}

TEST(Planners, SameSeedAndMapGiveTheSameSegment) {
  Corridor w;
  for (const char* name : {"ours", "volumetric", "aeos"}) {
    auto a = makePlanner(name, w.context(3000));
    auto b = makePlanner(name, w.context(3000));
    PlannerInput in = w.input();
    for (int step = 0; step < 3; ++step) {
      const PlanResult ra = a->plan(in), rb = b->plan(in);
      ASSERT_EQ(ra.status, rb.status);
      ASSERT_EQ(ra.segment.waypoints.size(), rb.segment.waypoints.size());
      for (size_t i = 0; i < ra.segment.waypoints.size(); ++i) {
        EXPECT_EQ(ra.segment.waypoints[i].position, rb.segment.waypoints[i].position) << name;
        EXPECT_EQ(ra.segment.waypoints[i].yaw_rad, rb.segment.waypoints[i].yaw_rad) << name;
      }
      EXPECT_EQ(ra.stats.samples_drawn, rb.stats.samples_drawn);
      if (ra.segment.waypoints.empty()) break;
      in.current = ra.segment.waypoints.back();
    }
  }
  // A different seed gives a different tree.
  PlannerContext c2 = w.context(3000);
  c2.seed = 43;
  auto a = makePlanner("ours", w.context(3000));
  auto b = makePlanner("ours", c2);
  EXPECT_NE(a->plan(w.input()).segment.waypoints.back().position,
            b->plan(w.input()).segment.waypoints.back().position);
}

TEST(Ours, RotatesThenExhaustsWhenNothingIsLeft) {
  Corridor w(false);
  w.map.fillBox(w.bounds, VoxelClass::kFree);
  w.map.updateEsdf();
  auto p = makePlanner("ours", w.context(3000));
  PlannerInput in = w.input();
  int rotations = 0;
  PlanResult r;
  for (int i = 0; i < 10; ++i) {
    r = p->plan(in);
    if (r.status != PlanStatus::kOk) break;
    EXPECT_EQ(r.stats.action, "rotate");
    ++rotations;
    in.current = r.segment.waypoints.back();
    EXPECT_EQ(in.current.position, w.start.position);
  }
  EXPECT_EQ(r.status, PlanStatus::kExhausted);
  // Four quarter turns, the frontier search finds nothing, one more look around, nothing again.
  EXPECT_EQ(rotations, 5);
  EXPECT_NE(r.message.find("no reachable frontier"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace ooe::planners
