// Mesh files through Assimp, welded into one indexed surface.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <unordered_map>

#include "armada/common/error.hpp"
#include "armada/model/solid.hpp"
#include "lattice_cell.hpp"

namespace armada {
namespace {

// Files beyond this are refused before Assimp reads them: a 2 M-triangle binary STL is 100 MB.
constexpr std::uintmax_t kMaxMeshFileBytes = 256ull << 20;

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                 const Eigen::Vector3d& scale, const Pose& pose,
                 std::vector<Eigen::Vector3d>& vertices, std::vector<std::array<int, 3>>& faces) {
  const aiMatrix4x4 to_file = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = to_file * mesh.mVertices[v];
      vertices.push_back(pose * Eigen::Vector3d(p.x * scale.x(), p.y * scale.y(), p.z * scale.z()));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by Triangulate
      faces.push_back({base + static_cast<int>(face.mIndices[0]),
                       base + static_cast<int>(face.mIndices[1]),
                       base + static_cast<int>(face.mIndices[2])});
    }
    if (faces.size() > kMaxMeshTriangles) return;
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    append_node(scene, *node.mChildren[c], to_file, scale, pose, vertices, faces);
}

}  // namespace

std::string resolve_mesh_path(const std::string& urdf_path, const std::string& filename,
                              const std::string& field) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(urdf_path).parent_path();
  if (filename.rfind("file://", 0) == 0) return filename.substr(7);
  if (filename.rfind("package://", 0) != 0)
    return fs::path(filename).is_absolute() ? filename : (dir / filename).string();
  const std::string rest_of = filename.substr(10);
  const size_t slash = rest_of.find('/');
  if (slash == std::string::npos) throw Error(urdf_path, field, "package:// needs PKG/path");
  const fs::path rest = rest_of.substr(slash + 1);
  for (fs::path d = dir;; d = d.parent_path()) {
    if (fs::exists(d / rest)) return (d / rest).string();
    if (d == d.parent_path()) break;
  }
  throw Error(urdf_path, field,
              "cannot find '" + filename + "' (no folder above the URDF holds " + rest.string() +
                  ")");
}

TriangleMesh read_mesh_file(const std::string& path, const Eigen::Vector3d& scale,
                            const Pose& pose) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec || !std::filesystem::is_regular_file(path)) throw Error(path, "mesh", "cannot open file");
  if (bytes > kMaxMeshFileBytes)
    throw Error(path, "mesh", "larger than 256 MB; simplify the mesh first");
  if (!scale.allFinite() || (scale.array() <= 0).any() || (scale.array() > 1e3).any())
    throw Error(path, "mesh scale", "must be positive, finite and at most 1000");
  Assimp::Importer importer;
  // Collada files declare their up axis; keep the file's own frame as URDF does.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw Error(path, "mesh", std::string("unreadable: ") + importer.GetErrorString());
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), scale, pose, vertices, faces);
  if (faces.size() > kMaxMeshTriangles)
    throw Error(path, "mesh", "more than 2,000,000 triangles; simplify the mesh first");
  for (const auto& v : vertices)
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > 1e3)
      throw Error(path, "mesh", "a vertex is not finite or lies beyond 1 km");
  TriangleMesh mesh = clean_mesh(std::move(vertices), faces);
  if (mesh.triangles.empty()) throw Error(path, "mesh", "has no triangles of positive area");
  return mesh;
}

TriangleMesh clean_mesh(std::vector<Eigen::Vector3d> vertices,
                        const std::vector<std::array<int, 3>>& triangles) {
  // Weld on a 1 nm lattice: files that repeat each corner per face (STL) become one surface.
  std::unordered_map<LatticeCell, int, LatticeCellHash> index;
  TriangleMesh mesh;
  std::vector<int> remap(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3d& v = vertices[i];
    const LatticeCell k{std::llround(v.x() * 1e9), std::llround(v.y() * 1e9), std::llround(v.z() * 1e9)};
    auto [it, fresh] = index.emplace(k, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(v);
    remap[i] = it->second;
  }
  std::unordered_map<long long, int> edge_uses;
  const long long n = static_cast<long long>(mesh.vertices.size());
  for (const auto& t : triangles) {
    const std::array<int, 3> w{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    const Eigen::Vector3d& a = mesh.vertices[w[0]];
    if ((mesh.vertices[w[1]] - a).cross(mesh.vertices[w[2]] - a).norm() < 1e-18) continue;
    mesh.triangles.push_back(w);
    for (int e = 0; e < 3; ++e) {
      const long long u = w[e], v = w[(e + 1) % 3];
      ++edge_uses[std::min(u, v) * n + std::max(u, v)];
    }
  }
  for (const auto& [edge, uses] : edge_uses) mesh.open_edges += uses != 2;
  return mesh;
}

}  // namespace armada
