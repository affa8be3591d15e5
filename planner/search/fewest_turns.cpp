#include "planner/search/fewest_turns.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "planner/core/joint_reversals.hpp"
#include "planner/search/shortcut.hpp"

namespace planner {

int legTurns(const std::vector<Eigen::VectorXd>& points) {
  int most = 0;
  if (points.size() < 3) return most;
  std::vector<double> values;
  for (Eigen::Index j = 0; j < points.front().size(); ++j) {
    values.clear();
    for (const auto& p : points) values.push_back(p[j]);
    most = std::max(most, jointReversals(values));
  }
  return most;
}

namespace {

// Points of the path in the order they come along it: its waypoints strictly between its ends
// (unless it has more than `samples` of them: a dense path), and `samples` points evenly along
// its joint length; then each of those kept within the box of the ends' joint values.
std::vector<Eigen::VectorXd> viaCandidates(const std::vector<Eigen::VectorXd>& path, int samples) {
  std::vector<std::pair<double, Eigen::VectorXd>> along;
  std::vector<double> at{0.0};
  for (std::size_t i = 1; i < path.size(); ++i) at.push_back(at.back() + (path[i] - path[i - 1]).norm());
  if (path.size() <= static_cast<std::size_t>(samples) + 2)
    for (std::size_t i = 1; i + 1 < path.size(); ++i) along.emplace_back(at[i], path[i]);
  const double total = at.back();
  std::size_t leg = 1;
  for (int k = 1; k <= samples && total > 0; ++k) {
    const double s = total * k / (samples + 1);
    while (leg + 1 < path.size() && at[leg] < s) ++leg;
    const double span = at[leg] - at[leg - 1];
    const double t = span > 0 ? (s - at[leg - 1]) / span : 0.0;
    along.emplace_back(s, path[leg - 1] + t * (path[leg] - path[leg - 1]));
  }
  std::stable_sort(along.begin(), along.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // Each also kept within the box of the ends' joint values: on legs through such points every
  // joint goes one way from end to end.
  const Eigen::VectorXd lo = path.front().cwiseMin(path.back()), hi = path.front().cwiseMax(path.back());
  std::vector<Eigen::VectorXd> out;
  for (auto& p : along) out.push_back(std::move(p.second));
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i)
    if (Eigen::VectorXd c = out[i].cwiseMax(lo).cwiseMin(hi); (c - out[i]).norm() > 1e-9) out.push_back(std::move(c));
  return out;
}

// The staged points between the ends: for each depth d, the joints at depth d or more gone all
// the way and those above it half or not at all, and the other way round.
std::vector<Eigen::VectorXd> stagedPoints(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<int>& depth) {
  std::vector<Eigen::VectorXd> out;
  if (depth.size() != static_cast<std::size_t>(a.size())) return out;
  std::vector<int> levels(depth.begin(), depth.end());
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  for (std::size_t l = 1; l < levels.size(); ++l)
    for (const bool distal_first : {true, false})
      for (const double other : {0.0, 0.5}) {
        Eigen::VectorXd v = a;
        for (Eigen::Index j = 0; j < a.size(); ++j) {
          const bool first = (depth[static_cast<std::size_t>(j)] >= levels[l]) == distal_first;
          v[j] = a[j] + (first ? 1.0 : other) * (b[j] - a[j]);
        }
        out.push_back(std::move(v));
      }
  return out;
}

// Joint j's values along `path` (its waypoints at the fractions `at` of its joint length) with
// none or one turn: with `turn` 0, straight from end to end; else monotone from the start to the
// value at waypoint `turn` and from there to the goal, each leg following the old values where
// they lie on its way (from its front, or from its back with `from_back`) and held where not.
void straighten(std::vector<Eigen::VectorXd>& path, const std::vector<double>& at, Eigen::Index j, std::size_t turn,
                bool from_back) {
  const std::size_t last = path.size() - 1;
  if (turn == 0 || turn >= last) {
    const double a = path.front()[j], b = path.back()[j];
    for (std::size_t i = 1; i < last; ++i) path[i][j] = a + at[i] * (b - a);
    return;
  }
  auto monotone = [&](std::size_t i0, std::size_t i1) {
    const double u = path[i0][j], v = path[i1][j], lo = std::min(u, v), hi = std::max(u, v);
    const bool up = v >= u;
    if (!from_back) {
      double run = u;
      for (std::size_t i = i0 + 1; i < i1; ++i) {
        run = up ? std::max(run, path[i][j]) : std::min(run, path[i][j]);
        path[i][j] = std::clamp(run, lo, hi);
      }
    } else {
      double run = v;
      for (std::size_t i = i1 - 1; i > i0; --i) {
        run = up ? std::min(run, path[i][j]) : std::max(run, path[i][j]);
        path[i][j] = std::clamp(run, lo, hi);
      }
    }
  };
  monotone(0, turn);
  monotone(turn, last);
}

// Where joint j may turn on a path made of its values: 0 (not at all), then the waypoints where
// its values turn, farthest off its straight line from end to end first.
std::vector<std::size_t> turningPoints(const std::vector<Eigen::VectorXd>& path, Eigen::Index j) {
  const std::size_t last = path.size() - 1;
  const double a = path.front()[j], b = path.back()[j];
  std::vector<std::pair<double, std::size_t>> extremes;
  for (std::size_t i = 1; i < last; ++i) {
    const double before = path[i][j] - path[i - 1][j], after = path[i + 1][j] - path[i][j];
    if (before * after < 0) extremes.emplace_back(-std::abs(path[i][j] - (a + (b - a) * double(i) / last)), i);
  }
  std::stable_sort(extremes.begin(), extremes.end());
  std::vector<std::size_t> out{0};
  for (const auto& e : extremes) out.push_back(e.second);
  return out;
}

double jointLength(const std::vector<Eigen::VectorXd>& points) {
  double l = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) l += (points[i] - points[i - 1]).norm();
  return l;
}

// `path` with legs of a like length to straighten joints along: thinned to kPoints points where
// their legs stay free (a dense reach), then each leg longer than kLeg cut into equal pieces.
std::vector<Eigen::VectorXd> evenLegs(std::vector<Eigen::VectorXd> path, const StraightFree& free) {
  constexpr double kLeg = 0.3;         // rad
  constexpr std::size_t kPoints = 32;
  if (path.size() > kPoints) {
    std::vector<Eigen::VectorXd> thin;
    for (std::size_t k = 0; k < kPoints; ++k) thin.push_back(path[k * (path.size() - 1) / (kPoints - 1)]);
    bool thin_free = true;
    for (std::size_t i = 1; i < thin.size() && thin_free; ++i) thin_free = free(thin[i - 1], thin[i]);
    if (thin_free) path = std::move(thin);
  }
  std::vector<Eigen::VectorXd> out{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((path[i] - path[i - 1]).norm() / kLeg)));
    for (int k = 1; k <= pieces; ++k) out.push_back(path[i - 1] + (path[i] - path[i - 1]) * (double(k) / pieces));
  }
  return out;
}

