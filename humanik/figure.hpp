#pragma once
// The seated figure as the planner sees it: IK solvers by name for scene files.

#include <string>

#include "planner/ik/ik_solver.hpp"

namespace humanik {

/// planner::makeIkSolver plus "humanik" (the arm IK of arm_ik.hpp for a frame on a hand). Pass
/// it to planner::checkScene so that scene files may say `ik: humanik`.
planner::IkSolverPtr makeIkSolver(const std::string& kind, planner::KinematicModelPtr model, const std::string& frame);

}  // namespace humanik
