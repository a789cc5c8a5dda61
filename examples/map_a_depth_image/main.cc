// Integrates one depth image into an ooe::mapping SemanticMap, labels a detection, and queries the
// map: what a drone's mapping node does with each frame (no simulator: mapping never links sim/).
//
// The scene is a wall, the plane x = kWallX, seen head-on by the paper's camera (320 x 200 px,
// 80 x 50 deg, 4 m range) at (0, 0, 1) looking along +x. So the true ESDF distance of a free point
// p in view is kWallX - p.x. Each query prints one line:
//   at X Y Z esdf_m D|none true_m T class unknown|free|occupied label L

#include <cstdio>
#include <string>

#include "ooe/common/camera.h"
#include "ooe/common/frame.h"
#include "ooe/mapping/semantic_map.h"

namespace {

constexpr double kWallX = 3.03;  // [m]

const char* className(ooe::mapping::VoxelClass c) {
  switch (c) {
    case ooe::mapping::VoxelClass::kFree:
      return "free";
    case ooe::mapping::VoxelClass::kOccupied:
      return "occupied";
    default:
      return "unknown";
  }
}

}  // namespace

int main() {
  // The camera and its pose T_W_C (optical frame: z forward = world +x, x right, y down).
  const ooe::PinholeCamera camera = ooe::PinholeCamera::fromConfig(ooe::CameraConfig{});
  ooe::Transformation T_W_C = ooe::Transformation::Identity();
  T_W_C.linear() = ooe::R_B_C_forward();
  T_W_C.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);

  // The depth image: each pixel's ray hits the wall; depth is measured along the optical axis.
  ooe::Frame frame;
  frame.camera = camera;
  frame.T_W_C = T_W_C;
  frame.depth_m = ooe::DepthImage(camera.width(), camera.height(), 0.f);
  for (int row = 0; row < camera.height(); ++row) {
    for (int col = 0; col < camera.width(); ++col) {
      const Eigen::Vector3d d_C = camera.rayDirection(Eigen::Vector2d(col + 0.5, row + 0.5));
      const Eigen::Vector3d d_W = T_W_C.linear() * d_C;
      const double t = (kWallX - T_W_C.translation().x()) / d_W.x();  // Ray length to the wall.
      frame.depth_m.at(col, row) = static_cast<float>(t * d_C.z());
    }
  }

  // The map: 10 cm voxels, ESDF up to 4 m (the camera's range).
  ooe::mapping::MapConfig config;
  config.voxel_size_m = 0.1;
  config.esdf_max_distance_m = 4.0;
  std::string why;
  if (!config.isValid(&why)) {
    std::fprintf(stderr, "bad map config: %s\n", why.c_str());
    return 1;
  }
  ooe::mapping::SemanticMap map(config);
  map.integrate(frame);  // TSDF now; the ESDF is brought up to date at the first ESDF read.
  map.updateEsdf();

  // A detector's box (class 0) in the middle of the image labels the wall voxels behind it.
  ooe::Detection det;
  det.x = 140, det.y = 80, det.w = 40, det.h = 40;
  det.class_id = 0;
  det.confidence = 0.9;
  const ooe::mapping::LabelStats labels =
      map.label({det}, camera, T_W_C, T_W_C.translation());  // Vehicle at the camera.

  std::printf("voxel_size_m %.2f wall_x_m %.2f voxels_updated %d voxels_labelled %d\n",
              map.voxelSize(), kWallX, map.lastIntegrateStats().voxels_updated,
              labels.voxels_labelled);
  // Four free points in view, the wall behind the box and outside it, a point behind the wall.
  const Eigen::Vector3d points[] = {{0.5, 0.02, 1.02}, {1.5, 0.02, 1.02},  {2.5, 0.02, 1.02},
                                    {2.0, 1.0, 1.5},   {3.05, 0.02, 1.02}, {3.05, 1.5, 1.02},
                                    {4.0, 0.02, 1.02}};
  for (const Eigen::Vector3d& p : points) {
    double d = 0;
    const bool known = map.distance(p, &d);
    char esdf[32] = "none";
    if (known) std::snprintf(esdf, sizeof(esdf), "%.3f", d);
    std::printf("at %.2f %.2f %.2f esdf_m %s true_m %.3f class %s label %d\n", p.x(), p.y(), p.z(),
                esdf, kWallX - p.x(), className(map.voxelClass(p)), map.label(map.indexOf(p)));
  }
  return 0;
}
