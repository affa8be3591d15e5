#pragma once
// Inverse kinematics of a human arm (Kondo 1994): seven joints, the redundant one resolved by
// the Soechting & Flanders sensorimotor transformation.
//
// The arm is a spherical shoulder (flexion, abduction, humeral rotation), an elbow, and a
// spherical wrist (forearm rotation, wrist flexion, wrist deviation) whose three axes meet at
// the wrist centre. For a hand pose the wrist centre is fixed, so the elbow lies on a circle
// about the shoulder-wrist line; its angle on that circle is the swivel angle. The solver takes
// the swivel the sensorimotor model predicts, places the wrist exactly, and solves the shoulder
// and wrist joints in closed form. When a joint limit would be violated it moves the elbow along
// the circle to the nearest swivel angle at which every joint is inside its limits.
//
// Conventions (docs/humanik.md): the shoulder frame S has x forward, y to the person's left and
// z up; at zero the arm hangs along -z, palm facing the body, thumb forward. The left arm is the
// mirror image of the right: the same joint values give the mirrored posture.
//
// Thread safety: all queries are const and keep no state.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "planner/ik/ik_solver.hpp"

namespace humanik {

enum class Side { Right, Left };
const char* toString(Side side);

/// The seven arm angles, in joint order: shoulder flexion, abduction, rotation, elbow flexion,
/// forearm rotation (pronation +), wrist flexion, wrist deviation (ulnar +). Radians.
using ArmAngles = Eigen::Matrix<double, 7, 1>;

/// One arm of a figure, read from its URDF model by joint names (`right_shoulder_flexion`,
/// ...; see docs/humanik.md). Throws planner::Error when the chain does not have the structure
/// above (axes, joint order, intersecting shoulder and wrist axes).
struct ArmChain {
  ArmChain(const planner::KinematicModel& model, Side side);

  Side side;
  std::array<int, 7> q_index{};  ///< indices of the seven joints in the model's q
  /// A joint between the root and the shoulder (the chair's swivel, the trunk's bends): its q
  /// index, its child frame at zero in the previous one's (the root's for the first), its axis.
  struct BodyJoint {
    int q = -1;
    Eigen::Isometry3d X_prev_child = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  };
  std::vector<BodyJoint> body;   ///< root to shoulder, in order
  int chair_q = -1;              ///< q index of the first of them, the chair swivel (-1: none)
  Eigen::Isometry3d X_JS = Eigen::Isometry3d::Identity();  ///< shoulder frame in the last body joint's frame
  double upper_arm = 0.0;                                  ///< shoulder to elbow, m
  double forearm = 0.0;                                    ///< elbow to wrist centre, m
  int hand_link = -1;                                      ///< the link after wrist deviation
  ArmAngles lower, upper;                                  ///< joint limits

  /// The shoulder frame S in the model's root frame for a configuration (its chair and trunk
  /// joints; a shorter vector leaves the missing ones at zero).
  Eigen::Isometry3d shoulderPose(const Eigen::VectorXd& q) const;
  /// The same with the chair at an angle and the trunk upright.
  Eigen::Isometry3d shoulderPose(double chair_angle) const;
  /// Pose of the hand link in S (exact forward kinematics of the seven joints).
  Eigen::Isometry3d handPose(const ArmAngles& q) const;
  /// Elbow and wrist-centre positions in S.
  Eigen::Vector3d elbow(const ArmAngles& q) const;
  Eigen::Vector3d wrist(const ArmAngles& q) const;
  bool withinLimits(const ArmAngles& q, double tolerance = 1e-9) const;
  /// The seven arm angles of a full model configuration.
  ArmAngles anglesOf(const Eigen::VectorXd& q) const;
};

/// The Soechting & Flanders (1989) linear model, "pointing in the dark": for a target relative
/// to the shoulder (S frame, metres) the upper arm's and forearm's elevation and yaw (degrees).
struct SensorimotorAngles {
  double upper_elevation = 0.0;    ///< theta
  double forearm_elevation = 0.0;  ///< beta
  double upper_yaw = 0.0;          ///< eta
  double forearm_yaw = 0.0;        ///< alpha
};
/// For the right arm; the left arm's target is mirrored first (the solver does that).
SensorimotorAngles sensorimotorAngles(const Eigen::Vector3d& target_S);
/// The elbow position the model predicts for a right-arm target, S frame.
Eigen::Vector3d sensorimotorElbow(const Eigen::Vector3d& target_S, double upper_arm);

/// What the solver did, beyond the joint values.
struct ArmSolution : planner::Outcome<planner::IkStatus> {
  ArmSolution() { status = planner::IkStatus::NoConvergence; }
  ArmAngles q = ArmAngles::Zero();
  double swivel = 0.0;        ///< the elbow's angle on its circle (0 = lowest), rad
  double model_swivel = 0.0;  ///< the angle the sensorimotor model asked for
  bool limit_active = false;  ///< the swivel was moved off the model's to respect a limit
};

class ArmIk : public planner::IkSolver {
 public:
  /// `frame` must be rigidly attached to the arm's hand (the palm frame `right_palm`, say); the
  /// side is the one whose hand carries it. `posture`: offer the figure's body posture (below);
  /// false for the posture's own solvers.
  ArmIk(planner::KinematicModelPtr model, const std::string& frame, bool posture = true);

