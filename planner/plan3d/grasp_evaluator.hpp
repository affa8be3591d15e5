#pragma once
// Which grasp assignments hold the object at one of its configurations (thesis section 4.2's
// feasibility rule): every working manipulator reaches its grasp with its IK branch, within its
// limits; every arm, its working manipulators at their grasps and the others at home, free of
// the obstacles, of itself and (except the working hands) of the object; the arms free of each
// other; arms with no working manipulator, at home, free of the object; the object free of the
// obstacles. And which of them carry it on from a neighbouring configuration: every working
// arm's joints change by at most the arm step. The answers of one object configuration are kept
// in its ObjectCheck: assignments that share a manipulator's grasp share its IK, and those that
// share an arm's state (its manipulators' grasps) share its collision checks.

#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/collision/body_checker.hpp"
#include "planner/plan3d/plan3d_problem.hpp"

namespace planner::plan3d {

/// One manipulator's IK at one grasp location with one IK branch: its arm's joints (the
/// manipulator's from IK, the others as asked from).
struct ManipulatorIk {
  bool ok = false;
  Eigen::VectorXd q;
};

/// One arm in one state (its manipulators' grasps) at one object configuration.
struct ArmState {
  bool ok = false;  ///< every working manipulator's IK, and the arm free of the obstacles, itself, the object
  Eigen::VectorXd q;
  LinkPoses poses;
};

/// What is known about one object configuration.
struct ObjectCheck {
  explicit ObjectCheck(const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) : X_WO(X) {}
  Eigen::Isometry3d X_WO;
  std::int8_t object_free = -1;
  std::unordered_map<int, ManipulatorIk> ik;            ///< by manipulator grasp
  std::unordered_map<std::uint32_t, ArmState> states;  ///< by arm state
  std::unordered_map<std::uint64_t, bool> pairs;       ///< by the two arm states
  std::unordered_map<int, Eigen::VectorXd> posed;      ///< by arm: home with the body posture here (figures)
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
  /// Manipulator w.manipulator at its grasp: IK (numeric solvers: tracking from `near`, its
  /// arm's joints, when given), kept in `at` (the first answer for a grasp stays).
  const ManipulatorIk& ik(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd* near = nullptr);
  /// Arm `arm` with g's manipulators of that arm at their grasps (the others at home), checked
  /// against the obstacles, itself and the object; `near` as for ik().
  const ArmState& arm(ObjectCheck& at, int arm, const GraspAssignment& g, const Eigen::VectorXd* near = nullptr);
  /// Arm a at q (g's hands of it at their grasps, the object at X_WO) when that is free of the
  /// obstacles, itself and the object; else the first free posture of a working hand's other
  /// ones (IkSolver::alternatives: a person's elbow moved round), the nearest to `near` (an
  /// arm's joints) first; nothing when none is free. `poses`, when given, gets the link poses
  /// of the posture returned.
  std::optional<Eigen::VectorXd> freeArm(int a, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO,
                                         const GraspAssignment& g, const Eigen::VectorXd* near = nullptr,
                                         LinkPoses* poses = nullptr);

  /// The largest joint change between the arms of assignments a and b at `at` (both holding).
  double armChange(ObjectCheck& at, const GraspAssignment& a, const GraspAssignment& b);
  /// Puts manipulator w.manipulator at its arm's joints q for grasp w in `at` (a hand that
  /// already holds there); before any arm state that uses it is asked for.
  void place(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd& q);
  /// Whether the arm at q is free of the obstacles, itself and the object at X_WO, the hands of
  /// g's manipulators on it allowed to touch the object.
  bool armFree(int arm, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO, const GraspAssignment& g);
  BodyChecker& checker() { return checker_; }
  const EvaluatorStats& stats() const { return stats_; }
  const Plan3dProblem& problem() const { return problem_; }
  /// The support the object may touch at X_WO, or -1: the scene's start or goal support there;
  /// a mounted object's mount everywhere (it rests on it wherever it has turned to).
  int supportAt(const Eigen::Isometry3d& X_WO) const;

 private:

  int key(const ManipulatorGrasp& w) const { return (w.manipulator * locations_ + w.location) * branches_ + w.branch; }
  std::uint32_t stateKey(int arm, const GraspAssignment& g) const;
  /// Bit a set when arm a has a working manipulator in g.
  std::uint64_t workingArms(const GraspAssignment& g) const;
  ContactAllowance handsOf(int arm, const GraspAssignment& g) const;
  /// Arm a's home with its body posture (a person's chair, trunk, head) set for the object at
  /// `at` (its home itself for an arm without one), computed once per object configuration.
  const Eigen::VectorXd& posedHome(ObjectCheck& at, int a) const;
  bool pairFree(ObjectCheck& at, int a, int b, const GraspAssignment& g);

  const Plan3dProblem& problem_;
  CollisionWorldPtr world_;
  BodyChecker checker_;
  int locations_, branches_, arms_;
  std::vector<std::uint32_t> state_offset_;  ///< per arm: where its states' keys begin
  std::vector<Eigen::VectorXd> rest_;   ///< per arm: where it waits when not working (home, or its start holding a rider)
  std::vector<LinkPoses> home_poses_;  ///< per arm: its links at rest_
  std::vector<int> obstacle_body_;       ///< per obstacle: its collision body
  /// The scene's worn rests: the object's pose and the wearer's collision body.
  std::vector<std::pair<Eigen::Isometry3d, int>> worn_rests_;
  std::vector<ContactAllowance> hands_;  ///< per manipulator
  std::vector<bool> numeric_;            ///< per manipulator
  EvaluatorStats stats_;
};

}  // namespace planner::plan3d
