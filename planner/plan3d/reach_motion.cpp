#include "planner/plan3d/reach_motion.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "planner/model/kinematics.hpp"

namespace planner::plan3d {

namespace {

constexpr double kTurnedBy = 0.6;  // of the way, where a reaching hand has its final orientation
constexpr double kRiseBack = 0.1;  // m a rising hand also draws back towards the shoulder

// A figure's hand that moves between a and b: its manipulator, arm, the two frame poses and its
// finger joints.
struct MovingHand {
  int m = -1, arm = -1;
  Eigen::Isometry3d from, to;
  std::vector<int> fingers;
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
                   linkPose(*arm.model, data, qb, man.link), fingerJoints(cell, man)});
  }
  return out;
}

}  // namespace

std::vector<int> fingerJoints(const Workcell& cell, const Manipulator& man) {
  const KinematicModel& model = *cell.arms[static_cast<std::size_t>(man.arm)].model;
  int hand = man.link;  // the link the frame is fixed to
  while (model.link(hand).parent_joint >= 0 && model.joint(model.link(hand).parent_joint).q_index < 0)
    hand = model.link(hand).parent_link;
  std::vector<int> out;
  for (int j = 0; j < model.numJoints(); ++j) {
    const Joint& joint = model.joint(j);
    if (joint.q_index < 0 || joint.isMimic() || joint.child_link == hand) continue;
    if (model.isAncestorOrSelf(hand, joint.child_link) && !model.isAncestorOrSelf(joint.child_link, man.link))
      out.push_back(joint.q_index);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// Where the first joint of manipulator `man` is at q (world).
Eigen::Vector3d firstJoint(const Workcell& cell, const Manipulator& man, const SystemConfig& q) {
  const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(man.arm)];
  const KinematicModel& model = *arm.model;
  KinematicData data(model);
  forwardKinematics(model, data, q.arms[static_cast<std::size_t>(man.arm)], arm.X_WB);
  const int first = *std::min_element(man.joints.begin(), man.joints.end());
  for (int j = 0; j < model.numJoints(); ++j)
    if (model.joint(j).q_index == first) return data.origin_W[static_cast<std::size_t>(j)];
  return arm.X_WB.translation();
}

// The hand's pose at s along its way: the position on the arc (a quadratic Bezier curve) through
// the chord's midpoint raised by `lift` (0: the straight line); the orientation by slerp, turned
// ahead of the position (done by kTurnedBy of the way, smoothly), as a hand shapes itself to the
// grasp before it arrives.
Eigen::Isometry3d between(const Eigen::Isometry3d& x, const Eigen::Isometry3d& y, double s, double lift) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double u = std::min(1.0, s / kTurnedBy), turn = u * u * (3 - 2 * u);
  X.linear() = Eigen::Quaterniond(x.linear()).slerp(turn, Eigen::Quaterniond(y.linear())).toRotationMatrix();
  const Eigen::Vector3d c = 0.5 * (x.translation() + y.translation()) + Eigen::Vector3d(0, 0, 2 * lift);
  X.translation() = (1 - s) * (1 - s) * x.translation() + 2 * s * (1 - s) * c + s * s * y.translation();
  return X;
}

}  // namespace

std::optional<std::vector<SystemConfig>> straightReach(const Workcell& cell, const SystemConfig& a, const SystemConfig& b,
                                                       double lift, double step, double tolerance, FingerPhase open) {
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
      const double closed = 1.0 - std::sin(M_PI * (open.from + s * (open.to - open.from)));
      for (int j : h.fingers) arm[j] *= closed;
    }
    out.push_back(std::move(q));
  }
  // Spread the difference between where tracking ended and b's own solution along the way.
  for (const auto& h : hands) {
    const auto arm = static_cast<std::size_t>(h.arm);
    const Eigen::VectorXd drift = b.arms[arm] - out.back().arms[arm];
    if (drift.cwiseAbs().maxCoeff() > tolerance) return std::nullopt;
    const KinematicModel& model = *cell.arms[arm].model;
    const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
    for (int k = 1; k <= n; ++k) {
      Eigen::VectorXd& q = out[static_cast<std::size_t>(k)].arms[arm];
      q = (q + (static_cast<double>(k) / n) * drift).cwiseMax(lower).cwiseMin(upper);  // IK ends at limits
    }
  }
  out.back() = b;
  return out;
}

