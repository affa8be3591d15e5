#pragma once
// Reading mesh files (OBJ, STL, PLY, COLLADA, glTF/GLB and whatever else assimp reads) into
// triangle meshes placed in their link frame the way ROS tools place them:
// - the file's own node hierarchy is applied;
// - COLLADA: the <unit meter="..."/> scale is applied and <up_axis> is ignored, as RViz does
//   (URDF origins in ROS description packages are written against that);
// - glTF/GLB: Y is up by the format's definition and is turned to Z up (as Gazebo does);
// - OBJ, STL, PLY carry no axis and are taken as they are.
// Materials: every sub-mesh keeps the diffuse colour (and opacity) of its material and its
// diffuse texture with the texture coordinates; files without materials of their own (STL, OBJ
// without .mtl) give none.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "planner/model/geometry.hpp"

namespace planner {

/// The triangles of one material of a mesh file.
struct MeshPart {
  TriangleMeshPtr mesh;
  std::optional<Eigen::Vector4d> rgba;  ///< diffuse colour and opacity, if the file gives a material
  std::string material;                 ///< the material's name in the file
  /// The material's diffuse texture: an image file (resolved against the mesh file's folder)
  /// when the file names one and the part has texture coordinates (then mesh->uvs is filled);
  /// "*N" for a texture embedded in the file (GLB), whose image is then `embedded`.
  std::string texture;
  std::shared_ptr<const EmbeddedTexture> embedded;
};

/// Reads a mesh file into one part per material (in the order the materials first appear),
/// applying the placement rules above and then the per-axis `scale` (URDF <mesh scale>).
/// Throws planner::Error naming the file when it cannot be read or holds no triangles.
std::vector<MeshPart> loadMeshParts(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// The parts as one triangle mesh (collision geometry), without texture coordinates.
TriangleMeshPtr mergeMeshParts(const std::vector<MeshPart>& parts);
/// The same file as one triangle mesh (collision geometry): the parts merged.
TriangleMeshPtr loadMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// The placement rule that applies to a file, by its extension: "collada", "gltf" or "plain".
std::string meshPlacementRule(const std::string& path);

}  // namespace planner
