#include "ooe/planners/rrt_star_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ooe/common/status.h"
#include "ooe/planners/parts.h"
#include "ooe/planners/planner_util.h"

namespace ooe::planners {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

RrtStarPlanner::RrtStarPlanner(std::string name, const PlannerContext& context,
                               std::unique_ptr<ObjectTracker> tracker)
    : name_(std::move(name)),
      context_(context),
      config_(context_.config),
      own_(configFrom<RrtStarConfig>(context_.config.params.at("ours"))),
      expansion_(
          makeTreeExpansion(own_.expansion, context_.config, context_.config.params.at("ours"))),
      gain_(makeGainFunction(own_.gain, context_.config, context_.config.params.at("ours"))),
      beta_(gain_->objectWeight()),
      value_(makeValueFunction(own_.value, context_.config, context_.config.params.at("ours"))),
      dead_end_(
          makeDeadEndPolicy(own_.dead_end, context_.config, context_.config.params.at("ours"))),
      rng_(makeRng(context.seed, "planner_" + name_)),
      tools_(context_.config, context_.region(), context_.start_W),
      tracker_(std::move(tracker)),
      grid_(1.0),
      frontier_(context_.config, context_.region()) {}

int RrtStarPlanner::newNode(const Eigen::Vector3d& p, double yaw) {
  int id;
  if (!free_.empty()) {
    id = free_.back();
    free_.pop_back();
  } else {
    id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    positions_.emplace_back();
  }
  Node& n = nodes_[id];
  n = Node{};
  n.pos = p;
  n.yaw = yaw;
  n.alive = true;
  positions_[id] = p;
  grid_.insert(id, p);
  ++live_;
  return id;
}

void RrtStarPlanner::freeNode(int id) {
  grid_.remove(id, positions_[id]);
  nodes_[id].alive = false;
  nodes_[id].children.clear();
  free_.push_back(id);
  --live_;
}

void RrtStarPlanner::killSubtree(int id) {
  std::vector<int> stack{id};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    for (int c : nodes_[n].children) stack.push_back(c);
    freeNode(n);
  }
}

void RrtStarPlanner::detach(int child) {
  const int p = nodes_[child].parent;
  if (p >= 0) {
    auto& ch = nodes_[p].children;
    ch.erase(std::find(ch.begin(), ch.end(), child));
  }
  nodes_[child].parent = -1;
}

double RrtStarPlanner::edgeCost(int from, int to) const {
  return segmentTime(config_, (nodes_[to].pos - nodes_[from].pos).norm(),
                     wrapAngle(nodes_[to].yaw - nodes_[from].yaw));
}

void RrtStarPlanner::attach(int child, int parent) {
  nodes_[child].parent = parent;
  nodes_[parent].children.push_back(child);
  nodes_[child].edge_cost = edgeCost(parent, child);
}

void RrtStarPlanner::pathSums(int id, double* g, double* c) const {
  *g = 0;
  *c = 0;
  for (int n = id; n >= 0 && n != root_; n = nodes_[n].parent) {
    *g += nodes_[n].gain;
    *c += nodes_[n].edge_cost;
  }
}

double RrtStarPlanner::pathValue(double g, double c) const { return value_->value(g, c); }

bool RrtStarPlanner::isAncestor(int a, int b) const {
  for (int n = b; n >= 0; n = nodes_[n].parent)
    if (n == a) return true;
  return false;
}

void RrtStarPlanner::evaluateGain(int id, PlanStats* stats) {
  ScopedTimer t(&stats->gain_ms);
  Node& n = nodes_[id];
  GainStep step{*tools_.caster, tools_.cache, config_};
  const NodeGain g = gain_->evaluate(step, n.pos);  // planner.ours.gain (parts.h)
  n.yaw = g.yaw_rad;
  n.gain_expl = g.gain_expl;
  n.gain_obj = g.gain_obj;
  n.gain = g.gain;
  if (tracker_ && n.gain < tracker_->config().min_gain_voxels) n.gain = 0;
  ++stats->gain_evaluations;
}

void RrtStarPlanner::recheckTree(PlanStats* stats) {
  ScopedTimer t(&stats->collision_ms);
  std::vector<int> stack{root_};
  while (!stack.empty()) {
    const int p = stack.back();
    stack.pop_back();
    const std::vector<int> children = nodes_[p].children;
    for (int c : children) {
      if (tools_.trav.isSegmentTraversable(*map_, nodes_[p].pos, nodes_[c].pos)) {
        nodes_[c].edge_cost = edgeCost(p, c);
        stack.push_back(c);
      } else {
        detach(c);
        killSubtree(c);
      }
    }
  }
}

