#pragma once
// Object meshes for scenarios: the default person figure and placing a mesh in the world.

#include <Eigen/Core>
#include <string>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

// The human figure shipped by Debian's assimp-testmodels (Collada, Y up as assimp reads it).
inline constexpr const char* kDefaultPersonMeshPath = "/usr/share/assimp/models/Collada/human.zae";

// The default person, normalised: Z up, feet on z = 0, centred on x = y = 0, facing +x, height 1.
// Loads `path` (cached per path); when it does not exist, returns boxHumanoid() and says so once on
// stderr. A file that exists but cannot be read is an InputError naming it.
sim::TriangleMesh defaultPersonMesh(const std::string& path = kDefaultPersonMeshPath);
// Whether the last defaultPersonMesh() call fell back to the box humanoid.
bool defaultPersonIsFallback(const std::string& path = kDefaultPersonMeshPath);

// A simple humanoid of boxes (legs, torso, arms, head), normalised as above: 0.5 x 0.3 x 1 wide at
// height 1, so scaled to 1.75 m it is about 0.45 x 0.27 x 1.75 m (paper: 0.5 x 0.33 x 2.0 m).
sim::TriangleMesh boxHumanoid();

// Scales `mesh` uniformly to `height_m` (its z extent), centres it on x = y = 0 with its lowest
// point on z = 0, turns it by yaw about z and moves that foot point to foot_W.
sim::TriangleMesh standMesh(sim::TriangleMesh mesh, double height_m, const Eigen::Vector3d& foot_W,
                            double yaw_rad);
// standMesh() as a placement of the unchanged mesh: p_W = T_W_M * (*scale_M * p_M) (a collision
// world instances one mesh so, sim::MeshInstance). Throws as standMesh() does.
Transformation standTransform(const sim::TriangleMesh& mesh, double height_m,
                              const Eigen::Vector3d& foot_W, double yaw_rad, double* scale_M);

// Distance from a point to the closest triangle of a mesh (infinity for an empty mesh).
double distanceToMesh(const sim::TriangleMesh& mesh, const Eigen::Vector3d& p);
// Whether p lies inside a closed part of an outward-wound mesh: along at least 4 of the 6 axis
// directions the first triangle hit is seen from its back (inside a wall's solid). A point in a
// room or a corridor sees front faces. Tolerant of open meshes (a maze has no roof).
bool insideMesh(const sim::TriangleMesh& mesh, const Eigen::Vector3d& p);
// Distance from a point to triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace ooe::worlds
