#pragma once
// Whether the object can be held at all where a task starts and ends: some motion grasp
// assignment of the problem's grasp classes (both hands of a two-hand class at once) reaches its
// grasps there by IK without a collision. The grasp evaluator's test of the two end states, with
// no search: what `taskanim check` reports beside each hand's own reach (a two-hand box each hand
// reaches alone may still have no hold of both at once), and what tells an unreachable task from
// a planner failure (docs/benchmarks.md, "Generated variants").

#include <string>
#include <vector>

#include "planner/plan3d/plan3d_problem.hpp"

namespace planner::plan3d {

/// One end of the task where no motion assignment holds the object: "initial" or "goal" (the
/// goal's look-alike poses under its symmetry all tried), with the classes that were tried.
struct UnheldEnd {
  std::string end;
  std::string message;  ///< "initial: no motion grasp assignment of the classes two_hands holds 'box' ..."
};

/// The ends at which no motion assignment holds the object (empty: both are held, or the
/// object starts or ends held, mounted, or has no grasps).
std::vector<UnheldEnd> unheldEnds(const Plan3dProblem& problem);

}  // namespace planner::plan3d
