#include "planner/plan3d/carry_certifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace planner::plan3d {

namespace {

// Of each arm, the joints whose value changes somewhere along `configs`.
std::vector<std::vector<int>> movingJoints(const std::vector<SystemConfig>& configs) {
  std::vector<std::vector<int>> out(configs[0].arms.size());
  for (std::size_t a = 0; a < out.size(); ++a) {
    const Eigen::VectorXd& q0 = configs[0].arms[a];
    for (Eigen::Index i = 0; i < q0.size(); ++i)
      for (const SystemConfig& c : configs)
        if (c.arms[a][i] != q0[i]) {
          out[a].push_back(static_cast<int>(i));
          break;
        }
  }
  return out;
}

}  // namespace

// The pairs the certifier left out of the motion a -> b (a graze), by samples `step` apart: the
// object alone against the obstacles where only its pairs with them are left out, else the
// whole motion by the validator's checker.
bool CarryCertifier::leftOutFree(CollisionContext& context, const SystemConfig& a, const SystemConfig& b,
                                 const ContactAllowance& touching, double step) {
  const std::vector<BodyPair> left = certifier_.leftOut();
  if (left.empty()) return true;
  ++sampled_;
  const CollisionWorld& world = checker_.world();
  const bool object_only = std::all_of(left.begin(), left.end(), [&](const BodyPair& p) {
    return p.first == world.objectBody() && world.body(p.second).kind == BodyKind::Obstacle;
  });
  if (!object_only) return !context.checkSegment(a, b, step, touching).collision;
  const int steps = std::max(1, static_cast<int>(std::ceil(maxStep(a, b) / step)));
  for (int k = 0; k <= steps; ++k)
    if (!checker_.objectFree(interpolatePose(a.object, b.object, static_cast<double>(k) / steps), touching)) return false;
  return true;
}

CarryCertifier::CarryCertifier(const CollisionWorldPtr& world) : checker_(world), certifier_(checker_, kGiveUp) {}

bool CarryCertifier::free(CollisionContext& context, const std::vector<SystemConfig>& configs,
                          const Allowance& allowed, double step) {
  if (configs.empty()) return true;
  if (context.check(configs[0], allowed(configs[0], configs[0])).collision) return false;
  if (configs.size() < 2) return true;
  const std::vector<std::vector<int>> joints = movingJoints(configs);
  std::vector<MovingArm> arms;
  std::vector<LinkPoses> fixed(joints.size());
  int width = 0;
  for (std::size_t a = 0; a < joints.size(); ++a) {
    if (joints[a].empty()) {
      checker_.armPoses(static_cast<int>(a), configs[0].arms[a], fixed[a]);
      continue;
    }
    arms.push_back({static_cast<int>(a), joints[a], width, configs[0].arms[a], {}});
    width += static_cast<int>(joints[a].size());
  }
  const auto stacked = [&](const SystemConfig& c) {
    Eigen::VectorXd x(width);
    for (const MovingArm& m : arms)
      for (std::size_t j = 0; j < m.joints.size(); ++j)
        x[m.offset + static_cast<int>(j)] = c.arms[static_cast<std::size_t>(m.arm)][m.joints[j]];
    return x;
  };
  const bool object = checker_.world().objectBody() >= 0;
  if (object)
    certifier_.bindMovingObject(arms, fixed);
  else
    certifier_.bind(arms, fixed, nullptr);
  Eigen::VectorXd from = stacked(configs[0]);
  for (std::size_t i = 1; i < configs.size(); ++i) {
    Eigen::VectorXd to = stacked(configs[i]);
    const ContactAllowance touching = allowed(configs[i - 1], configs[i]);
    const bool certified = object ? certifier_.free(from, to, {configs[i - 1].object, configs[i].object, touching})
                                  : certifier_.free(from, to);
    if (!certified) {  // at the floor (never seen): the validator's samples decide
      ++sampled_;
      if (context.checkSegment(configs[i - 1], configs[i], step, touching).collision) return false;
    } else if (!leftOutFree(context, configs[i - 1], configs[i], touching, step)) {
      return false;
    }
    from = std::move(to);
  }
  return true;
}

}  // namespace planner::plan3d
