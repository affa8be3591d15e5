#include "planner/timing/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planner/core/error.hpp"

namespace planner::timing {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRelTol = 1e-12;
constexpr double kCollapseTol = 1e-10;

// Union of intervals, kept sorted and disjoint.
void addInterval(std::vector<Interval>& set, Interval in) {
  if (set.empty()) {
    set.push_back(in);
    return;
  }
  set.push_back(in);
  std::sort(set.begin(), set.end(), [](const Interval& p, const Interval& q) { return p.lo < q.lo; });
  std::vector<Interval> merged;
  for (const Interval& i : set) {
    if (!merged.empty() && i.lo <= merged.back().hi * (1.0 + kRelTol) + 1e-300)
      merged.back().hi = std::max(merged.back().hi, i.hi);
    else
      merged.push_back(i);
  }
  set = std::move(merged);
}

// The interval of u allowed by rows at a fixed x (empty: lo > hi). blocking gets the id of a
// row whose bounds exclude every u, or of the row that emptied the interval.
Interval uRange(const Rows& rows, double x, double u_cap, int* blocking) {
  Interval r{-u_cap, u_cap};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double base = rows.b[k] * x + rows.c[k];
    const double a = rows.a[k];
    double bound = 0.0;
    if (std::isfinite(rows.lo[k])) bound = std::abs(rows.lo[k]);
    if (std::isfinite(rows.hi[k])) bound = std::max(bound, std::abs(rows.hi[k]));
    const double tol = kRelTol * (std::abs(base) + bound) + 1e-300;
    if (a == 0.0) {
      if (base < rows.lo[k] - tol || base > rows.hi[k] + tol) {
        if (blocking) *blocking = rows.id[k];
        return Interval{1.0, -1.0};
      }
      continue;
    }
    // Bounds widened by the rounding tolerance of the row's value: where a is tiny (a
    // zero-inertia point), x's last bits would otherwise swing u's interval wildly.
    double l = (rows.lo[k] - tol - base) / a, h = (rows.hi[k] + tol - base) / a;
    if (a < 0) std::swap(l, h);
    const double before_lo = r.lo, before_hi = r.hi;
    r.lo = std::max(r.lo, l);
    r.hi = std::min(r.hi, h);
    if (r.lo > r.hi && before_lo <= before_hi) {
      // On the limit curve the interval is a single point; rounding may leave it inverted by a
      // few ulps of the terms involved.
      const double slack = kCollapseTol * (std::abs(r.lo) + std::abs(r.hi) + (tol + std::abs(base)) / std::abs(a));
      if (r.lo - r.hi <= slack) {
        const double mid = 0.5 * (r.lo + r.hi);
        r.lo = r.hi = mid;
      } else if (blocking) {
        *blocking = rows.id[k];
      }
    }
  }
  return r;
}

Interval intersect(Interval p, Interval q) {
  return Interval{std::max(p.lo, q.lo), std::min(p.hi, q.hi)};
}

}  // namespace

void Rows::clear() {
  a.clear();
  b.clear();
  c.clear();
  lo.clear();
  hi.clear();
  id.clear();
}

void Rows::reserve(std::size_t n) {
  for (auto* v : {&a, &b, &c, &lo, &hi}) v->reserve(n);
  id.reserve(n);
}

void Rows::add(double a_, double b_, double c_, double lo_, double hi_, int id_) {
  a.push_back(a_);
  b.push_back(b_);
  c.push_back(c_);
  lo.push_back(lo_);
  hi.push_back(hi_);
  id.push_back(id_);
}

void HalfPlanes::clear() {
  alpha.clear();
  beta.clear();
  gamma.clear();
  id.clear();
}

void HalfPlanes::add(double a, double b, double g, int i) {
  alpha.push_back(a);
  beta.push_back(b);
  gamma.push_back(g);
  id.push_back(i);
}

void HalfPlanes::truncate(std::size_t n) {
  alpha.resize(n);
  beta.resize(n);
  gamma.resize(n);
  id.resize(n);
}

void HalfPlanes::addRows(const Rows& rows) {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (std::isfinite(rows.hi[k])) add(rows.a[k], rows.b[k], rows.hi[k] - rows.c[k], rows.id[k]);
    if (std::isfinite(rows.lo[k])) add(-rows.a[k], -rows.b[k], rows.c[k] - rows.lo[k], rows.id[k]);
  }
}

