#include "humanik/figure.hpp"

#include <algorithm>

#include "humanik/arm_ik.hpp"
#include "humanik/hand.hpp"
#include "planner/core/error.hpp"

namespace humanik {

planner::IkSolverPtr makeIkSolver(const std::string& kind, planner::KinematicModelPtr model, const std::string& frame) {
  if (kind == "humanik") return std::make_shared<ArmIk>(model, frame);
  const auto& kinds = planner::ikSolverKinds();
  if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
    planner::fail("unknown IK solver '", kind, "' (expected ", planner::listOfIkSolverKinds({"humanik"}), ")");
  return planner::makeIkSolver(kind, model, frame);
}

planner::Workcell figureWorkcell(const planner::KinematicModelPtr& model, Side side, const Eigen::VectorXd& posture) {
  planner::Workcell cell;
  cell.name = model->name();
  planner::WorkcellArm arm;
  arm.name = "figure";
  arm.model = model;
  arm.urdf_path = model->source();
  arm.end_effector = std::string(toString(side)) + "_palm";
  arm.end_effector_link = model->linkIndex(arm.end_effector);
  arm.ik = std::make_shared<ArmIk>(model, arm.end_effector);
  arm.home = posture;
  arm.manipulators = {0};
  cell.manipulators.push_back({arm.name, 0, arm.end_effector, arm.end_effector_link, arm.ik, arm.ik->movedJoints()});
  cell.arms.push_back(std::move(arm));
  return cell;
}

planner::SystemConfig withHandsClosed(const planner::Workcell& cell, const planner::TaskState& state) {
  planner::SystemConfig config = state.config;
  for (const auto& [name, grasp_name] : state.grasps) {
    const int m = cell.findManipulator(name);
    const int g = cell.object.findGrasp(grasp_name);
    if (m < 0 || g < 0) continue;
    const int a = cell.manipulator(m).arm;
    const auto& arm = cell.arms[static_cast<std::size_t>(a)];
    const auto* ik = dynamic_cast<const ArmIk*>(cell.manipulator(m).ik.get());
    const std::string& hand = cell.object.grasps[static_cast<std::size_t>(g)].hand;
    if (!ik || hand.empty()) continue;
    const Eigen::Isometry3d X_BO = arm.X_WB.inverse() * state.config.object;
    config.arms[static_cast<std::size_t>(a)] =
        closeHand(arm.model, config.arms[static_cast<std::size_t>(a)], ik->side(), graspClassFromString(hand),
                  cell.object.shapes, X_BO)
            .q;
  }
  return config;
}

}  // namespace humanik
