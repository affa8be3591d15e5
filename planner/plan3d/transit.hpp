#pragma once
// Transit paths (thesis section 4.3): some arms move while the others stay where they are and the
// object rests or is held. Two planners over the moving arms' joint space: RPP, the thesis's
// randomized potential planner (gradient motion on a 0.05 rad grid down the summed joint distance
// to the goal, random walks out of local minima, backtracking), and RRT-Connect (Kuffner and
// LaValle 2000). Both end with shortcut smoothing (appendix B.3). The straight line is tried
// first; every motion of an answer is certified free along its whole length from the bodies'
// clearances (planner/collision/motion_certifier.hpp); the search checks its motions lazily at
// samples and certifies only its path's (and searches again, certifying every motion, when one
// of those fails).

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "planner/collision/body_checker.hpp"
#include "planner/collision/motion_certifier.hpp"
#include "planner/core/manipulation_planner.hpp"
#include "planner/core/random.hpp"
#include "planner/plan3d/plan3d_problem.hpp"

namespace planner::plan3d {

/// One transit task: where every arm starts, which arms (and which of their joints) move and
/// where to.
struct TransitTask {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<Eigen::VectorXd> start;  ///< every arm's configuration; the fixed arms keep theirs
  std::vector<int> moving;             ///< arms that move
  std::vector<Eigen::VectorXd> goal;   ///< per moving arm (its joints that do not move as at the start)
  /// Per moving arm, the q indices that move (a hand of the arm that holds keeps its joints);
  /// empty, or shorter than `moving`: every joint of the arm.
  std::vector<std::vector<int>> joints;
};

/// The joints of arm `arm` that differ between two of its configurations x and y: every joint of
/// a manipulator with any joint that differs (a hand moves as a whole, one that holds not at
/// all), and the arm's other joints that differ.
std::vector<int> movingJoints(const Workcell& cell, int arm, const Eigen::VectorXd& x, const Eigen::VectorXd& y);
/// The transit task from `from` to `to` (the object where `from` has it) over the joints that differ.
TransitTask transitTaskBetween(const Workcell& cell, const SystemConfig& from, const SystemConfig& to);

struct TransitStats {
  std::size_t tasks = 0, failures = 0, nodes = 0, edge_checks = 0, configuration_checks = 0;
  std::size_t lazy_failures = 0;  ///< lazy searches whose path could not be repaired
  double seconds = 0.0;
  double search_seconds = 0.0;  ///< part of `seconds`: the search (what is not the end points' checks)
};

class TransitPlanner {
 public:
  TransitPlanner(const Plan3dProblem& problem, BodyChecker& checker);
  /// The moving arms' waypoints (composite joint vectors, start and goal included), or nothing
  /// when `stop` came first or the planner's budget ran out.
  std::optional<std::vector<Eigen::VectorXd>> plan(const TransitTask& task, Rng& rng, const Termination& stop);
  /// Whether the moving arms are free at composite configuration x of `task` (set by plan or bind).
  bool free(const Eigen::VectorXd& x);
  /// Whether the straight motion a -> b is free, checked every `step` of joint motion (<= 0: the
  /// problem's transit step).
  bool motionFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step = 0);
  /// Whether the straight motion a -> b is free along its whole length, certified from the
  /// bodies' clearances (MotionCertifier) rather than sampled: the planner's own check.
  bool certifiedFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  /// The same without b itself: the samples strictly between a and b (a caller that checked the
  /// configurations of a path already).
  bool innerFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step = 0);
  /// innerFree(a, b, kFineStep)'s answer, sooner: true where the motion is certified from the
  /// bodies' clearances with no pair left out (a second certifier that leaves out pairs closer
  /// than kGraze rather than chase them), else the samples decide.
  bool fineFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  /// Closer than this (m), fineFree samples a motion rather than certify it.
  static constexpr double kGraze = 1e-4;
  /// Every motion of a finished path is checked again at this step (rad), a fifth of the
  /// validator's: sampled checks miss grazes narrower than their step, and the validator samples
  /// other points (a timed transit is written at its spline's knots).
  static constexpr double kFineStep = 0.001;
  /// The sample spacing (rad) of the lazy search's motion checks; its path is then certified.
  static constexpr double kLazyStep = 0.05;
  /// Binds a task for free()/motionFree() without planning. `touching`: manipulators whose
  /// hands may touch the object (on their approach to a grasp).
  void bind(const TransitTask& task, const std::vector<int>& touching = {});
  /// The bound task's moving joints out of every arm's joint vector, stacked as the composite
  /// configurations of plan() and motionFree() are; and back.
  Eigen::VectorXd stacked(const std::vector<Eigen::VectorXd>& arms) const;
  void unstack(const Eigen::VectorXd& x, std::vector<Eigen::VectorXd>& arms) const;
  /// Per coordinate of the bound task's composite configurations, how many moving joints lie
  /// from its arm's root to its joint's link (1: the first joint).
  std::vector<int> stackedDepths() const;
  const TransitStats& stats() const { return stats_; }
  const CertifierStats& certifierStats() const { return certifier_.stats(); }
  /// The bound task's joint limits, stacked as its composite configurations (within +-pi).
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  std::optional<std::vector<Eigen::VectorXd>> rrtConnect(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Rng& rng,
                                                         const Termination& stop);
  std::optional<std::vector<Eigen::VectorXd>> rpp(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Rng& rng,
                                                  const Termination& stop);
  Eigen::VectorXd sample(Rng& rng) const;
  std::optional<std::vector<Eigen::VectorXd>> search(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Rng& rng,
                                                     const Termination& stop);
  std::optional<std::vector<Eigen::VectorXd>> rawSearch(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Rng& rng,
                                                        const Termination& stop);
  bool certifyPath(std::vector<Eigen::VectorXd>& path, Rng& rng, const Termination& stop);
  std::vector<Eigen::VectorXd> shortcutCertified(const std::vector<Eigen::VectorXd>& path);
  bool edgeFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  bool partFree(bool still);
  std::vector<MovingArm> movingArms() const;

  const Plan3dProblem& problem_;
  BodyChecker& checker_;
  CollisionWorldPtr world_;
  const TransitTask* task_ = nullptr;
  std::vector<LinkPoses> fixed_poses_;
  std::vector<int> offsets_;
  std::vector<std::vector<int>> joints_;  ///< per moving arm: the q indices that move
  std::vector<ContactAllowance> allowance_;
  std::vector<Eigen::VectorXd> arm_q_;  ///< per moving arm: scratch joint vector
  std::vector<std::vector<char>> moved_links_;  ///< per moving arm: the links its moving joints move
  /// Whether the pairs that no moving joint changes are free (-1: not asked yet).
  int still_free_ = -1;
  bool lazy_ = false;  ///< the search checks motions at kLazyStep samples
  Eigen::VectorXd lower_, upper_;
  TransitStats stats_;
  std::vector<LinkPoses> scratch_;
  MotionCertifier certifier_;
  MotionCertifier fine_certifier_;  ///< fineFree's, bound to the task on its first call
  bool fine_bound_ = false;
};

}  // namespace planner::plan3d
