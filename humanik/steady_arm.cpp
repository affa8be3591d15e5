#include "humanik/steady_arm.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "planner/core/joint_reversals.hpp"

namespace humanik {
namespace {

// A block of pooled values (weighted): its mean and its least-squares error about the mean.
struct Block {
  double weight = 0.0, sum = 0.0, sum_sq = 0.0;  // of w, w v, w v^2
  std::size_t count = 0;
  double mean() const { return sum / weight; }
  double error() const { return std::max(0.0, sum_sq - sum * sum / weight); }
};

// The non-decreasing fit of values[0, n) (pool-adjacent-violators, weighted by `w`); errors[k]
// (when given): the least-squares error of the fit of the first k + 1 values alone.
std::vector<Block> rising(const std::vector<double>& values, const std::vector<double>& w, std::size_t n,
                          std::vector<double>* errors = nullptr) {
  std::vector<Block> blocks;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    blocks.push_back({w[i], w[i] * values[i], w[i] * values[i] * values[i], 1});
    while (blocks.size() > 1 && blocks[blocks.size() - 2].mean() > blocks.back().mean()) {
      Block& a = blocks[blocks.size() - 2];
      const Block& b = blocks.back();
      total -= a.error() + b.error();
      a.weight += b.weight, a.sum += b.sum, a.sum_sq += b.sum_sq, a.count += b.count;
      total += a.error();
      blocks.pop_back();
    }
    if (errors) errors->push_back(total);
  }
  return blocks;
}

std::vector<double> expanded(const std::vector<Block>& blocks) {
  std::vector<double> out;
  for (const Block& b : blocks) out.insert(out.end(), b.count, b.mean());
  return out;
}

// The fit of sign * values that rises over [0, split) and falls over [split, n), and its error.
std::pair<double, std::size_t> bestSplit(const std::vector<double>& v, const std::vector<double>& w) {
  const std::size_t n = v.size();
  std::vector<double> up, down;  // errors of the rising prefixes, of the falling suffixes (reversed)
  rising(v, w, n, &up);
  rising(std::vector<double>(v.rbegin(), v.rend()), std::vector<double>(w.rbegin(), w.rend()), n, &down);
  std::pair<double, std::size_t> best{down[n - 1], 0};
  for (std::size_t split = 1; split <= n; ++split) {
    const double e = up[split - 1] + (split < n ? down[n - 1 - split] : 0.0);
    if (e < best.first) best = {e, split};
  }
  return best;
}

std::vector<double> riseThenFall(const std::vector<double>& v, const std::vector<double>& w, std::size_t split) {
  std::vector<double> out = expanded(rising(v, w, split));
  std::vector<double> tail(v.rbegin(), v.rend() - static_cast<std::ptrdiff_t>(split));
  std::vector<double> tail_w(w.rbegin(), w.rend() - static_cast<std::ptrdiff_t>(split));
  std::vector<double> fall = expanded(rising(tail, tail_w, tail.size()));
  out.insert(out.end(), fall.rbegin(), fall.rend());
  return out;
}

constexpr double kEndWeight = 1e6;  // the ends of a path are kept: the fit passes through them

bool keeps(const std::vector<bool>& kept, std::size_t i) {
  return i < kept.size() && kept[i];
}

Eigen::Vector3d palmOf(const ArmIk& ik, const ArmAngles& q) {
  return (ik.chain().handPose(q) * ik.X_HT()).translation();
}

}  // namespace

std::vector<double> nearestOneTurn(const std::vector<double>& values, const std::vector<bool>& kept) {
  const std::size_t n = values.size();
  if (n < 3) return values;
  std::vector<double> w(n, 1.0);
  w.front() = w.back() = kEndWeight;
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (keeps(kept, i)) w[i] = kEndWeight;
  std::vector<double> negated;
  for (double v : values) negated.push_back(-v);
  const auto peak = bestSplit(values, w), valley = bestSplit(negated, w);
  if (peak.first <= valley.first) return riseThenFall(values, w, peak.second);
  std::vector<double> out = riseThenFall(negated, w, valley.second);
  for (double& v : out) v = -v;
  return out;
}

