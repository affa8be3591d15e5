#pragma once
// Checks and small helpers that the closed-form IK solvers share: the structure of a chain
// (revolute joints, parallel axes), the start vector, failures and branch numbers.

#include <Eigen/Core>
#include <string>

#include "planner/ik/detail/z_chain.hpp"
#include "planner/ik/ik_solver.hpp"

namespace planner::detail {

/// Tolerance of the structure tests (parallel axes, shared wrist centres), in m and rad.
constexpr double kStructureTol = 1e-9;

/// `rest`, or zeros when it is empty; throws when it has the wrong size.
Eigen::VectorXd startVector(const KinematicModel& model, const Eigen::VectorXd& rest);
/// Throws unless chain joint i is revolute or continuous.
void requireRevolute(const KinematicModel& model, const ZChain& chain, int i, const char* solver);
/// Throws unless chain joint i is parallel to joint i - 1 (shares its z frame).
void requireParallel(const KinematicModel& model, const ZChain& chain, int i, const char* solver);
/// A result that says why not.
IkResult failure(IkStatus status, std::string message);
/// Throws unless 0 <= branch < count.
void checkBranch(int branch, int count, const char* solver);

}  // namespace planner::detail
