#include "planner/model/mesh_file.hpp"

#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <fstream>
#include <map>
#include <memory>

#include "planner/core/error.hpp"

namespace planner {
namespace {

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// glTF's +Y up becomes +Z up: a quarter turn about x.
aiMatrix4x4 yUpToZUp() {
  return aiMatrix4x4(1, 0, 0, 0,   //
                     0, 0, -1, 0,  //
                     0, 1, 0, 0,   //
                     0, 0, 0, 1);
}

struct PartBuilder {
  std::shared_ptr<TriangleMesh> mesh = std::make_shared<TriangleMesh>();
  std::optional<Eigen::Vector4d> rgba;
  std::string material;
  std::string texture;
  std::shared_ptr<const EmbeddedTexture> embedded;
};

// The image of an embedded texture ("*N"), copied out of assimp's scene; null if it has none.
std::shared_ptr<const EmbeddedTexture> embeddedTexture(const aiScene* scene, const std::string& name) {
  const aiTexture* t = scene->GetEmbeddedTexture(name.c_str());
  if (t == nullptr || t->pcData == nullptr) return nullptr;
  auto out = std::make_shared<EmbeddedTexture>();
  out->format = t->achFormatHint;
  if (t->mHeight == 0) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(t->pcData);
    out->data.assign(bytes, bytes + t->mWidth);
    return out;
  }
  out->width = static_cast<int>(t->mWidth);
  out->height = static_cast<int>(t->mHeight);
  out->data.reserve(std::size_t(t->mWidth) * t->mHeight * 4);
  for (std::size_t i = 0; i < std::size_t(t->mWidth) * t->mHeight; ++i) {
    const aiTexel& x = t->pcData[i];
    out->data.insert(out->data.end(), {x.r, x.g, x.b, x.a});
  }
  return out;
}

// The diffuse texture a material names: a file beside the mesh file (URL-ish prefixes and
// escapes that exporters write undone), "*N" for an embedded one, "" for none.
std::string textureOf(const aiMaterial* material, const std::string& mesh_path) {
  aiString name;
  if (material == nullptr || material->GetTextureCount(aiTextureType_DIFFUSE) == 0 ||
      material->GetTexture(aiTextureType_DIFFUSE, 0, &name) != AI_SUCCESS)
    return "";
  std::string file = name.C_Str();
  if (file.empty()) return "";
  if (file[0] == '*') return file;
  if (file.rfind("file://", 0) == 0) file = file.substr(7);
  for (std::size_t i; (i = file.find("%20")) != std::string::npos;) file.replace(i, 3, " ");
  std::replace(file.begin(), file.end(), '\\', '/');
  if (file[0] == '/') return file;
  const auto slash = mesh_path.find_last_of('/');
  return slash == std::string::npos ? file : mesh_path.substr(0, slash + 1) + file;
}

// The colour a file gives a material; nothing for the stand-in assimp makes for files that
// have none (STL, OBJ without .mtl).
std::optional<Eigen::Vector4d> diffuseOf(const aiMaterial* material) {
  if (material == nullptr || std::string(material->GetName().C_Str()) == AI_DEFAULT_MATERIAL_NAME) return std::nullopt;
  aiColor4D c;
  if (material->Get(AI_MATKEY_COLOR_DIFFUSE, c) != AI_SUCCESS) return std::nullopt;
  float opacity = 1.0f;
  if (material->Get(AI_MATKEY_OPACITY, opacity) != AI_SUCCESS) opacity = 1.0f;
  // Some exporters write a transparent diffuse alpha and mean an opaque surface; the opacity
  // key is what assimp's importers fill from the format's own transparency.
  return Eigen::Vector4d(c.r, c.g, c.b, std::clamp(double(opacity), 0.0, 1.0));
}

void appendMesh(const aiMesh* mesh, const aiMatrix4x4& X, const Eigen::Vector3d& scale, bool textured,
                TriangleMesh& out) {
  const int base = static_cast<int>(out.vertices.size());
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    const aiVector3D p = X * mesh->mVertices[v];
    out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    if (!textured) continue;
    const bool has = mesh->HasTextureCoords(0);
    out.uvs.emplace_back(has ? mesh->mTextureCoords[0][v].x : 0.0f, has ? mesh->mTextureCoords[0][v].y : 0.0f);
  }
  // A transform that mirrors (negative determinant) turns the winding: keep it outward.
  const bool mirrored = X.Determinant() < 0;
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines left by aiProcess_Triangulate
    const int a = base + static_cast<int>(face.mIndices[0]);
    const int b = base + static_cast<int>(face.mIndices[1]);
    const int c = base + static_cast<int>(face.mIndices[2]);
    out.triangles.emplace_back(a, mirrored ? c : b, mirrored ? b : c);
  }
}

