#include "ooe/planners/frontier_planner.h"

#include <algorithm>

#include "ooe/planners/rrt_star_planner.h"

namespace ooe::planners {

// Yamauchi's nearest-frontier explorer: no object term, so beta is 0 in what it records. Its
// goals lie at the frontier, beside what is only partly mapped (a person's thin arm, labels still
// unsure): it keeps clear of every labelled voxel and 0.1 m more of the ESDF (docs/planners.md).
PlannerRegistration frontierPlanner() {
  return {"frontier",
          [](const PlannerContext& c) -> std::unique_ptr<Planner> {
            return std::make_unique<RrtStarPlanner>("frontier", c);
          },
          [](PlannerConfig* c) {
            Params& ours = c->params.at("ours");
            ours.set("expansion", std::string("none"));
            ours.set("dead_end", std::string("nearest_frontier"));
            ours.set("gain", std::string("volumetric"));
            ours.set("object_gain_factor", 0.0);
            c->object_clearance_min_confidence = 0.0;
            // 0.1 m more, summed in tenths of a metre: 0.2 m gives the double 0.3, as before.
            c->esdf_margin_m = (c->esdf_margin_m * 10.0 + 1.0) / 10.0;
          },
          paramsOf(FrontierExplorerConfig{}),
          {}};
}

}  // namespace ooe::planners
