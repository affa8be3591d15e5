#include "planner/plan3d/grasp_evaluator.hpp"

#include <algorithm>
#include <cmath>

namespace planner::plan3d {

bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance) {
  return (a.translation() - b.translation()).norm() <= tolerance &&
         Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() <= tolerance;
}

GraspEvaluator::GraspEvaluator(const Plan3dProblem& problem, CollisionWorldPtr world)
    : problem_(problem),
      world_(world),
      checker_(world),
      locations_(std::max<int>(1, static_cast<int>(problem.cell->object.grasps.size()))),
      arms_(static_cast<int>(problem.cell->arms.size())) {
  branches_ = 1;
  for (const auto& arm : problem.cell->arms) branches_ = std::max(branches_, arm.ik->numBranches());
  for (int a = 0; a < arms_; ++a) {
    LinkPoses poses;
    checker_.armPoses(a, problem.cell->arms[static_cast<std::size_t>(a)].home, poses);
    home_poses_.push_back(poses);
    hands_.push_back(problem.cell->handContacts(*world, a));
    numeric_.push_back(problem.cell->arms[static_cast<std::size_t>(a)].ik->method() == "numeric");
  }
}

int GraspEvaluator::supportAt(const Eigen::Isometry3d& X_WO) const {
  const Workcell& cell = *problem_.cell;
  for (const TaskState* s : {&cell.initial, &cell.goal})
    if (!s->resting_on.empty() && samePose(X_WO, s->config.object))
      if (auto b = world_->findBody(s->resting_on)) return *b;
  return -1;
}

bool GraspEvaluator::objectFree(ObjectCheck& at) {
  if (at.object_free < 0) {
    ContactAllowance allowed;
    const int support = supportAt(at.X_WO);
    if (support >= 0) allowed.emplace_back(world_->objectBody(), support);
    const bool inside = problem_.settings.workspace.contains(at.X_WO.translation()) || support >= 0;
    at.object_free = inside && checker_.objectFree(at.X_WO, allowed) ? 1 : 0;
  }
  return at.object_free == 1;
}

const ArmAtGrasp& GraspEvaluator::arm(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd* near) {
  auto [it, fresh] = at.arms.try_emplace(key(w));
  ArmAtGrasp& s = it->second;
  if (!fresh) return s;
  const Workcell& cell = *problem_.cell;
  const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(w.manipulator)];
  ++stats_.ik_calls;
  // Numeric solvers follow the arm from the neighbouring configuration; closed forms keep the branch.
  const Eigen::Isometry3d target = cell.graspTarget(w.manipulator, w.location, at.X_WO);
  const IkResult r = near && numeric_[static_cast<std::size_t>(w.manipulator)]
                         ? arm.ik->track(target, *near)
                         : arm.ik->solve(target, w.branch, arm.home);
  if (!r.ok()) return s;
  s.q = r.q;
  checker_.armPoses(w.manipulator, s.q, s.poses);
  s.ok = checker_.armFree(w.manipulator, s.poses, &at.X_WO, hands_[static_cast<std::size_t>(w.manipulator)]);
  return s;
}

void GraspEvaluator::place(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd& q) {
  ArmAtGrasp& s = at.arms[key(w)];
  s.q = q;
  checker_.armPoses(w.manipulator, q, s.poses);
  s.ok = checker_.armFree(w.manipulator, s.poses, &at.X_WO, hands_[static_cast<std::size_t>(w.manipulator)]);
}

bool GraspEvaluator::pairFree(ObjectCheck& at, const ManipulatorGrasp& a, const ManipulatorGrasp& b) {
  const std::uint64_t k = (static_cast<std::uint64_t>(key(a)) << 32) | static_cast<std::uint32_t>(key(b));
  auto [it, fresh] = at.pairs.try_emplace(k, false);
  if (fresh) it->second = checker_.armsFree(a.manipulator, arm(at, a).poses, b.manipulator, arm(at, b).poses);
  return it->second;
}

