#pragma once
// Rigid-body dynamics of one arm, computed by Simbody from a KinematicModel. This header does
// not include Simbody (its 3.7 headers need C++17, and they are large): it stays behind an
// adapter.
//
// Thread safety: a Dynamics keeps one Simbody State that each call overwrites; use one
// Dynamics per thread. Links welded by fixed joints are merged into one body; the root is
// welded to the world at X_WB.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "planner/model/kinematic_model.hpp"

namespace planner {

/// TaskAnim's gravity everywhere unless a scene says otherwise: 9.81 m/s² along -z.
inline Eigen::Vector3d defaultGravity() {
  return Eigen::Vector3d(0, 0, -9.81);
}

struct OperationalSpace {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;  ///< [v; w] of the frame = J qdot (world axes)
  Eigen::Matrix<double, 6, 6> Lambda;          ///< (J M^-1 J^T)^+ : task-space inertia (pseudo-inverse
                                               ///< where the arm cannot move, e.g. out of a plane)
  Eigen::Matrix<double, 6, 1> mu_plus_p;       ///< task-space bias: Lambda (J M^-1 (C + g) - Jdot qdot)
};

class Dynamics {
 public:
  Dynamics(KinematicModelPtr model, const Eigen::Vector3d& gravity = defaultGravity(),
           const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());
  ~Dynamics();
  Dynamics(const Dynamics&) = delete;
  Dynamics& operator=(const Dynamics&) = delete;

  /// tau = M(q) qdd + C(q, qd) + g(q) (dim nq each).
  Eigen::VectorXd inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);
  /// qdd for applied joint torques tau.
  Eigen::VectorXd forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau);
  /// Joint-space mass matrix M(q) (nq x nq).
  Eigen::MatrixXd massMatrix(const Eigen::VectorXd& q);
  /// Gravity torques g(q): what the joints hold at rest.
  Eigen::VectorXd gravityTorques(const Eigen::VectorXd& q);
  /// Velocity terms C(q, qd) qd.
  Eigen::VectorXd velocityTorques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// Operational-space quantities of the point F fixed in `link` at p_LF.
  OperationalSpace operationalSpace(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int link,
                                    const Eigen::Vector3d& p_LF = Eigen::Vector3d::Zero());

  const KinematicModel& model() const { return *model_; }
  const Eigen::Vector3d& gravity() const { return gravity_; }

 private:
  struct Impl;
  KinematicModelPtr model_;
  Eigen::Vector3d gravity_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planner
