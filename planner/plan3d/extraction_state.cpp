#include "planner/plan3d/extraction_state.hpp"

#include <algorithm>
#include <cmath>

namespace planner::plan3d {

ExtractionState::ExtractionState(GraspEvaluator& evaluator, TransitPlanner& transit_planner, Rng& random,
                                 const Termination& termination)
    : eval(evaluator),
      transit(transit_planner),
      rng(random),
      stop(termination),
      problem(evaluator.problem()),
      context(std::make_unique<CollisionContext>(evaluator.checker().worldPtr())),
      carry(evaluator.checker().worldPtr()) {
  for (const auto& arm : problem.cell->arms) kin.emplace_back(*arm.model);
}

int objectSteps(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double dp, double dr) {
  const Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
  return std::max(
      1, static_cast<int>(std::ceil(std::max((b.translation() - a.translation()).norm() / dp, turn.angle() / dr))));
}

std::optional<SystemConfig> ExtractionState::configOf(int g, const Eigen::Isometry3d& X_WO, const SystemConfig& others,
                                                      const SystemConfig* near) {
  return configOf(assignment(g), X_WO, others, near);
}

std::vector<ArmGrasp> ExtractionState::armGrasps(const std::vector<ManipulatorGrasp>& working) const {
  std::vector<ArmGrasp> out;
  const Workcell& cell = *problem.cell;
  for (const auto& w : working)
    out.push_back({cell.manipulator(w.manipulator).name,
                   cell.object.grasps[static_cast<std::size_t>(w.location)].name,
                   "branch " + std::to_string(w.branch)});
  return out;
}

// Manipulators already at their grasp keep their joints (a holding hand does not move); the
// others get IK, solved by branch or, with `near`, tracked from it (numeric solvers). Every arm
// they move must be free of the obstacles, itself and the object.
std::optional<SystemConfig> ExtractionState::configOf(const GraspAssignment& g, const Eigen::Isometry3d& X_WO,
                                                  const SystemConfig& others, const SystemConfig* near) {
  const Workcell& cell = *problem.cell;
  SystemConfig q = others;
  q.object = X_WO;
  ObjectCheck at(X_WO);
  std::vector<int> moved;
  for (const auto& w : g.working) {
    const Manipulator& man = cell.manipulator(w.manipulator);
    const auto a = static_cast<std::size_t>(man.arm);
    const Eigen::Isometry3d target = cell.graspTarget(w.manipulator, w.location, X_WO);
    if (samePose(linkPose(*cell.arms[a].model, kin[a], others.arms[a], man.link), target)) continue;
    const ManipulatorIk& r = eval.ik(at, w, near ? &near->arms[a] : nullptr);
    if (!r.ok) return std::nullopt;
    if (std::find(moved.begin(), moved.end(), man.arm) == moved.end()) {
      q.arms[a] = cell.arms[a].posed(q.arms[a], X_WO);  // a person's chair, trunk and head follow
      moved.push_back(man.arm);
    }
    copyJoints(man.joints, r.q, q.arms[a]);
  }
  for (int a : moved) {
    Eigen::VectorXd& arm = q.arms[static_cast<std::size_t>(a)];
    const std::optional<Eigen::VectorXd> free = eval.freeArm(a, arm, X_WO, g, near ? &near->arms[static_cast<std::size_t>(a)] : nullptr);
    if (!free) return std::nullopt;
    arm = *free;
  }
  return q;
}

void ExtractionState::pushSegment(PathSegment::Kind kind, std::vector<ArmGrasp> grasps, std::vector<ArmGrasp> holding,
                              std::vector<SystemConfig> configs, std::vector<int> rests) {
  PathSegment seg;
  seg.kind = kind;
  seg.grasps = std::move(grasps);
  seg.holding = std::move(holding);
  seg.configs = std::move(configs);
  seg.rests = std::move(rests);
  segments.push_back(std::move(seg));
}
}  // namespace planner::plan3d