namespace {

constexpr int kPalmIterations = 20;    // Gauss-Newton steps back onto the palm's point
constexpr int kNearIterations = 60;    // steps along the constraint towards the wanted posture
constexpr double kPalmTolerance = 1e-6;  // m
constexpr double kMaxStep = 0.2;         // rad: the longest step along the constraint
constexpr double kSmallestStep = 1e-7;   // rad: a shorter one ends the search

// The Jacobian of the target frame's origin (shoulder frame) in the seven angles (central
// differences).
Eigen::Matrix<double, 3, 7> palmJacobian(const ArmIk& ik, const ArmAngles& q) {
  constexpr double h = 1e-6;
  Eigen::Matrix<double, 3, 7> J;
  for (int k = 0; k < 7; ++k) {
    ArmAngles a = q, b = q;
    a[k] += h, b[k] -= h;
    J.col(k) = (palmOf(ik, a) - palmOf(ik, b)) / (2 * h);
  }
  return J;
}

// The step from q towards the posture nearest `wanted` (weights w) that keeps the palm where it
// is to first order (J: the palm's Jacobian): the weighted projection of wanted - q onto the
// constraint's tangent space, the joints kept within their limits (each that the step would take
// past one is fixed at it, the others solved again: an active set).
ArmAngles tangentStep(const ArmChain& chain, const Eigen::Matrix<double, 3, 7>& J, const ArmAngles& q,
                      const ArmAngles& wanted, const ArmAngles& w) {
  Eigen::Matrix<double, 7, 1> free = Eigen::Matrix<double, 7, 1>::Ones();
  ArmAngles fixed = ArmAngles::Zero();  // the fixed joints' steps
  ArmAngles delta = ArmAngles::Zero();
  for (int pass = 0; pass < 7; ++pass) {
    const Eigen::Matrix<double, 7, 1> inv = free.cwiseQuotient(w);  // W^-1 with the fixed joints out
    const ArmAngles d = (wanted - q).cwiseProduct(free);
    const Eigen::Vector3d rest = -J * fixed;
    const Eigen::Matrix3d A = J * inv.asDiagonal() * J.transpose() + 1e-12 * Eigen::Matrix3d::Identity();
    delta = fixed + d + inv.asDiagonal() * J.transpose() * A.ldlt().solve(rest - J * d);
    bool fixing = false;
    for (int k = 0; k < 7; ++k) {
      if (free[k] == 0.0) continue;
      const double to = std::clamp(q[k] + delta[k], chain.lower[k], chain.upper[k]);
      if (to != q[k] + delta[k]) free[k] = 0.0, fixed[k] = to - q[k], fixing = true;
    }
    if (!fixing) break;
  }
  return delta;
}

// q moved onto the palm's point by damped Gauss-Newton steps (the least joint motion), kept within
// the limits; whether it comes within kPalmTolerance.
bool ontoPalm(const ArmIk& ik, const Eigen::Vector3d& palm, ArmAngles& q) {
  const ArmChain& chain = ik.chain();
  for (int it = 0; it < kPalmIterations; ++it) {
    const Eigen::Vector3d e = palm - palmOf(ik, q);
    if (e.norm() < 0.01 * kPalmTolerance) return true;
    const Eigen::Matrix<double, 3, 7> J = palmJacobian(ik, q);
    const Eigen::Matrix3d A = J * J.transpose() + 1e-10 * Eigen::Matrix3d::Identity();
    q = (q + J.transpose() * A.ldlt().solve(e)).cwiseMax(chain.lower).cwiseMin(chain.upper);
  }
  return (palm - palmOf(ik, q)).norm() < kPalmTolerance;
}

}  // namespace

