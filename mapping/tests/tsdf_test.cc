// TSDF integration against analytic signed distances (plane, corner, thin board, grazing floor,
// sphere), for each integrator.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "ooe/mapping/semantic_map.h"
#include "ooe/mapping/tests/test_scenes.h"

namespace ooe::mapping {
namespace {

using test::lookAt;
using test::paperCamera;
using test::render;
using test::Scene;

// Checks |tsdf - true| <= one voxel over the observed voxels of the truncation band whose viewing
// angle (ray from the camera vs the surface normal) is below max_angle_deg.
struct BandCheck {
  int checked = 0;
  int failed = 0;
  double worst = 0;
};

BandCheck checkBand(const SemanticMap& map,
                    const std::function<double(const Eigen::Vector3d&)>& sdf,
                    const std::vector<Eigen::Vector3d>& cams, double max_angle_deg) {
  BandCheck c;
  const double trunc = map.config().truncation_voxels * map.voxelSize();
  for (const VoxelIndex& v : map.observedVoxels()) {
    const Eigen::Vector3d p = map.centerOf(v);
    const double truth = sdf(p);
    if (std::abs(truth) > trunc) continue;
    // Numerical normal of the true field.
    const double h = 1e-4;
    Eigen::Vector3d g;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[i] = h;
      g[i] = (sdf(p + e) - sdf(p - e)) / (2 * h);
    }
    bool grazing = false;
    for (const Eigen::Vector3d& cam : cams) {
      const double cos_angle = std::abs(g.normalized().dot((p - cam).normalized()));
      if (cos_angle < std::cos(max_angle_deg * M_PI / 180)) grazing = true;
    }
    if (grazing) continue;
    double d = 0;
    EXPECT_TRUE(map.tsdf(v, &d, nullptr));
    const double err = std::abs(d - truth);
    ++c.checked;
    c.worst = std::max(c.worst, err);
    if (err > map.voxelSize() + 1e-6) {
      ++c.failed;
      ADD_FAILURE() << "voxel " << p.transpose() << " truth " << truth << " tsdf " << d;
    }
  }
  return c;
}
BandCheck checkBand(const SemanticMap& map, const Scene& scene,
                    const std::vector<Eigen::Vector3d>& cams, double max_angle_deg) {
  return checkBand(
      map, [&](const Eigen::Vector3d& p) { return scene.signedDistance(p); }, cams, max_angle_deg);
}

class TsdfTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TsdfTest, PlaneWithinOneVoxelFreeBeforeUnknownBehind) {
  MapConfig config;
  config.integrator = GetParam();
  SemanticMap map(config);
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -3.05});  // Wall x = 3.05, facing -x.
  const Eigen::Vector3d cam(0.03, 0.01, 1.0);
  map.integrate(render(scene, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX())));
  if (GetParam() == "projective") {
    // Voxel-centric: no rays, every voxel of the frustum read from the pixel it projects to.
    EXPECT_EQ(map.lastIntegrateStats().rays_cast, 0);
    EXPECT_EQ(map.lastIntegrateStats().pixel_stride, 1);
  } else {
    EXPECT_GT(map.lastIntegrateStats().rays_cast, 0);
    EXPECT_LT(map.lastIntegrateStats().rays_cast, 320 * 200 / 4);  // Pixels are sub-sampled.
  }
  EXPECT_GT(map.lastIntegrateStats().voxels_updated, 1000);
  // Projective distances overestimate |d| by 1/cos(angle) at oblique view: check within 30 deg.
  const BandCheck c = checkBand(map, scene, {cam}, 30.0);
  EXPECT_GT(c.checked, 500);
  EXPECT_EQ(c.failed, 0) << "worst " << c.worst;
  // Free space along the optical axis, up to the band; unknown behind the band and behind the
  // camera.
  for (double x = 0.5; x < 3.05 - 0.6 - 0.2; x += 0.1)
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(x, 0.01, 1.0)), VoxelClass::kFree) << x;
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.1, 0.01, 1.0)), VoxelClass::kOccupied);
  for (double x = 3.05 + 0.6 + 0.2; x < 6; x += 0.2)
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(x, 0.01, 1.0)), VoxelClass::kUnknown) << x;
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(-1.0, 0.0, 1.0)), VoxelClass::kUnknown);
  // Outside the field of view (80 deg wide): a point at 60 deg to the side.
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.0, 1.8, 1.0)), VoxelClass::kUnknown);
  EXPECT_TRUE(map.isSurface(map.indexOf(Eigen::Vector3d(3.1, 0.01, 1.0))));
  // The bulk read of a box (across block borders, half of it never observed) agrees with
  // voxelClass() voxel by voxel, and it holds all three classes.
  const VoxelIndex lo(-7, -20, -3);
  const Eigen::Vector3i dims(45, 41, 19);
  std::vector<uint8_t> classes(static_cast<size_t>(dims.prod()));
  map.voxelClasses(lo, dims, classes.data());
  int seen[3] = {0, 0, 0};
  size_t i = 0;
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x, ++i) {
        ASSERT_EQ(classes[i],
                  static_cast<uint8_t>(map.voxelClass(VoxelIndex(lo + VoxelIndex(x, y, z)))));
        ++seen[classes[i]];
      }
  EXPECT_GT(seen[0], 1000);
  EXPECT_GT(seen[1], 1000);
  EXPECT_GT(seen[2], 100);
}

