#pragma once
// A bounding-sphere hierarchy of a triangle mesh, for cheap lower bounds on its distance to other
// shapes: every node's sphere holds the corners (so the triangles) of the node's triangles, and
// each leaf holds one triangle, large ones halved until their sphere is at most a given radius.
// The gap between a leaf's sphere and a shape never exceeds the mesh's distance to it and is
// within two leaf radii of it.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "planner/model/geometry.hpp"

namespace planner {

struct SphereTree {
  struct Node {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0;
    int first = -1, second = -1;  ///< children; -1 for a leaf
    bool leaf() const { return first < 0; }
  };
  std::vector<Node> nodes;  ///< nodes[0] is the root; empty for a mesh without triangles
};

/// The hierarchy of `mesh`'s triangles (halved until each one's sphere is no larger than
/// `leaf_radius`), split at the median along the longest axis down to single triangles.
SphereTree sphereTree(const TriangleMesh& mesh, double leaf_radius);
/// The same, built once per mesh and leaf radius while the mesh lives, and shared (thread-safe).
std::shared_ptr<const SphereTree> sharedSphereTree(const TriangleMeshPtr& mesh, double leaf_radius);

/// A lower bound on the distance between tree `t` (its frame at X_ST in the shape's frame) and
/// `shape` (with its local bounds, as distanceToShape takes them), refined only below `enough`.
/// At or below 0: a leaf sphere meets the shape (the mesh itself may not).
double treeGapToShape(const SphereTree& t, const Eigen::Isometry3d& X_ST, const Shape& shape,
                      const Eigen::AlignedBox3d& local, double enough);
/// The same between two trees, a's frame at X_BA in b's.
double treeGap(const SphereTree& a, const Eigen::Isometry3d& X_BA, const SphereTree& b, double enough);

}  // namespace planner
