#pragma once
// Choosing and smoothing a person's reaches for a transit (docs/plan3d.md, "Human reaches"):
// the first free one of the human reaches (reach_motion.hpp), shortest first, and the steadiest
// of those nearly as short; else a swing or a slide to rest; each smoothed (stroke_smoothing.hpp)
// or steadied (steady arms) where that stays free.

#include <optional>
#include <vector>

#include "planner/plan3d/extraction_state.hpp"
#include "planner/plan3d/reach_motion.hpp"

namespace planner::plan3d {

class HumanReaches {
 public:
  explicit HumanReaches(ExtractionState& state) : s_(state) {}
  /// A figure's hands from a to b as a person reaches; nothing when no reach is free (or no hand
  /// of a figure moves): the random planner then finds the way.
  std::optional<std::vector<SystemConfig>> humanReach(const TransitTask& task, const SystemConfig& a,
                                                      const SystemConfig& b, ReachEnds ends);
  /// `way` made C2 where that stays free at the fine step; nothing when it cannot be.
  std::optional<std::vector<SystemConfig>> smoothed(const TransitTask& task, const std::vector<SystemConfig>& way);
  /// `way` with every arm that turns a joint back more than once steadied; nothing when that fails.
  std::optional<std::vector<SystemConfig>> steadied(const TransitTask& task, const std::vector<SystemConfig>& way);
  /// A random planner's path for `task` (composite configurations, TransitPlanner) through one or
  /// two of its own points instead, straight in joint space between them, so that no joint turns
  /// back more than once (fewestTurns), each leg certified free; nothing when no figure's arm moves,
  /// the path turns no joint back more than once already, or no such path is free.
  std::optional<std::vector<Eigen::VectorXd>> fewerTurns(const TransitTask& task, const std::vector<Eigen::VectorXd>& path);
  /// Whether every motion of `way` is free for `task`'s moving joints, checked every `step`.
  bool wayFree(const TransitTask& task, const std::vector<SystemConfig>& way, double step);

 private:
  std::optional<std::vector<SystemConfig>> freeReach(const TransitTask& task, std::vector<SystemConfig> reach);
  std::optional<std::vector<SystemConfig>> steadiestFree(const TransitTask& task,
                                                         std::vector<std::vector<SystemConfig>> reaches, int tries);
  std::optional<std::vector<SystemConfig>> phased(const TransitTask& task, const std::vector<SystemConfig>& way);
  std::optional<std::vector<Eigen::VectorXd>> boundOneWay(const std::vector<Eigen::VectorXd>& path);
  std::optional<std::vector<SystemConfig>> oneWay(const TransitTask& task, const std::vector<SystemConfig>& way);
  std::optional<std::vector<SystemConfig>> firstSteady(const TransitTask& task,
                                                       std::vector<std::vector<SystemConfig>> reaches);

  ExtractionState& s_;
};

}  // namespace planner::plan3d
