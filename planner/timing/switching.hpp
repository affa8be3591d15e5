#pragma once
// The thesis's own solver for the time-optimal profile (section 5.1, after Bobrow, Dubowsky
// and Gibson 1985 and Shiller and Lu 1990): integrate the phase plane forward at the largest
// path acceleration and backward at the smallest, and join the curves at switching points on
// the limit curve. It takes the same constraint rows as the reachability solver, but none of
// its machinery, so the two cross-check each other (tests/planner/timing_test.cpp).

#include <vector>

#include "planner/timing/constraint_rows.hpp"
#include "planner/timing/path_dynamics.hpp"

namespace planner::timing {

struct SwitchingOptions {
  int steps = 20000;  ///< integration steps over the path (Heun's method, fixed step in s)
  double sd_start = 0.0, sd_end = 0.0;
};

struct SwitchingProfile {
  std::vector<double> s, x;   ///< the profile on the integration grid (x = sd^2)
  std::vector<double> mvc;    ///< the limit curve there
  std::vector<int> switches;  ///< indices of the switching points used on the limit curve
  double time = 0.0;
};

/// Throws planner::Error if the integration cannot join start and end.
SwitchingProfile solveSwitchingPoints(const PathDynamics& dynamics, const TimingLimits& limits,
                                      const SwitchingOptions& options = {});

}  // namespace planner::timing
