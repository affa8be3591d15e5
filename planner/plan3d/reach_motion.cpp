#include "planner/plan3d/reach_motion.hpp"

#include <algorithm>
#include <cmath>

#include "planner/model/kinematics.hpp"

namespace planner::plan3d {

namespace {

// A figure's hand that moves between a and b: its manipulator, arm and the two frame poses.
struct MovingHand {
  int m = -1, arm = -1;
  Eigen::Isometry3d from, to;
};

std::vector<MovingHand> movingHands(const Workcell& cell, const SystemConfig& a, const SystemConfig& b) {
  std::vector<MovingHand> out;
  for (std::size_t m = 0; m < cell.manipulators.size(); ++m) {
    const Manipulator& man = cell.manipulators[m];
    const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(man.arm)];
    if (!arm.posture) continue;
    const auto& qa = a.arms[static_cast<std::size_t>(man.arm)];
    const auto& qb = b.arms[static_cast<std::size_t>(man.arm)];
    bool moves = false;
    for (int j : man.joints) moves = moves || std::abs(qa[j] - qb[j]) > 1e-12;
    if (!moves) continue;
    KinematicData data(*arm.model);
    out.push_back({static_cast<int>(m), man.arm, linkPose(*arm.model, data, qa, man.link),
                   linkPose(*arm.model, data, qb, man.link)});
  }
  return out;
}

// The hand's pose at s along its way: the orientation by slerp, the position on the arc (a
// quadratic Bezier curve) through the chord's midpoint raised by `lift` (0: the straight line).
Eigen::Isometry3d between(const Eigen::Isometry3d& x, const Eigen::Isometry3d& y, double s, double lift) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(x.linear()).slerp(s, Eigen::Quaterniond(y.linear())).toRotationMatrix();
  const Eigen::Vector3d c = 0.5 * (x.translation() + y.translation()) + Eigen::Vector3d(0, 0, 2 * lift);
  X.translation() = (1 - s) * (1 - s) * x.translation() + 2 * s * (1 - s) * c + s * s * y.translation();
  return X;
}

}  // namespace

std::optional<std::vector<SystemConfig>> straightReach(const Workcell& cell, const SystemConfig& a, const SystemConfig& b,
                                                       double lift, double step, double tolerance) {
  const std::vector<MovingHand> hands = movingHands(cell, a, b);
  if (hands.empty()) return std::nullopt;
  double longest = 0.0;
  for (const auto& h : hands) longest = std::max(longest, (h.to.translation() - h.from.translation()).norm());
  const int n = std::max(2, static_cast<int>(std::ceil(longest / step)));
  std::vector<SystemConfig> out{a};
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    SystemConfig q = b;
    for (std::size_t arm = 0; arm < q.arms.size(); ++arm) q.arms[arm] = (1 - s) * a.arms[arm] + s * b.arms[arm];
    for (const auto& h : hands) {
      const Manipulator& man = cell.manipulators[static_cast<std::size_t>(h.m)];
      Eigen::VectorXd& arm = q.arms[static_cast<std::size_t>(h.arm)];
      Eigen::VectorXd seed = arm;  // the body as interpolated, the hand's joints from the step before
      copyJoints(man.joints, out.back().arms[static_cast<std::size_t>(h.arm)], seed);
      const IkResult r = man.ik->track(between(h.from, h.to, s, lift), seed);
      if (!r.ok()) return std::nullopt;
      copyJoints(man.joints, r.q, arm);
    }
    out.push_back(std::move(q));
  }
  // Spread the difference between where tracking ended and b's own solution along the way.
  for (const auto& h : hands) {
    const auto arm = static_cast<std::size_t>(h.arm);
    const Eigen::VectorXd drift = b.arms[arm] - out.back().arms[arm];
    if (drift.cwiseAbs().maxCoeff() > tolerance) return std::nullopt;
    for (int k = 1; k <= n; ++k) out[static_cast<std::size_t>(k)].arms[arm] += (static_cast<double>(k) / n) * drift;
  }
  out.back() = b;
  return out;
}

std::vector<HandMotionMeasure> measureHands(const Workcell& cell, const std::vector<SystemConfig>& configs) {
  std::vector<HandMotionMeasure> out;
  if (configs.size() < 2) return out;
  for (std::size_t m = 0; m < cell.manipulators.size(); ++m) {
    const Manipulator& man = cell.manipulators[m];
    const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(man.arm)];
    if (!arm.posture) continue;
    KinematicData data(*arm.model);
    HandMotionMeasure h;
    h.manipulator = static_cast<int>(m);
    std::vector<Eigen::Vector3d> p;
    for (const auto& q : configs) p.push_back(linkPose(*arm.model, data, q.arms[static_cast<std::size_t>(man.arm)], man.link).translation());
    for (std::size_t i = 1; i < p.size(); ++i) h.length += (p[i] - p[i - 1]).norm();
    h.distance = (p.back() - p.front()).norm();
    if (h.length < 0.02) continue;
    for (int j : man.joints) {
      int sign = 0, reversals = 0;
      double since = 0.0;  // motion in the present direction, to ignore jitter under 0.5 deg
      for (std::size_t i = 1; i < configs.size(); ++i) {
        const double d = configs[i].arms[static_cast<std::size_t>(man.arm)][j] - configs[i - 1].arms[static_cast<std::size_t>(man.arm)][j];
        if (std::abs(d) < 1e-12) continue;
        const int s = d > 0 ? 1 : -1;
        if (sign != 0 && s != sign) {
          if (since > 0.5 * M_PI / 180) ++reversals;
          since = 0.0;
        }
        sign = s;
        since += std::abs(d);
      }
      h.reversals = std::max(h.reversals, reversals);
    }
    out.push_back(h);
  }
  return out;
}

}  // namespace planner::plan3d