TEST_P(TsdfTest, SphereFromSeveralViewsWithinOneVoxel) {
  MapConfig config;
  config.integrator = GetParam();
  SemanticMap map(config);
  Scene scene;
  scene.spheres.push_back({Eigen::Vector3d(3.0, 0.0, 1.0), 1.0});
  std::vector<Eigen::Vector3d> cams;
  for (int k = -2; k <= 2; ++k) {
    const double a = k * 0.12;
    cams.push_back(Eigen::Vector3d(3.0 - 2.8 * std::cos(a), 2.8 * std::sin(a), 1.2));
  }
  for (const auto& c : cams)
    map.integrate(render(scene, paperCamera(), lookAt(c, scene.spheres[0].center)));
  // Projective distances are wrong at grazing angles (silhouettes): check the band where every
  // camera sees the surface within 40 deg of its normal.
  const BandCheck c = checkBand(map, scene, cams, 40.0);
  EXPECT_GT(c.checked, 25);
  EXPECT_EQ(c.failed, 0) << "worst " << c.worst;
  // Inside the sphere beyond the band: unknown; centre of the sphere never observed.
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.0, 0.0, 1.0)), VoxelClass::kUnknown);
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.0, 0.0, 1.1)), VoxelClass::kFree);
}

TEST_P(TsdfTest, RoomCornerWithinOneVoxelOnBothWalls) {
  MapConfig config;
  config.integrator = GetParam();
  SemanticMap map(config);
  Scene scene;  // The inside corner of a room: walls x = 3.05 and y = 1.45.
  scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -3.05});
  scene.planes.push_back({Eigen::Vector3d(0, -1, 0), -1.45});
  const Eigen::Vector3d cam(0.5, -0.9, 1.0);
  const Eigen::Vector3d corner(3.05, 1.45, 1.0);
  map.integrate(render(scene, paperCamera(), lookAt(cam, corner)));
  // The true field of the free quadrant x < 3.05, y < 1.45 (behind the corner: the distance to its
  // edge, which the nearest-plane field of Scene gets wrong).
  const auto truth = [](const Eigen::Vector3d& p) {
    const double dx = p.x() - 3.05, dy = p.y() - 1.45;
    if (dx < 0 && dy < 0) return std::min(-dx, -dy);
    return -std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
  };
  const BandCheck c = checkBand(map, truth, {cam}, 30.0);
  EXPECT_GT(c.checked, 300);
  EXPECT_EQ(c.failed, 0) << "worst " << c.worst;
  // Both walls near the corner are surfaces; the space in front of the corner is free.
  EXPECT_TRUE(map.isSurface(map.indexOf(Eigen::Vector3d(3.1, 1.0, 1.0))));
  EXPECT_TRUE(map.isSurface(map.indexOf(Eigen::Vector3d(2.6, 1.5, 1.0))));
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(2.3, 0.7, 1.0)), VoxelClass::kFree);
  // Behind the corner (beyond both bands): unknown.
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(4.1, 2.5, 1.0)), VoxelClass::kUnknown);
}

