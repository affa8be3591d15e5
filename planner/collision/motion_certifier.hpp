#pragma once
// Straight joint motions certified free from clearances, not from samples (as adaptive dynamic
// collision checking does: Schwarzer, Saha and Latombe 2005). Along a motion of some joints, no
// point of a link moves faster than sum_i |dq_i| * r_i, where r_i bounds the distance of the
// link's geometry from joint i's axis in any configuration (the link chain's lengths). So a pair
// of bodies whose distance at the middle of a piece of the motion exceeds how far their points
// can move in half that piece stays apart over the whole piece. Within a piece the bound is
// tightened by the link's distance from each joint's axis at the middle (that distance changes
// only by the motion of the joints between the axis and the link). Pieces that cannot be certified
// are halved, down to a floor below which the motion counts as not free (a graze). The answer
// is exact where a sampled check is not: a motion certified free collides nowhere along it.
// A caller that can check some pairs otherwise (by samples) may have the certifier leave out the
// pairs it finds closer than a margin (leftOut) rather than chase them down to the floor.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "planner/collision/body_checker.hpp"

namespace planner {

/// Per link of `model`, per q index: a bound (m per rad, or m per m for a prismatic joint) on
/// the speed of any point of the link's geometry when q[i] moves alone, in any configuration.
/// `extent[l]`: the largest distance of link l's geometry from its frame's origin (< 0: the
/// link has no geometry, its row is 0). Throws planner::Error for a prismatic joint without
/// finite limits.
std::vector<Eigen::VectorXd> pointSpeedBounds(const KinematicModel& model, const std::vector<double>& extent);

/// One arm that moves: its joints that move, where they sit in the composite configuration
/// (`offset`), its joint vector (the joints that do not move keep their values) and the
/// contacts it may make with the obstacles and the object.
struct MovingArm {
  int arm = -1;
  std::vector<int> joints;
  int offset = 0;
  Eigen::VectorXd q;
  ContactAllowance allowed;
};

/// The object's straight motion over a motion of the arms, as SystemConfig's interpolation
/// moves it (its origin along the line, its turn by slerp), and the pairs it may touch on the
/// way (its holding hands, its support where it rests).
struct ObjectMotion {
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity(), to = Eigen::Isometry3d::Identity();
  ContactAllowance allowed;
};

struct CertifierStats {
  std::size_t motions = 0, configurations = 0, pair_bounds = 0;
};

class MotionCertifier {
 public:
  /// The smallest piece of a motion (rad of the largest joint's motion) that is halved further.
  static constexpr double kFloor = 1e-5;

  /// `give_up` (m): 0, free() answers false where a pair touches at a piece's middle; more, a
  /// pair found at most this far apart is left out of the motion's certificate instead (leftOut:
  /// a graze, such as a held object slid along a table microns above it, for the caller to
  /// check by samples).
  explicit MotionCertifier(BodyChecker& checker, double give_up = 0.0);
  /// The motion's moving arms; `fixed` the poses of every arm (empty for the moving ones and for
  /// arms left out); the object's pose (null: no object). The pairs checked are those in which
  /// a moving link takes part, as BodyChecker::armFree and armsFree take them.
  void bind(std::vector<MovingArm> arms, const std::vector<LinkPoses>& fixed, const Eigen::Isometry3d* X_WO);
  /// As bind, with the object moving as each call of free(a, b, object) says: its pairs with
  /// the obstacles, the arms that stay and the moving links are certified too.
  void bindMovingObject(std::vector<MovingArm> arms, const std::vector<LinkPoses>& fixed);
  /// Whether the straight motion a -> b of the composite configuration (end points included)
  /// keeps every bound pair apart. The pairs no moving joint changes are not checked.
  bool free(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  /// As free(a, b), the object moving along `object` (after bindMovingObject); the pairs in
  /// object.allowed are not checked.
  bool free(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const ObjectMotion& object);
  /// The pairs the last free() left out (see the constructor's give_up): its answer holds for
  /// every other pair.
  std::vector<BodyPair> leftOut() const;
  const CertifierStats& stats() const { return stats_; }

 private:
  /// A pair's k or other_k for the moving object.
  static constexpr int kObject = -2;
  struct Pair {
    int k, link, body;     ///< moving arm (index into arms_), its link and that link's body; or kObject
    int other_k, other_link, other_body;  ///< other_k == -1: a body that stays (placed at bind); kObject
    /// Two links of one arm: how many joints of each link's chain (from the link up) lie below
    /// the joints they share. The shared joints turn both together: they change the links'
    /// distance only in proportion to it. -1: not one arm's.
    int own = -1, other_own = -1;
  };
  /// One joint on the way from a link to the root, for that link's speed bound.
  struct ChainJoint {
    int child;       ///< the joint's child link (its frame is the joint's)
    int q;           ///< q index
    double rate;     ///< |d position / dq|
    double bound;    ///< the static point speed bound (pointSpeedBounds) of the link for this joint
    bool slides;     ///< prismatic
    Eigen::Vector3d axis;
  };
  struct LinkChain {
    std::vector<ChainJoint> joints;  ///< from the link up
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< of the geometry's box, link frame
    double radius = -1;                                 ///< the box's half diagonal (< 0: no geometry)
  };
  struct Piece {
    double t0, t1;
    std::vector<int> pairs;
  };
  void bindArms(std::vector<MovingArm> arms, const std::vector<LinkPoses>& fixed, const Eigen::Isometry3d* X_WO);
  void addPairs(std::size_t k, const std::vector<LinkPoses>& fixed, const Eigen::Isometry3d* X_WO);
  void addObjectPairs(const std::vector<LinkPoses>& fixed);
  bool certifyPairs(const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::vector<int> pairs);
  void place(const Eigen::VectorXd& x, double t);
  double speed(std::size_t k, int link, double half, int joints = -1) const;
  double sharedTurn(std::size_t k, int link, int from) const;
  void pairMotion(const Pair& p, double half, double& moves, double& shrink) const;
  void armChains(int arm);
  bool certify(Piece& piece, const Eigen::VectorXd& a, const Eigen::VectorXd& delta, double reach,
               std::vector<Piece>& next);

  BodyChecker& checker_;
  double give_up_;
  std::vector<char> left_out_;  ///< per pair: left out of the motion in hand
  std::vector<MovingArm> arms_;
  std::vector<std::vector<LinkChain>> chains_;  ///< per world arm, per link
  std::vector<Eigen::VectorXd> dq_;            ///< per moving arm: |joint motion| of the motion in hand (dim nq)
  std::vector<Pair> pairs_;
  std::vector<std::vector<char>> moved_;       ///< per moving arm: linksMovedBy its joints
  std::vector<LinkPoses> poses_;               ///< per moving arm, at the piece's middle
  std::vector<std::vector<double>> speeds_;    ///< per moving arm, per link: in the piece in hand
  bool object_moves_ = false;                  ///< bound by bindMovingObject
  const ObjectMotion* object_ = nullptr;       ///< the object's motion in hand
  double object_extent_ = 0;                   ///< the largest distance of its geometry from its origin
  double object_speed_ = 0;                    ///< bound on its points' speed along the motion in hand
  CertifierStats stats_;
};

}  // namespace planner
