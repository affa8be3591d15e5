#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/core/error.hpp"
#include <limits>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "planner/core/random.hpp"
#include "planner/model/geometry.hpp"
#include "planner/model/kinematics.hpp"

namespace planner::plan3d {

double Plan3dSettings::positionStep() const {
  return workspace.sizes().maxCoeff() / position_steps;
}

double Plan3dSettings::rotationStep() const {
  return 2.0 * M_PI / rotation_steps;
}

ArmReach armReach(const WorkcellArm& arm, int link) {
  const KinematicModel& m = *arm.model;
  KinematicData data(m);
  forwardKinematics(m, data, arm.home, arm.X_WB);
  ArmReach reach;
  reach.centre = arm.X_WB.translation();
  const std::vector<int> chain = m.chainTo(link);
  if (chain.size() >= 2) reach.centre = data.origin_W[static_cast<std::size_t>(*m.findJoint(m.jointOfQ(chain[1]).name))];
  Rng rng(7);
  Eigen::VectorXd q(m.nq());
  for (int s = 0; s < 2000; ++s) {
    for (int i = 0; i < m.nq(); ++i) {
      const Joint& j = m.jointOfQ(i);
      const double lo = std::max(j.limits.lower, -M_PI), hi = std::min(j.limits.upper, M_PI);
      q[i] = rng.uniform(lo, hi);
    }
    forwardKinematics(m, data, q, arm.X_WB);
    reach.radius = std::max(
        reach.radius, (data.X_WL[static_cast<std::size_t>(link)].translation() - reach.centre).norm());
  }
  return reach;
}

ArmReach armReach(const WorkcellArm& arm, const Manipulator& m) {
  ArmReach out = armReach(arm, m.link);
  if (m.ik)
    if (auto easy = m.ik->easyReach(arm.home)) out.easy = std::make_pair(Eigen::Vector3d(arm.X_WB * easy->first), easy->second);
  return out;
}

int Plan3dProblem::slider(int a, int b) const {
  const GraspAssignment& A = grasps.assignments[static_cast<std::size_t>(a)];
  const GraspAssignment& B = grasps.assignments[static_cast<std::size_t>(b)];
  if (A.working.size() != B.working.size()) return -1;
  int m = -1;
  for (std::size_t i = 0; i < A.working.size(); ++i) {
    if (A.working[i] == B.working[i]) continue;
    if (m >= 0 || A.working[i].manipulator != B.working[i].manipulator) return -1;
    m = A.working[i].manipulator;
  }
  return m;
}

namespace {

// Whether a hand may slide from location a to location b.
bool closeLocations(const MovableObject& o, int a, int b, const Plan3dSettings::Sliding& s) {
  const Eigen::Isometry3d& A = o.grasps[static_cast<std::size_t>(a)].X_OG;
  const Eigen::Isometry3d& B = o.grasps[static_cast<std::size_t>(b)].X_OG;
  return (A.translation() - B.translation()).norm() <= s.distance &&
         Eigen::AngleAxisd(A.linear().transpose() * B.linear()).angle() <= s.angle;
}

}  // namespace

std::vector<std::vector<int>> slidingNeighbours(const Plan3dProblem& p) {
  std::vector<std::vector<int>> out(p.grasps.size());
  if (!p.settings.sliding.enabled) return out;
  // Assignments grouped by everything but one working manipulator's location.
  std::map<std::string, std::vector<std::pair<int, int>>> groups;  // key -> (assignment, location)
  for (int g = 0; g < static_cast<int>(p.grasps.size()); ++g) {
    const GraspAssignment& A = p.grasps.assignments[static_cast<std::size_t>(g)];
    if (p.grasps.kinds[static_cast<std::size_t>(g)] != GraspKind::Motion || A.working.size() < 2) continue;
    for (std::size_t i = 0; i < A.working.size(); ++i) {
      GraspAssignment rest;
      std::string key = std::to_string(i) + ":" + std::to_string(A.working[i].manipulator) + "/" +
                        std::to_string(A.working[i].branch) + "|";
      for (std::size_t j = 0; j < A.working.size(); ++j)
        if (j != i) {
          rest.working.push_back(A.working[j]);
          key += std::to_string(A.working[j].manipulator) + "@" + std::to_string(A.working[j].location) + "/" +
                 std::to_string(A.working[j].branch) + " ";
        }
      if (p.payload.classify(rest)) groups[key].emplace_back(g, A.working[i].location);
    }
  }
  for (const auto& [key, members] : groups)
    for (const auto& [a, la] : members)
      for (const auto& [b, lb] : members)
        if (a != b && closeLocations(p.cell->object, la, lb, p.settings.sliding)) out[static_cast<std::size_t>(a)].push_back(b);
  for (auto& list : out) std::sort(list.begin(), list.end());
  return out;
}

Eigen::AlignedBox3d reachBox(const std::vector<ArmReach>& reaches) {
  Eigen::AlignedBox3d box;
  for (const ArmReach& r : reaches) {
    box.extend(r.centre - Eigen::Vector3d::Constant(r.radius));
    box.extend(r.centre + Eigen::Vector3d::Constant(r.radius));
  }
  Eigen::Vector3d lo = box.min();
  lo.z() = std::max(lo.z(), 0.0);
  return {lo, box.max()};
}

std::vector<Eigen::Vector3d> defaultControlPoints(const MovableObject& object) {
  const Eigen::AlignedBox3d b = shapesBounds(object.shapes);
  const Eigen::Vector3d c = b.center(), h = 0.5 * b.sizes();
  int axes[3] = {0, 1, 2};
  std::sort(axes, axes + 3, [&](int a, int b2) { return h[a] > h[b2]; });
  std::vector<Eigen::Vector3d> points{c};
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d p = c;
    p[axes[k]] += h[axes[k]];
    points.push_back(p);
  }
  return points;
}