TEST_P(TsdfTest, ThinWallNearTheRangeIsOccupiedAndHidesWhatIsBehind) {
  MapConfig config;
  config.integrator = GetParam();
  SemanticMap map(config);
  Scene scene;  // A 0.1 m board 3.85 m ahead, inside the 4 m depth range.
  scene.boxes.push_back(AlignedBox{Eigen::Vector3d(3.85, -2, 0), Eigen::Vector3d(3.95, 2, 2)});
  const Eigen::Vector3d cam(0.03, 0.01, 1.0);
  map.integrate(render(scene, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX())));
  // The board is seen: an occupied surface at its front face on the optical axis and off it.
  for (const double y : {-0.8, 0.0, 0.8}) {
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.9, y, 1.0)), VoxelClass::kOccupied) << y;
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.3, y, 1.0)), VoxelClass::kFree) << y;
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(4.9, y, 1.0)), VoxelClass::kUnknown) << y;
  }
  // The band in front of the board, checked against the distance to its front face (behind
  // it the true distance is to the back face, which the camera never saw).
  int front = 0;
  for (const VoxelIndex& v : map.observedVoxels()) {
    const Eigen::Vector3d p = map.centerOf(v);
    if (p.x() > 3.85 || p.x() < 3.35 || std::abs(p.y()) > 1.0 || p.z() < 0.4 || p.z() > 1.6)
      continue;
    double d = 0;
    ASSERT_TRUE(map.tsdf(v, &d, nullptr));
    EXPECT_NEAR(d, 3.85 - p.x(), map.voxelSize()) << p.transpose();
    ++front;
  }
  EXPECT_GT(front, 50);
}

TEST_P(TsdfTest, FloorAtGrazingAnglesLeavesNoObstacleInFreeSpace) {
  MapConfig config;
  config.integrator = GetParam();
  SemanticMap map(config);
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d(0, 0, 1), 0.0});  // Floor z = 0.
  // Camera 0.6 m above the floor looking 10 deg down: the floor is seen at 70-90 deg from its
  // normal, where projective distances overestimate |d| by 1/cos.
  const Eigen::Vector3d cam(0.03, 0.01, 0.6);
  const Eigen::Vector3d ahead(4.0, 0.01, 0.6 - 4.0 * std::tan(10.0 * M_PI / 180));
  map.integrate(render(scene, paperCamera(), lookAt(cam, ahead)));
  int occupied = 0, free_above = 0;
  for (const VoxelIndex& v : map.observedVoxels()) {
    const Eigen::Vector3d p = map.centerOf(v);
    const VoxelClass cls = map.voxelClass(v);
    if (cls == VoxelClass::kOccupied) {
      ++occupied;
      // Nothing occupied in free space: an occupied voxel reaches down to the floor's voxel row.
      EXPECT_LT(p.z(), 0.2) << p.transpose();
    } else if (cls == VoxelClass::kFree && p.z() > 0.2) {
      ++free_above;
    }
  }
  EXPECT_GT(occupied, 20);
  EXPECT_GT(free_above, 1000);
  // The floor itself (the voxel row under z = 0) is mapped from 1.5 m to 3.5 m ahead.
  for (double x = 1.5; x <= 3.5; x += 0.5)
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(x, 0.01, -0.1)), VoxelClass::kOccupied) << x;
}