// The joints of `path` that turn back more than once, each with the most turns first: its values
// made straight from end to end (straighten), else with one turn, where every leg of the path
// stays free; each change kept before the next joint. The path (fewer waypoints where the legs
// allow, shortcutPath) when then no joint turns back more than once; nothing otherwise.
std::optional<std::vector<Eigen::VectorXd>> straightenedJoints(std::vector<Eigen::VectorXd> path, const StraightFree& free,
                                                               const std::vector<int>& depth) {
  constexpr int kStraightenChecks = 1000;  // legs checked at most
  path = evenLegs(std::move(path), free);
  std::vector<double> at{0.0};
  for (std::size_t i = 1; i < path.size(); ++i) at.push_back(at.back() + (path[i] - path[i - 1]).norm());
  if (at.back() <= 0.0) return std::nullopt;
  for (double& s : at) s /= at.back();
  auto turnsOf = [&](Eigen::Index j) {
    std::vector<double> x;
    for (const auto& p : path) x.push_back(p[j]);
    return jointReversals(x);
  };
  std::vector<std::pair<int, Eigen::Index>> wandering;
  for (Eigen::Index j = 0; j < path.front().size(); ++j)
    if (const int t = turnsOf(j); t > 1)
      wandering.emplace_back(depth.size() == static_cast<std::size_t>(path.front().size()) ? depth[static_cast<std::size_t>(j)] : -t, j);
  std::stable_sort(wandering.begin(), wandering.end());
  // The legs of `candidate` that differ from `path`'s, free (within the budget of checks).
  int checks = 0;
  auto freeWhereMoved = [&](const std::vector<Eigen::VectorXd>& old, const std::vector<Eigen::VectorXd>& candidate) {
    for (std::size_t i = 1; i < candidate.size(); ++i)
      if (candidate[i - 1] != old[i - 1] || candidate[i] != old[i])
        if (++checks > kStraightenChecks || !free(candidate[i - 1], candidate[i])) return false;
    return true;
  };
  for (int pass = 0; pass < 3; ++pass) {
    bool changed = false;
    for (const auto& [t, j] : wandering) {
      if (turnsOf(j) <= 1) continue;
      bool done = false;
      for (std::size_t turn : turningPoints(path, j))
        for (const bool from_back : {false, true}) {
          if (done || (turn == 0 && from_back)) continue;
          std::vector<Eigen::VectorXd> candidate = path;
          straighten(candidate, at, j, turn, from_back);
          if (freeWhereMoved(path, candidate)) {
            path = std::move(candidate);
            changed = done = true;
          }
        }
    }
    if (!changed) break;
  }
  if (legTurns(path) > 1) return std::nullopt;
  shortcutPath(path, free);
  return path;
}

}  // namespace

std::optional<std::vector<Eigen::VectorXd>> fewestTurns(const std::vector<Eigen::VectorXd>& path,
                                                        const StraightFree& free, const std::vector<int>& depth,
                                                        int samples) {
  if (path.size() < 2) return std::nullopt;
  const Eigen::VectorXd &a = path.front(), &b = path.back();
  std::vector<Eigen::VectorXd> vias = viaCandidates(path, samples);
  for (Eigen::VectorXd& v : stagedPoints(a, b, depth)) vias.push_back(std::move(v));
  // One via: the shortest whose two legs are free.
  std::vector<std::size_t> order(vias.size());
  std::vector<double> length(vias.size());
  for (std::size_t i = 0; i < vias.size(); ++i) order[i] = i, length[i] = jointLength({a, vias[i], b});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return length[x] < length[y]; });
  constexpr std::size_t kVias = 60;  // one-via paths tried at most, shortest first
  for (std::size_t k = 0; k < order.size() && k < kVias; ++k)
    if (const std::size_t i = order[k]; free(a, vias[i]) && free(vias[i], b)) return std::vector<Eigen::VectorXd>{a, vias[i], b};
  return straightenedJoints(path, free, depth);
}

}  // namespace planner
