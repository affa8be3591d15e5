#pragma once
// The 2D manipulation planner of thesis chapter 3: find an object path on the (x, y, theta) grid
// with BFP* (appendix A) such that every configuration has a feasible grasp with the arms in the
// connected component of their start and goal, extract the fewest connectable transfer paths
// from it (section 3.5), and link them with transit paths through the arm grid (appendix B).
// With regrasp minimisation (section 3.7) the search itself counts regrasps and returns a path
// with the fewest of them for the grid.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/core/manipulation_path.hpp"
#include "planner/core/manipulation_planner.hpp"
#include "planner/plan2d/arm_grid.hpp"
#include "planner/plan2d/planar_scene.hpp"

namespace planner::plan2d {

/// The numerical navigation function NF1 on a 2D bitmap (appendix A.2): the wave distance
/// (4-neighbours, h = 1) of every free cell from the goal; `unreached` for blocked cells and for
/// free cells the wave cannot reach.
std::vector<int> nf1(const std::vector<std::uint8_t>& blocked, int nx, int ny, int goal_x, int goal_y, int unreached);

struct Plan2dOptions {
  bool min_regrasps = false;
  std::function<void(double fraction, const char* stage)> progress;  ///< the arm grid's precomputation
  /// The search's progress: configurations expanded so far (every few thousand), on the
  /// calling thread.
  std::function<void(std::size_t expanded)> search_progress;
  int threads = 0;  ///< 0: all cores
  /// Checked every 8192 expansions of the search: when it says stop, the search ends with
  /// status Stopped (the arm grid's precomputation runs to its end).
  std::function<bool()> stop;
};

enum class Plan2dStatus {
  Success,
  StartArmsBlocked,     ///< the arms' initial configuration is not free on the arm grid
  GoalArmsBlocked,      ///< nor the goal's
  DifferentComponents,  ///< initial and goal arm configurations in different components
  NoGraspAtStart,       ///< no feasible grasp in that component at the object's start
  NoGraspAtGoal,        ///< nor at its goal
  GoalUnreachable,      ///< BFP* explored every object configuration it could reach
  Stopped,              ///< the options' stop said so (time limit, cancel) before an answer
};
const char* toString(Plan2dStatus status);

/// The 2D planner's answer on the one result pattern (status, reason), with its counts.
struct Plan2dResult : Outcome<Plan2dStatus> {
  ManipulationPath path;  ///< transit, transfer, transit, ... (success only)
  int transfers = 0, regrasps = 0;
  int search_regrasps = -1;            ///< regrasps the minimising search counted (-1 without minimisation)
  std::size_t object_path = 0;         ///< configurations of tau_obj
  std::size_t expanded = 0, tree = 0;  ///< BFP* nodes taken from OPEN, and installed in the tree
  std::size_t reachable_cells = 0;     ///< object configurations the search reached
  std::size_t grid_cells = 0;          ///< object configurations of the grid
  ArmGridStats arm_grid;
  double potential_seconds = 0, search_seconds = 0, extract_seconds = 0;  ///< the grid's are in arm_grid
};

/// The search's predicates on their own, for checks and tools: whether an object configuration
/// is admissible (U < M: its control point is free and the wave reached it), its feasible grasp
/// set FILTER(GRASP(q)) with CC_arms the component of the arms' initial configuration (bit i:
/// scene.grasps[i]), and which grasps pass the closeness test of section 3.6 on the way to its
/// neighbour in direction dir (0/1: -x/+x, 2/3: -y/+y, 4/5: -theta/+theta). Results are cached.
class GraspFeasibility {
 public:
  GraspFeasibility(const PlanarScene& scene, const ArmGrid& grid);
  ~GraspFeasibility();
  int component() const;
  bool admissible(const ObjectCell& c) const;
  std::uint32_t feasible(const ObjectCell& c);
  std::uint32_t closeness(const ObjectCell& c, int dir, std::uint32_t candidates);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Plans on a precomputed arm grid (it depends on the arms and obstacles only, so several
/// tasks can share it).
Plan2dResult plan(const PlanarScene& scene, const ArmGrid& grid, const Plan2dOptions& options = {});
/// Builds the arm grid, then plans.
Plan2dResult plan(const PlanarScene& scene, const Plan2dOptions& options = {});

/// The 2D planner behind the ManipulationPlanner interface: made for one planar scene (its arm
/// grid is built on the first solve and kept), solve() plans within the termination's limits.
class Plan2dPlanner final : public ManipulationPlanner {
 public:
  explicit Plan2dPlanner(const PlanarScene& scene, Plan2dOptions options = {});
  ~Plan2dPlanner() override;
  std::string name() const override { return "plan2d"; }
  PlanResult solve(const Termination& stop = {}) override;
  /// The 2D planner's own account of the last solve (search counts, stage times).
  const Plan2dResult& details() const { return last_; }

 private:
  const PlanarScene& scene_;
  Plan2dOptions options_;
  std::unique_ptr<ArmGrid> grid_;
  Plan2dResult last_;
};

/// How a 2D planner status reads in the planners' common terms.
PlanStatus planStatusOf(Plan2dStatus status);

}  // namespace planner::plan2d
