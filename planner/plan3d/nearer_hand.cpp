#include "planner/plan3d/nearer_hand.hpp"

#include <algorithm>
#include <cmath>

#include "planner/plan3d/grasp_evaluator.hpp"

namespace planner::plan3d {

double handDistance(const Workcell& cell, int m, const SystemConfig& q, const Eigen::Isometry3d& X_WO) {
  return (cell.framePose(m, q).translation() - X_WO * cell.object.p_OC).norm();
}

std::vector<int> nearerFirst(const Workcell& cell, const GraspSet& grasps, const SystemConfig& q,
                             const Eigen::Isometry3d& X_WO, std::vector<int> candidates) {
  std::vector<long> mm(cell.manipulators.size());
  for (std::size_t m = 0; m < mm.size(); ++m)
    mm[m] = std::lround(1000.0 * handDistance(cell, static_cast<int>(m), q, X_WO));
  auto key = [&](int g) {
    const auto& working = grasps.assignments[static_cast<std::size_t>(g)].working;
    return std::make_pair(working.size(), working.size() == 1 ? mm[static_cast<std::size_t>(working.front().manipulator)] : 0L);
  };
  std::stable_sort(candidates.begin(), candidates.end(), [&](int a, int b) { return key(a) < key(b); });
  return candidates;
}

namespace {

// The manipulator of a one-hand assignment, -1 for more hands.
int soleHand(const GraspSet& grasps, int g) {
  const auto& working = grasps.assignments[static_cast<std::size_t>(g)].working;
  return working.size() == 1 ? working.front().manipulator : -1;
}

// Manipulator m's one-hand motion assignments that hold the object both at X0 and at one of
// the poses X1 (the way a hand alone takes it up is the way it sets it down: it cannot change
// its grasp in the air).
std::vector<int> holdingBoth(GraspEvaluator& eval, const GraspSet& grasps, int m, const Eigen::Isometry3d& X0,
                             const std::vector<Eigen::Isometry3d>& X1) {
  ObjectCheck a(X0);
  std::vector<ObjectCheck> ends(X1.begin(), X1.end());
  std::vector<int> out;
  for (int g = 0; g < static_cast<int>(grasps.size()); ++g) {
    if (soleHand(grasps, g) != m || grasps.kinds[static_cast<std::size_t>(g)] != GraspKind::Motion || !eval.holds(a, g))
      continue;
    for (ObjectCheck& b : ends)
      if (eval.holds(b, g)) {
        out.push_back(g);
        break;
      }
  }
  return out;
}

}  // namespace

std::optional<Plan3dProblem> nearerHandProblem(const Plan3dProblem& problem) {
  const Workcell& cell = *problem.cell;
  const SystemConfig& q = cell.initial.config;
  std::vector<int> hands;  // manipulators with one-hand assignments
  for (int g = 0; g < static_cast<int>(problem.grasps.size()); ++g)
    if (const int m = soleHand(problem.grasps, g); m >= 0 && std::find(hands.begin(), hands.end(), m) == hands.end())
      hands.push_back(m);
  if (hands.size() < 2 || !cell.initial.grasps.empty()) return std::nullopt;
  std::sort(hands.begin(), hands.end());
  int nearest = hands.front();
  long best = std::lround(1000.0 * handDistance(cell, nearest, q, q.object));
  for (int m : hands)
    if (const long d = std::lround(1000.0 * handDistance(cell, m, q, q.object)); d < best) nearest = m, best = d;
  GraspEvaluator eval(problem, cell.buildCollisionWorld());
  const std::vector<Eigen::Isometry3d> goals = cell.goalSymmetry().lookAlikes(cell.searchGoal());
  const std::vector<int> both = holdingBoth(eval, problem.grasps, nearest, q.object, goals);
  if (both.empty()) return std::nullopt;
  Plan3dProblem out = problem;
  out.grasps = GraspSet{};
  for (int g : both) {
    const auto k = static_cast<std::size_t>(g);
    out.grasps.add(problem.grasps.assignments[k], problem.grasps.kinds[k], problem.grasps.classes[k]);
  }
  out.slides = slidingNeighbours(out);
  return out;
}

FirstHand firstHand(const Workcell& cell, const ManipulationPath& path) {
  FirstHand out;
  for (const PathSegment& seg : path.segments) {
    if (seg.kind != PathSegment::Kind::Transfer) continue;
    if (seg.grasps.size() != 1) return out;
    out.manipulator = cell.findManipulator(seg.grasps.front().arm);
    break;
  }
  if (out.manipulator < 0) return out;
  const SystemConfig& q = cell.initial.config;
  out.distance = handDistance(cell, out.manipulator, q, q.object);
  for (int m = 0; m < static_cast<int>(cell.manipulators.size()); ++m) {
    if (m == out.manipulator) continue;
    const double d = handDistance(cell, m, q, q.object);
    if (out.other < 0 || d < out.other_distance) out.other = m, out.other_distance = d;
  }
  return out;
}

}  // namespace planner::plan3d
