// The paper's object term end to end, on real renders (sim -> detection -> mapping -> planners):
// a person standing down a straight corridor, beyond the 4 m depth range but inside the camera's
// view (common/camera.h). Algorithm 1's map-frontier branch labels frontier voxels toward it, the
// object gain g_obj (eq. 4) of a view facing them is positive and steers `ours`, the labels move
// forward as the map grows (Fig. 2) and land on the person once it is within depth range. Also:
// a drone sent past a mapped person keeps object_clearance_m from its labelled voxels.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "ooe/detection/detector.h"
#include "ooe/mapping/object_hypotheses.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/object_tracker.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/planner_util.h"
#include "ooe/planners/rrt_star_planner.h"
#include "ooe/planners/semantic_map_view.h"
#include "ooe/planners/traversability.h"
#include "ooe/planners/visibility.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/renderer.h"
#include "ooe/worlds/objects.h"

namespace ooe::runner {
namespace {
namespace fs = std::filesystem;

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

// A 1 x 5 cell maze: a straight corridor 12.5 m long, 2.3 m wide; a person at x = 7.5 m. The ground
// truth detector without noise (max_distance_m 10 m by default).
scenarios::Scenario farPersonCorridor() {
  scenarios::Scenario s;
  s.name = "far_person";
  s.source_path = "/virtual/far_person.yaml";
  s.world.maze.rows = 1;
  s.world.maze.cols = 5;
  s.world.maze.extra_openings = 0;
  s.bounds_max_m = {12.5, 2.5, 2.5};
  s.start_m = {1.25, 1.25, 1.2};
  scenarios::ObjectSpec o;
  o.id = "person_0";
  o.position_m = {7.5, 1.25, 0.0};
  o.yaw_deg = 180;
  s.objects.push_back(o);
  s.detector.ground_truth.noise = false;
  return s;
}

// The closed loop's sensing half, stepped by hand.
struct Pipeline {
  scenarios::Scenario sc;
  scenarios::LoadedWorld world;
  std::unique_ptr<sim::Renderer> renderer;
  std::unique_ptr<detection::Detector> detector;
  mapping::SemanticMap map;
  Eigen::Vector3d person_W;  // Centre of the person's mesh bounds.

