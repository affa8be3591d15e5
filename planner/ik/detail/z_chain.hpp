#pragma once
// The chain from a model's root to a frame, rewritten as a product of exponentials about z:
//   X_BT(q) = S[0] Z0(s0 q0) S[1] Z1(s1 q1) ... S[n-1] Zn-1(.) S_T
// where Zi is a rotation about z (revolute) or a translation along z (prismatic) and si = +-1.
// Consecutive parallel axes share their z frame (S[i] then has no rotation), which is what the
// closed-form solvers rely on.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "planner/model/kinematic_model.hpp"

namespace planner::detail {

struct ZChain {
  std::vector<int> q_index;  ///< model q index of each chain joint, root first
  std::vector<JointType> type;
  std::vector<double> sign;                               ///< +1 or -1: joint axis along +z or -z of its frame
  std::vector<Eigen::Isometry3d> S;                       ///< S[i]: z frame i in z frame i-1 (S[0]: in the root)
  Eigen::Isometry3d S_T = Eigen::Isometry3d::Identity();  ///< the end frame in the last z frame

  int size() const { return static_cast<int>(q_index.size()); }
  /// Writes the chain's joint values theta (dim size()) into the model's q as q = sign * theta.
  void setJoints(const double* theta, Eigen::VectorXd& q) const;
  /// The end frame for the chain's own joint values theta_i = sign_i * q_i (dim size()).
  Eigen::Isometry3d forward(const Eigen::VectorXd& theta) const;
};

ZChain extractZChain(const KinematicModel& model, int frame);

/// True if R is a rotation about z alone (to tol); then `angle` receives it.
bool isZRotation(const Eigen::Matrix3d& R, double tol, double* angle = nullptr);

/// Solves Rz(a) (t1 + Rz(b) t2) = w in the plane for (a, b); branch 0 or 1 picks the sign of
/// the elbow. Returns nothing when |w| is out of the ring the two links reach.
std::optional<Eigen::Vector2d> solveTwoLink(const Eigen::Vector2d& t1, const Eigen::Vector2d& t2,
                                            const Eigen::Vector2d& w, int branch);

}  // namespace planner::detail
