#include "ooe/planners/parts.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "ooe/common/registry.h"
#include "ooe/common/status.h"
#include "ooe/planners/planner_util.h"

namespace ooe::planners {

namespace {

constexpr double kPi = 3.14159265358979323846;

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
        fine = s.fine_frontier();
        built_fine_ = true;
      }
      const auto search = [&](FrontierSearch* f) {
        return f != nullptr &&
               f->search(s.map, s.caster, s.trav, s.current, s.beta, &g, &s.frontier_stats, &stats);
      };
      bool found = search(&s.frontier) || search(fine);
      if (!found && last_try && s.trav.hasKeepOut()) {
        const std::vector<Eigen::Vector3d> keep_out = s.trav.keepOut();
        s.trav.setKeepOut({});
        found = search(&s.frontier) || search(fine);
        s.trav.setKeepOut(keep_out);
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

void registerValueFunction(const std::string& name, PartFactory<ValueFunction> factory) {
  checkComponentName("value function", name, {});
  values().add(name, std::move(factory));
}

void registerDeadEndPolicy(const std::string& name, PartFactory<DeadEndPolicy> factory) {
  checkComponentName("dead-end policy", name, {});
  deadEnds().add(name, std::move(factory));
}

std::vector<std::string> valueFunctionNames() { return values().names(); }
std::vector<std::string> deadEndPolicyNames() { return deadEnds().names(); }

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
