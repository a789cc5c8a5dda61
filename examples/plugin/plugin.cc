// A plugin that adds three components to ooe without editing it, each with parameters of its own
// (declared here, so `ooe validate --plugin` prints them with their defaults and rejects unknown
// keys in their sections):
//   planner       random_hop   flies to a random traversable point near the vehicle
//   detector      id_boxes     one box per object visible in the instance-id image
//   world source  pillars      a walled hall with a grid of square pillars, on a floor
//
//   cmake -S examples/plugin -B /tmp/plugin -DCMAKE_PREFIX_PATH=<ooe prefix>
//   cmake --build /tmp/plugin
//   ooe sweep --plugin /tmp/plugin/libooe_example_plugin.so SWEEP.yaml --out OUT
// (docs/adding-a-planner.md walks through it).
#include "ooe/runner/plugin.h"

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "ooe/common/config.h"
#include "ooe/common/params.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/detection/detector.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/planner_util.h"
#include "ooe/planners/traversability.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/mesh.h"

namespace {

// --- random_hop: each step, up to `samples` random points within hop_radius_m of the vehicle
// (its own random stream, derived from the trial's seed); it flies to the first one whose straight
// segment is traversable, with a random yaw, and turns in place when none is.
class RandomHop : public ooe::planners::Planner {
 public:
  explicit RandomHop(const ooe::planners::PlannerContext& c)
      : context_(c),
        params_(c.config.params.at("random_hop")),
        rng_(ooe::makeRng(c.seed, "planner_random_hop")),
        trav_(context_.config, c.bounds_W, c.start_W) {}
  std::string name() const override { return "random_hop"; }

