#include "ooe/planners/parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "ooe/common/registry.h"
#include "ooe/common/status.h"
#include "ooe/planners/planner_util.h"

namespace ooe::planners {

namespace {

constexpr double kPi = 3.14159265358979323846;

// RRT* growth after Schmid et al. 2020: after each new root, n_local samples on a shell of
// r_local around it, then uniform in the bounds; connect from the nearest node, clip to l_max,
// crop at the first blocked point minus crop_margin; reject short or crowded extensions.
class RrtStarExpansion : public TreeExpansion {
 public:
  explicit RrtStarExpansion(const Params& section) : own_(configFrom<RrtStarConfig>(section)) {}

  int samplesPerStep() const override { return own_.samples_per_step; }
  void onNewRoot() override { local_left_ = own_.local_sampling_count; }

  bool propose(ExpansionStep& s, int* from_out, Eigen::Vector3d* p_out) override {
    Eigen::Vector3d goal;
    const AlignedBox& b = s.context.bounds_W;
    const double z_lo = std::max(b.min.z(), s.config.floor_m);
    const double z_hi = std::min(b.max.z(), s.config.ceiling_m);
    {
      ScopedTimer t(&s.stats.sampling_ms);
      if (local_left_ > 0) {
        // Uniform direction on the shell of radius r_local around the root.
        --local_left_;
        const double u = 2.0 * uniform01(s.rng) - 1.0;
        const double phi = 2.0 * kPi * uniform01(s.rng);
        const double r = std::sqrt(std::max(0.0, 1.0 - u * u));
        goal = s.root_W + own_.local_sampling_radius_m *
                              Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), u);
      } else {
        // In a prism, drawn again until inside (a box: the first draw is).
        for (int tries = 0; tries < kMaxRegionDraws; ++tries) {
          // Drawn z, y, x: one statement per draw, as arguments of one call are unsequenced (GCC
          // drew them right to left, and every result so far was made so).
          const double z = uniform(s.rng, z_lo, z_hi);
          const double y = uniform(s.rng, b.min.y(), b.max.y());
          goal = Eigen::Vector3d(uniform(s.rng, b.min.x(), b.max.x()), y, z);
          if (insidePolygon(s.context, goal)) break;
        }
      }
    }
    int from;
    Eigen::Vector3d p;
    {
      ScopedTimer t(&s.stats.sampling_ms);
      from = s.nearest(goal, nullptr);
      if (from < 0) return false;
      p = s.position(from);
    }
    Eigen::Vector3d d = goal - p;
    double len = d.norm();
    if (len < 1e-9) return false;
    d /= len;
    len = std::min(len, s.config.edge_length_m);
    if (len < own_.min_edge_length_m) return false;
    goal = p + len * d;
    {
      ScopedTimer t(&s.stats.collision_ms);
      const double f = s.trav.firstBlocked(s.map, p, goal);
      if (f < 1.0) {
        len = f * len - own_.crop_margin_m;
        if (len < own_.min_edge_length_m) return false;
        goal = p + len * d;
      }
    }
    {
      ScopedTimer t(&s.stats.sampling_ms);
      double d2 = 0;
      s.nearest(goal, &d2);
      if (d2 < own_.min_node_distance_m * own_.min_node_distance_m) return false;
    }
    *from_out = from;
    *p_out = goal;
    return true;
  }

 private:
  const RrtStarConfig own_;
  int local_left_ = 0;  // Shell samples left after the last new root.
};

// No tree: every planning step is the dead-end policy's (the frontier planner).
class NoExpansion : public TreeExpansion {
 public:
  bool growsTree() const override { return false; }
  int samplesPerStep() const override { return 0; }
  bool propose(ExpansionStep&, int*, Eigen::Vector3d*) override { return false; }
};

// The paper's gain, eq. (5): g = g_expl + beta * g_obj at the yaw that maximises it.
class PaperGain : public GainFunction {
 public:
  explicit PaperGain(double beta) : beta_(beta) {}
  NodeGain evaluate(GainStep& s, const Eigen::Vector3d& p_W) override {
    s.caster.castPanorama(s.cache, p_W);
    VisCounts c;
    NodeGain g;
    g.yaw_rad = s.caster.bestYaw(s.config.yaw_directions, beta_, &c);
    g.gain_expl = c.unknown;                  // eq. (3)
    g.gain_obj = s.caster.objectCount(c);     // eq. (4) (ours_tracked: open objects' labels)
    g.gain = c.unknown + beta_ * g.gain_obj;  // eq. (5)
    return g;
  }
  double objectWeight() const override { return beta_; }