struct NodeWalk {
  const aiScene* scene;
  std::string path;
  Eigen::Vector3d scale;
  std::vector<PartBuilder> parts;
  std::map<unsigned, std::size_t> part_of_material;
};

void appendNode(NodeWalk& walk, const aiNode* node, const aiMatrix4x4& parent) {
  const aiScene* scene = walk.scene;
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    auto [it, added] = walk.part_of_material.emplace(mesh->mMaterialIndex, walk.parts.size());
    if (added) {
      PartBuilder part;
      const aiMaterial* material =
          mesh->mMaterialIndex < scene->mNumMaterials ? scene->mMaterials[mesh->mMaterialIndex] : nullptr;
      part.rgba = diffuseOf(material);
      if (material) part.material = material->GetName().C_Str();
      part.texture = textureOf(material, walk.path);
      if (!part.texture.empty() && part.texture[0] == '*') part.embedded = embeddedTexture(scene, part.texture);
      walk.parts.push_back(std::move(part));
    }
    PartBuilder& part = walk.parts[it->second];
    appendMesh(mesh, X, walk.scale, !part.texture.empty(), *part.mesh);
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) appendNode(walk, node->mChildren[c], X);
}

}  // namespace

std::string meshPlacementRule(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "dae") return "collada";
  if (ext == "gltf" || ext == "glb") return "gltf";
  return "plain";
}

std::vector<MeshPart> loadMeshParts(const std::string& path, const Eigen::Vector3d& scale) {
  if (!std::ifstream(path).good()) fail("mesh '", path, "': file not found or not readable");
  Assimp::Importer importer;
  // COLLADA's up axis is left alone (RViz's placement); its unit scale stays in the root node.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    fail("mesh '", path, "': assimp could not read it: ", importer.GetErrorString());
  const aiMatrix4x4 root = meshPlacementRule(path) == "gltf" ? yUpToZUp() : aiMatrix4x4();
  NodeWalk walk{scene, path, scale, {}, {}};
  appendNode(walk, scene->mRootNode, root);
  std::vector<MeshPart> parts;
  for (auto& b : walk.parts)
    if (!b.mesh->triangles.empty()) parts.push_back(MeshPart{b.mesh, b.rgba, b.material, b.texture, b.embedded});
  if (parts.empty()) fail("mesh '", path, "': holds no triangles");
  return parts;
}

TriangleMeshPtr mergeMeshParts(const std::vector<MeshPart>& parts) {
  if (parts.size() == 1 && parts.front().mesh->uvs.empty()) return parts.front().mesh;
  auto merged = std::make_shared<TriangleMesh>();
  for (const auto& part : parts) {
    const int base = static_cast<int>(merged->vertices.size());
    merged->vertices.insert(merged->vertices.end(), part.mesh->vertices.begin(), part.mesh->vertices.end());
    for (const auto& t : part.mesh->triangles) merged->triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
  return merged;
}

TriangleMeshPtr loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  return mergeMeshParts(loadMeshParts(path, scale));
}

}  // namespace planner
