// Vertex clustering (the renderer's object level of detail) against analytic geometry.

#include "ooe/sim/mesh.h"

#include <gtest/gtest.h>

#include <set>

#include "ooe/sim/tests/test_meshes.h"

namespace ooe::sim {
namespace {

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

}  // namespace
}  // namespace ooe::sim