  explicit Pipeline(const scenarios::Scenario& s)
      : sc(s), world(scenarios::loadWorld(s)), map(s.mapper) {
    std::vector<std::pair<sim::TriangleMesh, Rgb8>> objects;
    detection::DetectorContext ctx;
    ctx.classes = sc.classes;
    for (const auto& o : world.objects) {
      objects.emplace_back(o.mesh_W, o.color);
      ctx.object_class_ids.push_back(o.class_id);
      ctx.object_bounds_W.push_back(o.mesh_W.bounds());
    }
    person_W = world.objects[0].mesh_W.bounds().center();
    renderer = std::make_unique<sim::Renderer>(
        sim::makeScene(world.world_mesh_W, world.world_color, objects), sc.camera, sc.renderer);
    detector = detection::makeDetector(sc.detector, ctx);
  }
  // One frame from body pose (x_W, yaw) at t_s: render, detect, integrate, label. Returns the
  // detections.
  Detections frame(const Eigen::Vector3d& x_W, double yaw, double t_s = -1.0) {
    const Transformation T_W_C = poseFromXyzYaw(x_W, yaw) * sc.camera.T_B_C();
    const Frame f = renderer->render(T_W_C);
    const Detections d = detector->detect(f);
    map.integrate(f);
    map.label(d, f.camera, f.T_W_C, x_W, t_s);
    return d;
  }
  int labelled(bool frontier) const {
    int n = 0;
    for (const auto& v : map.labelledVoxels()) n += v.frontier == frontier;
    return n;
  }
};

// First frame: the person (6.2 m from the camera) is detected though it has no depth; the centre
// ray ends at the mapped space's frontier near the depth range, and the labelled map-frontier
// voxels around it store directions that point at the person.
TEST(ObjectTerm, FrontierVoxelsAreLabelledTowardAPersonBeyondTheDepthRange) {
  Pipeline p(farPersonCorridor());
  const Eigen::Vector3d x0(1.25, 1.25, 1.2);
  const Detections d = p.frame(x0, 0.0);
  ASSERT_EQ(d.size(), 1u);
  const Eigen::Vector3d cam = x0 + Eigen::Vector3d(p.sc.camera.offset_x_m, 0, 0);
  EXPECT_GT((p.person_W - cam).norm(), p.sc.camera.range_m + 1.0);
  EXPECT_EQ(p.labelled(false), 0) << "nothing of the person is mapped yet";
  int frontier = 0;
  for (const auto& v : p.map.labelledVoxels()) {
    ASSERT_TRUE(v.frontier);
    ++frontier;
    const double r = (v.center_W - cam).norm();
    EXPECT_GT(r, 2.0) << "near the depth range, not at the camera";
    EXPECT_LT(r, p.sc.camera.range_m + 0.5);
    EXPECT_LT(angleBetween(v.center_W - cam, p.person_W - cam), 12.0 * M_PI / 180)
        << "around the ray toward the person";
    mapping::VoxelLabel l;
    ASSERT_TRUE(p.map.voxelLabel(v.index, &l));
    EXPECT_LT(angleBetween(l.direction_W, p.person_W - x0), 12.0 * M_PI / 180)
        << "stored direction c_m - x(t_det) points at the person";
  }
  EXPECT_GE(frontier, 3);
}

// The colour detector reads the RGB image, which reaches past the depth range too: it finds the
// orange figure 6 m away, with no depth on its pixels.
TEST(ObjectTerm, TheColourDetectorSeesTheFarPersonToo) {
  scenarios::Scenario s = farPersonCorridor();
  s.detector.type = "color";
  Pipeline p(s);
  const Eigen::Vector3d x0(1.25, 1.25, 1.2);
  const Transformation T_W_C = poseFromXyzYaw(x0, 0.0) * s.camera.T_B_C();
  const Frame f = p.renderer->render(T_W_C);
  const Detections d = p.detector->detect(f);
  ASSERT_EQ(d.size(), 1u);
  Eigen::Vector2d uv;
  ASSERT_TRUE(f.camera.project(T_W_C.inverse() * p.person_W, &uv));
  EXPECT_TRUE(d[0].contains(uv.x(), uv.y()));
  EXPECT_EQ(f.depth_m.at(static_cast<int>(uv.x()), static_cast<int>(uv.y())), 0.f);
  EXPECT_GT(d[0].h, 30.0);  // 1.75 m at 6.2 m: ~60 px tall.
}

// A view facing the labelled frontier has g_obj > 0, and `ours` (beta = 3000) goes for it although
// another view sees more unknown space. The corridor is half of a 12.5 x 5 m hall (no interior
// walls); the drone has looked from its start through -60 ... +20 deg: the person's frontier lies
// down the mapped half (+x), the unmapped half of the hall to its left (+y). (A start-up clearing
// of 1.6 m lets the tree grow without a full turn in place first.)
TEST(ObjectTerm, OursPicksTheViewOfTheLabelledFrontierOverABetterVolumetricOne) {
  scenarios::Scenario s = farPersonCorridor();
  s.world.maze.rows = 2;
  s.world.maze.extra_openings = 1.0;  // Every interior wall removed: one hall.
  s.bounds_max_m = {12.5, 5.0, 2.5};
  Pipeline p(s);
  const Eigen::Vector3d x0(1.25, 1.25, 1.2);
  for (int deg = -60; deg <= 20; deg += 10) p.frame(x0, deg * M_PI / 180);
  p.frame(x0, 0.0);
  p.map.updateEsdf();
  ASSERT_GT(p.labelled(true), 0);
  const std::unique_ptr<planners::MapView> view = planners::makeSemanticMapView(p.map);
  planners::CachedMapView cache;
  cache.reset(view.get(), p.sc.bounds());
  cache.beginStep(view.get());
  planners::VisibilityCaster caster(p.sc.planner, p.sc.bounds(), p.map.voxelSize());
  // The labelled frontier lies near the depth range, just beyond the planner's range from x0: a
  // viewpoint a metre ahead facing +x sees it.
  caster.castPanorama(cache, x0 + Eigen::Vector3d(1.0, 0, 0));
  EXPECT_GT(caster.window(0.0).labelled_frontier, 0.0) << "facing +x sees the labelled frontier";
  EXPECT_EQ(caster.window(M_PI / 2).labelled_frontier, 0.0);
  EXPECT_GT(caster.window(M_PI / 2).unknown, caster.window(0.0).unknown)
      << "facing +y sees more unknown space";

  planners::PlannerContext ctx;
  ctx.config = p.sc.planner;
  ctx.config.clearing_radius_m = 1.6;
  ctx.bounds_W = p.sc.bounds();
  ctx.start_W = x0;
  int chose_object = 0, volumetric_chose_object = 0, gave_up_volume = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    ctx.seed = seed;
    planners::PlannerInput in;
    in.map = &p.map;
    in.current = {x0, 0.0};
    planners::RrtStarPlanner ours("ours", ctx);
    const planners::PlanResult r = ours.plan(in);
    ASSERT_EQ(r.status, planners::PlanStatus::kOk) << r.message;
    ASSERT_EQ(r.stats.action, "tree");
    chose_object += r.stats.best_gain_obj > 0;
    planners::PlannerContext vctx = ctx;
    vctx.config.params.at("ours").set("object_gain_factor", 0.0);
    planners::RrtStarPlanner volumetric("volumetric", vctx);
    const planners::PlanResult v = volumetric.plan(in);
    ASSERT_EQ(v.status, planners::PlanStatus::kOk) << v.message;
    volumetric_chose_object += v.stats.best_gain_obj > 0;
    if (r.stats.best_gain_obj > 0) {
      // The chosen node faces down the corridor; from there the best purely volumetric yaw may
      // see more unknown voxels (where the object's view is also the widest, it sees as many).
      const planners::Viewpoint goal = r.segment.waypoints.back();
      EXPECT_LT(std::abs(wrapAngle(goal.yaw_rad)), M_PI / 2) << "seed " << seed;
      caster.castPanorama(cache, goal.position);
      planners::VisCounts best_volumetric;
      caster.bestYaw(p.sc.planner.yaw_directions, 0.0, &best_volumetric);
      gave_up_volume += best_volumetric.unknown > r.stats.best_gain_expl;
    }
  }
  EXPECT_EQ(chose_object, 3);
  EXPECT_GE(gave_up_volume, 1) << "ours never chose a view with less unknown space than it had";
  EXPECT_LT(volumetric_chose_object, 3);
}

// Flying down the corridor: the frontier labels move forward with the map (Fig. 2) and are never
// lost; once the person is within depth range its surface carries the label, and it is found
// (>= n_vox labelled voxels in its ground-truth box) before the drone comes near it.
TEST(ObjectTerm, LabelsMoveForwardWithTheMapAndLandOnThePerson) {
  Pipeline p(farPersonCorridor());
  const AlignedBox gt = p.world.objects[0].gt_box_W;
  double last_front = 0.0;
  bool surface_seen = false;
  std::optional<double> found_at_x;
  for (double x = 1.25; x <= 5.0; x += 0.1) {
    p.frame(Eigen::Vector3d(x, 1.25, 1.2), 0.0);
    const int frontier = p.labelled(true), surface = p.labelled(false);
    ASSERT_GT(frontier + surface, 0) << "labels lost at x = " << x;
    double front = 0.0;
    for (const auto& v : p.map.labelledVoxels())
      if (v.frontier) front = std::max(front, v.center_W.x());
    if (frontier > 0 && !surface_seen) {
      EXPECT_GE(front, last_front - 0.25) << "frontier labels moved back at x = " << x;
      last_front = std::max(last_front, front);
    }
    surface_seen = surface_seen || surface > 0;
    if (!found_at_x && p.map.countLabelled(gt, 0) >= p.sc.found_min_voxels) found_at_x = x;
  }
  EXPECT_GT(last_front, 5.0) << "the frontier labels advanced toward the person";
  // Within depth range the person's own surface carries the label.
  int surface_in_box = 0;
  for (const auto& v : p.map.labelledVoxels())
    surface_in_box += !v.frontier && gt.contains(v.center_W);
  EXPECT_GE(surface_in_box, p.sc.found_min_voxels);
  // Found (>= n_vox labelled voxels in the box: frontier labels that reached it count too) from
  // about the depth range, still well away from the person.
  ASSERT_TRUE(found_at_x.has_value());
  EXPECT_GT(gt.min.x() - *found_at_x, 1.0);
  EXPECT_LT(gt.min.x() - *found_at_x, p.sc.camera.range_m + 0.5);
}

// ours_tracked's object hypotheses on the same flight: the person seen beyond the depth range is
// an open frontier-only hypothesis whose labels the tracker shows; once its surface holds n_vox
// labels in a person-sized box it is localized from the map alone (within a second of the ground
// truth's found), and none of its labels, frontier ones included, counts any more.
TEST(ObjectTerm, TrackedHypothesesFollowThePersonFromFirstSightToLocalized) {
  Pipeline p(farPersonCorridor());
  const AlignedBox gt = p.world.objects[0].gt_box_W;
  const std::unique_ptr<planners::MapView> view = planners::makeSemanticMapView(p.map);
  planners::ObjectTracker tracker(planners::ObjectTrackerConfig{}, p.sc.planner, p.sc.region());
  std::optional<double> found_at_t, localized_at_t;
  double t = 0.0;
  for (double x = 1.25; x <= 5.0; x += 0.1, t += 0.1) {
    p.frame(Eigen::Vector3d(x, 1.25, 1.2), 0.0, t);
    p.map.updateEsdf();
    if (!found_at_t && p.map.countLabelled(gt, 0) >= p.sc.found_min_voxels) found_at_t = t;
    const mapping::ObjectHypotheses h =
        mapping::buildHypotheses(p.map.labelledVoxels(), mapping::HypothesisConfig{});
    bool localized = false;
    for (const auto& x_h : h.hypotheses) localized |= x_h.localized;
    if (localized && !localized_at_t) localized_at_t = t;
    tracker.update(*view, planners::Viewpoint{Eigen::Vector3d(x, 1.25, 1.2), 0.0});
    if (t < 0.05) {
      // First sight: labels on the frontier only, one hypothesis, open (one detection: tentative
      // for ours_tracked until a second frame confirms it).
      ASSERT_EQ(h.hypotheses.size(), 1u);
      EXPECT_EQ(h.hypotheses[0].surface_voxels, 0);
      EXPECT_GT(h.hypotheses[0].frontier_voxels, 2);
      EXPECT_TRUE(h.hypotheses[0].open());
      EXPECT_DOUBLE_EQ(h.hypotheses[0].first_detection_s, 0.0);
      EXPECT_EQ(tracker.stats().tentative, 1);
    } else if (t > 0.15 && t < 0.25) {
      EXPECT_GT(tracker.stats().open_voxels, 2) << "confirmed by a second frame: it counts";
    }
  }
  ASSERT_TRUE(found_at_t.has_value());
  ASSERT_TRUE(localized_at_t.has_value());
  // The ground truth counts the frontier labels that happen to lie in the person's box before its
  // surface holds them; the map needs its surface: half a metre of flight later here.
  EXPECT_GE(*localized_at_t, *found_at_t - 0.05);
  EXPECT_LE(*localized_at_t, *found_at_t + 1.0);
  // Localized: its labels no longer count, though labelled frontier voxels remain in the map.
  EXPECT_EQ(tracker.stats().localized, 1);
  for (const mapping::LabelledVoxel& v : p.map.labelledVoxels())
    if ((v.center_W - p.person_W).norm() < 3.0) {
      EXPECT_EQ(tracker.view().label(v.index), 0);
    }
}

// A planner wrapper that checks every segment `ours` returns against the labelled surface voxels of
// the map at that moment (those of at least object_clearance_min_confidence): every point (5 cm
// apart) keeps object_clearance_m from them, or (a vehicle already inside the keep-out) moves no
// closer.
class CheckedOurs : public planners::Planner {
 public:
  explicit CheckedOurs(const planners::PlannerContext& c) : ours_("ours", c), config_(c.config) {}
  std::string name() const override { return "test_checked_ours"; }
  planners::PlanResult plan(const planners::PlannerInput& in) override {
    const planners::PlanResult r = ours_.plan(in);
    std::vector<Eigen::Vector3d> labelled;
    for (const auto& v : in.map->labelledVoxels())
      if (!v.frontier && v.confidence >= config_.object_clearance_min_confidence)
        labelled.push_back(v.center_W);
    if (!labelled.empty()) ++steps_with_labels;
    auto nearest = [&](const Eigen::Vector3d& q) {
      double d = 1e9;
      for (const auto& c : labelled) d = std::min(d, (c - q).norm());
      return d;
    };
    for (size_t i = 1; i < r.segment.waypoints.size(); ++i) {
      const Eigen::Vector3d a = r.segment.waypoints[i - 1].position;
      const Eigen::Vector3d b = r.segment.waypoints[i].position;
      double last = nearest(a);
      for (double s = 0.05; s <= 1.0 + 1e-9; s += 0.05 / std::max(0.05, (b - a).norm())) {
        const double d = nearest(a + std::min(1.0, s) * (b - a));
        if (d < config_.object_clearance_m - 1e-9 && d < last - 1e-3) ++violations;
        min_distance = std::min(min_distance, d);
        last = d;
      }
    }
    return r;
  }
  static inline int violations = 0, steps_with_labels = 0;
  static inline double min_distance = 1e9;

