#pragma once
// Which grasp assignments hold the object at one of its configurations (thesis section 4.2's
// feasibility rule): every working arm reaches its grasp with its IK branch, within its limits,
// free of the obstacles, of itself and (except its hand) of the object; the arms free of each
// other; the free arms, at home, free of the object and of the working arms; the object free of
// the obstacles. And which of them carry it on from a neighbouring configuration: every working
// arm's joints change by at most the arm step. The answers of one object configuration are kept
// in its ObjectCheck, so assignments that share an arm's grasp share its IK and collision checks.

#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/collision/body_checker.hpp"
#include "planner/plan3d/plan3d_problem.hpp"

namespace planner::plan3d {

/// One arm at one grasp location with one IK branch, at one object configuration.
struct ArmAtGrasp {
  bool ok = false;
  Eigen::VectorXd q;
  LinkPoses poses;
};

/// What is known about one object configuration.
struct ObjectCheck {
  explicit ObjectCheck(const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) : X_WO(X) {}
  Eigen::Isometry3d X_WO;
  std::int8_t object_free = -1;
  std::vector<std::int8_t> home_free;  ///< per arm: at home, free of the object
  std::unordered_map<int, ArmAtGrasp> arms;
  std::unordered_map<std::uint64_t, bool> pairs;
};

struct EvaluatorStats {
  std::size_t ik_calls = 0;
  std::size_t assignment_checks = 0;
};

class GraspEvaluator {
 public:
  GraspEvaluator(const Plan3dProblem& problem, CollisionWorldPtr world);

  /// Whether assignment g holds the object at `at`.
  bool holds(ObjectCheck& at, int g);
  bool holds(ObjectCheck& at, const GraspAssignment& g);
  /// Whether g carries the object from `from` to `to` (holds at both, joints within the step).
  bool carries(ObjectCheck& from, ObjectCheck& to, int g);
  /// The assignments of `list` that carry the object from `from` to `to`.
  std::vector<int> carried(ObjectCheck& from, ObjectCheck& to, const std::vector<int>& list);
  /// Every assignment of the given kind (motion; or, with `any`, static ones too) that holds at `at`.
  std::vector<int> holding(ObjectCheck& at, bool any);
  /// The object free of the obstacles at `at` (its support allowed at the scene's start and goal).
  bool objectFree(ObjectCheck& at);
  /// The object free of the obstacles on the straight motion a -> b, every kSweepStep (m, rad).
  bool sweptFree(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
  static constexpr double kSweepStep = 0.0025;
  /// Arm m at its grasp: IK (numeric solvers: tracking from `near` when given) and its own
  /// collisions, kept in `at` (the first answer for a grasp stays).
  const ArmAtGrasp& arm(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd* near = nullptr);

  /// Puts arm w.manipulator at q for grasp w in `at` (an arm that already holds there).
  void place(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd& q);
  const LinkPoses& homePoses(int arm) const { return home_poses_[static_cast<std::size_t>(arm)]; }
  BodyChecker& checker() { return checker_; }
  const EvaluatorStats& stats() const { return stats_; }
  const Plan3dProblem& problem() const { return problem_; }
  /// The support the object may touch at X_WO (the scene's start or goal), or -1.
  int supportAt(const Eigen::Isometry3d& X_WO) const;

 private:
  int key(const ManipulatorGrasp& w) const { return (w.manipulator * locations_ + w.location) * branches_ + w.branch; }
  bool pairFree(ObjectCheck& at, const ManipulatorGrasp& a, const ManipulatorGrasp& b);
  bool freeArmFree(ObjectCheck& at, int free_arm, const ManipulatorGrasp& w);
  bool homeFree(ObjectCheck& at, int free_arm);

  const Plan3dProblem& problem_;
  CollisionWorldPtr world_;
  BodyChecker checker_;
  int locations_, branches_, arms_;
  std::vector<LinkPoses> home_poses_;
  std::vector<ContactAllowance> hands_;
  std::vector<bool> numeric_;
  EvaluatorStats stats_;
};

/// Whether two object poses are the same (1e-9 m and rad).
bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance = 1e-9);

}  // namespace planner::plan3d