void RrtStarPlanner::reevaluateGains(const Eigen::Vector3d& p, PlanStats* stats) {
  const std::vector<int> near =
      grid_.within(p, own_.updating_radius_m, positions_, std::numeric_limits<int>::max());
  for (int id : near) {
    if (id == root_) continue;
    const double yaw = nodes_[id].yaw;
    evaluateGain(id, stats);
    // The yaw change alters the edge costs in and out of this node.
    if (nodes_[id].yaw != yaw) {
      if (nodes_[id].parent >= 0) nodes_[id].edge_cost = edgeCost(nodes_[id].parent, id);
      for (int c : nodes_[id].children) nodes_[c].edge_cost = edgeCost(id, c);
    }
  }
}

void RrtStarPlanner::expandOnce(PlanStats* stats) {
  ++stats->samples_drawn;
  ExpansionStep step{
      *map_,
      context_,
      config_,
      tools_.trav,
      rng_,
      nodes_[root_].pos,
      [this](const Eigen::Vector3d& p, double* d2) { return grid_.nearest(p, positions_, d2); },
      [this](int node) -> const Eigen::Vector3d& { return positions_[node]; },
      *stats};
  int from;
  Eigen::Vector3d goal;
  if (!expansion_->propose(step, &from, &goal)) return;  // planner.ours.expansion (parts.h)
  const int id = newNode(goal, 0.0);
  evaluateGain(id, stats);

  // RRT* parent choice: the neighbour giving the new node the best path value.
  std::vector<int> neigh =
      grid_.within(goal, own_.rewire_radius_m, positions_, own_.rewire_max_neighbours + 1);
  neigh.erase(std::remove(neigh.begin(), neigh.end(), id), neigh.end());
  if (std::find(neigh.begin(), neigh.end(), from) == neigh.end()) neigh.push_back(from);
  int best_parent = -1;
  double best_value = -std::numeric_limits<double>::infinity();
  for (int q : neigh) {
    double g, c;
    pathSums(q, &g, &c);
    const double cost = segmentTime(config_, (goal - nodes_[q].pos).norm(),
                                    wrapAngle(nodes_[id].yaw - nodes_[q].yaw));
    const double v = pathValue(g + nodes_[id].gain, c + cost);
    if (v <= best_value) continue;
    if (q != from) {
      ScopedTimer t(&stats->collision_ms);
      if (!tools_.trav.isSegmentTraversable(*map_, nodes_[q].pos, goal)) continue;
    }
    best_value = v;
    best_parent = q;
  }
  assert(best_parent >= 0);  // `from` is always feasible.
  attach(id, best_parent);

  // Rewire neighbours through the new node where that raises their path value.
  double g_new, c_new;
  pathSums(id, &g_new, &c_new);
  for (int q : neigh) {
    if (q == root_ || q == best_parent || isAncestor(q, id)) continue;
    double g, c;
    pathSums(q, &g, &c);
    const double cost = segmentTime(config_, (nodes_[q].pos - goal).norm(),
                                    wrapAngle(nodes_[q].yaw - nodes_[id].yaw));
    if (pathValue(g_new + nodes_[q].gain, c_new + cost) <= pathValue(g, c) + 1e-12) continue;
    {
      ScopedTimer t(&stats->collision_ms);
      if (!tools_.trav.isSegmentTraversable(*map_, goal, nodes_[q].pos)) continue;
    }
    detach(q);
    attach(q, id);
  }
}

void RrtStarPlanner::computeValues() {
  // Pre-order walk with path sums, then children before parents for the subtree maximum.
  std::vector<int> order;
  std::vector<std::pair<double, double>> sums(nodes_.size(), {0.0, 0.0});
  std::vector<int> stack{root_};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    order.push_back(n);
    for (int c : nodes_[n].children) {
      sums[c] = {sums[n].first + nodes_[c].gain, sums[n].second + nodes_[c].edge_cost};
      stack.push_back(c);
    }
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    Node& n = nodes_[*it];
    n.value = *it == root_ ? 0.0 : pathValue(sums[*it].first, sums[*it].second);
    for (int c : n.children) n.value = std::max(n.value, nodes_[c].value);
  }
}

void RrtStarPlanner::changeRoot(int id) {
  const int old = root_;
  detach(id);
  const std::vector<int> others = nodes_[old].children;
  for (int o : others) {
    detach(o);
    if (tools_.trav.isSegmentTraversable(*map_, nodes_[id].pos, nodes_[o].pos)) {
      attach(o, id);
    } else {
      killSubtree(o);
    }
  }
  freeNode(old);
  root_ = id;
  nodes_[id].edge_cost = 0;
  expansion_->onNewRoot();
}