// The ray casters carve this post away at their default stride (the rays past it, to a wall as
// near as the post, outweigh the few that hit it); the projective integrator keeps it.
TEST(Tsdf, ProjectiveKeepsAThinPostBeforeAWallOccupied) {
  MapConfig config;
  config.integrator = "projective";
  {
    SemanticMap map(config);
    Scene scene;  // A 6 cm post (an arm, a chair leg) 1.5 m ahead, 0.5 m before a wall.
    scene.boxes.push_back(
        AlignedBox{Eigen::Vector3d(1.47, 0.07, 0.0), Eigen::Vector3d(1.53, 0.13, 2.0)});
    scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -2.0});
    // The vehicle passes by it: views from 0.3 m to either side, as a trial sees a person.
    for (int k = -3; k <= 3; ++k) {
      const Eigen::Vector3d cam(0.03, 0.1 * k, 1.0);
      map.integrate(render(scene, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX())));
    }
    // Every voxel holding the post at flight height is an obstacle, not carved free by the
    // pixels that see the wall past it; the space beside it stays free.
    for (double z = 0.5; z <= 1.5; z += 0.2)
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.5, 0.1, z)), VoxelClass::kOccupied) << z;
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.5, -0.5, 1.0)), VoxelClass::kFree);
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.5, 0.7, 1.0)), VoxelClass::kFree);
  }
  {
    // One view, a 4 cm post beside the ray through its voxel's centre (voxel y in [0, 0.2], the
    // post at y 0.02-0.06, the camera at y = 0.1): the centre pixel sees the wall, the footprint
    // holds the post.
    SemanticMap map(config);
    Scene scene;
    scene.boxes.push_back(
        AlignedBox{Eigen::Vector3d(1.48, 0.02, 0.0), Eigen::Vector3d(1.52, 0.06, 2.0)});
    scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -2.0});
    const Eigen::Vector3d cam(0.0, 0.1, 1.1);
    map.integrate(render(scene, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX())));
    for (double z = 0.7; z <= 1.5; z += 0.2)
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.5, 0.1, z)), VoxelClass::kOccupied) << z;
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.5, 0.5, 1.1)), VoxelClass::kFree);
  }
}

// A window in a wall, its sill's top at 0.5 m, approached at flight height: the sill's top is seen
// at grazing angles, and the rays that pass over it into the open carve a ray caster's voxel on the
// sill's top free (the voxel row under it stays occupied: the obstacle reads half a voxel lower,
// and a vehicle of 0.4 m radius passing at 0.9 m grazes it). The projective integrator keeps it.
TEST(Tsdf, ProjectiveKeepsAWindowSillsTopSeenAtGrazingAngles) {
  MapConfig config;
  config.integrator = "projective";
  SemanticMap map(config);
  Scene scene;  // Wall x in [3.0, 3.2]; window y in [-1, 1], z in [0.5, 2.0]; nothing beyond.
  scene.boxes.push_back(AlignedBox{Eigen::Vector3d(3.0, -1, 0), Eigen::Vector3d(3.2, 1, 0.5)});
  scene.boxes.push_back(AlignedBox{Eigen::Vector3d(3.0, -1, 2.0), Eigen::Vector3d(3.2, 1, 2.5)});
  scene.boxes.push_back(AlignedBox{Eigen::Vector3d(3.0, 1, 0), Eigen::Vector3d(3.2, 3, 2.5)});
  scene.boxes.push_back(AlignedBox{Eigen::Vector3d(3.0, -3, 0), Eigen::Vector3d(3.2, -1, 2.5)});
  scene.planes.push_back({Eigen::Vector3d(0, 0, 1), 0.0});  // The floor inside.
  for (double x = 0.6; x <= 2.41; x += 0.3)
    for (const double yaw : {-0.3, 0.0, 0.3}) {
      const Eigen::Vector3d cam(x, 0.03, 1.1);
      map.integrate(render(scene, paperCamera(),
                           lookAt(cam, cam + Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0))));
    }
  for (double y = -0.7; y <= 0.71; y += 0.2) {
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.1, y, 0.5)), VoxelClass::kOccupied) << y;
    EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.1, y, 0.9)), VoxelClass::kFree) << y;
  }
}