namespace {

// q with every moving hand of `hands` at its pose `at(h)`, the arm solved by IK tracking from q.
std::optional<SystemConfig> handsAt(const Workcell& cell, const std::vector<MovingHand>& hands, SystemConfig q,
                                    const std::function<Eigen::Isometry3d(const MovingHand&)>& at) {
  for (const auto& h : hands) {
    const Manipulator& man = cell.manipulators[static_cast<std::size_t>(h.m)];
    auto& arm = q.arms[static_cast<std::size_t>(h.arm)];
    const IkResult r = man.ik->track(at(h), arm);
    if (!r.ok()) return std::nullopt;
    copyJoints(man.joints, r.q, arm);
  }
  return q;
}

}  // namespace

std::optional<std::vector<SystemConfig>> riseAndReach(const Workcell& cell, const SystemConfig& a, const SystemConfig& b,
                                                      double rise, double standoff, double step) {
  const std::vector<MovingHand> hands = movingHands(cell, a, b);
  if (hands.empty()) return std::nullopt;
  const bool a_lower = hands.front().from.translation().z() <= hands.front().to.translation().z();
  // Up, and back towards the arm's first joint (the shoulder: out from under a table's edge).
  auto up = [&](const MovingHand& h) {
    Eigen::Isometry3d X = a_lower ? h.from : h.to;
    Eigen::Vector3d back = firstJoint(cell, cell.manipulators[static_cast<std::size_t>(h.m)], a_lower ? a : b) - X.translation();
    back.z() = 0.0;
    if (back.norm() > 1e-9) X.translation() += kRiseBack * back.normalized();
    X.translation().z() += rise;
    return X;
  };
  // The upper end drawn back along its frame's -z (the way a grasp is approached).
  auto off = [&](const MovingHand& h) {
    Eigen::Isometry3d X = a_lower ? h.to : h.from;
    X.translation() -= standoff * X.linear().col(2);
    return X;
  };
  const auto low = handsAt(cell, hands, a_lower ? a : b, up);
  const auto high = standoff > 0 ? handsAt(cell, hands, a_lower ? b : a, off) : std::optional<SystemConfig>(a_lower ? b : a);
  if (!low || !high) return std::nullopt;
  std::vector<SystemConfig> way{a};
  const std::vector<const SystemConfig*> stops =
      a_lower ? std::vector<const SystemConfig*>{&*low, &*high, &b} : std::vector<const SystemConfig*>{&*high, &*low, &b};
  // Reaching up, the fingers open as the hand leaves and close as it arrives; a hand going back
  // down to rest keeps them as they are.
  const FingerPhase phases[] = {{0.0, 0.5}, {0.5, 0.5}, {0.5, 1.0}};
  for (std::size_t k = 0; k < stops.size(); ++k) {
    if (k == 1 && standoff <= 0) continue;
    const FingerPhase phase =
        !a_lower ? FingerPhase{0.0, 0.0} : standoff > 0 ? phases[k] : (k == 0 ? phases[0] : phases[2]);
    auto leg = straightReach(cell, way.back(), *stops[k], 0.0, step, 1e9, phase);
    if (!leg) return std::nullopt;
    way.insert(way.end(), leg->begin() + 1, leg->end());
  }
  return way;
}

std::vector<std::vector<SystemConfig>> humanReaches(const Workcell& cell, const SystemConfig& a, const SystemConfig& b) {
  std::vector<std::vector<SystemConfig>> out;
  for (double lift : {0.0, 0.06, 0.12})
    if (auto r = straightReach(cell, a, b, lift)) out.push_back(std::move(*r));
  for (double standoff : {0.0, 0.1})
    for (double rise : {0.1, 0.2})
      if (auto r = riseAndReach(cell, a, b, rise, standoff)) out.push_back(std::move(*r));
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

HumanMotionSummary summarizeHumanMotion(const Workcell& cell, const ManipulationPath& path) {
  HumanMotionSummary out;
  std::vector<double> ratios;
  for (const auto& seg : path.segments)
    for (const auto& h : measureHands(cell, seg.configs)) {
      ++out.motions;
      ratios.push_back(h.ratio());
      out.straight += h.ratio() <= 1.3 ? 1 : 0;
      out.steady += h.reversals <= 1 ? 1 : 0;
      out.worst_ratio = std::max(out.worst_ratio, h.ratio());
      out.worst_reversals = std::max(out.worst_reversals, h.reversals);
    }
  if (!ratios.empty()) {
    std::sort(ratios.begin(), ratios.end());
    out.median_ratio = ratios[ratios.size() / 2];
  }
  return out;
}

}  // namespace planner::plan3d