 private:
  double beta_;
};

// Volumetric exploration (Schmid et al. 2020): g = g_expl, eq. (3), whatever the labels.
class VolumetricGain : public GainFunction {
 public:
  NodeGain evaluate(GainStep& s, const Eigen::Vector3d& p_W) override {
    s.caster.castPanorama(s.cache, p_W);
    VisCounts c;
    NodeGain g;
    g.yaw_rad = s.caster.bestYaw(s.config.yaw_directions, 0.0, &c);
    g.gain_expl = c.unknown;
    g.gain_obj = s.caster.objectCount(c);
    g.gain = c.unknown;
    return g;
  }
  double objectWeight() const override { return 0.0; }
};

// Schmid's "global normalized gain": gain per second of flight.
class RelativeValue : public ValueFunction {
 public:
  double value(double gain, double cost_s) const override {
    return cost_s > 0 ? gain / cost_s : 0.0;
  }
};

// Gain discounted by flight time, exp(-lambda c) (Table III's lambda = discount_lambda).
class ExponentialValue : public ValueFunction {
 public:
  explicit ExponentialValue(double lambda) : lambda_(lambda) {}
  double value(double gain, double cost_s) const override {
    return gain * std::exp(-lambda_ * cost_s);
  }

 private:
  double lambda_;
};

// The global layer (GLocal, Schmid et al. 2021; FUEL's fallback): fly to the best reachable
// frontier through space seen free; exhausted when none is reachable (docs/planners.md).
class FrontierDeadEnd : public DeadEndPolicy {
 public:
  void onProgress() override {
    failures_ = 0;
    goal_active_ = false;
  }

  void plan(DeadEndStep& s) override {
    PlanResult& result = s.result;
    PlanStats& stats = result.stats;
    // A goal reached that left the planner at a dead end again: its gain is not to be had.
    if (goal_active_ &&
        (goal_ - s.current.position).norm() <= s.config.frontier_blacklist_radius_m) {
      s.frontier.bar(goal_);
      if (built_fine_)
        if (FrontierSearch* fine = s.fine_frontier(); fine != nullptr) fine->bar(goal_);
    }
    FrontierGoal g;
    {
      ScopedTimer t(&stats.gain_ms);
      // In order: the lattice, then (on the second search in a row without a goal) the map's
      // voxel pitch, both clear of labelled voxels; then both on the ESDF's clearance alone.
      const bool last_try = failures_ >= 1;
      FrontierSearch* fine = nullptr;
      if (last_try) {
        // The goals barred before it was built are not barred on it (unlike nearest_frontier's):
        // carrying them over sends more searches on to the one without the keep-out from labels,
        // and so the vehicle closer to people (docs/planners.md).
        fine = s.fine_frontier();
        built_fine_ = true;
      }
      FrontierSearchMode mode;
      const auto search = [&](FrontierSearch* f) {
        return f != nullptr && f->search(s.map, s.caster, s.trav, s.current, s.beta, &g,
                                         &s.frontier_stats, &stats, mode);
      };
      bool found = search(&s.frontier) || search(fine);
      if (!found && last_try && s.trav.hasKeepOut())
        found = searchReleasingInSteps(&s.trav, &mode,
                                       [&] { return search(&s.frontier) || search(fine); });
      if (!found && last_try && s.frontier_stats.candidates > s.frontier_stats.evaluated) {
        // Candidates were left unevaluated (the budget spent on near ones that see too little):
        // every one of them, thinned to one per metre, before the verdict.
        mode.max_candidates = -1;
        found = search(&s.frontier) || search(fine);
      }
      stats.collision_checks = s.trav.checks() - s.collision_checks_before;
      if (!found && ++failures_ < 2) {
        // Once more after another look around: the map may still be catching up.
        stats.action = "rotate";
        result.segment = rotateSegment(s.config, s.current, 0.5 * kPi);
        result.status = PlanStatus::kOk;
        result.message = "no reachable frontier yet: rotating in place";
        return;
      }
      if (!found) {
        const FrontierSearchStats& f = s.frontier_stats;
        char msg[320];
        std::snprintf(msg, sizeof(msg),
                      "no node with positive value and no reachable frontier: %d frontier voxels "
                      "in the bounds under the ceiling, %d of %d lattice points reached, %d goal "
                      "candidates (%d evaluated, %d regions barred)",
                      f.frontier_voxels, f.reached, f.lattice_points, f.candidates, f.evaluated,
                      f.barred);
        result.status = PlanStatus::kExhausted;
        result.message = msg;
        return;
      }
    }
    failures_ = 0;
    takeGoal(g, "frontier", s.current, &s.history, &result);
    goal_active_ = true;
    goal_ = g.waypoints.back().position;
    s.turns = kTurnsBeforeDeadEnd - 1;  // One look around at the goal before searching again.
    result.status = PlanStatus::kOk;
    result.message = "no node with positive value: flying to the best reachable frontier";
  }

