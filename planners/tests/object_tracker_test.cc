// The object term of ours_tracked (object_tracker.h): which labels it shows, dismissal after good
// views, and the gain it gives the tree against the paper's eq. (4).

#include "ooe/planners/object_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ooe/common/status.h"
#include "ooe/planners/grid_map.h"
#include "ooe/planners/rrt_star_planner.h"

namespace ooe::planners {
namespace object_tracker_test {

constexpr double kPi = 3.14159265358979323846;

// A 10 x 6 x 3 m grid: free for x < 8 (floor below z = 0.2), unknown beyond. Object A (24 voxels,
// localized) at (4.2, 1.2, 1.0); object B (3 voxels) at (2.1, 4.1, 1.1); frontier label F1 at the
// free space's end pointing at A, F2 pointing into the unknown.
struct Room {
  DenseGridMap map{Eigen::Vector3d(0, 0, 0), Eigen::Vector3i(50, 30, 15), 0.2};
  AlignedBox bounds{Eigen::Vector3d(0.2, 0.2, 0.2), Eigen::Vector3d(9.8, 5.8, 2.8)};
  VoxelIndex a0, b0, f1, f2;
  // The grid's labels took one detection each: every object counts at once.
  static ObjectTrackerConfig config() {
    ObjectTrackerConfig c;
    c.hypotheses.confirmed_min_detections = 1;
    return c;
  }
  explicit Room(bool with_a = true, bool with_frontier = true) {
    map.fillBox({Eigen::Vector3d(0.2, 0.2, 0.2), Eigen::Vector3d(8.0, 5.8, 2.8)},
                VoxelClass::kFree);
    map.fillBox({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(8.0, 6, 0.2)}, VoxelClass::kOccupied);
    if (with_a) {
      const AlignedBox a{Eigen::Vector3d(4.0, 1.0, 0.4), Eigen::Vector3d(4.4, 1.4, 1.6)};
      map.fillBox(a, VoxelClass::kOccupied);
      labelBox(a);
      a0 = map.indexOf(Eigen::Vector3d(4.1, 1.1, 0.5));
    }
    const AlignedBox b{Eigen::Vector3d(2.0, 4.0, 0.8), Eigen::Vector3d(2.2, 4.2, 1.4)};
    map.fillBox(b, VoxelClass::kOccupied);
    labelBox(b);
    b0 = map.indexOf(Eigen::Vector3d(2.1, 4.1, 0.9));
    f1 = map.indexOf(Eigen::Vector3d(8.1, 1.1, 1.1));
    f2 = map.indexOf(Eigen::Vector3d(8.1, 4.5, 1.1));
    EXPECT_TRUE(map.isMapFrontier(f1));
    EXPECT_TRUE(map.isMapFrontier(f2));
    if (with_frontier) {
      map.setLabel(f1, 1, 0.8f, Eigen::Vector3d(4.2, 1.2, 1.0) - map.centerOf(f1));
      map.setLabel(f2, 1, 0.8f, Eigen::Vector3d(1, 0, 0));
    }
    map.updateEsdf();
  }
  void labelBox(const AlignedBox& box) {
    for (double z = box.min.z() + 0.1; z < box.max.z(); z += 0.2)
      for (double y = box.min.y() + 0.1; y < box.max.y(); y += 0.2)
        for (double x = box.min.x() + 0.1; x < box.max.x(); x += 0.2)
          map.setLabel(map.indexOf(Eigen::Vector3d(x, y, z)), 1, 0.8f);
  }
};

TEST(ObjectTracker, ShowsOnlyTheLabelsOfObjectsNotYetLocalized) {
  Room room;
  ObjectTracker tracker(Room::config(), PlannerConfig{}, room.bounds);
  tracker.update(room.map, Viewpoint{Eigen::Vector3d(1, 1, 1.2), 0.0});
  EXPECT_EQ(tracker.stats().hypotheses, 3);  // A with F1, B, F2.
  EXPECT_EQ(tracker.stats().localized, 1);
  EXPECT_EQ(tracker.stats().open, 2);
  EXPECT_EQ(tracker.stats().open_voxels, 4);  // B's 3 and F2.
  const MapView& view = tracker.view();
  EXPECT_EQ(view.label(room.a0), 0);  // Localized.
  EXPECT_EQ(view.label(room.f1), 0);  // Points at A.
  EXPECT_EQ(view.label(room.b0), 1);  // Partly seen.
  EXPECT_EQ(view.label(room.f2), 1);  // Seen beyond the map.
  // Everything else is the map's.
  EXPECT_EQ(view.voxelClass(room.a0), VoxelClass::kOccupied);
  EXPECT_TRUE(view.isMapFrontier(room.f2));
  EXPECT_EQ(view.labelledSurfaceVoxels(0.0).size(), room.map.labelledSurfaceVoxels(0.0).size());
}

TEST(ObjectTracker, GoodViewsWithoutGrowthDismissAnObjectAndAnewLabelReopensIt) {
  Room room;
  ObjectTrackerConfig config = Room::config();
  config.dismiss_after_views = 3;
  ObjectTracker tracker(config, PlannerConfig{}, room.bounds);
  const Viewpoint facing{Eigen::Vector3d(2.1, 2.0, 1.1), 0.5 * kPi};  // B 2.1 m ahead.
  const Viewpoint away{Eigen::Vector3d(2.1, 2.0, 1.1), -0.5 * kPi};
  for (int k = 0; k < 10; ++k) tracker.update(room.map, away);
  EXPECT_EQ(tracker.view().label(room.b0), 1);  // Not seen: stays open.
  for (int k = 1; k <= 3; ++k) {
    tracker.update(room.map, facing);
    EXPECT_EQ(tracker.view().label(room.b0), k < 3 ? 1 : 0) << k;
  }
  EXPECT_EQ(tracker.stats().dismissed, 1);
  EXPECT_EQ(tracker.view().label(room.f2), 1);  // 6.5 m away: never a good view from here.
  // A wall between the vehicle and B: no good view.
  Room walled;
  walled.map.fillBox({Eigen::Vector3d(1.0, 3.0, 0.2), Eigen::Vector3d(3.2, 3.2, 2.8)},
                     VoxelClass::kOccupied);
  ObjectTracker blind(config, PlannerConfig{}, room.bounds);
  for (int k = 0; k < 5; ++k) blind.update(walled.map, facing);
  EXPECT_EQ(blind.view().label(walled.b0), 1);
  // B grows by one voxel: open again, and three more good views dismiss it again.
  const VoxelIndex extra = room.map.indexOf(Eigen::Vector3d(2.1, 4.1, 1.5));
  room.map.setClass(extra, VoxelClass::kOccupied);
  room.map.setLabel(extra, 1, 0.8f);
  room.map.updateEsdf();
  tracker.update(room.map, facing);
  EXPECT_EQ(tracker.view().label(room.b0), 1);
  tracker.update(room.map, facing);
  tracker.update(room.map, facing);
  EXPECT_EQ(tracker.view().label(room.b0), 0);
  // 0: never dismissed.
  config.dismiss_after_views = 0;
  ObjectTracker never(config, PlannerConfig{}, room.bounds);
  for (int k = 0; k < 10; ++k) never.update(room.map, facing);
  EXPECT_EQ(never.view().label(room.b0), 1);
}

// A body's labels (2 x 6, x = 4.1) and those the same detections left on a wall 0.4 m behind it
// (2 x 6, x = 4.5): the found test's 1.0 m box centred on the body holds all 24, so the shared
// hypotheses call it localized; the found test's box around the person's true position would
// not hold the wall's. ours_tracked needs n_vox in a box 0.6 m wide, which holds no more than a
// box centred within a voxel of it: it goes on looking, and keeps localized_clearance_m from the
// labels meanwhile. A second column of the body's labels localizes it.
TEST(ObjectTracker, LocalizesWhereNVoxLabelsLieInABoxAVoxelNarrowerThanTheFoundTests) {
  Room room(/*with_a=*/false, /*with_frontier=*/false);
  const AlignedBox body{Eigen::Vector3d(4.0, 1.0, 0.4), Eigen::Vector3d(4.2, 1.4, 1.6)};
  const AlignedBox wall{Eigen::Vector3d(4.4, 1.0, 0.4), Eigen::Vector3d(4.6, 1.4, 1.6)};
  for (const AlignedBox& b : {body, wall}) {
    room.map.fillBox(b, VoxelClass::kOccupied);
    room.labelBox(b);
  }
  room.map.updateEsdf();
  const VoxelIndex on_body = room.map.indexOf(Eigen::Vector3d(4.1, 1.1, 0.9));
  const auto shared = mapping::buildHypotheses(room.map.labelledVoxels(), {});
  ASSERT_EQ(shared.hypotheses.size(), 2u);  // Body and wall; B.
  EXPECT_TRUE(shared.hypotheses[0].localized);
  EXPECT_EQ(shared.hypotheses[0].box_voxels, 24);
  ObjectTrackerConfig config;
  config.hypotheses.confirmed_min_detections = 1;
  const PlannerConfig pc;
  ObjectTracker tracker(config, pc, room.bounds);
  const Viewpoint away{Eigen::Vector3d(1, 1, 1.2), kPi};  // Out of view: no dismissal.
  tracker.update(room.map, away);
  EXPECT_EQ(tracker.stats().localized, 0);
  EXPECT_EQ(tracker.hypotheses().hypotheses[0].box_voxels, 12);
  EXPECT_EQ(tracker.view().label(on_body), 1) << "still open for ours_tracked";
  Traversability t(pc, room.bounds, away.position);
  tracker.setKeepOut(pc, room.map, &t);
  const Eigen::Vector3d by_body(4.1 - 0.9, 1.2, 0.9);  // 0.9 m from the body's labels.
  EXPECT_FALSE(t.isTraversable(room.map, by_body)) << "1.0 m from a body the map resolves";
  EXPECT_TRUE(t.isTraversable(room.map, by_body - Eigen::Vector3d(0.2, 0, 0)));
  const AlignedBox front{Eigen::Vector3d(3.8, 1.0, 0.4), Eigen::Vector3d(4.0, 1.4, 1.6)};
  room.map.fillBox(front, VoxelClass::kOccupied);
  room.labelBox(front);
  room.map.updateEsdf();
  tracker.update(room.map, away);
  EXPECT_EQ(tracker.stats().localized, 1);
  EXPECT_EQ(tracker.view().label(on_body), 0);
}

TEST(ObjectTracker, UnconfirmedAfterDetections) {
  Room room;
  ObjectTrackerConfig config = Room::config();
  config.hypotheses.unconfirmed_after_detections = 1;  // Every voxel here took one detection.
  ObjectTracker tracker(config, PlannerConfig{}, room.bounds);
  tracker.update(room.map, Viewpoint{Eigen::Vector3d(1, 1, 1.2), 0.0});
  EXPECT_EQ(tracker.stats().unconfirmed, 2);
  EXPECT_EQ(tracker.stats().open, 0);
  EXPECT_EQ(tracker.view().label(room.b0), 0);
  // The default: one detection is a ghost, not yet an object.
  ObjectTracker ghosts(ObjectTrackerConfig{}, PlannerConfig{}, room.bounds);
  ghosts.update(room.map, Viewpoint{Eigen::Vector3d(1, 1, 1.2), 0.0});
  EXPECT_EQ(ghosts.stats().tentative, 2);
  EXPECT_EQ(ghosts.stats().open, 0);
}

TEST(ObjectTracker, LabelsOutsideTheRegionAreLeftOut) {
  Room room(/*with_a=*/false, /*with_frontier=*/false);
  // The camera's reach over the ceiling ends below B (z from 0.8 to 1.4).
  PlannerConfig planner;
  planner.ceiling_m = 0.1;
  planner.camera_range_m = 1.0;  // Reach 0.1 + tan(25 deg) = 0.57 m: below B.
  ObjectTracker tracker(Room::config(), planner, room.bounds);
  tracker.update(room.map, Viewpoint{Eigen::Vector3d(1, 1, 1.2), 0.0});
  EXPECT_EQ(tracker.stats().outside_voxels, 3);
  EXPECT_EQ(tracker.stats().open, 0);
  ObjectTracker high(Room::config(), PlannerConfig{}, room.bounds);
  high.update(room.map, Viewpoint{Eigen::Vector3d(1, 1, 1.2), 0.0});
  EXPECT_EQ(high.stats().outside_voxels, 0);
  EXPECT_EQ(high.stats().open, 1);
}

// The tree's g_obj: eq. (4) counts labelled map-frontier voxels only, so a partly seen object with
// no frontier label adds nothing; ours_tracked counts its surface labels.
TEST(ObjectTracker, OursTrackedCountsPartlySeenObjectsWhereEq4CountsNothing) {
  Room room(/*with_a=*/false, /*with_frontier=*/false);
  PlannerContext c;
  c.bounds_W = room.bounds;
  c.start_W = Eigen::Vector3d(2.1, 2.0, 1.1);
  c.seed = 5;
  c.config.esdf_margin_m = 0.1;
  c.config.params.at("ours_tracked").set("confirmed_min_detections", 1);
  PlannerInput in;
  in.view = &room.map;
  in.current = Viewpoint{c.start_W, 0.0};
  double max_obj[2] = {0, 0};
  const char* names[2] = {"ours", "ours_tracked"};
  for (int k = 0; k < 2; ++k) {
    std::unique_ptr<Planner> p = makePlanner(names[k], c);
    auto* rrt = dynamic_cast<RrtStarPlanner*>(p.get());
    ASSERT_NE(rrt, nullptr);
    const PlanResult r = p->plan(in);
    EXPECT_EQ(r.status, PlanStatus::kOk) << r.message;
    for (const TreeNodeInfo& n : rrt->tree()) max_obj[k] = std::max(max_obj[k], n.gain_obj);
    EXPECT_EQ(rrt->tracker() != nullptr, k == 1);
  }
  EXPECT_EQ(max_obj[0], 0.0);
  EXPECT_GT(max_obj[1], 0.0);
  EXPECT_LE(max_obj[1], 3.0);  // B's three voxels at most.
}

// An open object 6 m behind the vehicle, beyond what the tree's views reach: ours_tracked flies
// toward its labels through the free space seen (action "object"); with beta = 0 it does not.
TEST(ObjectTracker, OursTrackedFliesToAnOpenObjectOutOfTheTreesView) {
  Room room(/*with_a=*/false, /*with_frontier=*/false);
  PlannerContext c;
  c.bounds_W = room.bounds;
  c.start_W = Eigen::Vector3d(7.5, 1.0, 1.1);
  c.seed = 3;
  c.config.esdf_margin_m = 0.1;
  c.config.params.at("ours").set("samples_per_step",
                                 5);  // A small tree: its views stay near the vehicle.
  c.config.params.at("ours_tracked").set("confirmed_min_detections", 1);
  // B has surface labels: the default ("frontier") flies only to objects seen beyond the map.
  EXPECT_NE(makePlanner("ours_tracked", c)
                ->plan(PlannerInput{nullptr, &room.map, Viewpoint{c.start_W, 0.0}, 0.0})
                .stats.action,
            "object");
  c.config.params.at("ours_tracked").set("object_search", std::string("all"));
  PlannerInput in;
  in.view = &room.map;
  in.current = Viewpoint{c.start_W, 0.0};
  std::unique_ptr<Planner> p = makePlanner("ours_tracked", c);
  const PlanResult r = p->plan(in);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
  EXPECT_EQ(r.stats.action, "object") << r.message;
  EXPECT_GT(r.stats.best_gain_obj, 0.0);
  ASSERT_GE(r.segment.waypoints.size(), 2u);
  const Eigen::Vector3d b(2.1, 4.1, 1.1);
  EXPECT_LT((r.segment.waypoints.back().position - b).norm(),
            (c.start_W - b).norm() - 2.0);  // Much closer to B.
  c.config.params.at("ours").set("object_gain_factor", 0.0);
  std::unique_ptr<Planner> v = makePlanner("ours_tracked", c);
  EXPECT_NE(v->plan(in).stats.action, "object");
}

// The keep-out: localized_clearance_m (1.0 m) from the labels of a localized object (A),
// planner.object_clearance_m (0.8 m) from the others (B); 0 leaves the shared keep-out alone.
TEST(ObjectTracker, KeepsMoreFromALocalizedObjectsLabels) {
  Room room;
  const PlannerConfig pc;
  ObjectTracker tracker(Room::config(), pc, room.bounds);
  tracker.update(room.map, Viewpoint{Eigen::Vector3d(1, 1, 1.2), 0.0});
  ASSERT_EQ(tracker.stats().localized, 1);
  Traversability t(pc, room.bounds, Eigen::Vector3d(1, 1, 1.2));
  tracker.setKeepOut(pc, room.map, &t);
  ASSERT_EQ(t.keepOut().size(), room.map.labelledSurfaceVoxels(0.5).size());
  // 0.9 m beside A's +x face (its labels' centres at x <= 4.3) and B's -x face (x >= 2.1).
  const Eigen::Vector3d by_a(4.3 + 0.9, 1.2, 1.1), by_b(2.1 - 0.9, 4.1, 1.1);
  EXPECT_FALSE(t.isTraversable(room.map, by_a));
  EXPECT_TRUE(t.isTraversable(room.map, by_b));
  EXPECT_TRUE(t.isTraversable(room.map, by_a + Eigen::Vector3d(0.2, 0, 0)));  // 1.1 m.
  ObjectTrackerConfig off = Room::config();
  off.localized_clearance_m = 0.0;
  ObjectTracker shared(off, pc, room.bounds);
  shared.update(room.map, Viewpoint{Eigen::Vector3d(1, 1, 1.2), 0.0});
  Traversability t0(pc, room.bounds, Eigen::Vector3d(1, 1, 1.2));
  shared.setKeepOut(pc, room.map, &t0);
  EXPECT_TRUE(t0.keepOutExtra().empty());
  EXPECT_TRUE(t0.isTraversable(room.map, by_a));
  std::string why;
  off.localized_clearance_m = -0.1;
  EXPECT_FALSE(off.isValid(&why));
  EXPECT_NE(why.find("localized_clearance_m"), std::string::npos) << why;
}

// min_gain_voxels: a room mapped but for a pocket of 4 unknown voxels. The paper's tree (0) flies
// to see them; with the default 20 no node is worth a step and the planner turns to its dead-end
// policy (a rotation first), as it does in a room with nothing left.
TEST(ObjectTracker, NodesSeeingFewerThanMinGainVoxelsAreWorthNothing) {
  DenseGridMap map{Eigen::Vector3d(0, 0, 0), Eigen::Vector3i(50, 30, 15), 0.2};
  map.fillBox({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 6, 3)}, VoxelClass::kFree);
  map.fillBox({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 6, 0.2)}, VoxelClass::kOccupied);
  const AlignedBox pocket{Eigen::Vector3d(5.0, 3.0, 1.0), Eigen::Vector3d(5.4, 3.4, 1.2)};
  map.fillBox(pocket, VoxelClass::kUnknown);
  map.updateEsdf();
  PlannerContext c;
  c.bounds_W = AlignedBox{Eigen::Vector3d(0.2, 0.2, 0.2), Eigen::Vector3d(9.8, 5.8, 2.8)};
  c.start_W = Eigen::Vector3d(2.0, 1.5, 1.1);
  c.seed = 5;
  c.config.esdf_margin_m = 0.1;
  const PlannerInput in{nullptr, &map, Viewpoint{c.start_W, 0.0}, 0.0};
  EXPECT_DOUBLE_EQ(ObjectTrackerConfig{}.min_gain_voxels, 20.0);
  c.config.params.at("ours_tracked").set("min_gain_voxels", 0.0);
  const PlanResult paper = makePlanner("ours_tracked", c)->plan(in);
  ASSERT_EQ(paper.status, PlanStatus::kOk) << paper.message;
  EXPECT_EQ(paper.stats.action, "tree");
  EXPECT_GT(paper.stats.best_gain_expl, 0.0);
  EXPECT_LT(paper.stats.best_gain_expl, 20.0);  // The pocket, seen by sampled rays.
  c.config.params.at("ours_tracked").set("min_gain_voxels", 20.0);
  const PlanResult thresholded = makePlanner("ours_tracked", c)->plan(in);
  ASSERT_EQ(thresholded.status, PlanStatus::kOk) << thresholded.message;
  EXPECT_EQ(thresholded.stats.action, "rotate");
  ObjectTrackerConfig bad;
  bad.min_gain_voxels = -1.0;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_NE(why.find("min_gain_voxels"), std::string::npos) << why;
}

