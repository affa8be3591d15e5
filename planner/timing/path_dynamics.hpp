#pragma once
// The dynamics of a system moving along a path q(s), as quantities linear in the path
// acceleration u = sdd and the squared path speed x = sd^2 (thesis eqs. 5.2, 5.15-5.17,
// 5.33-5.36): joint torques, and the wrench at every grasp contact. Three cases:
//   - OpenChainPath: one arm (section 5.1), optionally holding a payload in a grasp whose
//     contact wrench is reported (section 5.2; rigid or with the no-slip constraint);
//   - ClosedChainPath: r arms holding one object, with control-consistent torques from the
//     operational space formulation and a virtual-linkage partition of the object's wrench
//     with zero internal forces and moments (section 5.3).
// TimingLimits turns these quantities into the constraint rows of the solver.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/dynamics/rnea.hpp"
#include "planner/model/kinematic_model.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/timing/reachability.hpp"
#include "planner/timing/spline.hpp"

namespace planner::timing {

/// Soft-finger friction at a grasp: the Howe-Kao-Cutkosky model (thesis eq. 5.5) linearised as
/// in eq. 5.9: |f_x|, |f_y| <= (mu (N + |f_z|) - alpha |m_z|) / sqrt(2) and
/// |m_z| <= mu (N + |f_z|) / alpha, N the normal force the gripper squeezes with.
struct FrictionModel {
  double mu = 0.0;
  double alpha = 0.0;       ///< 0: Coulomb friction, torsion unbounded
  double grip_force = 0.0;  ///< N: for a parallel-jaw gripper, both fingers: 2 f_g
};

struct Contact {
  std::string name;
  FrictionModel friction;
  bool no_slip = true;  ///< impose the friction bounds (false: rigid grasp, bounds only reported)
};

/// One point of the path: the joint path there, and every quantity as rows (a, b, c) of
/// value = a u + b x + c.
struct PathPoint {
  double s = 0.0;
  Eigen::VectorXd q, dq, ddq;  ///< stacked joints of every arm; dq = q'(s), ddq = q''(s)
  Eigen::MatrixXd tau;         ///< nj x 3
  Eigen::MatrixXd wrench;      ///< 6 nc x 3: per contact [f_x f_y f_z m_x m_y m_z] in the contact frame, on the payload
};

/// Working memory of a PathDynamics for one thread (its Newton-Euler passes and kinematics),
/// from PathDynamics::makeScratch: the dynamics themselves stay a const model.
class PathScratch {
 public:
  virtual ~PathScratch() = default;
};

class PathDynamics {
 public:
  virtual ~PathDynamics() = default;
  double begin() const { return begin_; }
  double end() const { return end_; }
  int numJoints() const { return static_cast<int>(joint_names_.size()); }
  int numContacts() const { return static_cast<int>(contacts_.size()); }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const Eigen::VectorXd& torqueLower() const { return tau_lo_; }
  const Eigen::VectorXd& torqueUpper() const { return tau_hi_; }
  const Eigen::VectorXd& velocityLimits() const { return vel_; }  ///< from the URDFs (0: none)

  /// Working memory for evaluate(); one per thread.
  virtual std::unique_ptr<PathScratch> makeScratch() const = 0;
  /// The path point at s. `scratch` must come from this object's makeScratch().
  virtual void evaluate(double s, PathPoint& out, PathScratch& scratch) const = 0;

 protected:
  double begin_ = 0.0, end_ = 1.0;
  std::vector<std::string> joint_names_;
  std::vector<Contact> contacts_;
  Eigen::VectorXd tau_lo_, tau_hi_, vel_;
};

/// An arm and its joint path.
struct ArmPath {
  std::string name;  ///< prefix of the joint names in multi-arm output ("" for one arm)
  KinematicModelPtr model;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  CubicSpline path;  ///< q(s), one column per actuated joint in URDF order
};

/// A payload held in a grasp: frame G is the contact frame (origin at the contact centre, z
/// normal to the contact plane), fixed in `link` at X_LG.
struct HeldPayload {
  int link = -1;
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  double mass = 0.0;
  Eigen::Vector3d p_GC = Eigen::Vector3d::Zero();  ///< centre of mass in G
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();   ///< inertia about the centre, axes of G
  Contact contact;
};

class OpenChainPath : public PathDynamics {
 public:
  OpenChainPath(ArmPath arm, std::optional<HeldPayload> payload = std::nullopt,
                const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81));
  std::unique_ptr<PathScratch> makeScratch() const override;
  void evaluate(double s, PathPoint& out, PathScratch& scratch) const override;
  const ArmPath& arm() const { return arm_; }

 private:
  ArmPath arm_;
  Eigen::Vector3d gravity_;
  std::vector<AttachedBody> bodies_;  ///< the payload, if any
};

/// The object of a closed chain: operational point O at its centre of mass.
struct HeldObject {
  double mass = 0.0;
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();  ///< about O, axes of O
};

/// Grasp i: contact frame G_i fixed in arm i's link at X_LG, and at X_OG in the object.
struct ObjectGrasp {
  int link = -1;
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  Contact contact;
};

/// The partition of the object's wrench [F; M] (at O, object axes) among r grasps: a 6r x 6
/// matrix giving, per grasp, [f_i; m_i] (object axes, moment about the grasp point). With zero
/// internal forces (no stretching along the lines between grasps, thesis fig. 5.4) and the
/// smallest grasp moments (zero where forces alone can balance the object).
Eigen::MatrixXd virtualLinkagePartition(const std::vector<Eigen::Vector3d>& p_OG);
/// The same from a grasp description matrix G (6r x 6r, [eta; t; nu] = G [f_1; m_1; ...]):
/// the first six columns of G^-1 (internal forces and moments set to zero).
Eigen::MatrixXd partitionFromGraspMatrix(const Eigen::MatrixXd& G);

class ClosedChainPath : public PathDynamics {
 public:
  /// arms[i] holds grasps[i]; the object's path is that of arm 0's grasp. partition: 6r x 6.
  ClosedChainPath(std::vector<ArmPath> arms, HeldObject object, std::vector<ObjectGrasp> grasps,
                  Eigen::MatrixXd partition, const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81));
  /// The same with grasps[i] held by arms[grasp_arm[i]]: an arm may hold several grasps (a figure's
  /// two hands on one model), its torques then taking every one of its grasps' wrenches. grasp_arm[0]
  /// must be 0; every arm holds at least one grasp.
  ClosedChainPath(std::vector<ArmPath> arms, HeldObject object, std::vector<ObjectGrasp> grasps,
                  std::vector<int> grasp_arm, Eigen::MatrixXd partition,
                  const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81));
  std::unique_ptr<PathScratch> makeScratch() const override;
  void evaluate(double s, PathPoint& out, PathScratch& scratch) const override;
  /// The largest distance between where arm i's grasp is and where the object (carried by arm 0)
  /// says it is, over samples of the path: metres and radians.
  std::pair<double, double> closureError(int samples) const;

 private:
  std::vector<ArmPath> arms_;
  HeldObject object_;
  std::vector<ObjectGrasp> grasps_;
  std::vector<int> grasp_arm_;  ///< the arm of every grasp
  Eigen::MatrixXd partition_;
  Eigen::Vector3d gravity_;
  AttachedBody probe_body_;  ///< the object attached to arm 0 at O: its Newton-Euler wrench
  std::vector<int> offset_;
};

}  // namespace planner::timing
