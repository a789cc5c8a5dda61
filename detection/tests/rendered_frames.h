#pragma once
// Frames rendered with sim/ for the detector tests (tests may use sim/, the library may not): a
// 1.75 m human figure 3 m in front of the camera, before a grey wall, and the ground-truth box of
// what is visible of it (truthBox, test_frames.h).

#include "ooe/common/frame.h"
#include "ooe/detection/tests/test_frames.h"
#include "ooe/sim/mesh.h"
#include "ooe/sim/renderer.h"

namespace ooe::detection::testing {

// A quad facing -x (CCW seen from the camera looking along +x) or +z (a floor).
inline sim::TriangleMesh quad(Eigen::Vector3f a, Eigen::Vector3f b, Eigen::Vector3f c,
                              Eigen::Vector3f d) {
  sim::TriangleMesh m;
  m.vertices = {a, b, c, d};
  m.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)};
  return m;
}

inline sim::TriangleMesh humanMesh() {
  sim::MeshImportOptions opt;
  opt.up_axis = "y";
  sim::TriangleMesh m = sim::loadMesh("/usr/share/assimp/models/Collada/human.zae", opt);
  AlignedBox b = m.bounds();
  const Eigen::Vector3d size = b.size();
  // Scale to 1.75 m tall, feet on z = 0, centred at (3, 0).
  const double s = 1.75 / size.z();
  Transformation T = Transformation::Identity();
  T.linear() *= s;
  T.translation() = Eigen::Vector3d(3.0, 0.0, 0.0) -
                    s * Eigen::Vector3d(b.center().x(), b.center().y(), b.min.z());
  m.transform(T);
  return m;
}

inline Frame renderScene(bool with_person) {
  // Maze-grey wall 6 m ahead and a floor; camera 1.2 m high looking along +x.
  const Rgb8 grey{191, 191, 184};
  sim::TriangleMesh world = quad({6, 5, 0}, {6, -5, 0}, {6, -5, 3}, {6, 5, 3});
  world.append(quad({-1, -5, 0}, {7, -5, 0}, {7, 5, 0}, {-1, 5, 0}));
  std::vector<std::pair<sim::TriangleMesh, Rgb8>> objects;
  if (with_person) objects.push_back({humanMesh(), Rgb8{255, 115, 0}});
  const sim::Scene scene = sim::makeScene(world, grey, objects);
  CameraConfig cam;
  sim::RendererConfig rc;
  rc.llvmpipe_threads = 1;
  sim::Renderer renderer(scene, cam, rc);
  return renderer.render(poseFromXyzYaw(0, 0, 1.2, 0) * cam.T_B_C());
}

}  // namespace ooe::detection::testing
