#pragma once
// One hand holding the object where a state has it, as the scene check, the grasp generator and
// `taskanim grasps` test it: the arm posed to the object (a person's chair, trunk and head) and
// solved by its IK from there, every other arm at home, and nothing but the object touching the
// arm.

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "planner/collision/collision_world.hpp"
#include "planner/scene/workcell.hpp"

namespace planner {

struct HoldAttempt {
  std::optional<TaskState> held;  ///< the state with the hand holding, when its IK reaches it
  CollisionReport collisions;     ///< then the pairs with a body of the arm (every such pair)
  bool ok() const { return held && !collisions.collision; }
};

/// Manipulator m holding the object at X_OG (object frame) in `state`, named `grasp` in the
/// state's grasps; `posed` is its arm's home posed to the object there (WorkcellArm::posed),
/// which callers trying many grasps at one state compute once.
HoldAttempt holdAt(const Workcell& cell, CollisionContext& context, int m, const TaskState& state,
                   const Eigen::VectorXd& posed, const Eigen::Isometry3d& X_OG, const std::string& grasp);

}  // namespace planner
