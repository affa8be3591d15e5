#pragma once
// The 3D multi-arm manipulation planner of thesis chapter 4 (docs/plan3d.md): RPP* finds the
// object's path with the motion grasp assignments that can carry it (object_search.hpp); the
// transfer paths are extracted from it into the layered graph of figure 4.1, one layer per
// subpath, one transfer path per assignment spanning it; a depth-first walk over the layers links
// them by transit paths (transit.hpp), changing grasps through intermediate grasp assignments
// (figure 4.2) so that the object is always held or resting on its support.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "planner/core/manipulation_planner.hpp"
#include "planner/plan3d/grasp_evaluator.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/plan3d/potential.hpp"

namespace planner::plan3d {

struct Plan3dOptions {
  std::uint64_t seed = 1;
  /// The stage ("potential", "object path", "manipulation path") and what it has done so far.
  std::function<void(const std::string& stage, const std::string& detail)> progress;
};

class Plan3dPlanner : public ManipulationPlanner {
 public:
  Plan3dPlanner(std::shared_ptr<const Plan3dProblem> problem, Plan3dOptions options = {});
  std::string name() const override { return "plan3d"; }
  /// Up to kAttempts object paths are tried, each restart from a random walk of the object,
  /// until one yields a manipulation path or `stop` says so. Stats: attempts, seconds_potential, seconds_object_path,
  /// seconds_manipulation_path, ik_calls, collision_checks (narrow-phase shape pairs), object_path_nodes, transfers,
  /// regrasps, transit_tasks, transit_failures, resets, backtracks.
  PlanResult solve(const Termination& stop = {}) override;

  static constexpr int kAttempts = 8;

 private:
  Outcome<PlanStatus> attempt(int k, const ObjectPotential& potential, GraspEvaluator& evaluator,
                              const Termination& stop, PlanResult& result);
  std::shared_ptr<const Plan3dProblem> problem_;
  Plan3dOptions options_;
};

}  // namespace planner::plan3d
