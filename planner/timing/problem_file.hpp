#pragma once
// Reading timing problems: a joint path as CSV (header "s,<joint>,...", then one row per sample)
// and the YAML problem format for payloads and closed chains (docs/formats.md, "Timing
// problems"). Every problem is reported with its file and line.

#include <memory>
#include <string>
#include <vector>

#include "planner/timing/constraint_rows.hpp"
#include "planner/timing/path_dynamics.hpp"

namespace planner::timing {

/// Reads PATH.csv for `model`: the first column is s (strictly increasing), the next ones the
/// actuated joints in URDF order (radians, metres), named in the header as the URDF names them
/// (or q_<name>). Lines starting with '#' and blank lines are skipped.
CubicSpline readPathCsv(const std::string& path, const KinematicModel& model, SplineEnds ends = SplineEnds::NotAKnot);

struct TimingProblem {
  std::string source;
  std::unique_ptr<PathDynamics> dynamics;
  TimingLimits limits;
  int grid = 0;  ///< intervals; 0: the caller's default
  double start_speed = 0.0, end_speed = 0.0;
  std::string kind;  ///< "open chain", "open chain with a payload", "closed chain of r arms"
};

/// Loads PROBLEM.yaml; throws planner::Error listing every problem as FILE:LINE:COL: error: ...
TimingProblem loadTimingProblem(const std::string& path);

}  // namespace planner::timing
