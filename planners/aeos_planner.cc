#include "ooe/planners/aeos_planner.h"

#include <algorithm>
#include <cmath>

#include "ooe/planners/planner_util.h"

namespace ooe::planners {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

AeosPlanner::AeosPlanner(const PlannerContext& context)
    : context_(context),
      config_(context_.config),
      own_(configFrom<AeosConfig>(context_.config.params.at("aeos"))),
      rng_(makeRng(context.seed, "planner_aeos")),
      tools_(context_.config, context_.region(), context_.start_W),
      grid_(1.0) {
  const double fx = focalFromFov(config_.camera_h_fov_deg, config_.camera_width_px);
  const double fy = focalFromFov(config_.camera_v_fov_deg, config_.camera_height_px);
  resolution_coeff_ = own_.aeos_tau / (fx * fy);
}

int AeosPlanner::addNode(const Eigen::Vector3d& p, double yaw, int parent, PlanStats* stats) {
  Node n;
  n.pos = p;
  n.yaw = yaw;
  n.parent = parent;
  if (parent >= 0) {
    n.path_length = nodes_[parent].path_length + (p - nodes_[parent].pos).norm();
    ScopedTimer t(&stats->gain_ms);
    const VisCounts c = tools_.caster->castFov(tools_.cache, p, yaw, resolution_coeff_);
    ++stats->gain_evaluations;
    const double vs = map_->voxelSize();
    n.gain_vol = c.unknown * vs * vs * vs;
    n.gain_obj = own_.aeos_gamma * c.labelled_resolution;
    n.value = nodes_[parent].value +
              (n.gain_vol + n.gain_obj) * std::exp(-own_.aeos_lambda * n.path_length);
  }
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(n);
  positions_.push_back(p);
  grid_.insert(id, p);
  return id;
}

PlanResult AeosPlanner::plan(const PlannerInput& input) {
  PlanResult result;
  PlanStats& stats = result.stats;
  ScopedTimer total(&stats.time_ms);
  StepTools::Step step;
  if (!tools_.begin(input, &step, &result)) return result;
  map_ = step.map;
  const int checks0 = tools_.trav.checks();
  const Viewpoint& cur = input.current;

  // 1. New tree at the vehicle; re-insert the rest of the previous best branch.
  nodes_.clear();
  positions_.clear();
  grid_.clear();
  addNode(cur.position, cur.yaw_rad, -1, &stats);
  {
    int parent = 0;
    for (const Viewpoint& vp : kept_branch_) {
      bool ok;
      {
        ScopedTimer t(&stats.collision_ms);
        ok = tools_.trav.isSegmentTraversable(*map_, nodes_[parent].pos, vp.position);
      }
      if (!ok) break;
      parent = addNode(vp.position, vp.yaw_rad, parent, &stats);
    }
  }
  kept_branch_.clear();

  // 2-4. Sample until >= N_init nodes and a positive best gain; N_max nodes: no gain found.
  const AlignedBox& b = context_.bounds_W;
  const double z_lo = std::max(b.min.z(), config_.floor_m);
  const double z_hi = std::min(b.max.z(), config_.ceiling_m);
  auto bestIndex = [&] {
    int best = -1;
    for (int i = 1; i < static_cast<int>(nodes_.size()); ++i)
      if (best < 0 || nodes_[i].value > nodes_[best].value) best = i;
    return best;
  };
  int best = bestIndex();
  while (stats.samples_drawn < own_.aeos_max_samples) {
    const int added = static_cast<int>(nodes_.size()) - 1;
    const bool has_gain = best >= 0 && nodes_[best].value > 0;
    if (added >= own_.aeos_n_init && has_gain) break;
    if (added >= own_.aeos_n_max) break;
    ++stats.samples_drawn;
    Eigen::Vector3d goal;
    int from;
    double yaw;
    {
      ScopedTimer t(&stats.sampling_ms);
      // In a prism, drawn again until inside (a box: the first draw is).
      for (int tries = 0; tries < kMaxRegionDraws; ++tries) {
        // Drawn z, y, x (see RrtStarPlanner's sampling: the same order on every compiler).
        const double z = uniform(rng_, z_lo, z_hi);
        const double y = uniform(rng_, b.min.y(), b.max.y());
        goal = Eigen::Vector3d(uniform(rng_, b.min.x(), b.max.x()), y, z);
        if (insidePolygon(context_, goal)) break;
      }
      yaw = -kPi + 2.0 * kPi * uniform01(rng_);
      from = grid_.nearest(goal, positions_);
    }
    const Eigen::Vector3d p = nodes_[from].pos;
    Eigen::Vector3d d = goal - p;
    const double len = d.norm();
    if (len < 1e-9) continue;
    if (len > config_.edge_length_m) goal = p + d * (config_.edge_length_m / len);
    {
      ScopedTimer t(&stats.collision_ms);
      if (!tools_.trav.isSegmentTraversable(*map_, p, goal)) continue;
    }
    const int id = addNode(goal, yaw, from, &stats);
    if (best < 0 || nodes_[id].value > nodes_[best].value) best = id;
  }
  stats.nodes_in_tree = static_cast<int>(nodes_.size());
  stats.collision_checks = tools_.trav.checks() - checks0;

  if (best < 0) {
    // No traversable extension at all: look around rather than spin on kFailed.
    stats.action = "rotate";
    result.segment = rotateSegment(config_, cur, 0.5 * kPi);
    result.status = PlanStatus::kOk;
    result.message = "no traversable extension: rotating in place";
    return result;
  }
  if (!(nodes_[best].value > 0)) {
    // Look around before giving up: a full turn in quarter turns, as the start-up of the RH-NBV
    // implementation does; without it AEOS ended at t < 5 s, facing the start cell's wall, in 4 of
    // 30 paper-maze runs.
    if (look_around_left_ > 0) {
      --look_around_left_;
      kept_branch_.clear();
      stats.action = "rotate";
      result.segment = rotateSegment(config_, cur, 0.5 * kPi);
      result.status = PlanStatus::kOk;
      result.message = "no gain found within aeos_n_max nodes: rotating in place";
      return result;
    }
    result.status = PlanStatus::kExhausted;
    result.message = "no gain found within aeos_n_max nodes, after a full turn in place";
    return result;
  }
  look_around_left_ = kLookAroundQuarterTurns;
  // 5. Execute the first edge of the best branch; keep the rest for the next step.
  std::vector<int> branch;
  for (int n = best; n > 0; n = nodes_[n].parent) branch.push_back(n);
  std::reverse(branch.begin(), branch.end());
  const Node& first = nodes_[branch.front()];
  for (size_t i = 1; i < branch.size(); ++i)
    kept_branch_.push_back(Viewpoint{nodes_[branch[i]].pos, nodes_[branch[i]].yaw});
  stats.best_value = nodes_[best].value;
  stats.best_gain_expl = nodes_[best].gain_vol;
  stats.best_gain_obj = nodes_[best].gain_obj;
  stats.action = "tree";
  result.segment.waypoints = {cur, Viewpoint{first.pos, first.yaw}};
  result.segment.cost_s =
      segmentTime(config_, (first.pos - cur.position).norm(), wrapAngle(first.yaw - cur.yaw_rad));
  result.status = PlanStatus::kOk;
  return result;
}

PlannerRegistration aeosPlanner() {
  return {"aeos",
          [](const PlannerContext& c) -> std::unique_ptr<Planner> {
            return std::make_unique<AeosPlanner>(c);
          },
          {},
          paramsOf(AeosConfig{}),
          {}};
}

}  // namespace ooe::planners
