#include "planner/plan3d/grasp_evaluator.hpp"
#include "planner/scene/object_tasks.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/error.hpp"

namespace planner::plan3d {

GraspEvaluator::GraspEvaluator(const Plan3dProblem& problem, CollisionWorldPtr world)
    : problem_(problem),
      world_(world),
      checker_(world),
      locations_(std::max<int>(1, static_cast<int>(problem.cell->object.grasps.size()))),
      arms_(static_cast<int>(problem.cell->arms.size())) {
  const Workcell& cell = *problem.cell;
  if (arms_ > 64) fail("3D planner: at most 64 arms, the scene has ", arms_);
  for (const auto& o : cell.obstacles) obstacle_body_.push_back(world->findBody(o.name).value_or(-1));
  for (const TaskState* state : {&cell.initial, &cell.goal})  // a worn object rests on the wearer's link
    if (state->worn)
      if (auto body = world->findBody(state->resting_on)) worn_rests_.emplace_back(state->config.object, *body);
  branches_ = 1;
  for (const auto& m : cell.manipulators) branches_ = std::max(branches_, m.ik->numBranches());
  for (int m = 0; m < static_cast<int>(cell.manipulators.size()); ++m) {
    hands_.push_back(cell.handContacts(*world, m));
    numeric_.push_back(cell.manipulator(m).ik->method() == "numeric");
  }
  // An arm's states: every manipulator free or at one of (locations x branches) grasps.
  const double radix = static_cast<double>(locations_) * branches_ + 1;
  double next = 0;
  for (int a = 0; a < arms_; ++a) {
    const auto& arm = cell.arms[static_cast<std::size_t>(a)];
    state_offset_.push_back(static_cast<std::uint32_t>(next));
    next += std::pow(radix, static_cast<double>(arm.manipulators.size()));
    if (next >= 4294967296.0)
      fail("3D planner: arm '", arm.name, "' has too many end effectors for ", locations_, " grasp locations x ",
           branches_, " IK branches");
    // Where the arm waits while it does not work: home, but for an arm with a riding object in
    // hand, which keeps its posture of the start.
    rest_.push_back(holdsRider(cell, a) ? cell.initial.config.arms[static_cast<std::size_t>(a)] : arm.home);
    LinkPoses poses;
    checker_.armPoses(a, rest_.back(), poses);
    home_poses_.push_back(std::move(poses));
  }
}

std::uint32_t GraspEvaluator::stateKey(int a, const GraspAssignment& g) const {
  const std::uint32_t radix = static_cast<std::uint32_t>(locations_ * branches_ + 1);
  std::uint32_t code = 0, scale = 1;
  for (int m : problem_.cell->arms[static_cast<std::size_t>(a)].manipulators) {
    if (const ManipulatorGrasp* w = g.of(m))
      code += scale * static_cast<std::uint32_t>(w->location * branches_ + w->branch + 1);
    scale *= radix;
  }
  return state_offset_[static_cast<std::size_t>(a)] + code;
}

std::uint64_t GraspEvaluator::workingArms(const GraspAssignment& g) const {
  std::uint64_t mask = 0;
  for (const auto& w : g.working) mask |= std::uint64_t{1} << problem_.cell->manipulator(w.manipulator).arm;
  return mask;
}

ContactAllowance GraspEvaluator::handsOf(int a, const GraspAssignment& g) const {
  ContactAllowance out;
  for (int m : problem_.cell->arms[static_cast<std::size_t>(a)].manipulators)
    if (g.of(m)) out.insert(out.end(), hands_[static_cast<std::size_t>(m)].begin(), hands_[static_cast<std::size_t>(m)].end());
  return out;
}

int GraspEvaluator::supportAt(const Eigen::Isometry3d& X_WO) const {
  const int o = problem_.cell->stateSupport(X_WO, 1e-9);
  if (o >= 0) return obstacle_body_[static_cast<std::size_t>(o)];
  for (const auto& [X, body] : worn_rests_)
    if (samePose(X, X_WO, 1e-9)) return body;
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

const ManipulatorIk& GraspEvaluator::ik(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd* near) {
  auto [it, fresh] = at.ik.try_emplace(key(w));
  ManipulatorIk& s = it->second;
  if (!fresh) return s;
  const Workcell& cell = *problem_.cell;
  const Manipulator& m = cell.manipulator(w.manipulator);
  ++stats_.ik_calls;
  // Numeric solvers follow the arm from the neighbouring configuration (a person's body posed
  // for this object configuration: the arm is solved from the shoulder where it is here);
  // closed forms keep the branch.
  const Eigen::Isometry3d target = cell.graspTarget(w.manipulator, w.location, at.X_WO);
  const IkResult r = near && numeric_[static_cast<std::size_t>(w.manipulator)]
                         ? m.ik->track(target, cell.arms[static_cast<std::size_t>(m.arm)].posed(*near, at.X_WO))
                         : m.ik->solve(target, w.branch, posedHome(at, m.arm));
  if (!r.ok()) return s;
  s.ok = true;
  s.q = r.q;
  return s;
}

const ArmState& GraspEvaluator::arm(ObjectCheck& at, int a, const GraspAssignment& g, const Eigen::VectorXd* near) {
  auto [it, fresh] = at.states.try_emplace(stateKey(a, g));
  ArmState& s = it->second;
  if (!fresh) return s;
  const Workcell& cell = *problem_.cell;
  const WorkcellArm& wa = cell.arms[static_cast<std::size_t>(a)];
  s.q = rest_[static_cast<std::size_t>(a)];
  bool any = false;
  for (int m : wa.manipulators)
    if (const ManipulatorGrasp* w = g.of(m)) {
      const ManipulatorIk& r = ik(at, *w, near);
      if (!r.ok) return s;
      if (!any) s.q = posedHome(at, a);
      copyJoints(cell.manipulator(m).joints, r.q, s.q);
      any = true;
    }
  if (!any) {
    s.poses = home_poses_[static_cast<std::size_t>(a)];
    s.ok = checker_.armFree(a, s.poses, &at.X_WO, handsOf(a, g));
  } else if (std::optional<Eigen::VectorXd> q = freeArm(a, s.q, at.X_WO, g, near, &s.poses)) {
    s.q = std::move(*q);
    s.ok = true;
  }
  return s;
}

std::optional<Eigen::VectorXd> GraspEvaluator::freeArm(int a, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO,
                                                      const GraspAssignment& g, const Eigen::VectorXd* near,
                                                      LinkPoses* poses) {
  LinkPoses own;
  LinkPoses& p = poses ? *poses : own;
  checker_.armPoses(a, q, p);
  if (checker_.armFree(a, p, &X_WO, handsOf(a, g))) return q;
  const Workcell& cell = *problem_.cell;
  // Each working hand's other postures (a person's elbow moved round), the one nearest the
  // neighbouring configuration's first, the other hands as they are.
  for (int m : cell.arms[static_cast<std::size_t>(a)].manipulators) {
    const ManipulatorGrasp* w = g.of(m);
    if (!w) continue;
    const Manipulator& man = cell.manipulator(m);
    std::vector<Eigen::VectorXd> others = man.ik->alternatives(cell.graspTarget(m, w->location, X_WO), q);
    if (near) {
      const auto away = [&](const Eigen::VectorXd& x) {
        double d = 0;
        for (int j : man.joints) d += std::abs(x[j] - (*near)[j]);
        return d;
      };
      std::stable_sort(others.begin(), others.end(),
                       [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { return away(x) < away(y); });
    }
    for (const Eigen::VectorXd& alt : others) {
      checker_.armPoses(a, alt, p);
      if (checker_.armFree(a, p, &X_WO, handsOf(a, g))) return alt;
    }
  }
  return std::nullopt;
}

const Eigen::VectorXd& GraspEvaluator::posedHome(ObjectCheck& at, int a) const {
  const WorkcellArm& wa = problem_.cell->arms[static_cast<std::size_t>(a)];
  const Eigen::VectorXd& rest = rest_[static_cast<std::size_t>(a)];
  if (!wa.posture) return rest;
  auto [it, fresh] = at.posed.try_emplace(a);
  if (fresh) it->second = wa.posed(rest, at.X_WO);
  return it->second;
}

void GraspEvaluator::place(ObjectCheck& at, const ManipulatorGrasp& w, const Eigen::VectorXd& q) {
  ManipulatorIk& s = at.ik[key(w)];
  s.ok = true;
  s.q = q;
}

bool GraspEvaluator::armFree(int a, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO, const GraspAssignment& g) {
  LinkPoses poses;
  checker_.armPoses(a, q, poses);
  return checker_.armFree(a, poses, &X_WO, handsOf(a, g));
}

bool GraspEvaluator::pairFree(ObjectCheck& at, int a, int b, const GraspAssignment& g) {
  const std::uint64_t k = (static_cast<std::uint64_t>(stateKey(a, g)) << 32) | stateKey(b, g);
  auto [it, fresh] = at.pairs.try_emplace(k, false);
  if (fresh) it->second = checker_.armsFree(a, arm(at, a, g).poses, b, arm(at, b, g).poses);
  return it->second;
}

bool GraspEvaluator::holds(ObjectCheck& at, int g) {
  return holds(at, problem_.grasps.assignments[static_cast<std::size_t>(g)]);
}

bool GraspEvaluator::holds(ObjectCheck& at, const GraspAssignment& ga) {
  ++stats_.assignment_checks;
  if (!objectFree(at)) return false;
  for (const auto& w : ga.working)
    if (!ik(at, w).ok) return false;
  const std::uint64_t working = workingArms(ga);
  auto works = [working](int a) { return (working >> a) & 1; };
  for (int a = 0; a < arms_; ++a)
    if (works(a) && !arm(at, a, ga).ok) return false;
  for (int a = 0; a < arms_; ++a)
    for (int b = a + 1; b < arms_; ++b)
      if ((works(a) || works(b)) && !pairFree(at, a, b, ga)) return false;
  for (int a = 0; a < arms_; ++a)
    if (!works(a) && !arm(at, a, ga).ok) return false;
  return true;
}

bool GraspEvaluator::carries(ObjectCheck& from, ObjectCheck& to, int g) {
  const GraspAssignment& ga = problem_.grasps.assignments[static_cast<std::size_t>(g)];
  for (const auto& w : ga.working) {
    const ManipulatorIk& a = ik(from, w);
    if (!a.ok || !ik(to, w, &a.q).ok) return false;
  }
  if (!holds(to, g) || !holds(from, g)) return false;
  const std::uint64_t working = workingArms(ga);
  for (int a = 0; a < arms_; ++a) {
    if (!((working >> a) & 1)) continue;
    const double d = (arm(from, a, ga).q - arm(to, a, ga).q).cwiseAbs().maxCoeff();
    if (d > problem_.settings.arm_step) return false;
  }
  return true;
}

double GraspEvaluator::armChange(ObjectCheck& at, const GraspAssignment& a, const GraspAssignment& b) {
  double d = 0.0;
  const std::uint64_t working = workingArms(a) | workingArms(b);
  for (int arm_index = 0; arm_index < arms_; ++arm_index)
    if ((working >> arm_index) & 1)
      d = std::max(d, (arm(at, arm_index, a).q - arm(at, arm_index, b).q).cwiseAbs().maxCoeff());
  return d;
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
    // Between grid configurations it touches nothing (but a mounted object its mount).
    ContactAllowance allowed;
    if (const int support = supportAt(X); support >= 0) allowed.emplace_back(world_->objectBody(), support);
    if (!checker_.objectFree(X, allowed)) return false;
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