namespace {

// Whether assignment g's working grasps are exactly the state's (manipulator and location).
bool sameGrasps(const Workcell& cell, const GraspAssignment& g, const TaskState& state) {
  if (g.working.size() != state.grasps.size()) return false;
  for (const auto& w : g.working) {
    const auto it = state.grasps.find(cell.manipulator(w.manipulator).name);
    if (it == state.grasps.end() || cell.object.findGrasp(it->second) != w.location) return false;
  }
  return true;
}

// Whether g's IK branches give the state's joints (to 1e-3 rad) for each of its manipulators.
bool sameBranches(const Workcell& cell, const GraspAssignment& g, const TaskState& state) {
  for (const auto& w : g.working) {
    const Manipulator& man = cell.manipulator(w.manipulator);
    const Eigen::VectorXd& q = state.config.arms[static_cast<std::size_t>(man.arm)];
    const IkResult r = man.ik->solve(cell.graspTarget(w.manipulator, w.location, state.config.object), w.branch, q);
    if (!r.ok()) return false;
    for (int j : man.joints)
      if (std::abs(r.q[j] - q[j]) > 1e-3) return false;
  }
  return true;
}

}  // namespace

int heldAssignment(const Plan3dProblem& problem, const TaskState& state) {
  if (state.grasps.empty()) return -1;
  const Workcell& cell = *problem.cell;
  int first = -1;
  for (std::size_t g = 0; g < problem.grasps.size(); ++g) {
    const GraspAssignment& a = problem.grasps.assignments[g];
    if (!sameGrasps(cell, a, state)) continue;
    if (first < 0) first = static_cast<int>(g);
    if (sameBranches(cell, a, state)) return static_cast<int>(g);
  }
  return first;
}

std::string describeGrasps(const TaskState& state) {
  std::string out;
  for (const auto& [hand, grasp] : state.grasps) out += (out.empty() ? "" : ", ") + hand + " at " + grasp;
  return out;
}

Plan3dProblem plan3dProblemOver(std::shared_ptr<const Workcell> cell) {
  if (!cell) fail("plan3dProblemOver: no workcell");
  Plan3dProblem p;
  p.cell = std::move(cell);
  for (const auto& m : p.cell->manipulators)
    p.reaches.push_back(armReach(p.cell->arms[static_cast<std::size_t>(m.arm)], m));
  p.settings.workspace = reachBox(p.reaches);
  p.settings.control_points = defaultControlPoints(p.cell->object);
  p.payload.payload.assign(p.cell->manipulators.size(), std::numeric_limits<double>::infinity());
  p.payload.mass = p.cell->object.mass;
  return p;
}

Plan3dProblem defaultPlan3dProblem(std::shared_ptr<const Workcell> cell) {
  Plan3dProblem p = plan3dProblemOver(std::move(cell));
  p.classes = defaultGraspClasses(*p.cell);
  expandGraspClasses(p);
  return p;
}

std::vector<GraspClass> defaultGraspClasses(const Workcell& cell) {
  std::vector<GraspClass> out;
  const int n = static_cast<int>(cell.manipulators.size());
  const auto& grasps = cell.object.grasps;
  for (int k = 1; k <= std::min(n, 2); ++k) {
    GraspClass c;
    c.name = std::to_string(k) + " arm" + (k > 1 ? "s" : "");
    for (int a = 0; a < n; ++a) c.manipulators.push_back(a);
    // Written locations are anyone's; a generated one its own hand's, a generated flat palm
    // only with another hand.
    auto takes = [&](int g, int a) {
      const GraspLocation& l = grasps[static_cast<std::size_t>(g)];
      return l.manipulator.empty() || (l.manipulator == cell.manipulator(a).name && (k > 1 || l.hand != "flat-palm"));
    };
    for (int g = 0; g < static_cast<int>(grasps.size()); ++g)
      if (grasps[static_cast<std::size_t>(g)].manipulator.empty()) c.locations.push_back(g);
    for (int a = 0; a < n; ++a) {
      std::vector<int> own;
      for (int g = 0; g < static_cast<int>(grasps.size()); ++g)
        if (takes(g, a)) own.push_back(g);
      if (own != c.locations) c.locations_of[a] = std::move(own);
    }
    c.working = k;
    out.push_back(c);
  }
  return out;
}

void expandGraspClass(Plan3dProblem& problem, std::size_t i) {
  std::vector<int> counts;
  for (const auto& m : problem.cell->manipulators) counts.push_back(m.ik->numBranches());
  expandGraspClass(problem.classes.at(i), static_cast<int>(i), counts, problem.payload, kMaxAssignments, problem.grasps,
                   problem.too_weak);
}

void expandGraspClasses(Plan3dProblem& problem) {
  GraspSet written;  // the assignments written explicitly (class -1) stay
  for (std::size_t g = 0; g < problem.grasps.size(); ++g)
    if (problem.grasps.classes[g] < 0) written.add(problem.grasps.assignments[g], problem.grasps.kinds[g], -1);
  problem.grasps = std::move(written);
  problem.too_weak = 0;
  problem.payload.grips.clear();
  for (const GraspLocation& l : problem.cell->object.grasps)
    problem.payload.grips.push_back({l.hand != "flat-palm", l.X_OG.linear().col(2)});
  for (std::size_t i = 0; i < problem.classes.size(); ++i) {
    try {
      expandGraspClass(problem, i);
    } catch (const Error& e) {
      fail("grasp class ", i, " ('", problem.classes[i].name, "'): ", e.what());
    }
  }
  problem.slides = slidingNeighbours(problem);
}

}  // namespace planner::plan3d
