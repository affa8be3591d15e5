#pragma once
// Triangle meshes ready for drawing: positions, per-vertex normals, indices. Primitives are
// tessellated; loaded meshes get smooth normals, split where faces meet at a crease.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "planner/model/geometry.hpp"

namespace taskanim::render {

struct MeshData {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  ///< unit, one per position
  std::vector<std::uint32_t> indices;    ///< three per triangle, counter-clockwise outward
  std::vector<Eigen::Vector2f> uvs;      ///< texture coordinates, one per position, or empty

  std::size_t triangleCount() const { return indices.size() / 3; }
  /// True when the surface is closed and consistently wound (every edge, with positions
  /// welded, is used once in each direction): its back faces are never seen and can be culled.
  bool isClosed() const;
  /// Volume enclosed (positive when the triangles wind counter-clockwise seen from outside).
  double signedVolume() const;
  /// Reverses every triangle and normal (an inside-out mesh turned right way out).
  void flip();
  Eigen::AlignedBox3d bounds() const;
  /// Appends `other` transformed by X (positions and normals).
  void append(const MeshData& other, const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity());
};

MeshData boxMesh(const Eigen::Vector3d& size);
/// `segments` around the equator, half as many from pole to pole.
MeshData sphereMesh(double radius, int segments = 32);
/// Along local z, centred on the origin, with flat caps.
MeshData cylinderMesh(double radius, double length, int segments = 32);
/// Smooth normals, angle-weighted, shared only between faces whose normals differ by less than
/// `crease_deg`; sharper edges keep distinct vertices so boxes stay boxes.
MeshData smoothMesh(const planner::TriangleMesh& mesh, double crease_deg = 40.0);
/// Any planner shape as a drawable mesh, in the shape's own frame.
MeshData tessellate(const planner::Shape& shape, int segments = 32);

}  // namespace taskanim::render