Lp2Result maximize2(const HalfPlanes& h, double cu, double cx, double u_cap, double x_cap) {
  // Lexicographic objective: (c, u, x). Start at the best corner of the box.
  auto better = [&](double du, double dx) {  // sign of the objective's change along (du, dx)
    const double primary = cu * du + cx * dx;
    if (primary != 0.0) return primary > 0.0 ? 1 : -1;
    if (du != 0.0) return du > 0.0 ? 1 : -1;
    if (dx != 0.0) return dx > 0.0 ? 1 : -1;
    return 0;
  };
  Lp2Result r;
  r.u = (cu > 0.0 || cu == 0.0) ? u_cap : -u_cap;
  r.x = (cx > 0.0 || cx == 0.0) ? x_cap : 0.0;
  if (cu < 0.0) r.u = -u_cap;
  if (cx < 0.0) r.x = 0.0;
  const std::size_t m = h.size();
  for (std::size_t k = 0; k < m; ++k) {
    const double a = h.alpha[k], b = h.beta[k], g = h.gamma[k];
    const double lhs = a * r.u + b * r.x;
    const double scale = std::abs(a * r.u) + std::abs(b * r.x) + std::abs(g);
    if (lhs <= g + kRelTol * scale) continue;
    const double nn = a * a + b * b;
    if (nn == 0.0) {
      r.blocking = h.id[k];
      return r;
    }
    // The optimum moves onto the line a u + b x = g: p(t) = p0 + t d.
    const double p0u = g * a / nn, p0x = g * b / nn;
    const double du = -b, dx = a;
    double tl = -kInf, th = kInf;
    auto clip = [&](double ja, double jb, double jg) {
      const double coef = ja * du + jb * dx;
      const double rhs = jg - (ja * p0u + jb * p0x);
      if (coef > 0.0)
        th = std::min(th, rhs / coef);
      else if (coef < 0.0)
        tl = std::max(tl, rhs / coef);
      else if (rhs < -kRelTol * (std::abs(jg) + std::abs(ja * p0u) + std::abs(jb * p0x)))
        tl = kInf;  // parallel and outside
    };
    clip(1.0, 0.0, u_cap);
    clip(-1.0, 0.0, u_cap);
    clip(0.0, 1.0, x_cap);
    clip(0.0, -1.0, 0.0);
    for (std::size_t j = 0; j < k; ++j) clip(h.alpha[j], h.beta[j], h.gamma[j]);
    if (tl > th) {
      if (!(std::isfinite(tl) && std::isfinite(th)) || tl - th > kRelTol * (std::abs(tl) + std::abs(th)) + 1e-300) {
        r.blocking = h.id[k];
        return r;
      }
      th = tl = 0.5 * (tl + th);
    }
    const double t = better(du, dx) >= 0 ? th : tl;
    r.u = p0u + t * du;
    r.x = p0x + t * dx;
  }
  r.feasible = true;
  return r;
}

namespace {

// The passes of the reachability analysis over one grid (as toppra splits them): the limit
// curve, the controllable sets backward from the end, the forward pass that picks the largest
// acceleration keeping the profile controllable, and the switching points and times. Each pass
// returns false after recording the failure in the profile.
class ReachabilitySolver {
 public:
  ReachabilitySolver(const std::vector<double>& s, const std::vector<GridConstraints>& grid,
                     const ReachabilityOptions& options)
      : s_(s),
        grid_(grid),
        options_(options),
        N_(static_cast<int>(s.size()) - 1),
        x_cap_(options.x_cap),
        u_cap_(1e2 * options.x_cap) {
    const auto N1 = s.size();
    p_.s = s;
    p_.x.assign(N1, 0.0);
    p_.u.assign(N1, 0.0);
    p_.mvc.assign(N1, 0.0);
    p_.saturated.assign(N1, false);
    p_.controllable.assign(N1, {});
  }

  Profile solve() {
    if (limitCurve() && endSet() && controllableSets() && startInside()) {
      forwardPass();
      if (!failed_) endAcceleration();
      if (!failed_ && timesFinite()) p_.ok = true;
    }
    return p_;
  }

