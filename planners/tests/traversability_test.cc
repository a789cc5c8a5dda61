#include "ooe/planners/traversability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ooe/planners/grid_map.h"

namespace ooe::planners {
namespace {

// A free 10 x 10 x 3 m room (bounds), one occupied voxel at (5.1, 5.1, 1.3).
struct Room {
  DenseGridMap map{Eigen::Vector3d(0, 0, 0), Eigen::Vector3i(50, 50, 15), 0.2};
  AlignedBox bounds{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 10, 3)};
  Eigen::Vector3d obstacle{5.1, 5.1, 1.3};
  Room() {
    map.fillBox(bounds, VoxelClass::kFree);
    map.setClass(map.indexOf(obstacle), VoxelClass::kOccupied);
    map.updateEsdf();
  }
};

TEST(Traversability, RejectsSegmentsThroughOrNearOccupiedVoxels) {
  Room r;
  PlannerConfig c;
  Traversability t(c, r.bounds, Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d dx(1.5, 0, 0);
  // Through the voxel.
  EXPECT_FALSE(t.isSegmentTraversable(r.map, r.obstacle - dx, r.obstacle + dx));
  // Passing 0.3 m from its centre (< 0.4 m collision radius).
  const Eigen::Vector3d off(0, 0.3, 0);
  EXPECT_FALSE(t.isSegmentTraversable(r.map, r.obstacle + off - dx, r.obstacle + off + dx));
  // Passing 0.8 m away: clear.
  const Eigen::Vector3d far(0, 0.8, 0);
  EXPECT_TRUE(t.isSegmentTraversable(r.map, r.obstacle + far - dx, r.obstacle + far + dx));
  // The first blocked point is reported where the clearance ends (collision radius + ESDF margin
  // before the centre, within the probes' and voxels' granularity).
  const double f = t.firstBlocked(r.map, r.obstacle - dx, r.obstacle + dx);
  EXPECT_NEAR(f * 3.0, 1.5 - (c.collision_radius_m + c.esdf_margin_m), 0.25);
}

TEST(Traversability, CeilingFloorBoundsAndUnobservedSpace) {
  Room r;
  PlannerConfig c;
  const Eigen::Vector3d start(2, 2, 1);
  Traversability t(c, r.bounds, start);
  EXPECT_TRUE(t.isTraversable(r.map, Eigen::Vector3d(2, 2, 2.2)));
  EXPECT_FALSE(t.isTraversable(r.map, Eigen::Vector3d(2, 2, 2.3)));  // Above the 2.25 m ceiling.
  EXPECT_FALSE(
      t.isSegmentTraversable(r.map, Eigen::Vector3d(2, 2, 1.5), Eigen::Vector3d(2, 2, 2.6)));
  EXPECT_FALSE(t.isTraversable(r.map, Eigen::Vector3d(2, 2, 0.4)));   // Below floor_m.
  EXPECT_FALSE(t.isTraversable(r.map, Eigen::Vector3d(10.5, 2, 1)));  // Outside the bounds.
  // Unobserved: blocked, except within the clearing radius of the start.
  DenseGridMap unknown(Eigen::Vector3d(0, 0, 0), Eigen::Vector3i(50, 50, 15), 0.2);
  EXPECT_TRUE(t.isTraversable(unknown, start + Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_FALSE(t.isTraversable(unknown, start + Eigen::Vector3d(1.0, 0, 0)));
  EXPECT_FALSE(t.isSegmentTraversable(unknown, start, start + Eigen::Vector3d(1.5, 0, 0)));
}

TEST(Traversability, AVehicleInsideTheMarginCanEscapeButNotGoCloser) {
  Room r;
  PlannerConfig c;
  Traversability t(c, r.bounds, Eigen::Vector3d(1, 1, 1));
  const double bare = c.collision_radius_m, full = c.collision_radius_m + c.esdf_margin_m;
  // Between the bare radius and the margin, 1.3 m level with the obstacle voxel, on its +x side.
  const Eigen::Vector3d a = r.obstacle + Eigen::Vector3d(0.5 * (bare + full) + 0.1, 0, 0);
  ASSERT_FALSE(t.isTraversable(r.map, a));
  // Away from the obstacle (+x): allowed, and the rest of the segment is checked normally.
  EXPECT_TRUE(t.isSegmentTraversable(r.map, a, a + Eigen::Vector3d(1.5, 0, 0)));
  // Towards it (clearance falls): blocked at once.
  EXPECT_FALSE(t.isSegmentTraversable(r.map, a, a - Eigen::Vector3d(0.3, 0, 0)));
  EXPECT_LT(t.firstBlocked(r.map, a, a - Eigen::Vector3d(0.3, 0, 0)), 0.2);
  // A segment too short to leave the margin is no escape.
  EXPECT_FALSE(t.isSegmentTraversable(r.map, a, a + Eigen::Vector3d(0.05, 0, 0)));
  // Away from it but ending beyond a second obstacle: still blocked there.
  DenseGridMap two = r.map;
  two.setClass(two.indexOf(a + Eigen::Vector3d(1.2, 0, 0)), VoxelClass::kOccupied);
  two.updateEsdf();
  EXPECT_FALSE(t.isSegmentTraversable(two, a, a + Eigen::Vector3d(1.5, 0, 0)));
  // Inside the bare collision radius: no escape (the vehicle would already touch it).
  const Eigen::Vector3d touching = r.obstacle + Eigen::Vector3d(0.3, 0, 0);
  EXPECT_FALSE(t.isSegmentTraversable(r.map, touching, touching + Eigen::Vector3d(1.5, 0, 0)));
}

TEST(SegmentTime, TrapezoidTriangleAndYaw) {
  PlannerConfig c;                                    // v = 1, a = 1, yaw rate 1.6.
  EXPECT_NEAR(segmentTime(c, 2.0, 0.0), 3.0, 1e-12);  // 1 s up, 1 m cruise, 1 s down.
  EXPECT_NEAR(segmentTime(c, 0.5, 0.0), 2.0 * std::sqrt(0.5), 1e-12);  // Never reaches v_max.
  EXPECT_NEAR(segmentTime(c, 0.0, 3.2), 2.0, 1e-12);                   // Rotation only.
  EXPECT_NEAR(segmentTime(c, 2.0, 1.6), 3.0, 1e-12);                   // Turned while flying.
}

// Keep-out (object_clearance_m): a person mapped as a column of labelled voxels. A segment passing
// 0.8 m from it is clear of the ESDF margin (0.6 m) but not of the 1.0 m kept from labelled voxels;
// the same column unlabelled is passed. A vehicle already inside the keep-out may move away (not
// closer); with object_clearance_m = 0 labels change nothing.
TEST(Traversability, KeepsClearOfLabelledObjects) {
  Room r;
  for (double z = 0.3; z < 1.8; z += 0.2)
    r.map.setClass(r.map.indexOf({5.1, 5.1, z}), VoxelClass::kOccupied);
  r.map.updateEsdf();
  PlannerConfig c;
  c.object_clearance_m = 1.0;  // This test's geometry.
  Traversability t(c, r.bounds, Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d a(3.5, 5.9, 1.2), b(6.7, 5.9, 1.2);  // 0.8 m from the column's axis.
  EXPECT_TRUE(t.isSegmentTraversable(r.map, a, b)) << "unlabelled: only the ESDF margin";
  for (double z = 0.3; z < 1.8; z += 0.2) r.map.setLabel(r.map.indexOf({5.1, 5.1, z}), 1);
  ASSERT_EQ(r.map.labelledSurfaceVoxels(c.object_clearance_min_confidence).size(), 8u);
  std::vector<Eigen::Vector3d> centres;
  for (const VoxelIndex& v : r.map.labelledSurfaceVoxels(c.object_clearance_min_confidence))
    centres.push_back(r.map.centerOf(v));
  // A low-confidence label (a stray false positive) is not kept clear of.
  r.map.setLabel(r.map.indexOf({5.1, 8.1, 1.3}), 1, 0.3f);
  r.map.setClass(r.map.indexOf({5.1, 8.1, 1.3}), VoxelClass::kOccupied);
  EXPECT_EQ(r.map.labelledSurfaceVoxels(c.object_clearance_min_confidence).size(), 8u);
  EXPECT_EQ(r.map.labelledSurfaceVoxels(0.0).size(), 9u);
  t.setKeepOut(centres);
  EXPECT_FALSE(t.isSegmentTraversable(r.map, a, b));
  EXPECT_NEAR(t.keepOutDistance({5.9, 5.1, 1.3}), 0.8, 1e-9);
  EXPECT_TRUE(std::isinf(t.keepOutDistance({7.0, 5.1, 1.3})));
  // 1.1 m away: clear of both.
  EXPECT_TRUE(t.isSegmentTraversable(r.map, {3.5, 6.2, 1.2}, {6.7, 6.2, 1.2}));
  // Inside the keep-out (0.8 m): away is allowed, closer is not.
  const Eigen::Vector3d inside(5.9, 5.1, 1.3);
  EXPECT_FALSE(t.isTraversable(r.map, inside));
  EXPECT_TRUE(t.isSegmentTraversable(r.map, inside, inside + Eigen::Vector3d(1.2, 0, 0)));
  EXPECT_FALSE(t.isSegmentTraversable(r.map, inside, inside + Eigen::Vector3d(-0.1, 1.0, 0)));
  // Off: labels do not matter.
  PlannerConfig off = c;
  off.object_clearance_m = 0;
  Traversability t0(off, r.bounds, Eigen::Vector3d(1, 1, 1));
  t0.setKeepOut(centres);
  EXPECT_TRUE(t0.isSegmentTraversable(r.map, a, b));
}

// Per-centre extra clearance (a localized object's labels, object_tracker.h): 0.8 m from every
// labelled voxel, 1.0 m from those given 0.2 m more. keepOutDistance() reads the distance less the
// extra; a vehicle inside the larger keep-out may still move away, not closer; all-zero extras are
// the shared keep-out.
TEST(Traversability, KeepsMoreFromCentresGivenExtraClearance) {
  Room r;
  r.map.updateEsdf();
  PlannerConfig c;  // object_clearance_m = 0.8.
  Traversability t(c, r.bounds, Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d found(5.1, 5.1, 1.1), other(5.1, 8.1, 1.1);
  t.setKeepOut({found, other}, {0.2, 0.0});
  ASSERT_EQ(t.keepOutExtra().size(), 2u);
  // 0.9 m from each: inside the found one's 1.0 m, outside the other's 0.8 m.
  EXPECT_FALSE(t.isTraversable(r.map, found + Eigen::Vector3d(0.9, 0, 0)));
  EXPECT_TRUE(t.isTraversable(r.map, other + Eigen::Vector3d(0.9, 0, 0)));
  EXPECT_TRUE(t.isTraversable(r.map, found + Eigen::Vector3d(1.05, 0, 0)));
  EXPECT_NEAR(t.keepOutDistance(found + Eigen::Vector3d(0.9, 0, 0)), 0.7, 1e-9);
  EXPECT_TRUE(std::isinf(t.keepOutDistance(found + Eigen::Vector3d(1.05, 0, 0))));
  // A segment 0.9 m from the found one's centre is blocked, from the other's not.
  EXPECT_FALSE(t.isSegmentTraversable(r.map, {3.5, 6.0, 1.1}, {6.7, 6.0, 1.1}));
  EXPECT_TRUE(t.isSegmentTraversable(r.map, {3.5, 7.2, 1.1}, {6.7, 7.2, 1.1}));
  // Inside the larger keep-out: away is allowed (the escape reaches 1.0 m), closer is not.
  const Eigen::Vector3d inside = found + Eigen::Vector3d(0.9, 0, 0);
  EXPECT_TRUE(t.isSegmentTraversable(r.map, inside, inside + Eigen::Vector3d(0.6, 0, 0)));
  EXPECT_FALSE(t.isSegmentTraversable(r.map, inside, inside + Eigen::Vector3d(-0.1, 0.3, 0)));
  // Released (a search that found no goal clear of the keep-out): the found one's centre stays,
  // at the shared 0.8 m; the other (perhaps a false label on a wall) goes.
  const std::vector<Eigen::Vector3d> released = t.releasedKeepOut();
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0], found);
  Traversability r2(c, r.bounds, Eigen::Vector3d(1, 1, 1));
  r2.setKeepOut(released);
  EXPECT_FALSE(r2.isTraversable(r.map, found + Eigen::Vector3d(0.7, 0, 0)));
  EXPECT_TRUE(r2.isTraversable(r.map, found + Eigen::Vector3d(0.9, 0, 0)));
  EXPECT_TRUE(r2.isTraversable(r.map, other + Eigen::Vector3d(0.3, 0, 0)));
  // All-zero extras: the shared keep-out, and none are kept.
  t.setKeepOut({found, other}, {0.0, 0.0});
  EXPECT_TRUE(t.releasedKeepOut().empty());
  EXPECT_TRUE(t.keepOutExtra().empty());
  EXPECT_TRUE(t.isTraversable(r.map, found + Eigen::Vector3d(0.9, 0, 0)));
  EXPECT_NEAR(t.keepOutDistance(found + Eigen::Vector3d(0.7, 0, 0)), 0.7, 1e-9);
}

// The way flown (setTrail): a 2 m passage along x whose walls' voxel centres lie at y = 6.3 and
// 7.5, so its middle (y = 7.0) reads 0.5 m of clearance between the voxel centres at y = 6.9
// (0.6 m) and 7.1 (0.4 m): over the 0.4 m collision radius, under the 0.6 m it needs with the
// 0.2 m margin. On the trail it is traversable where it reads over the trail's clearance, only
// within the trail's radius and only clear of the keep-out.
TEST(Traversability, TrustsTheWayFlownThroughAPassageNarrowerThanTheMargin) {
  Room r;
  r.map.fillBox({Eigen::Vector3d(4.0, 6.2, 0), Eigen::Vector3d(6.0, 6.4, 3)},
                VoxelClass::kOccupied);
  r.map.fillBox({Eigen::Vector3d(4.0, 7.4, 0), Eigen::Vector3d(6.0, 7.6, 3)},
                VoxelClass::kOccupied);
  r.map.updateEsdf();
  PlannerConfig c;
  Traversability t(c, r.bounds, Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d mid(5.1, 7.0, 1.3);
  bool observed = false;
  EXPECT_NEAR(t.clearance(r.map, mid, &observed), 0.5, 1e-6);
  EXPECT_FALSE(t.isTraversable(r.map, mid));
  const Eigen::Vector3d a(3.0, 7.0, 1.3), b(7.0, 7.0, 1.3);
  EXPECT_FALSE(t.isSegmentTraversable(r.map, a, b));
  t.setTrail({Eigen::Vector3d(1.0, 7.0, 1.3), Eigen::Vector3d(9.0, 7.0, 1.3)}, 0.2,
             c.collision_radius_m + 0.05);
  EXPECT_TRUE(t.onTrail(mid));
  EXPECT_TRUE(t.isTraversable(r.map, mid));
  EXPECT_TRUE(t.isSegmentTraversable(r.map, a, b));
  // Off the trail by 0.3 m (above it), as clear: not trusted.
  EXPECT_FALSE(t.onTrail(mid + Eigen::Vector3d(0, 0, 0.3)));
  EXPECT_FALSE(t.isTraversable(r.map, mid + Eigen::Vector3d(0, 0, 0.3)));
  // On the trail, 0.1 m toward a wall: y = 7.1 reads 0.4 m, under the trail's 0.45 m.
  EXPECT_TRUE(t.onTrail(Eigen::Vector3d(5.1, 7.1, 1.3)));
  EXPECT_FALSE(t.isTraversable(r.map, Eigen::Vector3d(5.1, 7.1, 1.3)));
  // A trail asking more clearance than the passage has.
  t.setTrail({Eigen::Vector3d(1.0, 7.0, 1.3), Eigen::Vector3d(9.0, 7.0, 1.3)}, 0.2, 0.55);
  EXPECT_FALSE(t.isTraversable(r.map, mid));
  // The keep-out holds on the trail.
  t.setTrail({Eigen::Vector3d(1.0, 7.0, 1.3), Eigen::Vector3d(9.0, 7.0, 1.3)}, 0.2, 0.45);
  t.setKeepOut({Eigen::Vector3d(5.1, 7.0, 2.0)});
  EXPECT_FALSE(t.isTraversable(r.map, mid));
  EXPECT_TRUE(t.isTraversable(r.map, mid - Eigen::Vector3d(1.0, 0, 0)));
  // No trail: as before.
  t.setTrail({}, 0.2, 0.45);
  EXPECT_FALSE(t.onTrail(mid - Eigen::Vector3d(1.0, 0, 0)));
  EXPECT_FALSE(t.isTraversable(r.map, mid - Eigen::Vector3d(1.0, 0, 0)));
}

}  // namespace
}  // namespace ooe::planners
