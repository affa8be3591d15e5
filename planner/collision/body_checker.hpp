#pragma once
// Pairwise collision checks between parts of a configuration, for planners that check the parts
// separately and keep the answers: one arm at a grasp against the obstacles and the object, two
// arms against each other, the object against the obstacles (the 3D planner checks thousands of
// grasp assignments that share their arms' configurations). The geometry is the world's; each
// checker owns its FCL transforms, so use one per thread. Every narrow-phase test is counted.
//
// An axis-aligned box test in world coordinates comes before every FCL test of a pair of shapes.

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "planner/collision/collision_world.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

/// The world poses of one arm's links (as KinematicData::X_WL).
using LinkPoses = std::vector<Eigen::Isometry3d>;

class BodyChecker {
 public:
  explicit BodyChecker(CollisionWorldPtr world);

  /// Link poses of arm `arm` at q.
  void armPoses(int arm, const Eigen::VectorXd& q, LinkPoses& out);
  /// Arm `arm` against itself, the obstacles and (X_WO non-null) the object, except the world's
  /// allowed pairs and `allowed`.
  bool armFree(int arm, const LinkPoses& X_WL, const Eigen::Isometry3d* X_WO, const ContactAllowance& allowed = {});
  /// Two arms against each other.
  bool armsFree(int a, const LinkPoses& A, int b, const LinkPoses& B);
  /// The object at X_WO against the obstacles, except `allowed` (its support).
  bool objectFree(const Eigen::Isometry3d& X_WO, const ContactAllowance& allowed = {});

  /// Shape pairs tested by FCL (after the box test) since construction.
  std::size_t narrowChecks() const { return narrow_; }
  /// Body pairs asked about since construction.
  std::size_t pairChecks() const { return pairs_; }
  const CollisionWorld& world() const { return *world_; }
  const CollisionWorldPtr& worldPtr() const { return world_; }

 private:
  struct ShapeRef {
    int body;
    std::size_t shape;
    Eigen::Vector3d centre, half;  ///< box of the shape in its body's frame
  };
  bool skip(int a, int b, const ContactAllowance& allowed) const;
  bool bodiesCollide(int a, const Eigen::Isometry3d& X_WA, int b, const Eigen::Isometry3d& X_WB);

  CollisionWorldPtr world_;
  std::vector<std::vector<ShapeRef>> shapes_;  ///< per body
  std::vector<int> obstacles_;
  std::vector<KinematicData> kin_;
  std::size_t narrow_ = 0, pairs_ = 0;
};

}  // namespace planner