// A table (a 4 cm top at 0.73-0.77 m on 5 cm legs) approached and passed at flight height: its top,
// seen edge-on and from slightly above, is an obstacle across its whole width.
TEST(Tsdf, ProjectiveMapsATableTopSeenFromFlightHeight) {
  MapConfig config;
  config.integrator = "projective";
  SemanticMap map(config);
  Scene scene;
  scene.boxes.push_back(
      AlignedBox{Eigen::Vector3d(2.4, -0.4, 0.73), Eigen::Vector3d(3.6, 0.4, 0.77)});
  for (const double lx : {2.45, 3.5})
    for (const double ly : {-0.35, 0.3})
      scene.boxes.push_back(
          AlignedBox{Eigen::Vector3d(lx, ly, 0), Eigen::Vector3d(lx + 0.05, ly + 0.05, 0.73)});
  scene.planes.push_back({Eigen::Vector3d(0, 0, 1), 0.0});
  scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -5.0});  // A wall behind it.
  for (double x = 0.4; x <= 1.61; x += 0.3)
    for (const double yaw : {-0.3, 0.0, 0.3}) {
      const Eigen::Vector3d cam(x, 0.03, 1.1);
      map.integrate(render(scene, paperCamera(),
                           lookAt(cam, cam + Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0))));
    }
  for (double x = 2.5; x <= 3.51; x += 0.2)
    for (double y = -0.3; y <= 0.31; y += 0.2) {
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(x, y, 0.7)), VoxelClass::kOccupied) << x << " " << y;
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(x, y, 1.1)), VoxelClass::kFree) << x << " " << y;
    }
}

TEST_P(TsdfTest, NonFiniteAndTooNearPixelsSayNothing) {
  MapConfig config;
  config.integrator = GetParam();
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -3.05});
  const Eigen::Vector3d cam(0.03, 0.01, 1.0);
  Frame frame = render(scene, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX()));
  // The left half of the image is NaN, infinite or nearer than the near plane.
  for (int row = 0; row < frame.depth_m.height(); ++row)
    for (int col = 0; col < frame.depth_m.width() / 2; ++col)
      frame.depth_m.at(col, row) = row % 3 == 0   ? std::numeric_limits<float>::quiet_NaN()
                                   : row % 3 == 1 ? std::numeric_limits<float>::infinity()
                                                  : 0.05f;
  SemanticMap map(config);
  map.integrate(frame);
  // The left of the image is +y in the camera looking along +x (image x points to -y).
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(2.0, 1.0, 1.0)), VoxelClass::kUnknown);
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.1, 1.5, 1.0)), VoxelClass::kUnknown);
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(2.0, -1.0, 1.0)), VoxelClass::kFree);
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.1, -1.5, 1.0)), VoxelClass::kOccupied);
}