 private:
  planners::RrtStarPlanner ours_;
  planners::PlannerConfig config_;
};

// A wider corridor (3.5 m cells), the person by the side wall between the start and the unexplored
// end: the drone explores past it and keeps its distance from the person's labelled voxels.
TEST(ObjectTerm, ADroneSentPastAMappedPersonKeepsItsDistance) {
  planners::registerPlanner("test_checked_ours", [](const planners::PlannerContext& c) {
    return std::make_unique<CheckedOurs>(c);
  });
  scenarios::Scenario s = farPersonCorridor();
  s.world.maze.cell_m = 3.5;
  s.world.maze.cols = 4;
  s.bounds_max_m = {14.0, 3.5, 2.5};
  s.start_m = {1.5, 1.75, 1.2};
  s.objects[0].position_m = {6.5, 0.75, 0.0};
  s.mission_s = 150;
  const std::string dir =
      (fs::temp_directory_path() / ("ooe_object_term_" + std::to_string(::getpid()))).string();
  const TrialResult r = Trial(s, "test_checked_ours", 2).run(dir);
  fs::remove_all(dir);
  EXPECT_NE(r.status, TrialStatus::kCollided) << r.message;
  EXPECT_GT(CheckedOurs::steps_with_labels, 10) << "the person was mapped and labelled";
  EXPECT_EQ(CheckedOurs::violations, 0);
  EXPECT_GE(CheckedOurs::min_distance, s.planner.object_clearance_m - 0.2);
  ASSERT_TRUE(r.found_s[0].has_value());
  EXPECT_GT(r.final_coverage, 0.8) << "it went past the person and explored the far end";
}

// The default figure's hands reach 0.57 m from its axis, beyond what the 0.2 m map resolves of
// it: seen all round, its labelled voxels lie within a voxel or two of the axis. A point 0.8 m
// from the nearest of them (planner.object_clearance_m) can put the 0.4 m collision sphere into
// a hand; ours_tracked keeps localized_clearance_m (1.0 m) from the labels of a person whose box
// holds n_vox of them, and no point it calls traversable meets the figure's triangles. A 6 m wide
// hall, the person in its middle: the drone flies up to it, then round it at 2.4 m, facing it.
TEST(ObjectTerm, ALocalizedPersonsHandsStayOutOfTheCollisionSphere) {
  scenarios::Scenario s = farPersonCorridor();
  s.world.maze.cell_m = 6.0;
  s.world.maze.cols = 3;
  s.bounds_max_m = {18.0, 6.0, 2.5};
  s.objects[0].position_m = {9.0, 3.0, 0.0};
  Pipeline p(s);
  const Eigen::Vector3d axis(9.0, 3.0, 0.0);
  double t = 0.0;
  for (double x = 1.5; x <= 6.6; x += 0.2, t += 0.1) p.frame({x, 3.0, 1.2}, 0.0, t);
  for (double a = 180.0; a < 540.0; a += 10.0, t += 0.1) {
    const double r = a * M_PI / 180.0;
    p.frame(axis + Eigen::Vector3d(2.4 * std::cos(r), 2.4 * std::sin(r), 1.2), r + M_PI, t);
  }
  p.map.updateEsdf();
  const std::unique_ptr<planners::MapView> view = planners::makeSemanticMapView(p.map);
  const planners::PlannerConfig& pc = s.planner;
  const planners::Viewpoint here{axis + Eigen::Vector3d(-2.4, 0, 1.2), 0.0};
  planners::ObjectTracker tracker(planners::ObjectTrackerConfig{}, pc, s.region());
  tracker.update(*view, here);
  // Its box holds n_vox labels: the wider keep-out, localized or still looked at (ours_tracked
  // localizes at twice n_vox).
  int resolved = 0;
  for (const mapping::ObjectHypothesis& h : tracker.hypotheses().hypotheses)
    resolved += h.box_voxels >= planners::ObjectTrackerConfig{}.clearance_min_voxels;
  ASSERT_EQ(resolved, 1);
  planners::Traversability shared(pc, s.region(), here.position);
  planners::setKeepOutFromMap(pc, *view, &shared);
  planners::Traversability tracked(pc, s.region(), here.position);
  tracker.setKeepOut(pc, *view, &tracked);
  ASSERT_FALSE(shared.keepOut().empty());
  ASSERT_EQ(tracked.keepOut(), shared.keepOut());
  // Points all round the person from 0.6 to 1.6 m of its axis, from knee to head height.
  const sim::TriangleMesh& body = p.world.objects[0].mesh_W;
  int shared_hits = 0, tracked_free = 0, tracked_near = 0;
  double closest_tracked = 1e9;
  for (double z = 0.6; z <= 1.81; z += 0.2)
    for (double r = 0.6; r <= 1.61; r += 0.05)
      for (double a = 0.0; a < 360.0; a += 5.0) {
        const Eigen::Vector3d q = axis + Eigen::Vector3d(r * std::cos(a * M_PI / 180.0),
                                                         r * std::sin(a * M_PI / 180.0), z);
        // The distance to the body (its full mesh) only where a test needs it.
        const bool shared_free = shared.isTraversable(*view, q);
        const bool tracked_ok = tracked.isTraversable(*view, q);
        if (!shared_free && !tracked_ok) continue;
        const double d = worlds::distanceToMesh(body, q);
        if (shared_free && d < pc.collision_radius_m) ++shared_hits;
        if (!tracked_ok) continue;
        ++tracked_free;
        closest_tracked = std::min(closest_tracked, d);
        if (r <= 1.3) ++tracked_near;
      }
  EXPECT_GT(shared_hits, 0) << "0.8 m from the labels alone lets the sphere into the figure";
  EXPECT_GT(closest_tracked, pc.collision_radius_m);
  EXPECT_GT(tracked_free, 1000);
  // Still as close as the fairness checks need (0.9 m from the 1 m box: 1.4 m from the axis).
  EXPECT_GT(tracked_near, 0);
}

}  // namespace
}  // namespace ooe::runner
