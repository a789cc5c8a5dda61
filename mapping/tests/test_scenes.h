#pragma once
// Analytic scenes for the mapping tests: depth images by exact ray-primitive intersection through
// PinholeCamera (pixel centres at (i + 0.5, j + 0.5), common/camera.h).

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "ooe/common/camera.h"
#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"

namespace ooe::mapping::test {

struct Plane {
  Eigen::Vector3d normal;  // Unit.
  double offset;           // Points p with normal . p = offset.
};
struct Sphere {
  Eigen::Vector3d center;
  double radius;
};

struct Scene {
  std::vector<Plane> planes;
  std::vector<Sphere> spheres;
  std::vector<AlignedBox> boxes;
  // Distance along the unit ray to the first hit, or +inf.
  double intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const;
  // True signed distance to the nearest primitive surface (negative inside a sphere / box or behind
  // a plane).
  double signedDistance(const Eigen::Vector3d& p) const;
};

// The camera of the paper (Table I): 320 x 200, 80 x 50 deg, range 4 m.
PinholeCamera paperCamera(double range_m = 4.0);
// Renders depth along the optical axis (0 = no return beyond range or nearer than near).
Frame render(const Scene& scene, const PinholeCamera& camera, const Transformation& T_W_C);
// Camera pose at p_W looking at target_W (optical z towards the target, image y roughly down).
Transformation lookAt(const Eigen::Vector3d& p_W, const Eigen::Vector3d& target_W);

double boxSignedDistance(const AlignedBox& b, const Eigen::Vector3d& p);

}  // namespace ooe::mapping::test