 private:
  bool goal_active_ = false;  // A frontier flight ended and no tree step followed yet.
  int failures_ = 0;          // Searches in a row that found no goal.
  bool built_fine_ = false;   // The fine search exists (its bars follow the coarse one's).
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
};

// Schmid's RotateReverse: fly back along the executed path, one segment per step; exhausted
// when it is spent.
class BacktrackDeadEnd : public DeadEndPolicy {
 public:
  void plan(DeadEndStep& s) override {
    PlanResult& result = s.result;
    while (!s.history.empty()) {
      const Viewpoint back = s.history.back();
      s.history.pop_back();
      if ((back.position - s.current.position).norm() < 1e-6) continue;
      if (!s.trav.isSegmentTraversable(s.map, s.current.position, back.position)) continue;
      result.stats.action = "backtrack";
      result.segment.waypoints = {s.current, back};
      result.segment.cost_s = segmentTime(s.config, (back.position - s.current.position).norm(),
                                          wrapAngle(back.yaw_rad - s.current.yaw_rad));
      s.turns = kTurnsBeforeDeadEnd - 1;  // One look around at the back-tracked position.
      result.status = PlanStatus::kOk;
      result.message = "no node with positive value: back-tracking";
      return;
    }
    result.status = PlanStatus::kExhausted;
    result.message = "no node with positive value and nothing left to back-track";
  }
};

// Yamauchi's nearest-frontier explorer (Yamauchi 1997, in 3-D) as a policy that plans every step
// of a planner without a tree (the planner "frontier", frontier_planner.h):
//  1. frontier voxels clustered by 26-connectivity, clusters under frontier_min_cluster_voxels
//     (planner.frontier) ignored; 2. the nearest goal reachable through space seen free at a kept
//     cluster; 3. a full look around in quarter turns at the start and on each arrival.
class NearestFrontierDeadEnd : public DeadEndPolicy {
 public:
  explicit NearestFrontierDeadEnd(const Params& frontier_section)
      : own_(configFrom<FrontierExplorerConfig>(frontier_section)) {}

