#pragma once
// The figure's hands: nineteen joints each (thumb four, index/ring/little four, middle three),
// postures for classes of grasp, and closing the fingers onto an object's geometry.
//
// A grasp class gives, per finger, an open and a closed posture; closing moves each finger from
// open towards closed and stops it where one of its phalanges first touches the object (to
// about 0.1 mm), so the drawn hand visibly holds what it carries.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "humanik/arm_ik.hpp"
#include "planner/model/geometry.hpp"
#include "planner/model/kinematic_model.hpp"

namespace humanik {

enum class GraspClass {
  TwoFinger,  ///< an object held between the thumb and the side of the index and middle fingers
  Pinch,      ///< thumb tip against the index tip
  Power,      ///< every finger wrapped around a handle
  FlatPalm,   ///< the object rests on the open, flat hand (no closing)
};
const char* toString(GraspClass grasp);
/// "two-finger", "pinch", "power", "flat-palm"; throws planner::Error listing them otherwise.
GraspClass graspClassFromString(const std::string& name);

enum class Finger { Thumb, Index, Middle, Ring, Little };
constexpr int kFingers = 5;
const char* toString(Finger finger);

/// One hand of a figure, read from its model by joint and link names (docs/humanik.md).
struct HandChain {
  HandChain(const planner::KinematicModel& model, Side side);
  Side side;
  /// q indices of each finger's joints, base first: thumb (CMC abduction, CMC flexion, MCP, IP),
  /// index/ring/little (abduction, MCP, PIP, DIP), middle (MCP, PIP, DIP).
  std::array<std::vector<int>, kFingers> joints;
  std::array<std::vector<int>, kFingers> links;  ///< the links each finger's joints move
  int dof() const;                               ///< 19 for the generated figures
};

/// The posture of one grasp class at closure t (0 = open, 1 = closed), written into q.
void setHandPosture(const HandChain& hand, GraspClass grasp, double t, Eigen::VectorXd& q);
/// Per finger.
void setFingerPosture(const HandChain& hand, GraspClass grasp, Finger finger, double t, Eigen::VectorXd& q);

struct HandClosure {
  Eigen::VectorXd q;                       ///< the whole model's configuration, fingers closed
  std::array<bool, kFingers> touching{};   ///< the finger stopped on the object
  std::array<double, kFingers> closure{};  ///< where each finger stopped (0..1)
  int touchingCount() const;
};

/// Closes the hand of `side` in the grasp class's way onto the object (its shapes placed at
/// X_BO in the model's root frame), from configuration q (arm joints as they are). Fingers that
/// meet nothing close fully. Collision through FCL on the links' collision shapes.
HandClosure closeHand(const planner::KinematicModelPtr& model, const Eigen::VectorXd& q, Side side, GraspClass grasp,
                      const std::vector<planner::PlacedShape>& object, const Eigen::Isometry3d& X_BO);

}  // namespace humanik
