#include "ooe/planners/frontier_planner.h"

#include <algorithm>
#include <cstdio>

#include "ooe/planners/planner_util.h"

namespace ooe::planners {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

FrontierPlanner::FrontierPlanner(const PlannerContext& context)
    : context_(context),
      config_(context_.config),
      own_(configFrom<FrontierExplorerConfig>(context_.config.params.at("frontier"))),
      tools_(context_.config, context_.region(), context_.start_W),
      search_(context_.config, context_.region()) {}

PlanResult FrontierPlanner::plan(const PlannerInput& input) {
  PlanResult result;
  PlanStats& stats = result.stats;
  ScopedTimer total(&stats.time_ms);
  StepTools::Step step;
  if (!tools_.begin(input, &step, &result)) return result;
  const MapView* map = step.map;
  const int checks0 = tools_.trav.checks();
  const Viewpoint& cur = input.current;

  // 3. Look around (at the start and at each goal reached).
  if (turns_left_ > 0) {
    --turns_left_;
    stats.action = "rotate";
    result.segment = rotateSegment(config_, cur, 0.5 * kPi);
    result.status = PlanStatus::kOk;
    result.message = "looking around";
    return result;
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
    FrontierSearch* fine = failures_ >= 1 ? fineFrontierSearch(config_, context_.region(),
                                                               map->voxelSize(), &fine_search_)
                                          : nullptr;
    for (FrontierSearch* search : {&search_, fine}) {
      if (search == nullptr || found) continue;
      for (int attempt = 0; attempt <= kMaxResearches; ++attempt) {
        found = search->searchReleasingKeepOut(*map, tools_.caster.get(), &tools_.trav, cur, 0.0,
                                               true, &g, &search_stats_, &stats, mode);
        // The goal just reached, chosen again: its frontier cannot be seen from there.
        const bool again = found && goal_active_ &&
                           (g.waypoints.back().position - cur.position).norm() <=
                               config_.frontier_blacklist_radius_m &&
                           (goal_W_ - cur.position).norm() <= config_.frontier_blacklist_radius_m;
        if (!again) break;
        search_.bar(cur.position);
        if (fine_search_) fine_search_->bar(cur.position);
        goal_active_ = false;
        found = false;
      }
    }
  }
  stats.collision_checks = tools_.trav.checks() - checks0;
  if (!found) {
    goal_active_ = false;
    if (++failures_ < 2) {
      // Once more after another look around: the map may still be catching up.
      turns_left_ = kQuarterTurns - 1;
      stats.action = "rotate";
      result.segment = rotateSegment(config_, cur, 0.5 * kPi);
      result.status = PlanStatus::kOk;
      result.message = "no reachable frontier yet: looking around";
      return result;
    }
    char msg[320];
    std::snprintf(msg, sizeof(msg),
                  "no reachable frontier: %d frontier voxels in %d clusters of >= %d voxels in the "
                  "bounds under the ceiling, %d of %d lattice points reached, %d goal candidates "
                  "(%d evaluated, %d regions barred)",
                  search_stats_.frontier_voxels, search_stats_.frontier_clusters,
                  own_.frontier_min_cluster_voxels, search_stats_.reached,
                  search_stats_.lattice_points, search_stats_.candidates, search_stats_.evaluated,
                  search_stats_.barred);
    result.status = PlanStatus::kExhausted;
    result.message = msg;
    return result;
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
  result.status = PlanStatus::kOk;
  result.message = "flying to the nearest frontier";
  return result;
}

// Yamauchi's nearest-frontier explorer: no object term, so beta is 0 in what it records. Its
// goals lie at the frontier, beside what is only partly mapped (a person's thin arm, labels still
// unsure): it keeps clear of every labelled voxel and 0.1 m more of the ESDF (docs/planners.md).
PlannerRegistration frontierPlanner() {
  return {"frontier",
          [](const PlannerContext& c) -> std::unique_ptr<Planner> {
            return std::make_unique<FrontierPlanner>(c);
          },
          [](PlannerConfig* c) {
            c->params.at("ours").set("object_gain_factor", 0.0);
            c->object_clearance_min_confidence = 0.0;
            c->esdf_margin_m = std::max(c->esdf_margin_m, 0.3);
          },
          paramsOf(FrontierExplorerConfig{}),
          {}};
}

}  // namespace ooe::planners
