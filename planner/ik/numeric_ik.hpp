#pragma once
// Numeric IK for any chain: Levenberg-Marquardt on the 6D pose error with the joint limits
// enforced by projection. Branches are deterministic seeds; track() starts from q_prev, so the
// solution moves continuously along a path.

#include "planner/ik/ik_solver.hpp"

namespace planner {

struct NumericIkOptions {
  int branches = 8;  ///< seeds: branch 0 starts from `rest` (or mid-limits), others seeded
  int restarts = 3;  ///< extra seeded starts of a branch whose descent stalls
  int max_iterations = 300;
  double tolerance = 1e-12;  ///< stop when |dp| + |dtheta| (m + rad) is below this
  std::uint64_t seed = 1;    ///< seeds of branches >= 1 derive from this
  /// The q indices the solver may move (empty: every movable joint between the root and the
  /// frame); each must move the frame. Two end effectors of one model solve disjoint sets.
  std::vector<int> joints;
};

class NumericIk final : public IkSolver {
 public:
  NumericIk(KinematicModelPtr model, const std::string& frame, NumericIkOptions options = {});
  int numBranches() const override { return options_.branches; }
  IkResult solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest = {}) const override;
  IkResult track(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q_prev) const override;
  std::string method() const override { return "numeric"; }
  std::vector<int> movedJoints() const override;

  /// Runs the solver from q0 (dim nq).
  IkResult solveFrom(const Eigen::Isometry3d& X_BT, Eigen::VectorXd q0) const;
  /// The starting configuration of a branch (attempt 0) or of its restarts (attempt >= 1).
  Eigen::VectorXd seed(int branch, const Eigen::VectorXd& rest, int attempt = 0) const;

 private:
  double limitMeasure(const Eigen::VectorXd& q) const;
  Eigen::VectorXd limitGradient(const Eigen::VectorXd& q) const;
  IkResult awayFromLimits(IkResult r, const Eigen::Isometry3d& X_BT) const;
  NumericIkOptions options_;
  std::vector<int> chain_;
};

}  // namespace planner
