// Mesh loading through assimp: formats, up axis and scale, the default person,
// and broken/empty/missing files as errors that name the file.
#include "ooe/sim/mesh.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "ooe/common/status.h"
#include "ooe/worlds/objects.h"
#include "ooe/worlds/tests/temp_files.h"

namespace ooe::worlds::mesh_test {
namespace {

namespace fs = std::filesystem;
const std::string kModels = "/usr/share/assimp/models";

std::string tempPath(const std::string& name) {
  return (testutil::processTempDir() / name).string();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

// Expects loadMesh(path) to throw InputError whose message names the file.
void expectErrorNamingFile(const std::string& path) {
  try {
    sim::loadMesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// A box x in [0, 1], y in [0, 2] (up), z in [0, 3], as a Y-up tool would write it.
sim::TriangleMesh yUpBox() {
  sim::TriangleMesh m;
  const float X = 1, Y = 2, Z = 3;
  m.vertices = {{0, 0, 0}, {X, 0, 0}, {X, Y, 0}, {0, Y, 0},
                {0, 0, Z}, {X, 0, Z}, {X, Y, Z}, {0, Y, Z}};
  // CCW from outside.
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  return m;
}

double signedVolume(const sim::TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    v += m.vertices[t[0]].cast<double>().dot(
             m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) /
         6.0;
  }
  return v;
}

TEST(Mesh, UpAxisYAndScaleConvertToZUpMetres) {
  const std::string path = tempPath("ybox.ply");
  sim::saveMesh(yUpBox(), path);
  sim::MeshImportOptions o;
  o.up_axis = "y";
  o.scale = 0.5;
  const sim::TriangleMesh m = sim::loadMesh(path, o);
  const AlignedBox b = m.bounds();
  // (x, y, z) -> (x, -z, y) * 0.5: x [0, 0.5], y [-1.5, 0], z [0, 1] (the source's up is now z).
  EXPECT_NEAR(b.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(b.max.x(), 0.5, 1e-6);
  EXPECT_NEAR(b.min.y(), -1.5, 1e-6);
  EXPECT_NEAR(b.max.y(), 0.0, 1e-6);
  EXPECT_NEAR(b.min.z(), 0.0, 1e-6);
  EXPECT_NEAR(b.max.z(), 1.0, 1e-6);
  EXPECT_NEAR(signedVolume(m), 1 * 2 * 3 * 0.125, 1e-6);  // Winding still outward.
  // Z up, no scale: unchanged.
  const AlignedBox z = sim::loadMesh(path).bounds();
  EXPECT_NEAR(z.max.y(), 2.0, 1e-6);
  EXPECT_NEAR(z.max.z(), 3.0, 1e-6);
  // Bad options are errors naming the field.
  o.up_axis = "w";
  EXPECT_THROW(sim::loadMesh(path, o), InputError);
  o.up_axis = "z";
  o.scale = -1;
  try {
    sim::loadMesh(path, o);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scale"), std::string::npos);
  }
}

TEST(Mesh, LoadsObjPlyStlColladaGltf) {
  const sim::TriangleMesh box = yUpBox();
  for (const char* ext : {".obj", ".ply", ".stl"}) {
    const std::string p = tempPath(std::string("box") + ext);
    sim::saveMesh(box, p);
    const sim::TriangleMesh m = sim::loadMesh(p);
    EXPECT_EQ(m.numTriangles(), 12u) << ext;
    EXPECT_NEAR(signedVolume(m), 6.0, 1e-5) << ext;
  }
  // The unit cubes shipped with assimp-testmodels (Collada and glTF 2).
  for (const std::string rel :
       {"/Collada/cube_triangulate.dae", "/glTF2/BoxTextured-glTF/BoxTextured.gltf"}) {
    const std::string p = kModels + rel;
    if (!fs::exists(p)) GTEST_SKIP() << p << " missing (assimp-testmodels)";
    const sim::TriangleMesh m = sim::loadMesh(p);
    EXPECT_EQ(m.numTriangles(), 12u) << p;
    EXPECT_NEAR(m.bounds().size().x(), 1.0, 1e-5) << p;
    EXPECT_NEAR(m.bounds().size().z(), 1.0, 1e-5) << p;
  }
}

TEST(Mesh, BrokenEmptyOrMissingFilesAreErrorsNamingTheFile) {
  expectErrorNamingFile(tempPath("does_not_exist.obj"));
  const std::string empty = tempPath("empty.stl");
  writeText(empty, "");
  expectErrorNamingFile(empty);
  const std::string garbage = tempPath("garbage.ply");
  writeText(garbage, "ply\nformat nonsense 9.9\nelement vertex -3\n");
  expectErrorNamingFile(garbage);
  const std::string no_faces = tempPath("no_faces.obj");
  writeText(no_faces, "v 0 0 0\nv 1 0 0\n");
  expectErrorNamingFile(no_faces);
  expectErrorNamingFile(testing::TempDir());  // A directory.
  // assimp's own broken samples (not OutOfMemory.off: it makes assimp allocate hundreds of GB).
  for (const char* f : {"/invalid/empty.obj", "/invalid/empty.ply", "/invalid/malformed.obj"}) {
    if (fs::exists(kModels + f)) expectErrorNamingFile(kModels + f);
  }
  EXPECT_THROW(sim::saveMesh(yUpBox(), tempPath("box.xyz")), InputError);
  EXPECT_THROW(sim::saveMesh(sim::TriangleMesh{}, tempPath("empty_out.obj")), InputError);
}

TEST(Mesh, HumanZaeIsAnUprightFigureOfTheConfiguredHeight) {
  if (!fs::exists(kDefaultPersonMeshPath)) GTEST_SKIP() << "assimp-testmodels not installed";
  const sim::TriangleMesh unit = defaultPersonMesh();
  EXPECT_FALSE(defaultPersonIsFallback());
  EXPECT_GT(unit.numTriangles(), 10000u);  // The real figure, not the box fallback.
  for (double height : {1.75, 1.6, 2.0}) {
    const Eigen::Vector3d foot(3.0, -2.0, 0.5);
    const sim::TriangleMesh m = standMesh(unit, height, foot, 0.7);
    const AlignedBox b = m.bounds();
    EXPECT_NEAR(b.size().z(), height, 0.01);
    EXPECT_NEAR(b.min.z(), foot.z(), 1e-4);  // Feet on the floor.
    // Upright: much taller than wide; a person is at most ~0.65 of its height wide.
    EXPECT_LT(b.size().x(), 0.7 * height);
    EXPECT_LT(b.size().y(), 0.7 * height);
    // Centred on x, y (within the yaw-rotated box's half extent).
    EXPECT_NEAR(b.center().x(), foot.x(), 0.2);
    EXPECT_NEAR(b.center().y(), foot.y(), 0.2);
    // The head is at the top: the highest vertices lie near the vertical axis through the feet.
    Eigen::Vector3f top = m.vertices[0];
    for (const auto& v : m.vertices) {
      if (v.z() > top.z()) top = v;
    }
    EXPECT_LT((top.head<2>().cast<double>() - foot.head<2>()).norm(), 0.25);
  }
  // Read Z up as is, the Y-up Collada figure would lie on its back: its height is not along z.
  const AlignedBox lying = sim::loadMesh(kDefaultPersonMeshPath).bounds();
  EXPECT_LT(lying.size().z(), 0.5 * lying.size().y());
}

TEST(Mesh, MissingHumanFallsBackToBoxHumanoid) {
  const std::string missing = tempPath("no_such_human.zae");
  const sim::TriangleMesh m = defaultPersonMesh(missing);
  EXPECT_TRUE(defaultPersonIsFallback(missing));
  EXPECT_EQ(m.numTriangles(), boxHumanoid().numTriangles());
  const AlignedBox b = standMesh(m, 1.75, Eigen::Vector3d::Zero(), 0).bounds();
  EXPECT_NEAR(b.size().z(), 1.75, 1e-4);
  EXPECT_NEAR(b.min.z(), 0.0, 1e-5);
  EXPECT_NEAR(
      signedVolume(m),
      [] {
        // Sum of the box volumes (legs, torso, arms, neck, head), in normalised units.
        return 2 * 0.12 * 0.11 * 0.47 + 0.18 * 0.34 * 0.35 + 2 * 0.10 * 0.08 * 0.35 +
               0.1 * 0.08 * 0.04 + 0.14 * 0.13 * 0.14;
      }(),
      1e-5);
}

TEST(Mesh, PointTriangleDistance) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(pointTriangleDistance({0.2, 0.2, 0.5}, a, b, c), 0.5, 1e-12);  // Above the face.
  EXPECT_NEAR(pointTriangleDistance({-1, -1, 0}, a, b, c), std::sqrt(2.0), 1e-12);  // Vertex a.
  EXPECT_NEAR(pointTriangleDistance({0.5, -2, 0}, a, b, c), 2.0, 1e-12);            // Edge ab.
  EXPECT_NEAR(pointTriangleDistance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-12);    // Edge bc.
}

// The culled search returns the brute-force minimum over every triangle, bit for bit: at points
// all round the person figure and far from it, and on a box at its true distance.
TEST(Mesh, DistanceToMeshIsTheNearestTriangles) {
  const sim::TriangleMesh person = standMesh(defaultPersonMesh(), 1.8, {2.0, 3.0, 0.0}, 0.7);
  ASSERT_GT(person.triangles.size(), 100u);
  int n = 0;
  for (double x = -1.0; x <= 5.0; x += 0.9)
    for (double y = 0.0; y <= 6.0; y += 0.9)
      for (double z = -0.5; z <= 2.5; z += 0.55) {
        const Eigen::Vector3d p(x, y, z);
        double brute = std::numeric_limits<double>::infinity();
        for (const auto& t : person.triangles)
          brute = std::min(brute, pointTriangleDistance(p, person.vertices[t[0]].cast<double>(),
                                                        person.vertices[t[1]].cast<double>(),
                                                        person.vertices[t[2]].cast<double>()));
        ASSERT_EQ(distanceToMesh(person, p), brute) << p.transpose();
        ++n;
      }
  EXPECT_GT(n, 250);
  // A unit cube at the origin: the distance to a face, an edge and a corner.
  sim::TriangleMesh cube;
  for (int k = 0; k < 8; ++k) cube.vertices.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  for (const auto& q : std::vector<std::array<int, 4>>{
           {0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}}) {
    cube.triangles.emplace_back(q[0], q[1], q[2]);
    cube.triangles.emplace_back(q[0], q[2], q[3]);
  }
  EXPECT_NEAR(distanceToMesh(cube, {0.5, 0.5, -0.75}), 0.75, 1e-12);
  EXPECT_NEAR(distanceToMesh(cube, {0.5, 2.0, 2.0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(distanceToMesh(cube, {2.0, 2.0, 2.0}), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(distanceToMesh(cube, {0.5, 0.5, 0.4}), 0.4, 1e-12);  // Inside: to the nearest face.
  EXPECT_EQ(distanceToMesh(sim::TriangleMesh{}, {0, 0, 0}),
            std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace ooe::worlds::mesh_test
