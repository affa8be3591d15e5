#pragma once
// Time-optimal parameterization of a path (thesis ch. 5): grid, solve, and the trajectory
// (t, s, sd, sdd, q, qd, qdd, tau and grasp wrenches) at the grid points or at a rate.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "planner/core/result.hpp"
#include "planner/timing/constraint_rows.hpp"
#include "planner/timing/path_dynamics.hpp"
#include "planner/timing/reachability.hpp"

namespace planner::timing {

/// N intervals, N + 1 points, uniform in s.
std::vector<double> uniformGrid(double begin, double end, int intervals);

enum class TimingStatus {
  Solved,      ///< the profile is the time-optimal one
  Infeasible,  ///< no profile meets the bounds: `reason` names the grid point, s and the bound
  Unbounded,   ///< nothing limits the path speed somewhere (the path does not move a joint)
};
const char* toString(TimingStatus status);

/// The time-optimal profile on the one result pattern: status and reason, the place being the
/// grid point where it fails (OutcomePlace::configuration).
struct TimingSolution : Outcome<TimingStatus> {
  Profile profile;
  std::vector<PathPoint> points;  ///< the quantities at every grid point
  std::vector<GridConstraints> constraints;
};

/// Builds the rows at every grid point and solves. When no profile exists the status says so and
/// the reason names the grid point, s and the bound that cannot be met. Throws planner::Error
/// for misuse (a grid too short, dynamics that are not finite).
/// progress (optional) is called with the fraction of grid points whose rows are built, then
/// with 1 before the (much faster) solve.
TimingSolution solveTiming(const PathDynamics& dynamics, const std::vector<double>& grid, const TimingLimits& limits,
                           double sd_start = 0.0, double sd_end = 0.0,
                           const std::function<void(double)>& progress = nullptr);

struct TrajectorySample {
  double t = 0.0, s = 0.0, sd = 0.0, sdd = 0.0;
  Eigen::VectorXd q, qd, qdd, tau;
  Eigen::VectorXd wrench;         ///< 6 per contact, contact frame, on the payload
  Eigen::VectorXd shear_limit;    ///< per contact: bound on |f_x| and |f_y|
  Eigen::VectorXd torsion_limit;  ///< per contact: bound on |m_z|
};

/// One sample per grid point.
std::vector<TrajectorySample> gridTrajectory(const PathDynamics& dynamics, const TimingSolution& solution);
/// Samples every 1/rate seconds from t = 0 (and one at the end): within a grid interval the path
/// acceleration is constant, so s(t) is exact; the quantities are evaluated at the sample.
std::vector<TrajectorySample> resampleTrajectory(const PathDynamics& dynamics, const TimingSolution& solution,
                                                 double rate);

}  // namespace planner::timing