  ooe::planners::PlanResult plan(const ooe::planners::PlannerInput& input) override {
    using namespace ooe::planners;
    PlanResult r;
    std::unique_ptr<MapView> holder;
    const MapView* map = resolveView(input, &holder);
    if (map == nullptr) {
      r.message = "no map";
      return r;  // kFailed.
    }
    const double radius = params_.getDouble("hop_radius_m");
    const Viewpoint& cur = input.current;
    for (int i = 0; i < params_.getInt("samples"); ++i) {
      ++r.stats.samples_drawn;
      const Eigen::Vector3d d(ooe::uniform(rng_, -radius, radius),
                              ooe::uniform(rng_, -radius, radius), ooe::uniform(rng_, -0.5, 0.5));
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
  ooe::planners::PlannerContext context_;
  ooe::Params params_;
  ooe::Rng rng_;
  ooe::planners::Traversability trav_;
};

ooe::Params randomHopParams() {
  ooe::Params p;
  p.addDouble("hop_radius_m", 1.5, "largest hop along x and y [m]", 0.3, 20.0)
      .addInt("samples", 200, "random points tried per step", 1, 100000);
  return p;
}

// --- id_boxes: the tight box of every object with at least min_pixels pixels in the instance-id
// image (so it reads no colour: the trial skips rendering it), at a fixed confidence.
class IdBoxes : public ooe::detection::Detector {
 public:
  IdBoxes(const ooe::Params& p, const ooe::detection::DetectorContext& c)
      : min_pixels_(p.getInt("min_pixels")),
        confidence_(p.getDouble("confidence")),
        max_distance_m_(p.getDouble("max_distance_m")),
        context_(c) {}
  std::string name() const override { return "id_boxes"; }
  bool usesRgb() const override { return false; }
  double maxDistanceM() const override { return max_distance_m_; }

  ooe::Detections detect(const ooe::Frame& frame) override {
    struct Box {
      int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1, pixels = 0;
    };
    std::map<int, Box> boxes;  // By object index: the output's order is fixed.
    const ooe::InstanceImage& ids = frame.instance_ids;
    for (int v = 0; v < ids.height(); ++v) {
      for (int u = 0; u < ids.width(); ++u) {
        const int k = ooe::objectOfInstanceId(ids.at(u, v));
        if (k < 0 || k >= static_cast<int>(context_.object_class_ids.size())) continue;
        Box& b = boxes[k];
        b.u0 = std::min(b.u0, u), b.v0 = std::min(b.v0, v);
        b.u1 = std::max(b.u1, u), b.v1 = std::max(b.v1, v);
        ++b.pixels;
      }
    }
    ooe::Detections out;
    for (const auto& [k, b] : boxes) {
      if (b.pixels < min_pixels_) continue;
      ooe::Detection d;
      d.x = b.u0, d.y = b.v0, d.w = b.u1 - b.u0 + 1, d.h = b.v1 - b.v0 + 1;
      d.class_id = context_.object_class_ids[k];
      d.class_name = context_.classes[d.class_id];
      d.confidence = confidence_;
      d.object_index = k;
      out.push_back(d);
    }
    return out;
  }

 private:
  int min_pixels_;
  double confidence_;
  double max_distance_m_;
  ooe::detection::DetectorContext context_;
};

ooe::Params idBoxesParams() {
  ooe::Params p;
  p.addInt("min_pixels", 40, "smallest object image area reported [px]", 1, 1 << 24)
      .addDouble("confidence", 0.9, "confidence of every box", 0.0, 1.0)
      .addDouble("max_distance_m", 10.0, "objects farther are not drawn, so not seen [m]", 0.0,
                 1e4);
  return p;
}

// --- pillars: a hall of cols x rows bays of spacing_m, walled, with a square pillar at every
// inner grid point; the floor is z = 0 and the hall spans [0, (cols) spacing] x [0, rows spacing].
ooe::scenarios::WorldGeometry buildPillars(const ooe::scenarios::WorldSpec& world,
                                           const ooe::scenarios::WorldSourceContext&) {
  const ooe::Params& p = world.params.at("pillars");
  const int rows = p.getInt("rows"), cols = p.getInt("cols");
  const double s = p.getDouble("spacing_m"), w = p.getDouble("pillar_m");
  const double h = p.getDouble("height_m"), t = 0.2;
  const double x1 = cols * s, y1 = rows * s;
  if (w >= s - 1.0) throw ooe::InputError("pillar_m: leaves less than 1 m between pillars");
  ooe::scenarios::WorldGeometry g;
  const auto box = [&g](double x0, double y0, double z0, double xa, double ya, double za) {
    g.wall_boxes_W.push_back(
        ooe::AlignedBox{Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(xa, ya, za)});
  };
  box(-t, -t, 0, x1 + t, 0, h);       // South wall.
  box(-t, y1, 0, x1 + t, y1 + t, h);  // North wall.
  box(-t, 0, 0, 0, y1, h);            // West wall.
  box(x1, 0, 0, x1 + t, y1, h);       // East wall.
  for (int i = 1; i < cols; ++i)
    for (int j = 1; j < rows; ++j)
      box(i * s - w / 2, j * s - w / 2, 0, i * s + w / 2, j * s + w / 2, h);
  for (const ooe::AlignedBox& b : g.wall_boxes_W) ooe::sim::appendBox(b, &g.mesh_W);
  // The floor slab, not a wall box (objects and the start stand above it).
  ooe::sim::appendBox(
      ooe::AlignedBox{Eigen::Vector3d(-t, -t, -0.1), Eigen::Vector3d(x1 + t, y1 + t, 0)},
      &g.mesh_W);
  return g;
}

ooe::Params pillarsParams() {
  ooe::Params p;
  p.addInt("rows", 4, "bays along y", 1, 100)
      .addInt("cols", 4, "bays along x", 1, 100)
      .addDouble("spacing_m", 3.0, "pillar pitch [m]", 1.5, 50.0)
      .addDouble("pillar_m", 0.6, "pillar side [m]", 0.05, 10.0)
      .addDouble("height_m", 3.0, "wall and pillar height [m]", 0.5, 50.0);
  return p;
}

}  // namespace

OOE_PLUGIN {
  ooe::planners::registerPlanner(
      "random_hop",
      [](const ooe::planners::PlannerContext& c) { return std::make_unique<RandomHop>(c); }, {},
      randomHopParams());
  ooe::detection::registerDetector(
      "id_boxes",
      [](const ooe::detection::DetectorConfig& c, const ooe::detection::DetectorContext& x) {
        return std::make_unique<IdBoxes>(c.params.at("id_boxes"), x);
      },
      idBoxesParams());
  ooe::scenarios::registerWorldSource("pillars", buildPillars, pillarsParams());
}
