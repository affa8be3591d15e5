#pragma once
// One hand's fingers as the hand closing checks them (hand_closing.hpp): its finger joints grouped
// into fingers, and a world in which only they are checked, against everything (the object too)
// but the links the scene's world lets them touch (their neighbours).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "planner/collision/body_checker.hpp"
#include "planner/collision/collision_world.hpp"
#include "planner/core/system_config.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::plan3d {

class HandFingers {
 public:
  HandFingers(const Workcell& cell, const Manipulator& man);
  int arm = -1;
  std::vector<int> joints;     ///< q indices (fingerJoints)
  std::vector<int> finger_of;  ///< per entry of `joints`, its finger (0, 1, ...)
  int fingers = 0;
  /// The contacts of the marked fingers with the object.
  ContactAllowance onObject(const std::vector<bool>& marked) const;
  /// What may touch while the hand holds the object: its fingers the object (they keep their
  /// place on it, checked as they close) and each other and the hand (their shape is kept,
  /// checked where it closes and opens).
  const ContactAllowance& holding() const { return holding_; }
  /// Whether the fingers are free at q but for the contacts `allowed`.
  bool free(const SystemConfig& q, const ContactAllowance& allowed) { return freeIn(*checker_, q, allowed); }
  /// The same but for holding(), faster (a world that allows them).
  bool freeHolding(const SystemConfig& q) { return freeIn(*held_checker_, q, {}); }
  /// What collides at q (after free() said something does): a finger (-1: none after all) and
  /// whether it meets the object.
  struct Hit {
    int finger = -1;
    bool object = false;
  };
  Hit hitAt(const SystemConfig& q, const ContactAllowance& allowed);

 private:
  std::vector<int> body_finger_;  ///< per body of the world, the finger it belongs to, or -1
  int object_ = -1;               ///< the object's body
  ContactAllowance holding_;
  std::unique_ptr<BodyChecker> checker_, held_checker_;
  std::unique_ptr<CollisionContext> context_;  ///< names the colliding pair
  bool freeIn(BodyChecker& checker, const SystemConfig& q, const ContactAllowance& allowed);
  /// finger_of, fingers and body_finger_, from each joint's finger base (fingerBases).
  void markFingers(const KinematicModel& model, const CollisionWorld& world, const std::vector<int>& base);
  /// holding_: the fingers against the object, and against each other and the links of `hand`.
  void allowWhileHolding(const KinematicModel& model, const CollisionWorld& world, int hand);
  LinkPoses poses_, other_;
};

}  // namespace planner::plan3d