  void plan(DeadEndStep& s) override {
    PlanResult& result = s.result;
    PlanStats& stats = result.stats;
    const Viewpoint& cur = s.current;
    // 3. Look around (at the start and at each goal reached).
    if (turns_left_ > 0) {
      double dyaw = 0.5 * kPi;
      if (look_unknown_ && !nextQuarter(s, &dyaw)) turns_left_ = 0;
      if (turns_left_ > 0) {
        --turns_left_;
        stats.action = "rotate";
        result.segment = rotateSegment(s.config, cur, dyaw);
        result.status = PlanStatus::kOk;
        result.message = "looking around";
        return;
      }
    }

    // 1-2. The nearest reachable frontier cluster.
    const FrontierSearchMode mode{.nearest = true,
                                  .min_cluster_voxels = own_.frontier_min_cluster_voxels,
                                  .view_distance_m = kGoalToFrontierM};
    FrontierGoal g;
    bool found = false;
    {
      ScopedTimer t(&stats.gain_ms);
      // The lattice; on the last try before the mission ends, then the map's voxel pitch: a gap
      // the vehicle fits through (past a person, between furniture) can be narrower than the
      // lattice's pitch threads. Each keeps clear of labelled voxels first, then not.
      FrontierSearch* fine = nullptr;
      if (failures_ >= 1) {
        fine = s.fine_frontier();
        if (fine != nullptr && !built_fine_) {
          // Built now: the goals barred so far are barred on it too.
          for (const Eigen::Vector3d& b : s.frontier.barredPoints()) fine->bar(b);
        }
        built_fine_ = true;
      }
      for (FrontierSearch* search : {&s.frontier, fine}) {
        if (search == nullptr || found) continue;
        for (int attempt = 0; attempt <= kMaxResearches; ++attempt) {
          found = search->searchReleasingKeepOut(s.map, s.caster, &s.trav, cur, 0.0, true, &g,
                                                 &s.frontier_stats, &stats, mode);
          // The goal just reached, chosen again: its frontier cannot be seen from there.
          const bool again =
              found && goal_active_ &&
              (g.waypoints.back().position - cur.position).norm() <=
                  s.config.frontier_blacklist_radius_m &&
              (goal_W_ - cur.position).norm() <= s.config.frontier_blacklist_radius_m;
          if (!again) break;
          s.frontier.bar(cur.position);
          if (built_fine_)
            if (FrontierSearch* f = s.fine_frontier(); f != nullptr) f->bar(cur.position);
          goal_active_ = false;
          found = false;
        }
      }
    }
    const bool trusts_trail = s.config.trail_esdf_margin_m >= 0;
    if (!found && failures_ >= 1 &&
        (own_.last_try_esdf_margin_m < s.config.esdf_margin_m || trusts_trail)) {
      // The last try: the lattice again with the shared margin (a gap the fairness checks pass
      // may be narrower than the preset's margin threads) and the way flown trusted, clear of
      // people first, then not.
      ScopedTimer t(&stats.gain_ms);
      if (!narrow_) {
        PlannerConfig c = s.config;
        c.esdf_margin_m = std::min(c.esdf_margin_m, own_.last_try_esdf_margin_m);
        narrow_ = std::make_unique<Traversability>(c, s.context.region(), s.context.start_W);
      }
      narrow_->setKeepOut(s.trav.keepOut());
      if (trusts_trail)
        narrow_->setTrail(s.trail.points(), s.map.voxelSize(),
                          s.config.collision_radius_m + s.config.trail_esdf_margin_m);
      for (FrontierSearch* search : {&s.frontier, s.fine_frontier()}) {
        if (search == nullptr || found) continue;
        found = search->searchReleasingKeepOut(s.map, s.caster, narrow_.get(), cur, 0.0, true, &g,
                                               &s.frontier_stats, &stats, mode);
      }
    }
    stats.collision_checks = s.trav.checks() - s.collision_checks_before;
    if (!found) {
      // goal_active_ stays: the vehicle is still at the goal it flew to, and a goal there that the
      // next search (on the finer lattice) offers is one it has looked around from already.
      if (++failures_ < 2) {
        // Once more after another look around: the map may still be catching up.
        turns_left_ = kQuarterTurns - 1;
        look_started_ = false;
        stats.action = "rotate";
        result.segment = rotateSegment(s.config, cur, 0.5 * kPi);
        result.status = PlanStatus::kOk;
        result.message = "no reachable frontier yet: looking around";
        return;
      }
      const FrontierSearchStats& f = s.frontier_stats;
      char msg[320];
      std::snprintf(msg, sizeof(msg),
                    "no reachable frontier: %d frontier voxels in %d clusters of >= %d voxels in "
                    "the bounds under the ceiling, %d of %d lattice points reached, %d goal "
                    "candidates (%d evaluated, %d regions barred)",
                    f.frontier_voxels, f.frontier_clusters, own_.frontier_min_cluster_voxels,
                    f.reached, f.lattice_points, f.candidates, f.evaluated, f.barred);
      result.status = PlanStatus::kExhausted;
      result.message = msg;
      return;
    }
    failures_ = 0;
    stats.action = "frontier";
    stats.best_value = g.gain;
    stats.best_gain_expl = g.gain_expl;
    stats.best_gain_obj = 0.0;
    result.segment.waypoints = g.waypoints;
    result.segment.cost_s = g.travel_s;
    goal_active_ = true;
    goal_W_ = g.waypoints.back().position;
    turns_left_ = kQuarterTurns;
    look_started_ = false;
    result.status = PlanStatus::kOk;
    result.message = "flying to the nearest frontier";
  }

