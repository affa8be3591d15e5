#pragma once
// The seated figure's body follows the task (thesis 4.6.3, extended): the chair turns so that
// the object is in front of the person (SwivelChair), the trunk leans towards it only when it
// lies beyond the arms' comfortable reach with the chair turned, and the head turns and nods to
// look at it. All three are joints of the model (chair_swivel; trunk_flexion, trunk_lateral;
// neck_rotation, neck_flexion), so ergonomics scores read them like any other joint.
//
// Thread safety: apply() is const and keeps no state.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "humanik/arm_ik.hpp"
#include "humanik/chair.hpp"
#include "planner/ik/body_posture.hpp"

namespace humanik {

struct PostureOptions {
  /// Distance from the midpoint between the shoulders within which the object is reached
  /// without leaning (m); < 0: the upper arm plus the forearm of the model plus 0.1 m (a hand).
  double reach = -1.0;
  /// The head looks at objects farther than `look_far` from the eyes, straight ahead at those
  /// nearer than `look_near` (the glasses at the face), blended between (m).
  double look_near = 0.15, look_far = 0.30;
};

class FigurePosture : public planner::BodyPosture {
 public:
  /// For a model made by scripts/make_figure.py (the joints above, both arms, the eyes frame).
  /// Joints the model lacks are left out (a figure without a neck keeps its head still).
  explicit FigurePosture(planner::KinematicModelPtr model, PostureOptions options = {});
  void apply(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const override;
  /// The chair and trunk follow the object at p_B, the head looks at look_B.
  void applyLooking(Eigen::VectorXd& q, const Eigen::Vector3d& p_B, const Eigen::Vector3d& look_B) const override;
  std::vector<int> joints() const override { return joints_; }
  double reach() const { return reach_; }

  /// The parts of apply(), in its order (each reads the joints the earlier ones set).
  void turnChair(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const;
  void lean(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const;
  void look(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const;
  /// After the trunk moved from its angles in `before` to those in q: each arm re-solved so that
  /// its hand stays where it was on the seat (a hand resting on the thigh stays there as the
  /// trunk leans); an arm whose hand cannot stay keeps its joints. The hands of a working arm
  /// are placed again by the planner's IK afterwards.
  void keepHands(const Eigen::VectorXd& before, Eigen::VectorXd& q) const;
  /// The midpoint between the two shoulder centres for q (root frame).
  Eigen::Vector3d shoulderMidpoint(const Eigen::VectorXd& q) const;

 private:
  int qOf(const char* joint) const;
  double clampTo(int q_index, double value) const;

  planner::KinematicModelPtr model_;
  PostureOptions options_;
  SwivelChair chair_;
  ArmChain right_, left_;
  std::shared_ptr<const ArmIk> right_ik_, left_ik_;  ///< at the hand links, without a posture
  int seat_ = -1;  ///< the link the trunk joints turn against (the pelvis)
  int flexion_ = -1, lateral_ = -1, neck_rotation_ = -1, neck_flexion_ = -1;
  int eyes_ = -1, head_ = -1;
  double reach_ = 0.0;
  std::vector<int> joints_;
};

}  // namespace humanik
