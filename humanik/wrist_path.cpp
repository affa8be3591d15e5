#include "humanik/wrist_path.hpp"

#include <algorithm>
#include <cmath>

namespace humanik {
namespace {

constexpr double kStillMove = 0.01, kStillTurn = 2.0 * M_PI / 180;  // m, rad: a hand at rest

double turnBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

bool atRest(const std::vector<Eigen::Isometry3d>& X_SH) {
  for (const Eigen::Isometry3d& X : X_SH)
    if ((X.translation() - X_SH.front().translation()).norm() > kStillMove || turnBetween(X_SH.front(), X) > kStillTurn)
      return false;
  return true;
}

constexpr double kSwivelStep = 1.0 * M_PI / 180, kSwivelGive = 10.0 * M_PI / 180;  // rad
constexpr int kPalmPasses = 12;  // fixed-point passes of palmKept (each shrinks the gap about threefold)

// The posture for hand pose X_SH with the elbow at `swivel`, else the nearest swivel within
// kSwivelGive that keeps the joints inside their limits (a wrist turned otherwise may push a
// joint just past its limit at the swivel it had).
std::optional<ArmAngles> nearSwivel(const ArmIk& ik, const Eigen::Isometry3d& X_SH, double swivel, const ArmAngles& near) {
  const ArmSolution at = ik.solveAtSwivel(X_SH, swivel, &near);
  if (at.ok()) return at.q;
  std::vector<double> swivels;
  for (double d = kSwivelStep; d <= kSwivelGive + 1e-9; d += kSwivelStep) swivels.push_back(swivel - d), swivels.push_back(swivel + d);
  for (const auto& posture : ik.posturesAt(X_SH, swivels, &near))
    if (posture) return posture;
  return std::nullopt;
}

// The posture with the target frame at X_ST's position and the wrist joints of `wanted` (the
// shoulder and elbow solved for them, the elbow at `swivel`): the hand turned as wanted's wrist
// turns it, solved, and again, until the wrist joints are within `tolerance` of wanted's.
std::optional<ArmAngles> palmKept(const ArmIk& ik, const Eigen::Isometry3d& X_ST, ArmAngles wanted, double swivel,
                                  double tolerance) {
  for (int pass = 0; pass < kPalmPasses; ++pass) {
    Eigen::Isometry3d X_SH = ik.chain().handPose(wanted);  // the turn of wanted's wrist
    X_SH.translation() = X_ST.translation() - X_SH.linear() * ik.X_HT().translation();
    const auto s = nearSwivel(ik, X_SH, swivel, wanted);
    if (!s) return std::nullopt;
    if ((s->tail<3>() - wanted.tail<3>()).cwiseAbs().maxCoeff() < tolerance) return *s;
    wanted.head<4>() = s->head<4>();
  }
  return std::nullopt;
}

// The one-way sequence nearest `values` (least squares: pool-adjacent-violators) going from the
// first value towards the last, kept between the two, the ends exact.
std::vector<double> nearestSteady(const std::vector<double>& values) {
  const double sign = values.back() >= values.front() ? 1.0 : -1.0;
  std::vector<double> mean;
  std::vector<std::size_t> count;
  for (double v : values) {
    mean.push_back(sign * v), count.push_back(1);
    while (mean.size() > 1 && mean[mean.size() - 2] > mean.back()) {  // pool the violating pair
      const std::size_t n = count.back() + count[count.size() - 2];
      const double m = (mean.back() * count.back() + mean[mean.size() - 2] * count[count.size() - 2]) / n;
      mean.pop_back(), count.pop_back();
      mean.back() = m, count.back() = n;
    }
  }
  std::vector<double> out;
  const double lo = std::min(values.front(), values.back()), hi = std::max(values.front(), values.back());
  for (std::size_t b = 0; b < mean.size(); ++b)
    for (std::size_t k = 0; k < count[b]; ++k) out.push_back(std::clamp(sign * mean[b], lo, hi));
  out.front() = values.front();
  out.back() = values.back();
  return out;
}

}  // namespace

bool steady(const std::vector<double>& values, double tolerance) {
  if (values.size() < 3) return true;
  const double way = values.back() - values.front();
  if (std::abs(way) <= tolerance)  // no way to go: it stays near the first
    return std::all_of(values.begin(), values.end(), [&](double v) { return std::abs(v - values.front()) <= tolerance; });
  const double sign = way > 0 ? 1.0 : -1.0;
  double reached = values.front();  // the furthest along the way so far
  for (double v : values) {
    if (sign * (reached - v) > tolerance) return false;
    if (sign * (v - reached) > 0) reached = v;
  }
  return true;
}

std::optional<std::vector<ArmAngles>> steadyWrist(const ArmIk& ik, const std::vector<ArmAngles>& q, double tolerance) {
  if (q.size() < 3) return std::nullopt;
  std::vector<Eigen::Isometry3d> X_SH;
  for (const ArmAngles& a : q) X_SH.push_back(ik.chain().handPose(a));
  if (atRest(X_SH)) return std::nullopt;
  std::vector<int> turning;  // the wrist joints that go back, and where they go instead
  std::vector<std::vector<double>> target(7);
  for (int k = kFirstWristJoint; k < 7; ++k) {
    std::vector<double> values;
    for (const ArmAngles& a : q) values.push_back(a[k]);
    if (steady(values, tolerance)) continue;
    turning.push_back(k);
    target[static_cast<std::size_t>(k)] = nearestSteady(values);
  }
  if (turning.empty()) return std::nullopt;
  std::vector<ArmAngles> out = q;
  for (std::size_t i = 1; i + 1 < q.size(); ++i) {
    ArmAngles wanted = q[i];
    for (int k : turning) wanted[k] = target[static_cast<std::size_t>(k)][i];
    const auto posture = palmKept(ik, X_SH[i] * ik.X_HT(), wanted, ik.swivelOf(q[i]), 0.1 * tolerance);
    if (!posture) return std::nullopt;
    out[i] = *posture;
  }
  return out;
}

}  // namespace humanik