// An image whose size is no multiple of the pyramids' cells (163 x 101: odd, and a width that
// leaves columns after the last group of eight): a board 1 m ahead hides the wall from all but
// the image's last two columns, so only the pixel by pixel tail of the reach pyramid says that
// the wall's voxels, 2 m ahead, can be updated (the projective integrator: the ray casters
// sample pixels with a stride).
TEST(Tsdf, ProjectiveOddImageSizeMapsWhatOnlyTheLastColumnsSee) {
  MapConfig config;
  config.integrator = "projective";
  CameraConfig cc;
  cc.width_px = 163;
  cc.height_px = 101;
  const PinholeCamera camera = PinholeCamera::fromConfig(cc);
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -2.05});  // Wall x = 2.05.
  scene.boxes.push_back(AlignedBox{Eigen::Vector3d(1.0, -0.775, -5.0), Eigen::Vector3d(1.1, 5, 5)});
  const Eigen::Vector3d cam(0.03, 0.01, 1.0);
  const Transformation T_W_C = lookAt(cam, cam + Eigen::Vector3d::UnitX());
  SemanticMap map(config);
  map.integrate(render(scene, camera, T_W_C));
  for (const auto& [col, row] : std::vector<std::pair<int, int>>{{162, 30}, {162, 50}, {162, 70}}) {
    const Eigen::Vector3d d_W =
        T_W_C.linear() * camera.rayDirection(Eigen::Vector2d(col + 0.5, row + 0.5));
    const Eigen::Vector3d hit = cam + d_W * ((2.05 - cam.x()) / d_W.x());
    // The ray passes beside the board's face (x = 1.0, y >= -0.775).
    ASSERT_LT(cam.y() + (1.0 - cam.x()) / (2.05 - cam.x()) * (hit.y() - cam.y()), -0.775);
    // Half a voxel in front of the wall along the ray: in the band on the camera's side.
    const VoxelIndex v = map.indexOf(hit - 0.1 * d_W.normalized());
    double d = 0;
    ASSERT_TRUE(map.tsdf(v, &d, nullptr)) << col << "," << row;
    // Up to 44 deg off the wall's normal at the corners: projective distances run long by 1/cos.
    const double truth = scene.signedDistance(map.centerOf(v));
    EXPECT_NEAR(d, truth, 0.5 * map.voxelSize() + 0.45 * std::abs(truth)) << col << "," << row;
  }
  // The board's own face, seen by every other column.
  EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.05, 0.0, 1.0)), VoxelClass::kOccupied);
}

INSTANTIATE_TEST_SUITE_P(Integrators, TsdfTest, ::testing::Values("projective", "fast", "merged"));

TEST(Tsdf, NoReturnPixelsCarveOnlyWhenConfigured) {
  for (const char* integrator : {"projective", "fast", "merged"}) {
    SCOPED_TRACE(integrator);
    Scene empty;  // Nothing within range: every pixel is a no-return.
    const Eigen::Vector3d cam(0, 0, 1);
    const auto frame = render(empty, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX()));
    EXPECT_TRUE(MapConfig{}.carve_no_return);  // The default (see mapping/config.h).
    {
      MapConfig config;
      config.integrator = integrator;
      config.carve_no_return = false;
      SemanticMap map(config);
      map.integrate(frame);
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(2, 0, 1)), VoxelClass::kUnknown);
      EXPECT_EQ(map.numBlocks(), 0u);
    }
    {
      MapConfig config;
      config.integrator = integrator;
      config.carve_no_return = true;
      SemanticMap map(config);
      map.integrate(frame);
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(2, 0, 1)), VoxelClass::kFree);
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(3.7, 0, 1)), VoxelClass::kFree);
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(4.5, 0, 1)), VoxelClass::kUnknown);
    }
  }
}

