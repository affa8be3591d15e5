#pragma once
// The nearer hand (docs/plan3d.md, "The nearer hand"): a task that one hand can do is done by the
// manipulator whose frame is nearest the object where it starts, unless that one cannot (then
// the next nearest); the first listed of two equally near ones (to the millimetre) wins, so a
// figure whose right hand is listed first is right-handed.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "planner/core/manipulation_path.hpp"
#include "planner/grasp/grasp_set.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::plan3d {

/// How far manipulator m's frame is from the object's centre of mass at X_WO with the arms at q (m).
double handDistance(const Workcell& cell, int m, const SystemConfig& q, const Eigen::Isometry3d& X_WO);

/// `candidates` (assignments of `grasps`) in the order the planner tries them at the start:
/// fewer working hands first, and of the one-hand ones the nearer hand's first (stable: as they
/// were otherwise).
std::vector<int> nearerFirst(const Workcell& cell, const GraspSet& grasps, const SystemConfig& q,
                             const Eigen::Isometry3d& X_WO, std::vector<int> candidates);

/// The problem with only those of the nearest hand's one-hand assignments that hold the object
/// both at its start and at its goal (or a look-alike of it), when one-hand assignments of a
/// farther hand would otherwise compete and there is one such (the object's start free, no hand
/// holding it): a hand alone cannot change its grasp in the air, so it takes the object up the
/// way it will set it down. The planner tries it first, and the whole problem when it finds no
/// plan. Nothing when there is nothing to prefer.
std::optional<Plan3dProblem> nearerHandProblem(const Plan3dProblem& problem);

/// The hand that takes the object first along `path` when one hand alone does (its first
/// transfer's one grasp), its distance at the start, and the nearest other hand's; -1 when the
/// first transfer has more hands or there is none.
struct FirstHand {
  int manipulator = -1;
  double distance = 0.0;
  int other = -1;  ///< the nearest other manipulator, -1 when there is none
  double other_distance = 0.0;
};
FirstHand firstHand(const Workcell& cell, const ManipulationPath& path);

}  // namespace planner::plan3d
