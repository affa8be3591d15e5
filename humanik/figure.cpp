#include "humanik/figure.hpp"

#include "humanik/arm_ik.hpp"
#include "humanik/hand.hpp"
#include "planner/core/error.hpp"

namespace humanik {

planner::IkSolverPtr makeIkSolver(const std::string& kind, planner::KinematicModelPtr model, const std::string& frame) {
  if (kind == "humanik") return std::make_shared<ArmIk>(model, frame);
  try {
    return planner::makeIkSolver(kind, model, frame);
  } catch (const planner::Error& e) {
    const std::string text = e.what();
    if (text.rfind("unknown IK solver", 0) == 0)
      planner::fail("unknown IK solver '", kind,
                    "' (expected auto, planar3, scara, spherical-wrist, puma560, numeric or humanik)");
    throw;
  }
}

planner::SystemConfig withHandsClosed(const planner::Workcell& cell, const planner::TaskState& state) {
  planner::SystemConfig config = state.config;
  for (const auto& [arm_name, grasp_name] : state.grasps) {
    const int a = cell.findArm(arm_name);
    const int g = cell.object.findGrasp(grasp_name);
    if (a < 0 || g < 0) continue;
    const auto& arm = cell.arms[static_cast<std::size_t>(a)];
    const auto* ik = dynamic_cast<const ArmIk*>(arm.ik.get());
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
