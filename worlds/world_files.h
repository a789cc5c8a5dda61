#pragma once
// Worlds assembled from files: an SDF world (Gazebo's .world, models included by model:// URI) and
// a plain list of meshes, each placed by a pose. Both come out as one triangle mesh in the world
// frame (z up, metres), as the renderer and the collision checker take it.

#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::worlds {

// One mesh of `world: {type: meshes, parts: [...]}`.
struct MeshPart {
  std::string file;  // Mesh file (relative to the scenario file).
  // Placement in the world: x, y, z [m], roll, pitch, yaw [rad], as SDF's <pose> (rotation
  // R = Rz(yaw) Ry(pitch) Rx(roll), applied after the scale).
  std::vector<double> pose = {0, 0, 0, 0, 0, 0};
  std::vector<double> scale = {1, 1, 1};  // Per-axis scale of the file's coordinates, > 0.
  // The file's up axis: z, y, or auto (y for Collada and glTF, which assimp returns Y up, z else).
  std::string up_axis = "auto";

  template <class V>
  void visit(V& v) {
    v("file", file, "mesh file");
    v("pose", pose, "x, y, z [m], roll, pitch, yaw [rad]");
    v("scale", scale, "scale per axis x, y, z");
    v("up_axis", up_axis, "the file's up axis: auto | z | y");
  }
};

// Checks a part (file existence aside); the message names the field.
bool isValidPart(const MeshPart& part, std::string* why);

// The rotation convention of SDF's <pose> (and MeshPart::pose): x y z roll pitch yaw.
Transformation poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);

// The up axis assimp leaves a file in, for up_axis auto: y for Collada (.dae, .zae) and glTF
// (.gltf, .glb), z for every other format.
std::string autoUpAxis(const std::string& path);

// A mesh file through sim::loadMesh, read once per process: a sweep loads its world to validate
// the scenario, again for the failed-trial skeleton, and once more in every forked worker (which
// inherits this cache); a 2 M-triangle OBJ took ~4 s in assimp each time, and an SDF world reads
// every model's meshes. Keyed by path, import options and the file's size and modification time,
// so an edited file is read again; up to kMeshCacheTriangles triangles are kept. Prints progress
// for files over 10 MB. Throws as sim::loadMesh.
sim::TriangleMesh loadMeshFile(const std::string& path, const sim::MeshImportOptions& import);
inline constexpr size_t kMeshCacheTriangles = 8'000'000;  // ~200 MB of meshes.

// The meshes of `parts`, each loaded through assimp, scaled, posed and appended in order. Throws
// InputError naming parts[i] for a file that cannot be read.
sim::TriangleMesh loadMeshParts(const std::vector<MeshPart>& parts);

// What an SDF world file is made of, besides its mesh (for `ooe validate` and the docs).
struct SdfWorldInfo {
  int models = 0;                  // Models placed (in the world, included or nested).
  int visuals = 0;                 // Visual geometries turned into triangles.
  std::vector<std::string> notes;  // What was read in a way worth saying (skipped lights, ...).
};

// Reads an SDF world (or model) file: every <model> in <world>, every <include> whose <uri> is
// model://NAME/... (looked up as NAME/ in each folder of model_path in turn, as Gazebo does along
// GAZEBO_MODEL_PATH; the model's file named by its model.config, else model.sdf), file:// or a path
// relative to the including file; nested models; each link's <visual> geometry (its <collision>
// geometry where a link has no visual): <mesh> (<uri>, <scale>), <box>, <cylinder>, <sphere> and
// <plane> (a 0.1 m slab under the plane, of its <size>). Poses compose world <- model <- link <-
// visual. A model://ground_plane or model://sun not found along model_path stands for Gazebo's
// own: a 100 x 100 m ground plane at z = 0, and a light (nothing to draw). Throws InputError
// "FILE:LINE: ..." for what it cannot read: a missing model or mesh, a malformed pose, a
// geometry or pose form it does not support.
sim::TriangleMesh loadSdfWorld(const std::string& file, const std::vector<std::string>& model_path,
                               SdfWorldInfo* info = nullptr);

}  // namespace ooe::worlds