PlanResult RrtStarPlanner::plan(const PlannerInput& input) {
  trail_.note(input.current.position);
  PlanResult result = planStep(input);
  trail_.setSegment(result.segment.waypoints);
  return result;
}

PlanResult RrtStarPlanner::planStep(const PlannerInput& input) {
  PlanResult result;
  PlanStats& stats = result.stats;
  ScopedTimer total(&stats.time_ms);
  StepTools::Step step;
  // With a tracker, the keep-out is the tracker's (localized objects kept farther from), set once
  // it has read the map.
  if (!tools_.begin(input, &step, &result, /*keep_out=*/!tracker_)) return result;
  map_ = step.map;
  if (tracker_) {
    // The step reads the map through the tracker's view: labels of open objects only.
    tracker_->update(*map_, input.current);
    tracker_->setKeepOut(config_, *map_, &tools_.trav);
    map_ = &tracker_->view();
    tools_.cache.beginStep(map_);
    tools_.caster->setObjectTerm(ObjectTerm::kLabelled);
  }
  const int checks0 = tools_.trav.checks();
  const Viewpoint& cur = input.current;
  if (!expansion_->growsTree()) {
    deadEnd(cur, checks0, &result);
    return result;
  }

  // 1. Keep the tree: root at the vehicle.
  if (root_ < 0) {
    root_ = newNode(cur.position, cur.yaw_rad);
    expansion_->onNewRoot();
  } else if ((nodes_[root_].pos - cur.position).norm() > own_.min_edge_length_m) {
    // The vehicle is not where the last segment ended (aborted segment): new root here.
    const int r = newNode(cur.position, cur.yaw_rad);
    const int old = root_;
    const std::vector<int> others = nodes_[old].children;
    for (int o : others) {
      detach(o);
      if (tools_.trav.isSegmentTraversable(*map_, cur.position, nodes_[o].pos)) {
        attach(o, r);
      } else {
        killSubtree(o);
      }
    }
    freeNode(old);
    root_ = r;
    expansion_->onNewRoot();
  } else {
    grid_.remove(root_, positions_[root_]);
    nodes_[root_].pos = positions_[root_] = cur.position;
    grid_.insert(root_, cur.position);
  }
  nodes_[root_].yaw = cur.yaw_rad;
  nodes_[root_].gain = nodes_[root_].gain_expl = nodes_[root_].gain_obj = 0;
  recheckTree(&stats);
  reevaluateGains(cur.position, &stats);

  // 2. Expand by a fixed sample budget.
  for (int i = 0; i < expansion_->samplesPerStep(); ++i) expandOnce(&stats);

  // 3. Values; the root's best child.
  computeValues();
  stats.nodes_in_tree = live_;
  int best = -1;
  for (int c : nodes_[root_].children)
    if (nodes_[c].value > 0 && (best < 0 || nodes_[c].value > nodes_[best].value)) best = c;
  stats.collision_checks = tools_.trav.checks() - checks0;

  if (tracker_ && beta_ > 0 && !tracker_->searchVoxels().empty() &&
      (best < 0 || nodes_[best].gain_obj <= 0) &&
      tracker_->searchDigest() != object_search_failed_digest_) {
    // 3b. Open objects out of the tree's view: a goal near their labels through seen free space.
    FrontierGoal g;
    FrontierSearchMode mode;
    mode.targets = &tracker_->searchVoxels();
    FrontierSearchStats fs;
    bool found;
    {
      ScopedTimer t(&stats.gain_ms);
      found = frontier_.search(*map_, tools_.caster.get(), tools_.trav, cur, beta_, &g, &fs, &stats,
                               mode);
    }
    stats.collision_checks = tools_.trav.checks() - checks0;
    // The same goal again once reached: what it promised is not to be seen from there.
    if (found && object_goal_active_ &&
        (g.waypoints.back().position - object_goal_).norm() <=
            config_.frontier_blacklist_radius_m &&
        (cur.position - object_goal_).norm() <= config_.frontier_blacklist_radius_m) {
      frontier_.bar(object_goal_);
      found = false;
    }
    if (found && g.gain_obj > 0) {
      takeGoal(g, "object", cur, &history_, &result);
      rotations_ = 0;
      object_goal_active_ = true;
      object_goal_ = g.waypoints.back().position;
      result.status = PlanStatus::kOk;
      result.message = "open objects out of the tree's view: flying toward their labels";
      return result;
    }
    object_search_failed_digest_ = tracker_->searchDigest();
  }
  object_goal_active_ = false;

  if (best >= 0) {
    const Node& b = nodes_[best];
    stats.best_value = b.value;
    stats.best_gain_expl = b.gain_expl;
    stats.best_gain_obj = b.gain_obj;
    stats.action = "tree";
    result.segment.waypoints = {cur, Viewpoint{b.pos, b.yaw}};
    result.segment.cost_s =
        segmentTime(config_, (b.pos - cur.position).norm(), wrapAngle(b.yaw - cur.yaw_rad));
    history_.push_back(cur);
    rotations_ = 0;
    dead_end_->onProgress();
    changeRoot(best);
    result.status = PlanStatus::kOk;
    return result;
  }

  // 4. Nothing of value: RotateReverse (rotate in place, then back-track the executed path).
  if (rotations_ < kTurnsBeforeDeadEnd) {
    ++rotations_;
    stats.action = "rotate";
    result.segment = rotateSegment(config_, cur, 0.5 * kPi);
    result.status = PlanStatus::kOk;
    result.message = "no node with positive value: rotating in place";
    return result;
  }
  // 5. The dead-end policy (planner.ours.dead_end: parts.h).
  deadEnd(cur, checks0, &result);
  return result;
}

