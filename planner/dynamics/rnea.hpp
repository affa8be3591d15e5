#pragma once
// TaskAnim's own recursive Newton-Euler inverse dynamics on a KinematicModel, with rigid bodies
// attached to links (a held payload) whose interaction wrench with the link it reports. It is
// the fast inner loop of the time-optimal parameterization (three calls per grid point); the
// Simbody adapter in dynamics.hpp is the independent answer it is tested against.
//
// Thread safety: an Rnea owns scratch space; use one per thread.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "planner/model/kinematic_model.hpp"

namespace planner {

/// A rigid body welded to a link: a payload held in a grasp. Its frame B sits in the link at
/// X_LB; for a grasp, B is the contact frame (origin at the contact centre, z normal to the
/// contact plane, as in thesis section 5.2).
struct AttachedBody {
  int link = -1;
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();
  double mass = 0.0;
  Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();  ///< centre of mass in B
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();   ///< inertia about C, axes of B
};

/// The wrench a link exerts on an attached body, in the body frame B: force, and moment about
/// B's origin. For a grasp this is eta_int of thesis eq. 5.8: [f_x f_y f_z m_x m_y m_z].
using Wrench = Eigen::Matrix<double, 6, 1>;

class Rnea {
 public:
  explicit Rnea(KinematicModelPtr model, const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81),
                const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity(), std::vector<AttachedBody> bodies = {});

  /// tau = M(q) qdd + C(q, qd) qd + g(q), including the attached bodies; with_gravity = false
  /// drops g. wrenches (optional, one per attached body): the link's wrench on each body.
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool with_gravity,
               Eigen::Ref<Eigen::VectorXd> tau, std::vector<Wrench>* wrenches = nullptr);
  Eigen::VectorXd inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

  /// The path coefficients of thesis eq. 5.2 at one point of a path q(s) with q' = dq,
  /// q'' = ddq: tau = a sdd + b sd^2 + c, columns (a, b, c) of tau_abc (nq x 3); likewise the
  /// attached bodies' wrenches (6 x 3 each). One kinematics pass serves all three.
  void pathCoefficients(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                        Eigen::Ref<Eigen::MatrixXd> tau_abc,
                        std::vector<Eigen::Matrix<double, 6, 3>>* wrench_abc = nullptr);

  const KinematicModel& model() const { return *model_; }
  const std::vector<AttachedBody>& bodies() const { return bodies_; }
  const Eigen::Vector3d& gravity() const { return gravity_; }
  const Eigen::Isometry3d& basePose() const { return X_WB_; }

 private:
  KinematicModelPtr model_;
  Eigen::Vector3d gravity_;
  Eigen::Isometry3d X_WB_;
  std::vector<AttachedBody> bodies_;
  std::vector<std::vector<int>> bodies_of_link_;
  std::vector<bool> massive_;  ///< links with mass or inertia (the others carry only their children)
  void kinematics(const Eigen::VectorXd& q);
  void dynamics(const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool with_gravity, bool at_rest,
                Eigen::Ref<Eigen::VectorXd> tau, std::vector<Wrench>* wrenches);

  // Scratch (world axes). Per link: pose, world inertia about and offset to the centre of mass,
  // angular velocity and acceleration, acceleration of the origin, force and moment (about the
  // origin) from the parent. Per joint: axis, offset of its origin from the parent's origin,
  // prismatic displacement. Per attached body: rotation, offset from the link origin, inertia
  // and centre offset.
  std::vector<Eigen::Isometry3d> X_;
  std::vector<Eigen::Matrix3d> I_;
  std::vector<Eigen::Vector3d> c_, w_, dw_, a_, f_, n_;
  std::vector<Eigen::Vector3d> axis_, r_, d_;
  std::vector<double> joint_tau_;  ///< per joint: the force along its own axis
  std::vector<Eigen::Matrix3d> body_R_, body_I_;
  std::vector<Eigen::Vector3d> body_o_, body_c_;
  std::vector<Wrench> channel_;
  Eigen::VectorXd zero_;
};

}  // namespace planner