TEST(ObjectTracker, RegisteredWithItsOwnSection) {
  const std::vector<std::string> names = plannerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "ours_tracked"), names.end());
  PlannerConfig config;
  ASSERT_TRUE(config.params.count("ours_tracked"));
  const ObjectTrackerConfig tc = objectTrackerConfig(config.params.at("ours_tracked"));
  EXPECT_EQ(tc.dismiss_after_views, ObjectTrackerConfig{}.dismiss_after_views);
  EXPECT_EQ(tc.hypotheses.localized_min_voxels, 20);
  EXPECT_DOUBLE_EQ(tc.hypotheses.localized_box_xy_m, 0.6);
  EXPECT_EQ(tc.hypotheses.localized_min_surface_voxels, 10);
  EXPECT_EQ(mapping::HypothesisConfig{}.localized_min_surface_voxels, 0);  // The found test's.
  EXPECT_DOUBLE_EQ(tc.localized_clearance_m, 1.0);
  std::string why;
  config.params.at("ours_tracked").set("view_distance_m", -1.0);
  EXPECT_FALSE(config.isValid(&why));
  EXPECT_NE(why.find("view_distance_m"), std::string::npos) << why;
  // ours is the paper's: unchanged by the section.
  EXPECT_TRUE(PlannerConfig{}.isValid(&why));
}

