#pragma once
// Transfer paths along an object path (thesis section 3.5): given, at every configuration of
// the object path, the grasp assignments that can take hold there and those that carried the
// object in from the previous configuration, the fewest transfer paths are found greedily: from
// where the last one ended, the assignment that carries the object furthest, and so on. Shared
// by the planners; the masks index their grasp set.

#include <cstddef>
#include <optional>
#include <vector>

#include "planner/grasp/grasp_assignment.hpp"

namespace planner {

struct TransferRun {
  int grasp = -1;                ///< index in the grasp set
  std::size_t from = 0, to = 0;  ///< configurations of the object path it spans
};

/// `feasible[i]`: assignments that hold the object at configuration i; `carried[i]`: those
/// that moved it from i - 1 to i. Nothing when the path breaks (no assignment carries it on
/// from some configuration): the caller's search was wrong.
std::optional<std::vector<TransferRun>> longestRuns(const std::vector<GraspMask>& feasible,
                                                    const std::vector<GraspMask>& carried);

}  // namespace planner