 private:
  bool failAt(int i, int row, const std::string& what) {
    p_.ok = false;
    p_.failure.index = i;
    p_.failure.s = s_[static_cast<std::size_t>(i)];
    p_.failure.row_id = row;
    p_.failure.what = what;
    failed_ = true;
    return false;
  }
  // The pieces of point i: common rows, each alternative appended.
  std::size_t pieceCount(int i) const {
    return std::max<std::size_t>(1, grid_[static_cast<std::size_t>(i)].alternatives.size());
  }
  void loadPiece(int i, std::size_t piece) {
    hp_.clear();
    const GridConstraints& g = grid_[static_cast<std::size_t>(i)];
    hp_.addRows(g.common);
    if (!g.alternatives.empty()) hp_.addRows(g.alternatives[piece]);
  }
  Interval pieceURange(int i, std::size_t piece, double x, int* blocking) const {
    const GridConstraints& g = grid_[static_cast<std::size_t>(i)];
    Interval r = uRange(g.common, x, u_cap_, blocking);
    if (!g.alternatives.empty() && r.lo <= r.hi) r = intersect(r, uRange(g.alternatives[piece], x, u_cap_, blocking));
    return r;
  }
  double twoDelta(int i) const { return 2.0 * (s_[static_cast<std::size_t>(i) + 1] - s_[static_cast<std::size_t>(i)]); }

  bool limitCurve();
  bool endSet();
  bool controllableSets();
  void controllableAt(int i, int& blocking);
  int blockingBound(int i);
  bool startInside();
  void forwardPass();
  void forwardStep(int i);
  void endAcceleration();
  bool timesFinite();

  const std::vector<double>& s_;
  const std::vector<GridConstraints>& grid_;
  const ReachabilityOptions& options_;
  const int N_;
  const double x_cap_, u_cap_;
  HalfPlanes hp_;
  Profile p_;
  bool failed_ = false;
};

// The limit curve: the largest x at each point for which some acceleration is feasible.
bool ReachabilitySolver::limitCurve() {
  for (int i = 0; i <= N_; ++i) {
    double best = -1.0;
    int blocking = -1;
    for (std::size_t piece = 0; piece < pieceCount(i); ++piece) {
      loadPiece(i, piece);
      const Lp2Result r = maximize2(hp_, 0.0, 1.0, u_cap_, x_cap_);
      if (r.feasible)
        best = std::max(best, r.x);
      else
        blocking = r.blocking;
    }
    if (best < 0.0) return failAt(i, blocking, "no path acceleration satisfies the constraints even at rest");
    p_.mvc[static_cast<std::size_t>(i)] = best;
  }
  return true;
}

bool ReachabilitySolver::endSet() {
  const double x_end = options_.sd_end * options_.sd_end;
  int blocking = -1;
  bool ok = false;
  for (std::size_t piece = 0; piece < pieceCount(N_); ++piece) {
    const Interval r = pieceURange(N_, piece, x_end, &blocking);
    if (r.lo <= r.hi) ok = true;
  }
  if (!ok) {
    std::ostringstream what;
    what << "the end speed " << options_.sd_end << " is not feasible (the limit curve allows at most "
         << std::sqrt(p_.mvc[static_cast<std::size_t>(N_)]) << ")";
    return failAt(N_, blocking, what.str());
  }
  p_.controllable[static_cast<std::size_t>(N_)] = {Interval{x_end, x_end}};
  return true;
}

// K_i: the speeds at point i from which some feasible acceleration reaches K_{i+1}.
void ReachabilitySolver::controllableAt(int i, int& blocking) {
  const double two_delta = twoDelta(i);
  std::vector<Interval>& K = p_.controllable[static_cast<std::size_t>(i)];
  for (std::size_t piece = 0; piece < pieceCount(i); ++piece) {
    loadPiece(i, piece);
    const std::size_t rows = hp_.size();
    for (const Interval& next : p_.controllable[static_cast<std::size_t>(i) + 1]) {
      hp_.truncate(rows);  // this point's rows, then the reach of this interval of K_{i+1}
      hp_.add(two_delta, 1.0, next.hi, -1);
      hp_.add(-two_delta, -1.0, -next.lo, -1);
      const Lp2Result hi = maximize2(hp_, 0.0, 1.0, u_cap_, x_cap_);
      if (!hi.feasible) {
        if (hi.blocking >= 0) blocking = hi.blocking;
        continue;
      }
      const Lp2Result lo = maximize2(hp_, 0.0, -1.0, u_cap_, x_cap_);
      addInterval(K, Interval{std::max(0.0, lo.feasible ? std::min(lo.x, hi.x) : hi.x), std::max(0.0, hi.x)});
    }
  }
}

// When K_i is empty: the bound whose removal would let some speed here reach K_{i+1}; of those
// that would do, the one most violated when the path holds still.
int ReachabilitySolver::blockingBound(int i) {
  const double two_delta = twoDelta(i);
  std::vector<int> ids;
  int blocking = -1;
  double blocking_score = 0.0;
  const GridConstraints& g = grid_[static_cast<std::size_t>(i)];
  for (int id : g.common.id) ids.push_back(id);
  for (const Rows& alt : g.alternatives)
    for (int id : alt.id) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int skip : ids) {
    bool feasible = false;
    for (std::size_t piece = 0; piece < pieceCount(i) && !feasible; ++piece) {
      for (const Interval& next : p_.controllable[static_cast<std::size_t>(i) + 1]) {
        loadPiece(i, piece);
        HalfPlanes reduced;
        for (std::size_t k = 0; k < hp_.size(); ++k)
          if (hp_.id[k] != skip) reduced.add(hp_.alpha[k], hp_.beta[k], hp_.gamma[k], hp_.id[k]);
        reduced.add(two_delta, 1.0, next.hi, -1);
        reduced.add(-two_delta, -1.0, -next.lo, -1);
        if (maximize2(reduced, 0.0, 1.0, u_cap_, x_cap_).feasible) feasible = true;
      }
    }
    if (!feasible) continue;
    const double x_rest = p_.controllable[static_cast<std::size_t>(i) + 1].front().lo;
    double violation = 0.0;
    auto measure = [&](const Rows& rows) {
      for (std::size_t k = 0; k < rows.size(); ++k) {
        if (rows.id[k] != skip) continue;
        const double v = rows.b[k] * x_rest + rows.c[k];
        const double scale = std::max({std::abs(rows.lo[k]) * std::isfinite(rows.lo[k]),
                                       std::abs(rows.hi[k]) * std::isfinite(rows.hi[k]), 1e-300});
        violation = std::max(violation, std::max(rows.lo[k] - v, v - rows.hi[k]) / scale);
      }
    };
    measure(g.common);
    for (const Rows& alt : g.alternatives) measure(alt);
    if (blocking < 0 || violation > blocking_score) {
      blocking = skip;
      blocking_score = violation;
    }
  }
  return blocking;
}

