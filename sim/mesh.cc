// Implementation of sim/mesh.h: assimp import/export of triangle meshes.
#include "ooe/sim/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "ooe/common/config.h"
#include "ooe/common/status.h"

namespace ooe::sim {

void appendBox(const AlignedBox& box, TriangleMesh* mesh, unsigned faces) {
  for (int f = 0; f < 6; ++f) {
    if ((faces & (1u << f)) == 0) continue;
    const int a = f / 2;
    const bool positive = (f % 2) == 1;
    // u x v = outward normal: cyclic order for +, swapped for -.
    int u = (a + 1) % 3, v = (a + 2) % 3;
    if (!positive) std::swap(u, v);
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    n[a] = positive ? 1.f : -1.f;
    const double fixed = positive ? box.max[a] : box.min[a];
    const int base = static_cast<int>(mesh->vertices.size());
    const double us[4] = {box.min[u], box.max[u], box.max[u], box.min[u]};
    const double vs[4] = {box.min[v], box.min[v], box.max[v], box.max[v]};
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector3d p;
      p[a] = fixed;
      p[u] = us[k];
      p[v] = vs[k];
      mesh->vertices.push_back(p.cast<float>());
      mesh->normals.push_back(n);
    }
    mesh->triangles.emplace_back(base, base + 1, base + 2);
    mesh->triangles.emplace_back(base, base + 2, base + 3);
  }
}

AlignedBox TriangleMesh::bounds() const {
  AlignedBox box;
  if (vertices.empty()) return box;
  box.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  // Only vertices used by triangles count (unused vertices are not geometry).
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = vertices[t[k]].cast<double>();
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  }
  if (triangles.empty()) box = AlignedBox{};
  return box;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  const bool keep_normals = normals.size() == vertices.size() &&
                            other.normals.size() == other.vertices.size() &&
                            (!normals.empty() || vertices.empty());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  if (keep_normals) {
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  } else {
    normals.clear();
  }
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

void TriangleMesh::transform(const Transformation& T) {
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Matrix3d N = R.inverse().transpose();
  for (auto& v : vertices) v = (T * v.cast<double>()).cast<float>();
  for (auto& n : normals) {
    Eigen::Vector3d m = N * n.cast<double>();
    const double len = m.norm();
    if (len > 0) m /= len;
    n = m.cast<float>();
  }
  // A reflection reverses the winding; restore CCW-from-outside.
  if (R.determinant() < 0) {
    for (auto& t : triangles) std::swap(t[1], t[2]);
  }
}

bool MeshImportOptions::isValid(std::string* why) const {
  if (up_axis != "z" && up_axis != "y") return invalid(why, "up_axis", "must be z or y");
  if (!std::isfinite(scale) || scale <= 0) return invalid(why, "scale", "must be > 0");
  return true;
}

namespace {

void flatten(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh* out,
             bool* all_normals) {
  const aiMatrix4x4 M = parent * node->mTransformation;
  aiMatrix3x3 Mn(M);
  Mn.Inverse().Transpose();
  const bool flip = aiMatrix3x3(M).Determinant() < 0;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    if ((mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const int offset = static_cast<int>(out->vertices.size());
    if (!mesh->HasNormals()) *all_normals = false;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = M * mesh->mVertices[v];
      out->vertices.emplace_back(p.x, p.y, p.z);
      if (mesh->HasNormals()) {
        aiVector3D n = Mn * mesh->mNormals[v];
        n.Normalize();
        out->normals.emplace_back(n.x, n.y, n.z);
      } else {
        out->normals.emplace_back(0.f, 0.f, 0.f);
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // Points and lines are not surfaces.
      Eigen::Vector3i t(offset + static_cast<int>(face.mIndices[0]),
                        offset + static_cast<int>(face.mIndices[1]),
                        offset + static_cast<int>(face.mIndices[2]));
      if (flip) std::swap(t[1], t[2]);
      out->triangles.push_back(t);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    flatten(scene, node->mChildren[c], M, out, all_normals);
  }
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshImportOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError(path + ": import." + why);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": mesh file not found");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": mesh path is a directory, not a file");
  }
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(path + ": mesh file is empty");

  Assimp::Importer importer;
  // Keep triangles only; points and lines are dropped. No vertex welding or re-ordering beyond
  // what assimp's loaders do, so a round trip keeps the triangle count.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType |
                                                     aiProcess_JoinIdenticalVertices |
                                                     aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  bool all_normals = true;
  flatten(scene, scene->mRootNode, aiMatrix4x4(), &mesh, &all_normals);
  if (mesh.triangles.empty()) throw InputError(path + ": mesh file has no triangles");
  if (!all_normals) mesh.normals.clear();
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) throw InputError(path + ": mesh has non-finite vertex coordinates");
  }

  // Convert to Z up, metres. Y up -> Z up is +90 deg about x: (x, y, z) -> (x, -z, y), a proper
  // rotation, so the winding is kept.
  Transformation T = Transformation::Identity();
  if (options.up_axis == "y") {
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    T.linear() = R;
  }
  T.linear() *= options.scale;
  if (!T.isApprox(Transformation::Identity())) mesh.transform(T);
  return mesh;
}

void saveMesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = lowerExtension(path);
  std::string format;
  if (ext == ".obj") {
    format = "objnomtl";  // One self-contained file.
  } else if (ext == ".ply") {
    format = "ply";
  } else if (ext == ".stl") {
    format = "stl";
  } else {
    throw InputError(path + ": unsupported mesh format '" + ext + "' (use .obj, .ply or .stl)");
  }
  if (mesh.triangles.empty()) throw InputError(path + ": refusing to write an empty mesh");

  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mName = "ooe";
  scene->mMaterials = new aiMaterial*[1];
  scene->mMaterials[0] = new aiMaterial();
  scene->mNumMaterials = 1;
  scene->mMeshes = new aiMesh*[1];
  scene->mMeshes[0] = new aiMesh();
  scene->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mRootNode->mNumMeshes = 1;

  aiMesh* m = scene->mMeshes[0];
  m->mMaterialIndex = 0;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    const auto& v = mesh.vertices[i];
    m->mVertices[i] = aiVector3D(v.x(), v.y(), v.z());
  }
  if (mesh.normals.size() == mesh.vertices.size()) {
    m->mNormals = new aiVector3D[m->mNumVertices];
    for (unsigned i = 0; i < m->mNumVertices; ++i) {
      const auto& n = mesh.normals[i];
      m->mNormals[i] = aiVector3D(n.x(), n.y(), n.z());
    }
  }
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    aiFace& face = m->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) face.mIndices[k] = static_cast<unsigned>(mesh.triangles[f][k]);
  }

  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format, path) != AI_SUCCESS) {
    throw OutputError(path + ": cannot write mesh: " + exporter.GetErrorString());
  }
}

TriangleMesh clusterVertices(const TriangleMesh& mesh, double cell_m) {
  if (!(cell_m > 0)) return mesh;
  const size_t n = mesh.vertices.size();
  const bool normals = mesh.normals.size() == n && n > 0;
  // 21 bits per axis around the origin: cells of 1 mm cover +-1 km. A mesh reaching past that
  // range in cells (or a cell so small that the index overflows) is left as it is: clustering
  // only saves drawing time, and a wrapped key would merge far-apart vertices.
  constexpr int64_t kOff = 1 << 20;
  double max_abs = 0;
  for (const Eigen::Vector3f& p : mesh.vertices)
    max_abs = std::max(max_abs, static_cast<double>(p.cwiseAbs().maxCoeff()));
  if (!(max_abs / cell_m < static_cast<double>(kOff - 1))) return mesh;
  auto key = [cell_m](const Eigen::Vector3f& p) {
    constexpr uint64_t kMask = (1u << 21) - 1;
    const auto axis = [&](float x) {
      return static_cast<uint64_t>(static_cast<int64_t>(std::floor(x / cell_m)) + kOff) & kMask;
    };
    return (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
  };
  std::unordered_map<uint64_t, int> cluster_of_cell;
  std::vector<int> cluster(n);
  std::vector<Eigen::Vector3d> sum, nsum;
  std::vector<int> count;
  for (size_t i = 0; i < n; ++i) {
    const auto [it, inserted] =
        cluster_of_cell.emplace(key(mesh.vertices[i]), static_cast<int>(sum.size()));
    if (inserted) {
      sum.emplace_back(Eigen::Vector3d::Zero());
      nsum.emplace_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    const int c = it->second;
    cluster[i] = c;
    sum[c] += mesh.vertices[i].cast<double>();
    if (normals) nsum[c] += mesh.normals[i].cast<double>();
    ++count[c];
  }
  TriangleMesh out;
  out.vertices.reserve(sum.size());
  for (size_t c = 0; c < sum.size(); ++c) out.vertices.push_back((sum[c] / count[c]).cast<float>());
  if (normals) {
    for (size_t c = 0; c < sum.size(); ++c) {
      const double len = nsum[c].norm();
      out.normals.push_back(len > 1e-12 ? Eigen::Vector3f((nsum[c] / len).cast<float>())
                                        : Eigen::Vector3f::UnitZ());
    }
  }
  std::unordered_set<uint64_t> seen;  // Sorted cluster triple (21 bits each): drop repeats.
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3i c(cluster[t[0]], cluster[t[1]], cluster[t[2]]);
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;  // Collapsed.
    std::array<int, 3> sorted = {c[0], c[1], c[2]};
    std::sort(sorted.begin(), sorted.end());
    const uint64_t k = (static_cast<uint64_t>(sorted[0]) << 42) |
                       (static_cast<uint64_t>(sorted[1]) << 21) | static_cast<uint64_t>(sorted[2]);
    if (!seen.insert(k).second) continue;
    out.triangles.push_back(c);
  }
  return out;
}

}  // namespace ooe::sim
