#pragma once
// Pairwise collision checks between parts of a configuration, for planners that check the parts
// separately and keep the answers: one arm at a grasp against the obstacles and the object, two
// arms against each other, the object against the obstacles (the 3D planner checks thousands of
// grasp assignments that share their arms' configurations). The geometry is the world's; each
// checker owns its FCL transforms, so use one per thread. Every narrow-phase test is counted.
//
// Before FCL tests a pair of shapes, two cheaper tests may settle it as apart: their world
// axis-aligned boxes do not overlap; or every ball of the balls covering one shape (strung along
// its box's longest axis) lies farther from the other shape than its radius (exact distances to
// boxes, spheres and cylinders; to a mesh's bounding box). Both are conservative: FCL stays the
// exact check for the pairs they cannot separate.

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <vector>

#include "planner/collision/collision_world.hpp"
#include "planner/collision/sphere_tree.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

/// The world poses of one arm's links (as KinematicData::X_WL).
using LinkPoses = std::vector<Eigen::Isometry3d>;

/// A part of the pairs a check asks about, for motions that move some links of an arm and keep
/// the rest: `a` (and `b`, the other arm of armsFree) mark the moving links, per link of the
/// arm's model; `still` false takes the pairs in which a link moves, true those in which none
/// does (they keep their answer along such a motion). No marks: every pair.
struct PairPart {
  const std::vector<char>* a = nullptr;
  const std::vector<char>* b = nullptr;
  bool still = false;
  bool takes(bool a_moves, bool b_moves) const { return (!a && !b) || (a_moves || b_moves) != still; }
};

/// Per link of an arm's model, whether q[i] for some i in `joints` moves it.
std::vector<char> linksMovedBy(const KinematicModel& model, const std::vector<int>& joints);

class BodyChecker {
 public:
  explicit BodyChecker(CollisionWorldPtr world);

  /// Link poses of arm `arm` at q.
  void armPoses(int arm, const Eigen::VectorXd& q, LinkPoses& out);
  /// Arm `arm` against itself, the obstacles and (X_WO non-null) the object, except the world's
  /// allowed pairs and `allowed`.
  bool armFree(int arm, const LinkPoses& X_WL, const Eigen::Isometry3d* X_WO, const ContactAllowance& allowed = {},
               const PairPart& part = {});
  /// Two arms against each other.
  bool armsFree(int a, const LinkPoses& A, int b, const LinkPoses& B, const PairPart& part = {});
  /// The object at X_WO against the obstacles, except `allowed` (its support).
  bool objectFree(const Eigen::Isometry3d& X_WO, const ContactAllowance& allowed = {});

  /// A lower bound on the distance (m) between body a at X_WA and body b at X_WB, refined only
  /// while it is below `enough`: the gap between their world boxes, then per pair of shapes the
  /// boxes' gap, the covering balls' gap and last FCL's distance (less 0.1 mm for its solver's
  /// tolerance). At or below 0: they touch or overlap.
  double clearance(int a, const Eigen::Isometry3d& X_WA, int b, const Eigen::Isometry3d& X_WB, double enough);
  /// Places body `body` at X_WB for placedClearance (the obstacles are placed already).
  void place(int body, const Eigen::Isometry3d& X_WB);
  /// clearance() between two bodies where place() put them last.
  double placedClearance(int a, int b, double enough);
  /// The bounds of body `body`'s shapes in its own frame (empty for a body without shapes).
  Eigen::AlignedBox3d bodyBounds(int body) const;
  /// Whether the pair (a, b) is checked at all: not the same body, not both fixed, not allowed
  /// by the world or `allowed`.
  bool checks(int a, int b, const ContactAllowance& allowed = {}) const { return !skip(a, b, allowed); }
  /// The static obstacles' bodies.
  const std::vector<int>& obstacles() const { return obstacles_; }
  /// Arm `arm`'s pairs of links (l, k), l < k, that are bodies and not always allowed.
  const std::vector<std::pair<int, int>>& selfPairs(int arm) const {
    return self_pairs_.at(static_cast<std::size_t>(arm));
  }
  /// FCL distance queries made by clearance() since construction.
  std::size_t distanceQueries() const { return distances_; }

  /// Shape pairs tested by FCL (after the box and ball tests) since construction.
  std::size_t narrowChecks() const { return narrow_; }
  /// Shape pairs the ball test separated (no FCL call).
  std::size_t ballSeparations() const { return ball_; }
  /// Body pairs asked about since construction.
  std::size_t pairChecks() const { return pairs_; }
  const CollisionWorld& world() const { return *world_; }
  const CollisionWorldPtr& worldPtr() const { return world_; }

 private:
  struct Ball {
    Eigen::Vector3d centre;  ///< in the body frame
    double radius;
  };
  struct ShapeRef {
    int body;
    std::size_t shape;
    Eigen::Vector3d centre, half;  ///< box of the shape in its body's frame
    std::vector<Ball> balls;       ///< covering that box
    Eigen::AlignedBox3d local;     ///< the shape's bounds in its own frame
  };
  struct WorldBoxes {
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> shapes;  ///< (lo, hi) per shape
    Eigen::Vector3d lo, hi;                                           ///< the whole body
  };
  static bool boxesMeet(const WorldBoxes& A, const WorldBoxes& B);
  const WorldBoxes& boxesOf(int body, const Eigen::Isometry3d& X_WB, WorldBoxes& scratch) const;
  bool ballsApart(const ShapeRef& a, const Eigen::Isometry3d& X_WA, const ShapeRef& b,
                  const Eigen::Isometry3d& X_WB) const;
  double ballsGap(const ShapeRef& a, const Eigen::Isometry3d& X_WA, const ShapeRef& b,
                  const Eigen::Isometry3d& X_WB, double floor) const;
  double shapesClearance(const ShapeRef& a, const Eigen::Isometry3d& X_WA, const ShapeRef& b,
                         const Eigen::Isometry3d& X_WB, double enough);
  double meshGap(const ShapeRef& a, const Eigen::Isometry3d& Ta, const ShapeRef& b, const Eigen::Isometry3d& Tb,
                 double enough);
  const SphereTree& treeOf(const ShapeRef& s);
  bool skip(int a, int b, const ContactAllowance& allowed) const;
  void linkBoxes(int arm, const LinkPoses& X_WL, std::vector<WorldBoxes>& out) const;
  bool bodiesCollide(int a, const Eigen::Isometry3d& X_WA, const WorldBoxes& A, int b, const Eigen::Isometry3d& X_WB,
                     const WorldBoxes& B);

  CollisionWorldPtr world_;
  std::vector<std::vector<ShapeRef>> shapes_;  ///< per body
  std::vector<int> obstacles_;
  /// Per arm: its pairs of links (l, k), l < k, that are bodies and not always allowed.
  std::vector<std::vector<std::pair<int, int>>> self_pairs_;
  std::vector<WorldBoxes> fixed_boxes_;        ///< per body; filled for the obstacles only
  std::vector<WorldBoxes> boxes_a_, boxes_b_;  ///< per link, for the call in progress
  WorldBoxes object_boxes_;
  std::vector<WorldBoxes> placed_;          ///< per body: its boxes where place() put it
  std::vector<Eigen::Isometry3d> placed_at_;  ///< per body: where place() put it
  /// Per body, per shape: a mesh's sphere tree, built when clearance() first needs it.
  std::vector<std::vector<std::shared_ptr<const SphereTree>>> trees_;
  std::vector<KinematicData> kin_;
  std::size_t narrow_ = 0, pairs_ = 0, ball_ = 0, distances_ = 0;
};

}  // namespace planner
