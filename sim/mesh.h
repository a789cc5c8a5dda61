#pragma once
// Triangle meshes: loaded from any assimp format and written with assimp's exporter.
// Convention: Z up, metres (ROS). Triangles wind counter-clockwise seen from outside (outward
// normals), which the renderer's back-face culling relies on.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"

namespace ooe::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;    // Per vertex; may be empty (renderer uses face normals).
  std::vector<Eigen::Vector3i> triangles;  // Indices into vertices, CCW from outside.

  size_t numTriangles() const { return triangles.size(); }
  AlignedBox bounds() const;
  void append(const TriangleMesh& other);
  void transform(const Transformation& T);
};

// Appends the faces of `box` whose bit is set in `faces` (bit 0 -x, 1 +x, 2 -y, 3 +y, 4 -z, 5 +z;
// default all six), each as two triangles CCW from outside with the face normal on its vertices.
void appendBox(const AlignedBox& box, TriangleMesh* mesh, unsigned faces = 0x3f);

struct MeshImportOptions {
  std::string up_axis = "z";  // Source up axis: z (ROS) or y (glTF, Collada defaults, many tools).
  double scale = 1.0;         // Multiplies coordinates (e.g. 0.01 for centimetres).

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("up_axis", up_axis, "source up axis: z | y");
    v("scale", scale, "coordinate scale to metres");
  }
};

// Loads every mesh in the file, flattened with node transforms, converted to Z up and metres.
// Any format assimp reads (OBJ, PLY, STL, Collada .dae/.zae, glTF/.glb, ...). `up_axis` is the up
// axis of the coordinates as assimp returns them: assimp applies a Collada file's own <up_axis> and
// returns Collada and glTF scenes Y up, so those need up_axis: y. Only triangles are kept.
// Throws ooe::InputError naming the file for a missing, unreadable or empty file.
TriangleMesh loadMesh(const std::string& path, const MeshImportOptions& options = {});
// Vertex clustering (Rossignac & Borrel 1993): vertices in the same cell_m grid cell merge into
// their mean (normals: normalised mean); triangles that collapse or repeat are dropped. Every
// vertex moves by less than a cell diagonal; a mesh whose vertices are all in distinct cells comes
// back unchanged. Deterministic (clusters numbered by first vertex). cell_m <= 0, or a mesh
// reaching past 2^20 cells from the origin on an axis: a copy.
TriangleMesh clusterVertices(const TriangleMesh& mesh, double cell_m);
// Writes with assimp's exporter; the format follows the extension (.obj, .ply, .stl).
// Throws ooe::InputError on failure.
void saveMesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace ooe::sim
