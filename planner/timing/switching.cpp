#include "planner/timing/switching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/core/error.hpp"
#include "planner/timing/timing.hpp"

namespace planner::timing {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The interval [lo, hi] of u allowed at x by a piece of rows (empty if lo > hi).
void allowed(const Rows& rows, double x, double& lo, double& hi) {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double base = rows.b[k] * x + rows.c[k];
    const double a = rows.a[k];
    const double scale = 1e-12 * (std::abs(base) + (std::isfinite(rows.hi[k]) ? std::abs(rows.hi[k]) : 0.0) +
                                  (std::isfinite(rows.lo[k]) ? std::abs(rows.lo[k]) : 0.0));
    if (a == 0.0) {
      if (base < rows.lo[k] - scale || base > rows.hi[k] + scale) {
        lo = kInf;
        hi = -kInf;
      }
      continue;
    }
    double l = (rows.lo[k] - scale - base) / a, h = (rows.hi[k] + scale - base) / a;
    if (a < 0) std::swap(l, h);
    lo = std::max(lo, l);
    hi = std::min(hi, h);
  }
}

struct Phase {
  const std::vector<GridConstraints>& g;
  // Largest and smallest path acceleration at (k, x); false if x is above the limit curve.
  bool range(std::size_t k, double x, double& lo, double& hi) const {
    const GridConstraints& c = g[k];
    double L = -kInf, H = kInf;
    allowed(c.common, x, L, H);
    if (c.alternatives.empty()) {
      lo = L;
      hi = H;
      return L <= H;
    }
    lo = kInf;
    hi = -kInf;
    for (const Rows& alt : c.alternatives) {
      double l = L, h = H;
      allowed(alt, x, l, h);
      if (l <= h) {
        lo = std::min(lo, l);
        hi = std::max(hi, h);
      }
    }
    return lo <= hi;
  }
};

}  // namespace