void RrtStarPlanner::deadEnd(const Viewpoint& cur, int checks0, PlanResult* result) {
  DeadEndStep step{*map_,
                   cur,
                   config_,
                   tools_.trav,
                   tools_.caster.get(),
                   beta_,
                   checks0,
                   frontier_,
                   [this] { return fineFrontier(); },
                   frontier_stats_,
                   history_,
                   rotations_,
                   *result,
                   context_,
                   trail_};
  dead_end_->plan(step);
}

FrontierSearch* RrtStarPlanner::fineFrontier() {
  return fineFrontierSearch(config_, context_.region(), map_->voxelSize(), &fine_frontier_);
}

std::vector<TreeNodeInfo> RrtStarPlanner::tree() const {
  std::vector<TreeNodeInfo> out;
  if (root_ < 0) return out;
  std::vector<int> index(nodes_.size(), -1);
  std::vector<int> stack{root_};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    index[n] = static_cast<int>(out.size());
    const Node& node = nodes_[n];
    TreeNodeInfo info;
    info.viewpoint = Viewpoint{node.pos, node.yaw};
    info.parent = node.parent >= 0 ? index[node.parent] : -1;
    info.gain = node.gain;
    info.gain_expl = node.gain_expl;
    info.gain_obj = node.gain_obj;
    info.edge_cost_s = node.edge_cost;
    info.value = node.value;
    out.push_back(info);
    for (int c : node.children) stack.push_back(c);
  }
  return out;
}

std::vector<PlannerRegistration> rrtStarPlanners() {
  std::vector<PlannerRegistration> r;
  r.push_back({"ours",
               [](const PlannerContext& c) -> std::unique_ptr<Planner> {
                 return std::make_unique<RrtStarPlanner>("ours", c);
               },
               {},
               paramsOf(RrtStarConfig{}),
               {}});
  // Pure exploration (Schmid et al.): the gain "volumetric" (beta = 0 as recorded), the same
  // planner and section otherwise.
  r.push_back({"volumetric",
               [](const PlannerContext& c) -> std::unique_ptr<Planner> {
                 return std::make_unique<RrtStarPlanner>("volumetric", c);
               },
               [](PlannerConfig* c) {
                 c->params.at("ours").set("gain", std::string("volumetric"));
                 c->params.at("ours").set("object_gain_factor", 0.0);
               },
               {},
               {}});
  // ours with the object term on objects not yet found (object_tracker.h): planner.ours and a
  // section of its own, planner.ours_tracked.
  r.push_back({"ours_tracked",
               [](const PlannerContext& c) -> std::unique_ptr<Planner> {
                 const ObjectTrackerConfig tc =
                     objectTrackerConfig(c.config.params.at("ours_tracked"));
                 std::string why;
                 if (!tc.isValid(&why))
                   throw InputError("planner 'ours_tracked': planner.ours_tracked." + why);
                 return std::make_unique<RrtStarPlanner>(
                     "ours_tracked", c, std::make_unique<ObjectTracker>(tc, c.config, c.region()));
               },
               {},
               objectTrackerParams(),
               // Its map's label hygiene, from its own section (docs/mapping.md).
               [](const PlannerConfig& c, mapping::MapConfig* m) {
                 const Params& p = c.params.at("ours_tracked");
                 m->label_in_region = p.getBool("label_in_region");
                 m->wavefront_seed_pixels = p.getInt("wavefront_seed_pixels");
                 m->wavefront_depth_gate = p.getBool("wavefront_depth_gate");
                 m->frontier_projection_along_ray = p.getBool("frontier_projection_along_ray");
               }});
  return r;
}

}  // namespace ooe::planners
