#pragma once
// Time-optimal parameterization of a path by reachability analysis (the discretised problem of
// thesis ch. 5 solved exactly). On a grid s_0 < ... < s_N the unknowns are x_i = sd_i^2 and the
// path acceleration u_i = sdd_i, held constant on [s_i, s_{i+1}], so x_{i+1} = x_i + 2 (s_{i+1} -
// s_i) u_i. Every constraint is a row linear in (u, x) at each grid point. A backward pass
// computes the controllable sets K_i (the x_i from which the end speed can still be met) with
// two-variable linear programs solved exactly; a forward pass then takes the largest
// acceleration that stays in K_{i+1}. The result is the pointwise-largest feasible velocity
// profile, which minimises the traversal time.

#include <string>
#include <vector>

namespace planner::timing {

/// Rows lo <= a u + b x + c <= hi (x = sd^2, u = sdd); lo may be -inf and hi +inf. id names the
/// constraint a row comes from (an index into the problem's row names) for error messages.
struct Rows {
  std::vector<double> a, b, c, lo, hi;
  std::vector<int> id;
  void clear();
  void reserve(std::size_t n);
  void add(double a, double b, double c, double lo, double hi, int id);
  std::size_t size() const { return a.size(); }
};

/// The feasible set at one grid point: `common` and, if `alternatives` is not empty, at least
/// one of them (a union of convex pieces, used for |f_z| in the soft-finger friction model).
struct GridConstraints {
  Rows common;
  std::vector<Rows> alternatives;
};

struct Interval {
  double lo = 0.0, hi = 0.0;
};

struct ReachabilityOptions {
  double sd_start = 0.0;  ///< path speed at s_0
  double sd_end = 0.0;    ///< path speed at s_N
  /// Upper bound on x = sd^2 where nothing else bounds it (a path that does not move the
  /// joints); a profile that reaches it is reported as unbounded.
  double x_cap = 1e8;
};

/// Why a profile does not exist: the grid point, s, and the constraint that cannot be met.
struct Infeasibility {
  int index = -1;
  double s = 0.0;
  int row_id = -1;   ///< the constraint that made the set empty (-1 if none in particular)
  std::string what;  ///< full sentence, without the row's name
};

struct Profile {
  bool ok = false;
  Infeasibility failure;
  std::vector<double> s;    ///< grid, N + 1 points
  std::vector<double> x;    ///< sd^2 at every grid point
  std::vector<double> u;    ///< sdd at every grid point (u_N is a feasible value at the end)
  std::vector<double> mvc;  ///< largest feasible x at each point, ignoring the end speed (limit curve)
  std::vector<std::vector<Interval>> controllable;  ///< K_i
  std::vector<int> switching;                       ///< grid points where the profile leaves maximum acceleration
  std::vector<bool> saturated;                      ///< u_i is the largest acceleration the rows allow at x_i
  double time = 0.0;                                ///< traversal time
};

/// Times of the grid points of a profile x = sd^2 whose path acceleration is constant on each
/// interval: t_0 = 0, t_{i+1} = t_i + 2 (s_{i+1} - s_i) / (sd_i + sd_{i+1}); +inf from the first
/// interval with zero speed at both ends (a profile that stops cannot be traversed).
std::vector<double> gridTimes(const std::vector<double>& s, const std::vector<double>& x);
inline std::vector<double> gridTimes(const Profile& p) {
  return gridTimes(p.s, p.x);
}

/// Solves the discretised problem. grid.size() == s.size().
Profile solveReachability(const std::vector<double>& s, const std::vector<GridConstraints>& grid,
                          const ReachabilityOptions& options = {});

/// Half-planes alpha u + beta x <= gamma; the two-variable LP used by the solver.
struct HalfPlanes {
  std::vector<double> alpha, beta, gamma;
  std::vector<int> id;
  void clear();
  void add(double alpha, double beta, double gamma, int id);
  /// Both sides of every finite bound of rows.
  void addRows(const Rows& rows);
  /// Drops the half-planes after the first n.
  void truncate(std::size_t n);
  std::size_t size() const { return alpha.size(); }
};

struct Lp2Result {
  bool feasible = false;
  double u = 0.0, x = 0.0;
  int blocking = -1;  ///< when infeasible: the id of the half-plane that emptied the set
};

/// Maximises cu u + cx x over the half-planes within the box |u| <= u_cap, 0 <= x <= x_cap.
/// Exact up to rounding (Seidel's incremental algorithm in a fixed order); ties are broken
/// towards larger u, then larger x, so the optimum is a unique vertex.
Lp2Result maximize2(const HalfPlanes& h, double cu, double cx, double u_cap, double x_cap);

}  // namespace planner::timing
