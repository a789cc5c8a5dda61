// A planner of your own in a sweep, without editing ooe: the planner is one class behind
// ooe::planners::Planner and one registerPlanner() call; the sweep is ooe's own (seeded trials in
// worker processes, resumable, the results format `ooe analyze` and `ooe report` read), so a sweep
// file may list "random_hop" beside "ours" and "aeos".
//
// random_hop: each step, up to 200 random points within 1.5 m of the vehicle (its own random
// stream, derived from the trial's seed); it flies to the first one whose straight segment is
// traversable, with a random yaw, and turns in place when none is.
//
//   custom_planner_sweep SWEEP.yaml OUT_DIR [JOBS]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/planner_util.h"
#include "ooe/planners/traversability.h"
#include "ooe/runner/sweep.h"
#include "ooe/runner/sweep_plan.h"

namespace {

using namespace ooe::planners;

class RandomHop : public Planner {
 public:
  explicit RandomHop(const PlannerContext& c)
      : context_(c),
        rng_(ooe::makeRng(c.seed, "planner_random_hop")),
        trav_(context_.config, c.bounds_W, c.start_W) {}
  std::string name() const override { return "random_hop"; }

  PlanResult plan(const PlannerInput& input) override {
    PlanResult r;
    std::unique_ptr<MapView> holder;
    const MapView* map = resolveView(input, &holder);
    if (map == nullptr) {
      r.message = "no map";
      return r;  // kFailed.
    }
    const Viewpoint& cur = input.current;
    for (int i = 0; i < 200; ++i) {
      ++r.stats.samples_drawn;
      const Eigen::Vector3d d(ooe::uniform(rng_, -1.5, 1.5), ooe::uniform(rng_, -1.5, 1.5),
                              ooe::uniform(rng_, -0.5, 0.5));
      const Eigen::Vector3d goal = cur.position + d;
      if (d.norm() < 0.3 || !trav_.isSegmentTraversable(*map, cur.position, goal)) continue;
      r.segment.waypoints = {cur, Viewpoint{goal, ooe::uniform(rng_, -M_PI, M_PI)}};
      r.segment.cost_s = d.norm() / context_.config.v_max_m_s;
      r.stats.action = "hop";
      r.status = PlanStatus::kOk;
      return r;
    }
    r.segment = rotateSegment(context_.config, cur, 0.5 * M_PI);
    r.stats.action = "rotate";
    r.status = PlanStatus::kOk;
    return r;
  }

 private:
  PlannerContext context_;
  ooe::Rng rng_;
  Traversability trav_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: custom_planner_sweep SWEEP.yaml OUT_DIR [JOBS]\n");
    return 2;
  }
  // The one line that adds a planner (before the sweep file is read: it checks planner names).
  registerPlanner("random_hop",
                  [](const PlannerContext& c) { return std::make_unique<RandomHop>(c); });
  try {
    const ooe::runner::LoadedSweep loaded = ooe::runner::loadSweepPlan(argv[1]);
    ooe::runner::SweepOptions options;
    options.out_dir = argv[2];
    options.jobs = argc > 3 ? std::atoi(argv[3]) : ooe::runner::defaultJobs();
    options.progress = 0;
    const ooe::runner::SweepReport report = ooe::runner::runSweep(
        loaded.plan, ooe::runner::scenarioTrialFunction(loaded.scenarios), options);
    std::printf("custom_planner_sweep: %d trials run, %d failed; results in %s\n", report.ran,
                report.failed(), argv[2]);
    return report.failed() == 0 ? 0 : 1;
  } catch (const ooe::InputError& e) {
    std::fprintf(stderr, "custom_planner_sweep: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_planner_sweep: %s\n", e.what());
    return 1;
  }
}
