#pragma once
// The interface the manipulation planners implement (docs/api.md), in the manner of OMPL's
// Planner::solve: a planner is made for one problem (the 2D planner from a planar scene, the 3D
// planner from a workcell task), then solve() runs it until it has an answer or is told to stop.

#include <chrono>
#include <functional>
#include <limits>
#include <map>
#include <string>

#include "planner/core/manipulation_path.hpp"
#include "planner/core/result.hpp"

namespace planner {

/// When a planner must give up early: a time limit, a caller's cancel, or both. Planners check
/// it between steps (every few thousand search expansions), so they stop within milliseconds.
class Termination {
 public:
  /// Never stops.
  Termination() = default;
  /// Stops `seconds` after now (from the moment this object is made).
  static Termination after(double seconds);
  /// Also stops once `cancelled` returns true (called from the planning threads; on top of any
  /// earlier condition).
  Termination& orWhen(std::function<bool()> cancelled);

  bool timedOut() const;
  bool cancelled() const;
  bool stop() const { return timedOut() || cancelled(); }

 private:
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  std::function<bool()> cancelled_;
};

enum class PlanStatus {
  Solved,          ///< `path` holds a manipulation path from the initial to the goal state
  NoPath,          ///< the planner has shown (within its resolution) that there is none
  InvalidProblem,  ///< the start or goal cannot be used (blocked, no grasp there)
  TimedOut,        ///< the time limit passed first
  Cancelled,       ///< the caller cancelled
};
const char* toString(PlanStatus status);

struct PlanResult : Outcome<PlanStatus> {
  ManipulationPath path;                ///< Solved only
  std::map<std::string, double> stats;  ///< counts and times of the run, by name
};

class ManipulationPlanner {
 public:
  virtual ~ManipulationPlanner() = default;
  /// "plan2d", "plan3d".
  virtual std::string name() const = 0;
  /// Plans, checking `stop` between steps.
  virtual PlanResult solve(const Termination& stop = {}) = 0;
};

}  // namespace planner