std::optional<ArmAngles> nearestWithPalm(const ArmIk& ik, const Eigen::Vector3d& palm, const ArmAngles& wanted,
                                         const ArmAngles& weight, ArmAngles q) {
  const ArmChain& chain = ik.chain();
  if (!ontoPalm(ik, palm, q)) return std::nullopt;
  auto distance = [&](const ArmAngles& a) { return (a - wanted).cwiseAbs2().dot(weight); };
  double cap = kMaxStep;
  for (int it = 0; it < kNearIterations && cap > kSmallestStep; ++it) {
    ArmAngles step = tangentStep(chain, palmJacobian(ik, q), q, wanted, weight);
    if (step.norm() < kSmallestStep) break;
    if (step.norm() > cap) step *= cap / step.norm();
    ArmAngles next = (q + step).cwiseMax(chain.lower).cwiseMin(chain.upper);
    if (!ontoPalm(ik, palm, next) || distance(next) >= distance(q)) {
      cap *= 0.5;  // too long a step for the constraint's curvature
      continue;
    }
    q = next;
  }
  return q;
}

namespace {

constexpr double kSteadyWeight = 10.0;  // how much more a joint being steadied counts than the others
constexpr double kSteadyStep = 0.2;     // rad: a steadied path may step this far between postures

std::vector<double> jointValues(const std::vector<ArmAngles>& q, int k) {
  std::vector<double> values;
  for (const ArmAngles& a : q) values.push_back(a[k]);
  return values;
}

bool turnsBackTwice(const std::vector<ArmAngles>& q, int k) {
  return planner::jointReversals(jointValues(q, k)) > 1;
}

// The postures `q` want, their joints that turn back more than once (weighted kSteadyWeight)
// replaced by nearestOneTurn (through the `kept` postures); false when none does.
bool steadyTargets(const std::vector<ArmAngles>& q, const std::vector<bool>& kept, std::vector<ArmAngles>& wanted,
                   ArmAngles& weight) {
  wanted = q;
  bool any = false;
  for (int k = 0; k < 7; ++k) {
    const std::vector<double> values = jointValues(q, k);
    if (planner::jointReversals(values) <= 1) continue;
    any = true;
    weight[k] = kSteadyWeight;
    const std::vector<double> target = nearestOneTurn(values, kept);
    for (std::size_t i = 0; i < q.size(); ++i) wanted[i][k] = target[i];
  }
  return any;
}

// The postures with the palms at `palms` (the ends and the `kept` ones as in q) nearest the
// straight line in joint space between q's ends, at the palm's path length t along the way; with
// `ends_kept`, nearest q + sin(pi t) (line - q) instead: the line in the middle, q's own postures
// towards the ends (where the hand is near what it leaves or takes, turned as planned).
std::optional<std::vector<ArmAngles>> jointLine(const ArmIk& ik, const std::vector<Eigen::Vector3d>& palms,
                                                const std::vector<ArmAngles>& q, const std::vector<bool>& kept,
                                                bool ends_kept) {
  const std::size_t n = q.size();
  std::vector<double> length{0.0};
  for (std::size_t i = 1; i < n; ++i) length.push_back(length.back() + (palms[i] - palms[i - 1]).norm());
  if (length.back() <= 0.0) return std::nullopt;
  std::vector<ArmAngles> out = q;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (keeps(kept, i)) continue;
    const double t = length[i] / length.back();
    ArmAngles wanted = q.front() + t * (q.back() - q.front());
    if (ends_kept) wanted = q[i] + std::sin(M_PI * t) * (wanted - q[i]);
    const auto posture = nearestWithPalm(ik, palms[i], wanted, ArmAngles::Ones(), out[i - 1]);
    if (!posture) return std::nullopt;
    out[i] = *posture;
  }
  return out;
}

