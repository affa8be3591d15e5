#include "planner/timing/timing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/core/error.hpp"

namespace planner::timing {

std::vector<double> uniformGrid(double begin, double end, int intervals) {
  if (intervals < 1) fail("time-optimal parameterization: the grid needs at least 1 interval, got ", intervals);
  if (!(end > begin)) fail("time-optimal parameterization: the path spans s in [", begin, ", ", end, "]");
  std::vector<double> s(static_cast<std::size_t>(intervals) + 1);
  for (int i = 0; i <= intervals; ++i) s[static_cast<std::size_t>(i)] = begin + (end - begin) * i / intervals;
  s.back() = end;
  return s;
}

const char* toString(TimingStatus status) {
  switch (status) {
    case TimingStatus::Solved:
      return "solved";
    case TimingStatus::Infeasible:
      return "infeasible";
    case TimingStatus::Unbounded:
      return "unbounded";
  }
  return "?";
}

TimingSolution solveTiming(const PathDynamics& d, const std::vector<double>& grid, const TimingLimits& limits,
                           double sd_start, double sd_end, const std::function<void(double)>& progress) {
  TimingSolution sol;
  sol.points.resize(grid.size());
  sol.constraints.resize(grid.size());
  const auto rows = constraintRowsFor(d, limits);
  const auto scratch = d.makeScratch();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    d.evaluate(grid[i], sol.points[i], *scratch);
    if (!sol.points[i].tau.allFinite() || !sol.points[i].wrench.allFinite())
      fail("time-optimal parameterization: the dynamics are not finite at grid point ", i, " (s = ", grid[i], ")");
    buildConstraints(rows, d, sol.points[i], sol.constraints[i]);
    if (progress && (i & 4095) == 4095) progress(static_cast<double>(i + 1) / static_cast<double>(grid.size()));
  }
  if (progress) progress(1.0);
  ReachabilityOptions options;
  options.sd_start = sd_start;
  options.sd_end = sd_end;
  sol.profile = solveReachability(grid, sol.constraints, options);
  auto failAt = [&](TimingStatus status, int index, const std::string& reason) {
    sol.status = status;
    sol.reason = reason;
    OutcomePlace place;
    place.configuration = index;
    sol.place = place;
    return sol;
  };
  if (!sol.profile.ok) {
    const Infeasibility& f = sol.profile.failure;
    std::ostringstream m;
    m.precision(10);
    m << "no time parameterization exists: at grid point " << f.index << " (s = " << f.s << ") " << f.what
      << (f.row_id >= 0 ? "; the " + rowName(d, f.row_id) + " cannot be met" : std::string());
    return failAt(TimingStatus::Infeasible, f.index, m.str());
  }
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (sol.profile.x[i] >= options.x_cap * (1.0 - 1e-9)) {
      std::ostringstream m;
      m.precision(10);
      m << "time-optimal parameterization: the path speed is unbounded at grid point " << i << " (s = " << grid[i]
        << "): nothing limits the motion there (does the path move any joint?)";
      return failAt(TimingStatus::Unbounded, static_cast<int>(i), m.str());
    }
  sol.status = TimingStatus::Solved;
  return sol;
}

namespace {
TrajectorySample sampleAt(const PathDynamics& d, const PathPoint& pt, double t, double sd, double sdd) {
  TrajectorySample r;
  r.t = t;
  r.s = pt.s;
  r.sd = sd;
  r.sdd = sdd;
  const double x = sd * sd;
  r.q = pt.q;
  r.qd = pt.dq * sd;
  r.qdd = pt.dq * sdd + pt.ddq * x;
  const Eigen::Vector3d ux(sdd, x, 1.0);
  r.tau = pt.tau * ux;
  r.wrench = pt.wrench * ux;
  const int nc = d.numContacts();
  r.shear_limit.resize(nc);
  r.torsion_limit.resize(nc);
  for (int c = 0; c < nc; ++c) {
    const auto lim = frictionLimits(d.contacts()[static_cast<std::size_t>(c)].friction, r.wrench.segment<6>(6 * c));
    r.shear_limit[c] = lim.first;
    r.torsion_limit[c] = lim.second;
  }
  return r;
}
}  // namespace

std::vector<TrajectorySample> gridTrajectory(const PathDynamics& d, const TimingSolution& sol) {
  if (!sol.ok()) fail("trajectory: the timing has no profile (", sol.reason, ")");
  const Profile& p = sol.profile;
  const std::vector<double> t = gridTimes(p);
  std::vector<TrajectorySample> out;
  out.reserve(p.s.size());
  for (std::size_t i = 0; i < p.s.size(); ++i)
    out.push_back(sampleAt(d, sol.points[i], t[i], std::sqrt(p.x[i]), p.u[i]));
  return out;
}

std::vector<TrajectorySample> resampleTrajectory(const PathDynamics& d, const TimingSolution& sol, double rate) {
  if (!(rate > 0.0) || !std::isfinite(rate)) fail("trajectory: the sample rate must be > 0 Hz, got ", rate);
  if (!sol.ok()) fail("trajectory: the timing has no profile (", sol.reason, ")");
  const Profile& p = sol.profile;
  const std::vector<double> t = gridTimes(p);
  const double T = t.back();
  const double samples = std::floor(T * rate + 1e-9);
  if (samples > 1e7) fail("trajectory: ", samples, " samples at ", rate, " Hz is too many");
  std::vector<TrajectorySample> out;
  std::size_t i = 0;
  PathPoint pt;
  const auto scratch = d.makeScratch();
  const auto n = static_cast<std::size_t>(samples);
  for (std::size_t k = 0; k <= n; ++k) {
    const double tk = static_cast<double>(k) / rate;
    while (i + 2 < t.size() && t[i + 1] <= tk) ++i;
    const double tau = std::max(0.0, tk - t[i]);
    const double sd0 = std::sqrt(p.x[i]);
    const double u = p.u[i];
    double s = p.s[i] + sd0 * tau + 0.5 * u * tau * tau;
    s = std::clamp(s, p.s[i], p.s[i + 1]);
    const double sd = std::sqrt(std::max(0.0, p.x[i] + 2.0 * u * (s - p.s[i])));
    d.evaluate(s, pt, *scratch);
    out.push_back(sampleAt(d, pt, tk, sd, u));
  }
  if (T - static_cast<double>(n) / rate > 1e-9)
    out.push_back(sampleAt(d, sol.points.back(), T, std::sqrt(p.x.back()), p.u.back()));
  return out;
}

}  // namespace planner::timing
