#pragma once
// The seated figure as the planner sees it: IK solvers by name for scene files.

#include <string>

#include "humanik/arm_ik.hpp"
#include "planner/ik/ik_solver.hpp"
#include "planner/scene/workcell.hpp"

namespace humanik {

/// planner::makeIkSolver plus "humanik" (the arm IK of arm_ik.hpp for a frame on a hand). Pass
/// it to planner::checkScene so that scene files may say `ik: humanik`.
planner::IkSolverPtr makeIkSolver(const std::string& kind, planner::KinematicModelPtr model, const std::string& frame);

/// A workcell of the figure alone (no object, no obstacles): one arm named "figure" whose end
/// effector is the palm of `side`, with humanik's IK and `posture` as its home. For drawing a
/// figure outside a scene (taskanim reach, taskanim hands).
planner::Workcell figureWorkcell(const planner::KinematicModelPtr& model, Side side, const Eigen::VectorXd& posture);

/// The state's configuration with the fingers of every figure hand that holds the object closed
/// onto it, in the way its grasp location's `hand` says (power, pinch, ...). Arms whose IK is not
/// humanik, and grasps without a hand shape, keep their joint values.
planner::SystemConfig withHandsClosed(const planner::Workcell& cell, const planner::TaskState& state);

}  // namespace humanik
