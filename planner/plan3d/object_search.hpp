#pragma once
// RPP* (thesis section 4.2, appendix C.1): the object's path over its configuration grid, each
// configuration with the motion grasp assignments that hold it there (its feasible set, FS).
// Gradient motion follows the potential: first straight to the goal in each control point's
// grid (rotations about that point), then down the summed potential over the twelve grid
// neighbours. A neighbour is adjacent when some assignment of the grasp assignment list GL
// carries the object to it; GL narrows as the object moves. Stuck for want of assignments, GL is
// reset at q_best to every motion assignment holding there (a regrasp); stuck in a local minimum,
// random walks escape it, and after K failed escapes the search backtracks. A mounted object
// (a wheel on its axle) only turns: its path is the turn to the goal in grid steps, with resets
// where GL runs out and steps back to earlier nodes for a reset there.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "planner/core/manipulation_planner.hpp"
#include "planner/core/random.hpp"
#include "planner/plan3d/grasp_evaluator.hpp"
#include "planner/plan3d/potential.hpp"

namespace planner::plan3d {

struct ObjectNode {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<int> carried;  ///< motion assignments that carried the object in from the previous node
  std::vector<int> reset;    ///< GL reset here (a regrasp point; the start): every motion assignment holding
  bool reset_tried = false;  ///< a reset was considered here
  /// FS: the assignments that may carry the object on from here (GL).
  const std::vector<int>& held() const { return reset.empty() ? carried : reset; }
};

enum class ObjectSearchStatus { Found, NoGraspAtStart, NoGraspAtGoal, NotFound, Stopped };

struct ObjectSearchResult : Outcome<ObjectSearchStatus> {
  std::vector<ObjectNode> path;
  std::size_t steps_tried = 0, gradient_steps = 0, random_steps = 0, resets = 0, backtracks = 0, escapes = 0;
};

class ObjectSearch {
 public:
  /// `initial_walk`: random steps before the first gradient motion (a restart's way of
  /// finding another object path).
  ObjectSearch(GraspEvaluator& evaluator, const ObjectPotential& potential, std::uint64_t seed, const Termination& stop,
               int initial_walk = 0);
  ObjectSearchResult run();

 private:
  using Path = std::vector<ObjectNode>;
  ObjectSearchResult turn();
  ObjectSearchResult finish(Path& path, bool found, const std::string& not_found);
  bool step(Path& path, const Eigen::Isometry3d& X);
  void slideIn(ObjectCheck& at, std::vector<int>& carried);
  bool lineStep(Path& path, std::size_t point);
  bool descend(Path& path);
  bool resetGl(Path& path);
  void gradient(Path& path);
  void randomWalk(Path& path, int steps);
  bool escape(Path& path, std::vector<Path>& walks);
  void backtrack(Path& path, const std::vector<Path>& walks);
  Eigen::Isometry3d goalFor(const Eigen::Isometry3d& X, std::size_t* element = nullptr) const;
  bool atGoal(const Path& path) const;
  std::string goalProblem();
  bool approach(Path& path);
  bool stuck(const Eigen::Isometry3d& X);
  Eigen::Isometry3d move(const Eigen::Isometry3d& X, int m, const Eigen::Vector3d& centre) const;
  ObjectCheck& check(const Eigen::Isometry3d& X);

  int initial_walk_;
  GraspEvaluator& eval_;
  const ObjectPotential& u_;
  Rng rng_;
  const Termination& stop_;
  Eigen::Isometry3d goal_;
  double dp_, dr_;
  bool air_regrasps_ = false;  ///< more than one manipulator may hold the object
  ObjectSearchResult result_;
  ObjectCheck last_, candidate_;
  bool have_last_ = false;
};

}  // namespace planner::plan3d
