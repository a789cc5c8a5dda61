// Vertex clustering (the renderer's object level of detail) against analytic geometry; units and
// axes of a Collada file as assimp applies them (docs/worlds.md).

#include "ooe/sim/mesh.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "ooe/sim/tests/test_meshes.h"

namespace ooe::sim {
namespace {

// A Collada file in centimetres, Z up: two triangles spanning 1000 x 500 x 300 units. assimp
// applies <unit> (10 x 5 x 3 m) and turns the scene to Y up, so up_axis: y gives it back as
// authored, and up_axis: z leaves it on its side.
TEST(LoadMesh, ColladaUnitAndUpAxisAsAssimpAppliesThem) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ooe_unit_" + std::to_string(::getpid()) + ".dae"))
          .string();
  std::ofstream(path) << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 1000 0 0 1000 500 0 0 500 300</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3"><param name="X" type="float"/>
      <param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common>
    </source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="2"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2 0 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)";
  MeshImportOptions y_up;
  y_up.up_axis = "y";
  const AlignedBox b = loadMesh(path, y_up).bounds();
  EXPECT_TRUE(b.min.isApprox(Eigen::Vector3d(0, 0, 0), 1e-5)) << b.min.transpose();
  EXPECT_TRUE(b.max.isApprox(Eigen::Vector3d(10, 5, 3), 1e-5)) << b.max.transpose();
  const AlignedBox z = loadMesh(path, MeshImportOptions{}).bounds();
  EXPECT_NEAR(z.size().z(), 5.0, 1e-5);  // On its side: y became z.
  std::filesystem::remove(path);
}

TEST(ClusterVertices, SphereKeepsItsShapeWithFarFewerTriangles) {
  const Eigen::Vector3d c(0.3, -0.2, 1.0);
  const double radius = 0.5, cell = 0.02;
  const TriangleMesh fine = testing::makeSphere(c, radius, 192, 384);
  const TriangleMesh coarse = clusterVertices(fine, cell);
  std::printf("sphere %zu -> %zu triangles, %zu -> %zu vertices\n", fine.numTriangles(),
              coarse.numTriangles(), fine.vertices.size(), coarse.vertices.size());
  EXPECT_LT(coarse.numTriangles() * 3, fine.numTriangles());
  EXPECT_GT(coarse.numTriangles(), 1000u);
  ASSERT_EQ(coarse.normals.size(), coarse.vertices.size());
  // A cluster's mean lies inside the convex sphere and within a cell diagonal of its surface.
  for (const auto& v : coarse.vertices) {
    const double d = (v.cast<double>() - c).norm();
    EXPECT_LE(d, radius + 1e-5);
    EXPECT_GE(d, radius - cell * std::sqrt(3.0));
  }
  std::set<std::array<int, 3>> unique;
  int outward = 0;
  for (const auto& t : coarse.triangles) {
    ASSERT_NE(t[0], t[1]);
    ASSERT_NE(t[1], t[2]);
    ASSERT_NE(t[0], t[2]);
    std::array<int, 3> s = {t[0], t[1], t[2]};
    std::sort(s.begin(), s.end());
    EXPECT_TRUE(unique.insert(s).second) << "repeated triangle";
    const Eigen::Vector3d a = coarse.vertices[t[0]].cast<double>(),
                          b = coarse.vertices[t[1]].cast<double>(),
                          e = coarse.vertices[t[2]].cast<double>();
    outward += (b - a).cross(e - a).dot((a + b + e) / 3 - c) > 0;
  }
  // Clustering may fold a sliver near the poles; the winding survives almost everywhere.
  EXPECT_GT(outward, 0.99 * coarse.numTriangles());
  for (size_t i = 0; i < coarse.vertices.size(); ++i) {
    const Eigen::Vector3d radial = (coarse.vertices[i].cast<double>() - c).normalized();
    EXPECT_GT(coarse.normals[i].cast<double>().dot(radial), 0.99);
  }
}

TEST(ClusterVertices, DistinctCellsComeBackUnchangedAndZeroCellCopies) {
  const TriangleMesh box = testing::makeBox({0.01, 0.01, 0.01}, {1.01, 0.51, 2.01});
  for (double cell : {0.0, 0.02, 0.3}) {
    const TriangleMesh out = clusterVertices(box, cell);
    ASSERT_EQ(out.vertices.size(), box.vertices.size()) << cell;
    for (size_t i = 0; i < box.vertices.size(); ++i)
      EXPECT_EQ(out.vertices[i], box.vertices[i]) << cell;
    EXPECT_EQ(out.triangles, box.triangles) << cell;
  }
  // A cell larger than the box collapses it entirely.
  EXPECT_EQ(clusterVertices(box, 5.0).numTriangles(), 0u);
}

TEST(ClusterVertices, CellIndicesPastTheKeyRangeLeaveTheMeshAsItIs) {
  // 1e-300 m cells overflow a 64-bit index; 1 mm cells cover +-1 km, and this box reaches 3 km.
  const TriangleMesh small = testing::makeBox({0.01, 0.01, 0.01}, {1.01, 0.51, 2.01});
  const TriangleMesh far = testing::makeBox({2999.0, 0.0, 0.0}, {3000.0, 1.0, 1.0});
  for (const auto& [mesh, cell] : {std::pair{&small, 1e-300}, std::pair{&far, 1e-3}}) {
    const TriangleMesh out = clusterVertices(*mesh, cell);
    ASSERT_EQ(out.vertices.size(), mesh->vertices.size()) << cell;
    for (size_t i = 0; i < mesh->vertices.size(); ++i)
      EXPECT_EQ(out.vertices[i], mesh->vertices[i]) << cell;
    EXPECT_EQ(out.triangles, mesh->triangles) << cell;
  }
}

}  // namespace
}  // namespace ooe::sim
