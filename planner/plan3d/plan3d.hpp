#pragma once
// The 3D multi-arm manipulation planner of thesis chapter 4 (docs/plan3d.md): RPP* finds the
// object's path with the motion grasp assignments that can carry it (object_search.hpp); the
// transfer paths are extracted from it into the layered graph of figure 4.1, one layer per
// subpath, one transfer path per assignment spanning it; a depth-first walk over the layers links
// them by transit paths (transit.hpp), changing grasps through intermediate grasp assignments
// (figure 4.2) so that the object is always held or resting on its support.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "planner/core/manipulation_planner.hpp"
#include "planner/plan3d/grasp_evaluator.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/plan3d/potential.hpp"

namespace planner::plan3d {

struct Plan3dOptions {
  std::uint64_t seed = 1;
  /// Attempts run at once (each its own object path; the lowest that succeeds wins, so the
  /// result is the same on any number of threads). Progress may then come from any of them.
  int threads = 1;
  /// When no change of grasp in the air links the object's path, put the object down on one of
  /// the scene's `supports` in a stable placement and take it up again (placement.hpp).
  bool placements = true;
  /// Close a person's fingers onto the object over each hold of the path, and open them to let
  /// go (hand_closing.hpp); false: the hands keep the planner's finger shapes.
  bool close_fingers = true;
  /// A task one hand can do is tried first with the hand nearest the object's start alone
  /// (nearer_hand.hpp), then with every hand.
  bool nearer_hand = true;
  /// Object paths tried at most (1..kAttempts); the nearer hand's own try takes one.
  int attempts = 8;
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
  /// Placements tried (nearest first) when the direct plan fails.
  static constexpr std::size_t kPlacementPoses = 6;

 private:
  /// What one attempt found, and its counts.
  struct AttemptRun {
    Outcome<PlanStatus> out;
    std::vector<PathSegment> segments;
    std::map<std::string, double> sums;   ///< added over the attempts
    std::map<std::string, double> lasts;  ///< the last attempt's stand
    bool done = false;                    ///< ran to its end (not stopped because a lower one won)
  };
  Outcome<PlanStatus> attempt(int k, const ObjectPotential& potential, GraspEvaluator& evaluator,
                              const Termination& stop, AttemptRun& run) const;
  std::vector<AttemptRun> attempts(const ObjectPotential& potential, const CollisionWorldPtr& world,
                                   const Termination& stop) const;
  void report(const std::string& stage, const std::string& detail) const;
  PlanResult solveDirect(const Termination& stop) const;
  PlanResult throughPlacement(const PlanResult& direct, const Termination& stop) const;
  std::shared_ptr<const Plan3dProblem> problem_;
  Plan3dOptions options_;
  mutable std::mutex progress_mutex_;
};

}  // namespace planner::plan3d