// Backward pass: the controllable sets.
bool ReachabilitySolver::controllableSets() {
  for (int i = N_ - 1; i >= 0; --i) {
    int blocking = -1;
    controllableAt(i, blocking);
    if (p_.controllable[static_cast<std::size_t>(i)].empty()) {
      std::ostringstream what;
      what << "no speed here can reach the controllable speeds at s = " << s_[static_cast<std::size_t>(i) + 1];
      return failAt(i, blockingBound(i), what.str());
    }
  }
  return true;
}

bool ReachabilitySolver::startInside() {
  const double x_start = options_.sd_start * options_.sd_start;
  const std::vector<Interval>& K0 = p_.controllable[0];
  bool inside = false;
  for (const Interval& k : K0)
    if (x_start >= k.lo * (1.0 - 1e-9) - 1e-12 && x_start <= k.hi * (1.0 + 1e-9) + 1e-12) inside = true;
  if (!inside) {
    std::ostringstream what;
    what << "the start speed " << options_.sd_start << " is not controllable: from s = " << s_[0]
         << " the end speed can be met only from path speeds in";
    for (const Interval& k : K0) what << " [" << std::sqrt(k.lo) << ", " << std::sqrt(k.hi) << "]";
    return failAt(0, -1, what.str());
  }
  p_.x[0] = x_start;
  return true;
}