 private:
  // look_around "unknown": the turn to the nearest quarter of this look around (quarters of the
  // yaw it began at; the first is its own view, seen) not yet turned to whose view holds at least
  // look_around_min_unknown unknown voxels. False: none does, the look around is over.
  bool nextQuarter(DeadEndStep& s, double* dyaw) {
    if (s.caster == nullptr) return true;  // Nothing to count with: every quarter.
    const Viewpoint& cur = s.current;
    if (!look_started_) {
      look_started_ = true;
      look_yaw0_ = cur.yaw_rad;
      quarters_done_ = 1;
    }
    {
      ScopedTimer t(&s.result.stats.gain_ms);
      if (!cache_ready_) {
        cache_.reset(&s.map, s.context.bounds_W);
        cache_ready_ = true;
      }
      cache_.beginStep(&s.map);
      s.caster->castPanorama(cache_, cur.position);
    }
    int best = -1;
    double best_turn = 0;
    for (int k = 1; k < kQuarterTurns; ++k) {
      if ((quarters_done_ >> k) & 1) continue;
      const double yaw = look_yaw0_ + 0.5 * kPi * k;
      if (s.caster->window(yaw).unknown < own_.look_around_min_unknown) continue;
      const double turn = wrapAngle(yaw - cur.yaw_rad);
      // Nearest first; of two equally near, the one counter-clockwise (as "full" turns).
      if (best < 0 || std::abs(turn) < std::abs(best_turn) - 1e-9) {
        best = k;
        best_turn = turn;
      }
    }
    if (best < 0) return false;
    quarters_done_ |= 1 << best;
    *dyaw = best_turn;
    return true;
  }

  static constexpr int kQuarterTurns = 4;   // One full circle on arrival.
  static constexpr int kMaxResearches = 4;  // Goals barred and searched again within one step.
  // Goals lie at the frontier, as Yamauchi's robot drives to it: within this distance of a kept
  // cluster through free space (the lattice is 0.4 m) [m].
  static constexpr double kGoalToFrontierM = 1.0;

  const FrontierExplorerConfig own_;                         // planner.frontier.
  const bool look_unknown_ = own_.look_around == "unknown";  // Turn only where unknown is.
  int turns_left_ = kQuarterTurns;  // The start is looked around from first.
  bool look_started_ = false;       // look_around unknown: this look around's first turn made.
  double look_yaw0_ = 0;            // Its first yaw: the quarters are of it.
  int quarters_done_ = 0;           // Bit k: quarter k seen (0: the view it began with).
  CachedMapView cache_;             // For the quarters' counts.
  bool cache_ready_ = false;
  int failures_ = 0;          // Searches in a row without a goal.
  bool goal_active_ = false;  // The last segment flew to a frontier goal.
  bool built_fine_ = false;   // The fine search was asked for (its bars follow).
  Eigen::Vector3d goal_W_ = Eigen::Vector3d::Zero();
  std::unique_ptr<Traversability> narrow_;  // The last try's check (last_try_esdf_margin_m).
};

ComponentRegistry<PartFactory<TreeExpansion>>& expansions() {
  static ComponentRegistry<PartFactory<TreeExpansion>> r(
      [](ComponentRegistry<PartFactory<TreeExpansion>>* b) {
        b->add("rrt_star", [](const PlannerConfig&, const Params& section) {
          return std::unique_ptr<TreeExpansion>(new RrtStarExpansion(section));
        });
        b->add("none", [](const PlannerConfig&, const Params&) {
          return std::unique_ptr<TreeExpansion>(new NoExpansion());
        });
      });
  return r;
}

ComponentRegistry<PartFactory<GainFunction>>& gains() {
  static ComponentRegistry<PartFactory<GainFunction>> r(
      [](ComponentRegistry<PartFactory<GainFunction>>* b) {
        b->add("paper", [](const PlannerConfig&, const Params& section) {
          return std::unique_ptr<GainFunction>(
              new PaperGain(section.getDouble("object_gain_factor")));
        });
        b->add("volumetric", [](const PlannerConfig&, const Params&) {
          return std::unique_ptr<GainFunction>(new VolumetricGain());
        });
      });
  return r;
}

