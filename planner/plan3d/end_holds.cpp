#include "planner/plan3d/end_holds.hpp"

#include "planner/plan3d/grasp_evaluator.hpp"

namespace planner::plan3d {

namespace {

std::string classNames(const Plan3dProblem& problem) {
  std::string out;
  for (const GraspClass& c : problem.classes) out += (out.empty() ? "" : ", ") + c.name;
  return out.empty() ? "(none)" : out;
}

}  // namespace

std::vector<UnheldEnd> unheldEnds(const Plan3dProblem& problem) {
  std::vector<UnheldEnd> out;
  const Workcell& cell = *problem.cell;
  if (!cell.hasObject() || cell.object.grasps.empty() || cell.object.mount.mounted() || problem.grasps.size() == 0)
    return out;
  GraspEvaluator evaluator(problem, cell.buildCollisionWorld());
  auto held = [&](const std::vector<Eigen::Isometry3d>& poses) {
    for (const Eigen::Isometry3d& X : poses) {
      ObjectCheck at(X);
      if (!evaluator.holding(at, false).empty()) return true;
    }
    return false;
  };
  const std::string what = " holds '" + cell.object.name + "' without collision here (classes: " + classNames(problem) + ")";
  if (heldAssignment(problem, cell.initial) < 0 && !held({cell.initial.config.object}))
    out.push_back({"initial", "initial: no motion grasp assignment" + what});
  if (cell.goalRests() && !held(cell.goalSymmetry().lookAlikes(cell.goal.config.object)))
    out.push_back({"goal", "goal: no motion grasp assignment" + what});
  return out;
}

}  // namespace planner::plan3d
