#include "planner/model/geometry.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <fstream>

#include "planner/core/error.hpp"

namespace planner {
namespace {

// Tessellation used for counting primitive triangles; renderers use the same numbers.
constexpr int kRoundSegments = 32;
constexpr int kSphereRings = 16;

void appendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
                TriangleMesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by aiProcess_Triangulate
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) appendNode(scene, node->mChildren[c], X, scale, out);
}

}  // namespace

TriangleMeshPtr loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!std::ifstream(path).good()) fail("mesh '", path, "': file not found or not readable");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    fail("mesh '", path, "': assimp could not read it: ", importer.GetErrorString());
  auto mesh = std::make_shared<TriangleMesh>();
  appendNode(scene, scene->mRootNode, aiMatrix4x4(), scale, *mesh);
  if (mesh->triangles.empty()) fail("mesh '", path, "': holds no triangles");
  return mesh;
}

Shape Shape::box(const Eigen::Vector3d& size) {
  Shape s;
  s.type = ShapeType::Box;
  s.size = size;
  return s;
}
Shape Shape::sphere(double radius) {
  Shape s;
  s.type = ShapeType::Sphere;
  s.radius = radius;
  return s;
}
Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = ShapeType::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}
Shape Shape::fromMesh(TriangleMeshPtr mesh, std::string path) {
  Shape s;
  s.type = ShapeType::Mesh;
  s.mesh = std::move(mesh);
  s.mesh_path = std::move(path);
  return s;
}

std::size_t Shape::triangleCount() const {
  switch (type) {
    case ShapeType::Box:
      return 12;
    case ShapeType::Sphere:
      return 2 * kRoundSegments * (kSphereRings - 1);
    case ShapeType::Cylinder:
      return 4 * kRoundSegments;
    case ShapeType::Mesh:
      return mesh ? mesh->triangles.size() : 0;
  }
  return 0;
}

Eigen::AlignedBox3d Shape::localBounds() const {
  Eigen::AlignedBox3d box;
  switch (type) {
    case ShapeType::Box:
      box.extend(-size / 2);
      box.extend(size / 2);
      break;
    case ShapeType::Sphere:
      box.extend(Eigen::Vector3d::Constant(-radius));
      box.extend(Eigen::Vector3d::Constant(radius));
      break;
    case ShapeType::Cylinder:
      box.extend(Eigen::Vector3d(-radius, -radius, -length / 2));
      box.extend(Eigen::Vector3d(radius, radius, length / 2));
      break;
    case ShapeType::Mesh:
      if (mesh)
        for (const auto& v : mesh->vertices) box.extend(v);
      break;
  }
  return box;
}

const char* toString(ShapeType type) {
  switch (type) {
    case ShapeType::Box:
      return "box";
    case ShapeType::Sphere:
      return "sphere";
    case ShapeType::Cylinder:
      return "cylinder";
    case ShapeType::Mesh:
      return "mesh";
  }
  return "?";
}

}  // namespace planner
