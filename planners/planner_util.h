#pragma once
// Small pieces shared by the planner implementations.

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "ooe/common/timer.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/semantic_map_view.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"

namespace ooe::planners {

// The map a step reads: input.view when set, else an adapter over input.map (owned by *holder).
inline const MapView* resolveView(const PlannerInput& input, std::unique_ptr<MapView>* holder) {
  if (input.view != nullptr) return input.view;
  if (input.map == nullptr) return nullptr;
  *holder = makeSemanticMapView(*input.map);
  return holder->get();
}

// Samples drawn in the bounds' box before one inside their polygon is taken as it comes.
inline constexpr int kMaxRegionDraws = 64;
// Whether p lies inside the bounds' polygon in x-y (always, for a box).
inline bool insidePolygon(const PlannerContext& context, const Eigen::Vector3d& p) {
  return context.bounds_polygon_W.empty() || pointInPolygon(context.bounds_polygon_W, p.x(), p.y());
}

// Per-step set-up of the gain ray casting shared by the planners: the caster and the voxel cache
// are built on the first step (a null caster means not yet), then the cache starts a new step.
inline void beginGainStep(const PlannerConfig& config, const Region& bounds_W, const MapView* map,
                          std::unique_ptr<VisibilityCaster>* caster, CachedMapView* cache) {
  if (*caster == nullptr) {
    *caster = std::make_unique<VisibilityCaster>(config, bounds_W, map->voxelSize());
    cache->reset(map, bounds_W.box);
  }
  cache->beginStep(map);
}

// The step's keep-out (PlannerConfig::object_clearance_m): centres of the map's labelled surface
// voxels; `extra_m`, where given, the extra clearance of each (Traversability::setKeepOut).
inline void setKeepOutFromMap(const PlannerConfig& config, const MapView& map, Traversability* trav,
                              const std::function<double(const VoxelIndex&)>& extra_m = {}) {
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> extras;
  if (config.object_clearance_m > 0)
    for (const VoxelIndex& v : map.labelledSurfaceVoxels(config.object_clearance_min_confidence)) {
      centres.push_back(map.centerOf(v));
      if (extra_m) extras.push_back(extra_m(v));
    }
  trav->setKeepOut(std::move(centres), std::move(extras));
}

// What a planner keeps from step to step for the steps' checks and casts, and the start of a step
// that every planner makes with it.
struct StepTools {
  StepTools(const PlannerConfig& config, const Region& bounds_W, const Eigen::Vector3d& start_W)
      : trav(config, bounds_W, start_W), config_(config), bounds_W_(bounds_W) {}

  Traversability trav;                       // The ESDF clearance check, keep-out included.
  std::unique_ptr<VisibilityCaster> caster;  // The gain casts, built on the first step.
  CachedMapView cache;                       // Their voxel cache.

  // One planning step's state: the map it reads (input.view, or an adapter over input.map owned
  // here), the viewpoint and the collision checks made before it.
  struct Step {
    std::unique_ptr<MapView> holder;
    const MapView* map = nullptr;
    Viewpoint current;
    int checks_before = 0;
    int checks(const Traversability& trav) const { return trav.checks() - checks_before; }
  };

  // The start of a step: the map, the casts' per-step set-up and the step's keep-out (unless
  // keep_out is false: a planner that sets its own, after it has read the map). False when the
  // input has no map: then *result is the failed step to return.
  bool begin(const PlannerInput& input, Step* step, PlanResult* result, bool keep_out = true) {
    step->map = resolveView(input, &step->holder);
    if (step->map == nullptr) {
      result->status = PlanStatus::kFailed;
      result->message = "no map: PlannerInput has neither view nor a linked SemanticMap";
      return false;
    }
    beginGainStep(config_, bounds_W_, step->map, &caster, &cache);
    if (keep_out) setKeepOutFromMap(config_, *step->map, &trav);
    step->current = input.current;
    step->checks_before = trav.checks();
    return true;
  }

 private:
  const PlannerConfig& config_;
  Region bounds_W_;
};

// A rotate-in-place segment at the current viewpoint.
inline Segment rotateSegment(const PlannerConfig& config, const Viewpoint& current, double dyaw) {
  Segment s;
  s.waypoints.push_back(current);
  Viewpoint goal = current;
  goal.yaw_rad = wrapAngle(current.yaw_rad + dyaw);
  s.waypoints.push_back(goal);
  s.cost_s = std::abs(dyaw) / config.yaw_rate_max_rad_s;
  return s;
}

}  // namespace ooe::planners