bool GraspEvaluator::homeFree(ObjectCheck& at, int free_arm) {
  if (at.home_free.empty()) at.home_free.assign(static_cast<std::size_t>(arms_), -1);
  std::int8_t& v = at.home_free[static_cast<std::size_t>(free_arm)];
  if (v < 0) v = checker_.armFree(free_arm, homePoses(free_arm), &at.X_WO) ? 1 : 0;
  return v == 1;
}

bool GraspEvaluator::freeArmFree(ObjectCheck& at, int free_arm, const ManipulatorGrasp& w) {
  // Keyed as a pair with a pseudo-grasp: the free arm's own key space lies beyond the grasps'.
  const int home_key = arms_ * locations_ * branches_ + free_arm;
  const std::uint64_t k = (static_cast<std::uint64_t>(home_key) << 32) | static_cast<std::uint32_t>(key(w));
  auto [it, fresh] = at.pairs.try_emplace(k, false);
  if (fresh) it->second = checker_.armsFree(free_arm, homePoses(free_arm), w.manipulator, arm(at, w).poses);
  return it->second;
}

bool GraspEvaluator::holds(ObjectCheck& at, int g) {
  return holds(at, problem_.grasps.assignments[static_cast<std::size_t>(g)]);
}

bool GraspEvaluator::holds(ObjectCheck& at, const GraspAssignment& ga) {
  ++stats_.assignment_checks;
  if (!objectFree(at)) return false;
  for (const auto& w : ga.working)
    if (!arm(at, w).ok) return false;
  for (std::size_t i = 0; i < ga.working.size(); ++i)
    for (std::size_t j = i + 1; j < ga.working.size(); ++j)
      if (!pairFree(at, ga.working[i], ga.working[j])) return false;
  for (int m = 0; m < arms_; ++m) {
    if (ga.of(m)) continue;
    if (!homeFree(at, m)) return false;
    for (const auto& w : ga.working)
      if (!freeArmFree(at, m, w)) return false;
  }
  return true;
}

bool GraspEvaluator::carries(ObjectCheck& from, ObjectCheck& to, int g) {
  const GraspAssignment& ga = problem_.grasps.assignments[static_cast<std::size_t>(g)];
  for (const auto& w : ga.working) {
    const ArmAtGrasp& a = arm(from, w);
    if (!a.ok || !arm(to, w, &a.q).ok) return false;
  }
  if (!holds(to, g) || !holds(from, g)) return false;
  for (const auto& w : ga.working) {
    const double d = (arm(from, w).q - arm(to, w).q).cwiseAbs().maxCoeff();
    if (d > problem_.settings.arm_step) return false;
  }
  return true;
}

bool GraspEvaluator::sweptFree(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double length = std::max((b.translation() - a.translation()).norm(),
                                 Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kSweepStep)));
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  for (int k = 1; k < steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = qa.slerp(t, qb).toRotationMatrix();
    X.translation() = (1 - t) * a.translation() + t * b.translation();
    if (!checker_.objectFree(X)) return false;  // between grid configurations it touches nothing
  }
  return true;
}

std::vector<int> GraspEvaluator::carried(ObjectCheck& from, ObjectCheck& to, const std::vector<int>& list) {
  std::vector<int> out;
  if (!objectFree(to) || !sweptFree(from.X_WO, to.X_WO)) return out;
  for (int g : list)
    if (carries(from, to, g)) out.push_back(g);
  return out;
}

std::vector<int> GraspEvaluator::holding(ObjectCheck& at, bool any) {
  std::vector<int> out;
  if (!objectFree(at)) return out;
  for (int g = 0; g < static_cast<int>(problem_.grasps.size()); ++g)
    if ((any || problem_.grasps.kinds[static_cast<std::size_t>(g)] == GraspKind::Motion) && holds(at, g))
      out.push_back(g);
  return out;
}

}  // namespace planner::plan3d