SwitchingProfile solveSwitchingPoints(const PathDynamics& d, const TimingLimits& limits, const SwitchingOptions& o) {
  const int M = o.steps;
  if (M < 2) fail("switching-point integration: needs at least 2 steps, got ", M);
  const std::vector<double> s = uniformGrid(d.begin(), d.end(), M);
  const double h = s[1] - s[0];
  std::vector<GridConstraints> g(s.size());
  PathPoint p;
  const auto rows = constraintRowsFor(d, limits);
  const auto scratch = d.makeScratch();
  for (std::size_t k = 0; k < s.size(); ++k) {
    d.evaluate(s[k], p, *scratch);
    buildConstraints(rows, d, p, g[k]);
  }
  // The limit curve: the largest x with some feasible u, by bisection on the feasibility of the
  // u interval (not by the other solver's LP, so that the two stay independent).
  const Phase ph{g};
  SwitchingProfile out;
  out.s = s;
  out.mvc.assign(s.size(), 0.0);
  const double x_cap = 1e8;
  for (std::size_t k = 0; k < s.size(); ++k) {
    double lo, hi;
    if (!ph.range(k, 0.0, lo, hi)) fail("switching-point integration: no feasible acceleration at rest at s = ", s[k]);
    if (ph.range(k, x_cap, lo, hi)) {
      out.mvc[k] = x_cap;
      continue;
    }
    double a = 0.0, b = x_cap;
    for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
      const double m = 0.5 * (a + b);
      (ph.range(k, m, lo, hi) ? a : b) = m;
    }
    out.mvc[k] = a;
  }
  const std::size_t last = s.size() - 1;
  const double x_start = o.sd_start * o.sd_start, x_end = o.sd_end * o.sd_end;
  if (x_start > out.mvc[0] * (1 + 1e-9)) fail("switching-point integration: the start speed is above the limit curve");
  if (x_end > out.mvc[last] * (1 + 1e-9)) fail("switching-point integration: the end speed is above the limit curve");

  // One Heun step forward (dir = +1, largest u) or backward (dir = -1, smallest u) from k.
  // Returns false when the curve leaves the admissible region (above the limit curve).
  auto step = [&](std::size_t k, double x, int dir, double& next) {
    double lo, hi;
    if (!ph.range(k, x, lo, hi)) return false;
    const double u0 = dir > 0 ? hi : lo;
    const std::size_t k1 = dir > 0 ? k + 1 : k - 1;
    const double pred = std::max(0.0, x + dir * 2.0 * h * u0);
    double lo1, hi1;
    if (!ph.range(k1, pred, lo1, hi1)) {
      // The predictor left the region: a first-order step, then check.
      next = pred;
      return ph.range(k1, next, lo1, hi1);
    }
    const double u1 = dir > 0 ? hi1 : lo1;
    next = std::max(0.0, x + dir * h * (u0 + u1));
    return ph.range(k1, next, lo1, hi1);
  };

  // The final deceleration curve, backward from the end.
  std::vector<double> profile(s.size(), kInf);
  profile[last] = x_end;
  std::size_t k = last;
  while (k > 0) {
    double next;
    if (!step(k, profile[k], -1, next)) break;
    profile[k - 1] = std::min(next, out.mvc[k - 1]);
    --k;
    if (next > out.mvc[k]) break;
  }
  const std::size_t final_reach = k;  // profile is the final curve from here to the end

  // Forward acceleration from the start; at the limit curve, find the next switching point,
  // integrate backward from it until it meets the forward curve, and go on from it.
  std::vector<double> fwd(s.size(), kInf);
  fwd[0] = x_start;
  std::size_t i = 0;
  while (true) {
    bool hit = false;
    while (i < last) {
      if (i >= final_reach && fwd[i] >= profile[i]) break;  // met the final curve
      double next;
      if (!step(i, fwd[i], +1, next) || next > out.mvc[i + 1]) {
        hit = true;
        break;
      }
      fwd[i + 1] = next;
      ++i;
    }
    if (!hit) break;
    // Switching point: a point on the limit curve from which the curve can be left both
    // backward at the smallest and forward at the largest acceleration.
    std::size_t sw = i + 1;
    const int look = 3;
    for (; sw < last; ++sw) {
      const double xs = out.mvc[sw] * (1.0 - 1e-7);
      bool ok = true;
      double x = xs, n;
      for (int j = 0; j < look && sw >= static_cast<std::size_t>(j + 1) && ok; ++j) {
        ok = step(sw - static_cast<std::size_t>(j), x, -1, n) &&
             n <= out.mvc[sw - static_cast<std::size_t>(j) - 1] * (1.0 + 1e-7);
        x = n;
      }
      x = xs;
      for (int j = 0; j < look && sw + static_cast<std::size_t>(j) < last && ok; ++j) {
        ok = step(sw + static_cast<std::size_t>(j), x, +1, n) &&
             n <= out.mvc[sw + static_cast<std::size_t>(j) + 1] * (1.0 + 1e-7);
        x = n;
      }
      if (ok) break;
    }
    if (sw >= last) {
      // No tangent point: take the next local minimum of the limit curve (a singular point,
      // where an inertia coefficient vanishes and the limit curve has a corner).
      for (sw = i + 1; sw < last; ++sw)
        if (out.mvc[sw] <= out.mvc[sw - 1] && out.mvc[sw] <= out.mvc[sw + 1]) break;
    }
    if (sw >= last) fail("switching-point integration: no switching point after s = ", s[i]);
    out.switches.push_back(static_cast<int>(sw));
    // Backward from the switching point until it meets the forward curve.
    std::vector<double> back(s.size(), kInf);
    back[sw] = out.mvc[sw] * (1.0 - 1e-7);
    std::size_t b = sw;
    while (b > 0 && (fwd[b] == kInf || back[b] < fwd[b])) {
      double n;
      if (!step(b, back[b], -1, n)) n = out.mvc[b - 1];  // on the limit curve: follow it
      back[b - 1] = std::min(n, out.mvc[b - 1]);
      --b;
    }
    if (fwd[b] == kInf)
      fail("switching-point integration: the curve back from s = ", s[sw], " does not meet the forward curve");
    for (std::size_t j = b; j <= sw; ++j) fwd[j] = std::min(fwd[j] == kInf ? back[j] : fwd[j], back[j]);
    i = sw;
    fwd[i] = back[sw];
  }
  for (std::size_t j = 0; j <= last; ++j) {
    double v = std::min(fwd[j], profile[j]);
    if (v == kInf) fail("switching-point integration: the profile is not defined at s = ", s[j]);
    out.x.push_back(std::max(0.0, v));
  }
  const std::vector<double> t = gridTimes(s, out.x);
  for (std::size_t j = 0; j < last; ++j)
    if (!std::isfinite(t[j + 1])) fail("switching-point integration: the profile stops at s = ", s[j]);
  out.time = t.back();
  return out;
}

}  // namespace planner::timing