// One step of the forward pass: the largest acceleration that keeps the profile controllable.
void ReachabilitySolver::forwardStep(int i) {
  const auto I = static_cast<std::size_t>(i);
  const double two_delta = twoDelta(i);
  const double xi = p_.x[I];
  double best_u = -kInf, best_free = -kInf;
  Interval best_target{0.0, 0.0};
  double nearest_u = 0.0, nearest_gap = kInf;
  Interval nearest_target{0.0, 0.0};
  for (std::size_t piece = 0; piece < pieceCount(i); ++piece) {
    const Interval free = pieceURange(i, piece, xi, nullptr);
    if (free.lo > free.hi) continue;
    best_free = std::max(best_free, free.hi);
    for (const Interval& next : p_.controllable[I + 1]) {
      const Interval reach{(next.lo - xi) / two_delta, (next.hi - xi) / two_delta};
      const Interval u = intersect(free, reach);
      if (u.lo <= u.hi) {
        if (u.hi > best_u) {
          best_u = u.hi;
          best_target = next;
        }
      } else {
        const double gap = u.lo - u.hi;
        if (gap < nearest_gap) {
          nearest_gap = gap;
          nearest_u = free.hi < reach.lo ? free.hi : free.lo;
          nearest_target = next;
        }
      }
    }
  }
  if (!std::isfinite(best_u)) {
    // Only rounding can cause this (x_i is in K_i): accept the nearest point if it is close.
    if (nearest_gap > 1e-9 * (std::abs(nearest_u) + 1.0)) {
      std::ostringstream what;
      what << "the forward pass left the controllable set (speed " << std::sqrt(xi) << ")";
      failAt(i, -1, what.str());
      return;
    }
    best_u = nearest_u;
    best_target = nearest_target;
  }
  p_.u[I] = best_u;
  p_.saturated[I] = best_u >= best_free - 1e-9 * (std::abs(best_free) + 1.0);
  double next_x = xi + two_delta * best_u;
  next_x = std::clamp(next_x, best_target.lo, best_target.hi);
  p_.x[I + 1] = std::max(0.0, next_x);
}

void ReachabilitySolver::forwardPass() {
  for (int i = 0; i < N_ && !failed_; ++i) forwardStep(i);
}

// A feasible acceleration at the end point: the one closest to the last interval's.
void ReachabilitySolver::endAcceleration() {
  double best = p_.u[static_cast<std::size_t>(N_) - 1], gap = kInf, chosen = best;
  for (std::size_t piece = 0; piece < pieceCount(N_); ++piece) {
    const Interval r = pieceURange(N_, piece, p_.x[static_cast<std::size_t>(N_)], nullptr);
    if (r.lo > r.hi) continue;
    const double c = std::clamp(best, r.lo, r.hi);
    if (std::abs(c - best) < gap) {
      gap = std::abs(c - best);
      chosen = c;
    }
  }
  p_.u[static_cast<std::size_t>(N_)] = chosen;
  p_.saturated[static_cast<std::size_t>(N_)] = false;
}

// Switching points (where the saturation changes) and the times, which must stay finite.
bool ReachabilitySolver::timesFinite() {
  for (int i = 1; i < N_; ++i)
    if (p_.saturated[static_cast<std::size_t>(i) - 1] != p_.saturated[static_cast<std::size_t>(i)])
      p_.switching.push_back(i);
  const std::vector<double> t = gridTimes(s_, p_.x);
  for (int i = 0; i < N_; ++i) {
    const auto I = static_cast<std::size_t>(i);
    if (std::isfinite(t[I + 1])) continue;
    std::ostringstream what;
    what << "the profile stops between s = " << s_[I] << " and s = " << s_[I + 1]
         << " (zero speed at both points): the path cannot be traversed";
    return failAt(i, -1, what.str());
  }
  p_.time = t.back();
  return true;
}

}  // namespace

Profile solveReachability(const std::vector<double>& s, const std::vector<GridConstraints>& grid,
                          const ReachabilityOptions& options) {
  const int N1 = static_cast<int>(s.size());
  if (N1 < 2) fail("time-optimal parameterization: the grid needs at least 2 points, got ", N1);
  if (static_cast<int>(grid.size()) != N1)
    fail("time-optimal parameterization: ", N1, " grid points but ", grid.size(), " constraint sets");
  if (!(options.sd_start >= 0.0) || !(options.sd_end >= 0.0) || !std::isfinite(options.sd_start) ||
      !std::isfinite(options.sd_end))
    fail("time-optimal parameterization: boundary speeds must be finite and >= 0, got start ", options.sd_start,
         " and end ", options.sd_end);
  return ReachabilitySolver(s, grid, options).solve();
}

std::vector<double> gridTimes(const std::vector<double>& s, const std::vector<double>& x) {
  std::vector<double> t(s.size(), 0.0);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double v = std::sqrt(x[i]) + std::sqrt(x[i + 1]);
    t[i + 1] = v > 0.0 ? t[i] + 2.0 * (s[i + 1] - s[i]) / v : kInf;
  }
  return t;
}

}  // namespace planner::timing