double largestStep(const std::vector<ArmAngles>& path) {
  double most = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) most = std::max(most, (path[i] - path[i - 1]).cwiseAbs().maxCoeff());
  return most;
}

constexpr int kKeptBlend = 20;        // postures over which the pull towards a kept one fades
constexpr double kKeptWeight = 30.0;   // that pull's weight beside a kept posture

// How near posture i lies to a kept one (the ends do not count): 1 beside it, fading as a cosine
// to 0 at kKeptBlend postures away.
double keptNearness(const std::vector<bool>& kept, std::size_t i) {
  int nearest = kKeptBlend;
  for (int d = 1; d < kKeptBlend && nearest == kKeptBlend; ++d)
    for (const std::ptrdiff_t j : {static_cast<std::ptrdiff_t>(i) - d, static_cast<std::ptrdiff_t>(i) + d})
      if (j > 0 && j + 1 < static_cast<std::ptrdiff_t>(kept.size()) && kept[static_cast<std::size_t>(j)]) nearest = d;
  return 0.5 * (1.0 + std::cos(M_PI * (nearest - 1) / (kKeptBlend - 1)));
}

// Up to `rounds` of re-solving `out` (but its `kept` postures) for steadyTargets; the path once no
// joint turns back more than once, unless a joint then steps more than `largest` between postures
// (the arm jumped to another way of holding the palm there). Beside kept postures every joint is
// pulled towards `ref`'s (keptNearness), so that the path meets them without a jump.
std::optional<std::vector<ArmAngles>> steadied(const ArmIk& ik, const std::vector<Eigen::Vector3d>& palms,
                                               const std::vector<ArmAngles>& ref, std::vector<ArmAngles> out,
                                               const std::vector<bool>& kept, int rounds, double largest) {
  std::vector<ArmAngles> wanted;
  ArmAngles weight = ArmAngles::Ones();
  for (int round = 0;; ++round) {
    if (!steadyTargets(out, kept, wanted, weight)) return largestStep(out) <= largest ? std::optional(out) : std::nullopt;
    if (round == rounds) return std::nullopt;
    const std::vector<ArmAngles> was = out;
    for (std::size_t i = 1; i + 1 < out.size(); ++i) {
      if (keeps(kept, i)) continue;
      ArmAngles want = wanted[i], w = weight;
      if (const double a = keptNearness(kept, i); a > 0.0)
        want += a * (ref[i] - want), w += a * (ArmAngles::Constant(kKeptWeight) - w);
      // From the posture before, as solved now, moved as it moved: the arm stays on its way.
      const ArmAngles start = (out[i - 1] + was[i] - was[i - 1]).cwiseMax(ik.chain().lower).cwiseMin(ik.chain().upper);
      const auto posture = nearestWithPalm(ik, palms[i], want, w, start);
      if (!posture) return std::nullopt;
      out[i] = *posture;
    }
  }
}

}  // namespace

std::optional<std::vector<ArmAngles>> steadyArm(const ArmIk& ik, const std::vector<ArmAngles>& q,
                                                const std::vector<bool>& kept, int rounds) {
  if (q.size() < 3) return std::nullopt;
  bool unsteady = false;
  for (int k = 0; k < 7 && !unsteady; ++k) unsteady = turnsBackTwice(q, k);
  if (!unsteady) return std::nullopt;
  std::vector<Eigen::Vector3d> palms;
  for (const ArmAngles& a : q) palms.push_back(palmOf(ik, a));
  // No joint steps farther between postures than it did, or than kSteadyStep.
  const double largest = std::max(largestStep(q), kSteadyStep);
  if (auto near = steadied(ik, palms, q, q, kept, rounds, largest)) return near;
  for (bool ends_kept : {true, false})
    if (const auto line = jointLine(ik, palms, q, kept, ends_kept))
      if (auto steady = steadied(ik, palms, q, *line, kept, rounds, largest)) return steady;
  return std::nullopt;
}

}  // namespace humanik