  int numBranches() const override { return 1; }
  /// The chair angle is taken from `rest` (zero when empty); every joint but the seven arm
  /// joints keeps its `rest` value.
  planner::IkResult solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest = {}) const override;
  /// Keeps the elbow on the side of the swivel circle it was on in `q_prev` and the shoulder
  /// on the same Euler branch, so the arm moves continuously along a path.
  planner::IkResult track(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q_prev) const override;
  std::string method() const override { return "humanik"; }
  /// The figure's chair, trunk and head following the object (posture.hpp) when the model is a
  /// whole figure (both arms on a chair); null otherwise.
  planner::BodyPosturePtr bodyPosture() const override;
  /// The seven arm joints (the chair's angle comes from `rest`).
  std::vector<int> movedJoints() const override;

  /// The arm problem in the shoulder frame: pose of the hand link H in S. `previous` (may be
  /// null) asks for the solution continuing that posture.
  ArmSolution solveArm(const Eigen::Isometry3d& X_SH, const ArmAngles* previous = nullptr) const;
  /// The posture with the elbow at a given swivel angle (no search): Success when every joint
  /// is inside its limits, JointLimit (q filled) when not. `previous` (may be null) keeps the
  /// shoulder on the Euler branch nearest that posture.
  ArmSolution solveAtSwivel(const Eigen::Isometry3d& X_SH, double swivel, const ArmAngles* previous = nullptr) const;
  /// For each of `swivels`, the posture with the elbow there when it keeps every joint inside its
  /// limits with the shoulder on the branch nearest `previous` (any branch when null); none where
  /// it does not, and none at all when the hand pose is out of reach.
  std::vector<std::optional<ArmAngles>> posturesAt(const Eigen::Isometry3d& X_SH, const std::vector<double>& swivels,
                                                   const ArmAngles* previous) const;
  /// The swivel angle the sensorimotor model predicts for a hand pose (its elbow seen on the
  /// circle); NaN when the pose is out of reach.
  double modelSwivel(const Eigen::Isometry3d& X_SH) const;
  /// A path of configurations with the elbows' swivel re-chosen to move smoothly for the same
  /// hand poses (swivel_path.hpp); the first and last configurations stay as they are.
  bool smoothRedundancy(std::vector<Eigen::VectorXd>& path) const override;
  /// The elbow elsewhere on its swivel circle, `kSwivelStep` apart up to `kSwivelReach` either
  /// way from where q has it, nearest first; only postures within every joint limit, the
  /// shoulder on q's Euler branch.
  std::vector<Eigen::VectorXd> alternatives(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q) const override;
  /// The shoulder's centre at q, and the upper arm, forearm and a hand's length (0.1 m).
  std::optional<std::pair<Eigen::Vector3d, double>> easyReach(const Eigen::VectorXd& q) const override;
  /// A free hand's path with every wrist joint that turns back made to go steadily from end to
  /// end, the palm's path and the elbow's swivel kept (wrist_path.hpp).
  bool steadyTurns(std::vector<Eigen::VectorXd>& path) const override;
  /// A free hand's path with no arm joint turning back more than once, the palm's path kept
  /// (steady_arm.hpp).
  bool steadyJoints(std::vector<Eigen::VectorXd>& path, const std::vector<bool>& kept) const override;
  /// The hand in the closed posture of the grasp class `hand` names (setHandPosture, hand.hpp).
  std::optional<Eigen::VectorXd> closedHand(const Eigen::VectorXd& q, const std::string& hand) const override;
  /// The thumb on the palm frame's -y (right hand) or +y (left); the pinch and two-finger points
  /// from the fingertips in those shapes closed, the arm at zero.
  std::optional<planner::HandLayout> handLayout() const override;
  /// The swivel angle of a posture (elbow on the circle about its own shoulder-wrist line).
  double swivelOf(const ArmAngles& q) const;

  const ArmChain& chain() const { return chain_; }
  Side side() const { return chain_.side; }
  /// Pose of the target frame in the hand link (fixed).
  const Eigen::Isometry3d& X_HT() const { return X_HT_; }

 private:
  /// The seven arm angles of each configuration of a path (whole-model q; checked for size).
  std::vector<ArmAngles> anglesAlong(const std::vector<Eigen::VectorXd>& path) const;
  /// Writes q[i]'s seven arm angles into path[i], the other joints untouched; false (path as it
  /// was) when there is no q: what a path re-solve returns.
  bool setAngles(const std::optional<std::vector<ArmAngles>>& q, std::vector<Eigen::VectorXd>& path) const;
  planner::IkResult toResult(const ArmSolution& s, const Eigen::VectorXd& base, const Eigen::Isometry3d& X_ST) const;
  planner::IkResult run(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& base, const Eigen::VectorXd* prev) const;

  ArmChain chain_;
  Eigen::Isometry3d X_HT_ = Eigen::Isometry3d::Identity();
  planner::BodyPosturePtr posture_;
};

}  // namespace humanik
