// worlds::placePeople on a site built of boxes: a 10 x 6 m floor with a wall across half of it.

#include "ooe/worlds/placement.h"

#include <gtest/gtest.h>

#include "ooe/common/status.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/objects.h"

namespace ooe::worlds {
namespace {

struct Site {
  sim::TriangleMesh mesh;
  std::vector<AlignedBox> solids;
  PlacementSite site;

  Site() {
    solids = {AlignedBox{{0, 0, -0.2}, {10, 6, 0}},       // floor slab
              AlignedBox{{4.9, 0, 0}, {5.1, 3.5, 2.5}}};  // a wall from y = 0 to 3.5 at x = 5
    for (const AlignedBox& b : solids) sim::appendBox(b, &mesh);
    site.world_W = &mesh;
    site.solid_boxes_W = &solids;
    site.region = Region(AlignedBox{{0, 0, 0}, {10, 6, 2.5}});
    site.floor_z = 0;
    site.start_W = {1, 1, 1.2};
  }
};

// Distance from p to the box (0 inside).
double boxDistance(const AlignedBox& b, const Eigen::Vector3d& p) {
  return (p.cwiseMax(b.min).cwiseMin(b.max) - p).norm();
}

TEST(Placement, PeopleStandOnTheFloorApartFromTheStartAndEachOtherAndClearOfTheWall) {
  Site s;
  PlacementConfig c;
  c.people = 4;
  c.seed = 7;
  const std::vector<PlacedPerson> placed = placePeople(s.site, c);
  ASSERT_EQ(placed.size(), 4u);
  const sim::TriangleMesh figure = defaultPersonMesh();
  for (size_t i = 0; i < placed.size(); ++i) {
    const PlacedPerson& p = placed[i];
    EXPECT_DOUBLE_EQ(p.foot_W.z(), 0.0);
    EXPECT_TRUE(s.site.region.containsXy(p.foot_W.x(), p.foot_W.y()));
    EXPECT_GE((p.foot_W - s.site.start_W).head<2>().norm(), c.min_start_distance_m);
    EXPECT_GE(p.yaw_deg, 0.0);
    EXPECT_LE(p.yaw_deg, 360.0);
    for (size_t j = 0; j < i; ++j)
      EXPECT_GE((p.foot_W - placed[j].foot_W).head<2>().norm(), c.min_separation_m);
    // The figure as it stands is clear of the wall (its box beside the wall's).
    const AlignedBox extent =
        standMesh(figure, s.site.height_m, p.foot_W, p.yaw_deg * M_PI / 180.0).bounds();
    const AlignedBox& wall = s.solids[1];
    const bool overlaps = (extent.min.array() < wall.max.array()).all() &&
                          (extent.max.array() > wall.min.array()).all();
    EXPECT_FALSE(overlaps) << "person " << i << " at " << p.foot_W.transpose();
  }
  // Deterministic in (site, config); another seed places them elsewhere.
  const std::vector<PlacedPerson> again = placePeople(s.site, c);
  for (size_t i = 0; i < placed.size(); ++i) {
    EXPECT_EQ(again[i].foot_W, placed[i].foot_W);
    EXPECT_EQ(again[i].yaw_deg, placed[i].yaw_deg);
  }
  c.seed = 8;
  EXPECT_NE(placePeople(s.site, c)[0].foot_W, placed[0].foot_W);
}

TEST(Placement, AgainstWallsKeepsEachBodyAxisNearTheWorld) {
  Site s;
  PlacementConfig c;
  c.people = 2;  // Only the wall stands near a body axis (the floor's edge is 1 m below it).
  c.mode = "against_walls";
  for (const PlacedPerson& p : placePeople(s.site, c)) {
    // Within wall_distance_max_m of the wall at 1 m up, one voxel's slack (the flight space
    // resolves the world to 0.1 m).
    const Eigen::Vector3d axis = p.foot_W + Eigen::Vector3d(0, 0, 1.0);
    EXPECT_LE(boxDistance(s.solids[1], axis), c.wall_distance_max_m + 0.1) << p.foot_W.transpose();
  }
}

TEST(Placement, TooManyPeopleIsAnErrorSayingHowManyFit) {
  Site s;
  PlacementConfig c;
  c.people = 40;  // 2 m apart on 60 m^2 with a wall: far fewer fit.
  try {
    placePeople(s.site, c);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("of 40 people fit"), std::string::npos) << e.what();
  }
  c.people = 2;
  c.mode = "nowhere";
  EXPECT_THROW(placePeople(s.site, c), InputError);
}

}  // namespace
}  // namespace ooe::worlds
