#pragma once
// Several independent open chains that share one path parameter (arms moving together, none
// holding another's load): their joints and torque rows stacked, so that one time law keeps
// every arm within its limits.

#include <memory>
#include <vector>

#include "planner/timing/path_dynamics.hpp"

namespace planner::timing {

class StackedPath : public PathDynamics {
 public:
  /// Every arm's path must span the same s range. Joint names get the arm's name as prefix.
  explicit StackedPath(std::vector<std::shared_ptr<const OpenChainPath>> arms);
  std::unique_ptr<PathScratch> makeScratch() const override;
  void evaluate(double s, PathPoint& out, PathScratch& scratch) const override;

 private:
  std::vector<std::shared_ptr<const OpenChainPath>> arms_;
};

}  // namespace planner::timing
