#pragma once
// The joints of an arm that no manipulator's IK moves but that follow the task: a seated
// person's chair turns to face the object, the trunk leans when the object is out of reach, the
// head looks at it (humanik's FigurePosture). A solver offers one through
// IkSolver::bodyPosture(); the scene reader gives it to the arm, and the planners set those
// joints from the object's position wherever one of the arm's manipulators works on the object.
//
// Thread safety: apply() is const and keeps no state.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace planner {

class BodyPosture {
 public:
  virtual ~BodyPosture() = default;
  /// Sets the posture joints of q (a configuration of the arm's model) for the object at p_B
  /// (its reference point, in the arm's base frame); the other joints keep their values.
  virtual void apply(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const = 0;
  /// As apply, but the head (where the posture turns one) looks at look_B (base frame) instead of
  /// the object: a gaze target (WorkcellArm::gaze). By default the same as apply.
  virtual void applyLooking(Eigen::VectorXd& q, const Eigen::Vector3d& p_B, const Eigen::Vector3d& look_B) const {
    (void)look_B;
    apply(q, p_B);
  }
  /// The q indices apply() sets, ascending.
  virtual std::vector<int> joints() const = 0;
};
using BodyPosturePtr = std::shared_ptr<const BodyPosture>;

}  // namespace planner
