#pragma once
// Closed-form IK for the structures the thesis's robots have. Each constructor checks that the
// chain to the frame has that structure and throws planner::Error saying what does not fit.

#include "planner/ik/detail/z_chain.hpp"
#include "planner/ik/ik_solver.hpp"

namespace planner {

/// Three parallel revolute joints (the planar3 arm of thesis table 5.1): the target must lie in
/// the arm's plane; branches 0/1 are the two elbow signs.
class Planar3Ik final : public IkSolver {
 public:
  Planar3Ik(KinematicModelPtr model, const std::string& frame);
  int numBranches() const override { return 2; }
  IkResult solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest = {}) const override;
  std::string method() const override { return "planar3"; }

 private:
  detail::ZChain chain_;
};

/// SCARA: three parallel revolute joints and a prismatic joint along the same direction
/// (thesis chapter 3). The tool may only turn about that direction; branches are the elbows.
class ScaraIk final : public IkSolver {
 public:
  ScaraIk(KinematicModelPtr model, const std::string& frame);
  int numBranches() const override { return 2; }
  IkResult solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest = {}) const override;
  std::string method() const override { return "scara"; }

 private:
  detail::ZChain chain_;
};

/// Six revolute joints: axis 2 parallel to axis 3, and axes 4, 5, 6 meeting in a wrist centre
/// (the PUMA 560 and its kin). Eight branches: bit 0 the shoulder, bit 1 the elbow, bit 2 the
/// wrist flip.
class SphericalWristIk final : public IkSolver {
 public:
  SphericalWristIk(KinematicModelPtr model, const std::string& frame);
  int numBranches() const override { return 8; }
  IkResult solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest = {}) const override;
  std::string method() const override { return "spherical-wrist"; }

 private:
  detail::ZChain chain_;
  double wrist_twist_ = 0.0;  ///< beta0: direction of axis 5 about axis 4
  double wrist_psi_ = 0.0;    ///< rotation about z of S5*S6
};

/// Six revolute joints whose axes 2, 3 and 4 are parallel, axis 5 perpendicular to axis 4 and
/// axis 6 perpendicular to axis 5, meeting it (Universal Robots UR3/5/10/16 and e-series, and
/// arms built the same way). Eight branches: bit 0 the shoulder, bit 1 the elbow, bit 2 the
/// wrist (the sign of joint 5 about its mid-position). Derivation in docs/robots.md.
class UrIk final : public IkSolver {
 public:
  UrIk(KinematicModelPtr model, const std::string& frame);
  int numBranches() const override { return 8; }
  IkResult solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest = {}) const override;
  std::string method() const override { return "ur"; }

 private:
  detail::ZChain chain_;
  double c5_ = 0.0;     ///< height of axis 5 along the parallel axes, in the shoulder plane frame
  double d6_ = 0.0;     ///< from where axis 6 meets axis 5 to the origin of joint 6's frame
  double gamma_ = 0.0;  ///< direction of the parallel axes in joint 5's frame
  double beta_ = 0.0;   ///< direction of axis 6 in joint 5's frame at q5 = 0
};

}  // namespace planner