// A wall 0.2 m thick with its faces on voxel centres, mapped from the front, then passed along
// with the camera 0.05 m off the plane of its face, the wall just beyond the image's edge: the
// voxels on the face reach into the frustum, their centres do not, and the border pixel's ray runs
// along the face through their free half and out of range. With border_keeps_occupied those rays
// do not clear what the front view found occupied; they still map the space they pass through.
TEST(Tsdf, ProjectiveBorderRaysAlongAFaceClearNoOccupiedVoxelWhenKept) {
  Scene scene;
  scene.boxes.push_back(
      AlignedBox{Eigen::Vector3d(1.9, -3.0, 0.0), Eigen::Vector3d(2.1, 0.0, 3.0)});
  const double half_fov = std::atan(paperCamera().cx() / paperCamera().fx());
  // The wall's face voxels (x = 1.9) that the front views map occupied, and how many of them the
  // pass leaves free.
  const auto run = [&](bool keep, int* occupied, int* observed) {
    MapConfig config;
    config.border_keeps_occupied = keep;
    SemanticMap map(config);
    for (const double y : {-2.0, -1.0}) {
      const Eigen::Vector3d cam(0.5, y, 1.1);
      map.integrate(render(scene, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX())));
    }
    std::vector<Eigen::Vector3d> face;
    for (double y = -2.9; y < 0.0; y += 0.2)
      for (double z = 0.5; z < 1.8; z += 0.2)
        if (map.voxelClass(Eigen::Vector3d(1.9, y, z)) == VoxelClass::kOccupied)
          face.emplace_back(1.9, y, z);
    *occupied = static_cast<int>(face.size());
    // Along the wall towards -y, turned by half the field of view away from it: the image's edge
    // on the wall's side runs parallel to the face, 0.05 m from it.
    const Eigen::Vector3d dir(-std::sin(half_fov), -std::cos(half_fov), 0.0);
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3d cam(1.85, 1.0 - 0.05 * i, 1.13);
      map.integrate(render(scene, paperCamera(), lookAt(cam, cam + dir)));
    }
    for (const Eigen::Vector3d& p : face)
      if (map.voxelClass(p) == VoxelClass::kFree) --*occupied;
    *observed = static_cast<int>(map.observedVoxels().size());
    // The corridor beside the face stays free.
    for (double y = -2.5; y < 0.0; y += 0.5)
      EXPECT_EQ(map.voxelClass(Eigen::Vector3d(1.5, y, 1.1)), VoxelClass::kFree) << y;
  };
  int kept = 0, observed = 0, kept_k = 0, observed_k = 0;
  run(false, &kept, &observed);
  run(true, &kept_k, &observed_k);
  EXPECT_GE(kept_k, 100);  // Of the 105 face voxels at 0.5 - 1.7 m: all the front views mapped.
  EXPECT_LT(kept, kept_k / 2) << "without the rule border rays clear most of the face";
  EXPECT_EQ(observed_k, observed);  // The border rays still map what they pass through.
}

TEST(Tsdf, WeightIsCappedAndConstantWeightingCounts) {
  MapConfig config;
  config.weighting = "constant";
  config.max_weight = 3.0;
  SemanticMap map(config);
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d(-1, 0, 0), -2.05});
  const Eigen::Vector3d cam(0.03, 0.01, 1.0);
  const auto frame = render(scene, paperCamera(), lookAt(cam, cam + Eigen::Vector3d::UnitX()));
  map.integrate(frame);
  double w = 0;
  ASSERT_TRUE(map.tsdf(map.indexOf(Eigen::Vector3d(1.0, 0.01, 1.0)), nullptr, &w));
  EXPECT_FLOAT_EQ(w, 1.0);  // One update per voxel and frame.
  for (int i = 0; i < 5; ++i) map.integrate(frame);
  ASSERT_TRUE(map.tsdf(map.indexOf(Eigen::Vector3d(1.0, 0.01, 1.0)), nullptr, &w));
  EXPECT_FLOAT_EQ(w, 3.0);
}

TEST(Tsdf, ConfigValidationNamesTheField) {
  MapConfig c;
  c.voxels_per_side = 12;
  std::string why;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("voxels_per_side"), std::string::npos);
  c = MapConfig{};
  c.gradient_test = "bogus";
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("gradient_test"), std::string::npos);
  c = MapConfig{};
  c.border_ray_max_offset_m = -0.01;
  EXPECT_FALSE(c.isValid(&why));
  EXPECT_NE(why.find("border_ray_max_offset_m"), std::string::npos);
}

}  // namespace
}  // namespace ooe::mapping