ComponentRegistry<PartFactory<ValueFunction>>& values() {
  static ComponentRegistry<PartFactory<ValueFunction>> r(
      [](ComponentRegistry<PartFactory<ValueFunction>>* b) {
        b->add("relative", [](const PlannerConfig&, const Params&) {
          return std::unique_ptr<ValueFunction>(new RelativeValue());
        });
        b->add("exponential", [](const PlannerConfig&, const Params& section) {
          return std::unique_ptr<ValueFunction>(
              new ExponentialValue(section.getDouble("discount_lambda")));
        });
      });
  return r;
}

ComponentRegistry<PartFactory<DeadEndPolicy>>& deadEnds() {
  static ComponentRegistry<PartFactory<DeadEndPolicy>> r(
      [](ComponentRegistry<PartFactory<DeadEndPolicy>>* b) {
        b->add("frontier", [](const PlannerConfig&, const Params&) {
          return std::unique_ptr<DeadEndPolicy>(new FrontierDeadEnd());
        });
        b->add("backtrack", [](const PlannerConfig&, const Params&) {
          return std::unique_ptr<DeadEndPolicy>(new BacktrackDeadEnd());
        });
        b->add("nearest_frontier", [](const PlannerConfig& config, const Params&) {
          return std::unique_ptr<DeadEndPolicy>(
              new NearestFrontierDeadEnd(config.params.at("frontier")));
        });
      });
  return r;
}

template <class Part>
std::unique_ptr<Part> make(ComponentRegistry<PartFactory<Part>>& registry, const char* key,
                           const std::string& name, const PlannerConfig& config,
                           const Params& section) {
  const auto e = registry.find(name);
  if (!e) {
    throw InputError(std::string(key) + ": unknown '" + name +
                     "' (known: " + registry.joinedNames() + ")");
  }
  std::unique_ptr<Part> part = e->value(config, section);
  if (part == nullptr) throw InputError(std::string(key) + ": '" + name + "' built nothing");
  return part;
}

}  // namespace

void registerTreeExpansion(const std::string& name, PartFactory<TreeExpansion> factory) {
  checkComponentName("tree expansion", name, {});
  expansions().add(name, std::move(factory));
}

void registerGainFunction(const std::string& name, PartFactory<GainFunction> factory) {
  checkComponentName("gain function", name, {});
  gains().add(name, std::move(factory));
}

void registerValueFunction(const std::string& name, PartFactory<ValueFunction> factory) {
  checkComponentName("value function", name, {});
  values().add(name, std::move(factory));
}

void registerDeadEndPolicy(const std::string& name, PartFactory<DeadEndPolicy> factory) {
  checkComponentName("dead-end policy", name, {});
  deadEnds().add(name, std::move(factory));
}

std::vector<std::string> treeExpansionNames() { return expansions().names(); }
std::vector<std::string> gainFunctionNames() { return gains().names(); }
std::vector<std::string> valueFunctionNames() { return values().names(); }
std::vector<std::string> deadEndPolicyNames() { return deadEnds().names(); }

std::unique_ptr<TreeExpansion> makeTreeExpansion(const std::string& name,
                                                 const PlannerConfig& config,
                                                 const Params& section) {
  return make(expansions(), "expansion", name, config, section);
}

std::unique_ptr<GainFunction> makeGainFunction(const std::string& name, const PlannerConfig& config,
                                               const Params& section) {
  return make(gains(), "gain", name, config, section);
}

std::unique_ptr<ValueFunction> makeValueFunction(const std::string& name,
                                                 const PlannerConfig& config,
                                                 const Params& section) {
  return make(values(), "value", name, config, section);
}

std::unique_ptr<DeadEndPolicy> makeDeadEndPolicy(const std::string& name,
                                                 const PlannerConfig& config,
                                                 const Params& section) {
  return make(deadEnds(), "dead_end", name, config, section);
}

void takeGoal(const FrontierGoal& goal, const char* action, const Viewpoint& current,
              std::vector<Viewpoint>* history, PlanResult* result) {
  PlanStats& stats = result->stats;
  stats.action = action;
  stats.best_value = goal.gain;
  stats.best_gain_expl = goal.gain_expl;
  stats.best_gain_obj = goal.gain_obj;
  result->segment.waypoints = goal.waypoints;
  result->segment.cost_s = goal.travel_s;
  history->push_back(current);
}

}  // namespace ooe::planners
