#pragma once
// Small pieces shared by the planner implementations.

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
// voxels.
inline void setKeepOutFromMap(const PlannerConfig& config, const MapView& map,
                              Traversability* trav) {
  std::vector<Eigen::Vector3d> centres;
  if (config.object_clearance_m > 0)
    for (const VoxelIndex& v : map.labelledSurfaceVoxels(config.object_clearance_min_confidence))
      centres.push_back(map.centerOf(v));
  trav->setKeepOut(std::move(centres));
}

// The start of a planning step shared by the planners: the map view (owned by *holder when
// adapted), the gain casts' per-step set-up and the step's keep-out. nullptr when the input has no
// map: then *result is the failed step to return.
inline const MapView* beginPlanStep(const PlannerInput& input, const PlannerConfig& config,
                                    const Region& bounds_W, std::unique_ptr<MapView>* holder,
                                    std::unique_ptr<VisibilityCaster>* caster, CachedMapView* cache,
                                    Traversability* trav, PlanResult* result) {
  const MapView* map = resolveView(input, holder);
  if (map == nullptr) {
    result->status = PlanStatus::kFailed;
    result->message = "no map: PlannerInput has neither view nor a linked SemanticMap";
    return nullptr;
  }
  beginGainStep(config, bounds_W, map, caster, cache);
  setKeepOutFromMap(config, *map, trav);
  return map;
}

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