// ours_tracked's map preset turns the label hygiene on from its own section; ours keeps the paper's
// Algorithm 1.
TEST(ObjectTracker, ItsMapPresetSetsTheLabelHygiene) {
  PlannerConfig config;
  const mapping::MapConfig paper;
  const mapping::MapConfig ours = mapConfigFor("ours", config, paper);
  EXPECT_FALSE(ours.label_in_region);
  EXPECT_EQ(ours.wavefront_seed_pixels, 1);
  EXPECT_FALSE(ours.wavefront_depth_gate);
  EXPECT_FALSE(ours.frontier_projection_along_ray);
  const mapping::MapConfig tracked = mapConfigFor("ours_tracked", config, paper);
  EXPECT_TRUE(tracked.label_in_region);
  EXPECT_EQ(tracked.wavefront_seed_pixels, 5);
  EXPECT_TRUE(tracked.wavefront_depth_gate);
  EXPECT_TRUE(tracked.frontier_projection_along_ray);
  config.params.at("ours_tracked").set("label_in_region", false);
  config.params.at("ours_tracked").set("wavefront_seed_pixels", 1);
  config.params.at("ours_tracked").set("wavefront_depth_gate", false);
  config.params.at("ours_tracked").set("frontier_projection_along_ray", false);
  EXPECT_FALSE(mapConfigFor("ours_tracked", config, paper).label_in_region);
  EXPECT_EQ(mapConfigFor("ours_tracked", config, paper).wavefront_seed_pixels, 1);
  EXPECT_FALSE(mapConfigFor("ours_tracked", config, paper).wavefront_depth_gate);
  EXPECT_FALSE(mapConfigFor("ours_tracked", config, paper).frontier_projection_along_ray);
  EXPECT_THROW(mapConfigFor("no_such_planner", config, paper), InputError);
}

}  // namespace object_tracker_test
}  // namespace ooe::planners
