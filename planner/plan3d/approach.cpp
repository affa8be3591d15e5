#include "planner/plan3d/approach.hpp"

#include <algorithm>
#include <iterator>

#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/reach_motion.hpp"

namespace planner::plan3d {

namespace {
constexpr double kRetreatJump = 0.5;  // rad: a retreat farther than this in joint space is refused
}  // namespace

// Where the hand backs off a grasp to, best first: along the grasp frame's -z by the approach
// distance, or by half of it where the arm cannot reach that far (at the edge of its workspace);
// failing that, straight up off the object, or level towards the arm's base; then out sideways
// along the face it holds as it leaves it, or up and away from the base (`slides`: a hand
// between the object and the body has no room to back off, and towards the base takes the
// forearm into the torso); last, a quarter of the distance back or half of it up (a grasp at
// the edge of the arm's reach, deep in a box, that the arm can leave by no more). These last
// and the slides must end clear of the object. Each with the arm as its IK tracks it there,
// then its other postures (a person's elbow moved round), nearest first.
std::vector<Approaches::Retreat> Approaches::retreats(int m, const Eigen::VectorXd& q) const {
  const Manipulator& man = s_.problem.cell->manipulator(m);
  const WorkcellArm& a = s_.problem.cell->arms[static_cast<std::size_t>(man.arm)];
  const Eigen::Isometry3d X_BE = linkPose(*a.model, s_.kin[static_cast<std::size_t>(man.arm)], q, man.link);
  const double d = s_.problem.settings.approach;
  const Eigen::Vector3d up_B = a.X_WB.linear().transpose() * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d home_B = -X_BE.translation();
  home_B -= home_B.dot(up_B) * up_B;
  if (home_B.norm() > 1e-9) home_B.normalize();
  const Eigen::Matrix3d R = X_BE.linear();
  const Eigen::Vector3d back = -0.5 * d * R.col(2);
  const Eigen::Vector3d moves[] = {-d * R.col(2),          back,          d * up_B,      d * home_B,
                                   0.5 * d * (up_B + home_B), d * R.col(0) + back, -d * R.col(0) + back,
                                   d * R.col(1) + back,    -d * R.col(1) + back, 0.7 * d * (up_B - home_B),
                                   -0.25 * d * R.col(2),   0.5 * d * up_B};
  constexpr std::size_t kFirstSlide = 5;
  const auto away = [&](const Eigen::VectorXd& x) { return (x - q).cwiseAbs().maxCoeff(); };
  std::vector<Retreat> out;
  for (std::size_t i = 0; i < std::size(moves); ++i) {
    Eigen::Isometry3d target = X_BE;
    target.translation() += moves[i];
    const IkResult r = man.ik->track(target, q);
    if (!r.ok()) continue;
    Eigen::VectorXd first = q;
    copyJoints(man.joints, r.q, first);
    std::vector<Eigen::VectorXd> postures = man.ik->alternatives(target, first);
    std::stable_sort(postures.begin(), postures.end(),
                     [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { return away(x) < away(y); });
    postures.insert(postures.begin(), std::move(first));
    for (Eigen::VectorXd& p : postures)
      if (away(p) <= kRetreatJump) out.push_back({std::move(p), i >= kFirstSlide});
  }
  return out;
}

// Whether the hands' straight motion a -> b (joint space) is free, at the fine step.
bool Approaches::straightFree(const SystemConfig& a, const SystemConfig& b, const std::vector<int>& hands) {
  if (hands.empty()) return true;
  const TransitTask t = transitTaskBetween(*s_.problem.cell, a, b);
  if (t.moving.empty()) return true;
  s_.transit.bind(t, hands);
  const Eigen::VectorXd from = s_.transit.stacked(a.arms), to = s_.transit.stacked(b.arms);
  return s_.transit.free(to) && s_.transit.fineFree(from, to);
}

// Whether the hands that move from a to b are clear of everything at b, the object too (a
// retreat ends off what it let go).
bool Approaches::endsClear(const SystemConfig& a, const SystemConfig& b) {
  const TransitTask t = transitTaskBetween(*s_.problem.cell, a, b);
  if (t.moving.empty()) return true;
  s_.transit.bind(t);
  return s_.transit.free(s_.transit.stacked(b.arms));
}

// The fingers of the figures' hands among `hands` straightened (to zero, or their nearest
// limit) in q; false when none of them has fingers.
bool Approaches::openFingers(const std::vector<int>& hands, SystemConfig& q) const {
  bool any = false;
  for (int m : hands) {
    const Manipulator& man = s_.problem.cell->manipulator(m);
    const WorkcellArm& arm = s_.problem.cell->arms[static_cast<std::size_t>(man.arm)];
    if (!arm.posture) continue;
    Eigen::VectorXd& x = q.arms[static_cast<std::size_t>(man.arm)];
    for (int j : fingerJoints(*s_.problem.cell, man)) {
      x[j] = std::clamp(0.0, arm.model->lowerLimits()[j], arm.model->upperLimits()[j]);
      any = true;
    }
  }
  return any;
}

// Every hand of `hands` backed off its grasp in q, each to the first of its retreats() that it
// moves to straight without a collision (a slide ending clear of the object); false when a hand
// has none.
bool Approaches::backOff(const std::vector<int>& hands, SystemConfig& q) {
  for (int m : hands) {
    const auto a = static_cast<std::size_t>(s_.problem.cell->manipulator(m).arm);
    bool done = false;
    for (Retreat& r : retreats(m, q.arms[a])) {
      SystemConfig to = q;
      to.arms[a] = std::move(r.q);
      if (!straightFree(q, to, {m}) || (r.slides && !endsClear(q, to))) continue;
      q = std::move(to);
      done = true;
      break;
    }
    if (!done) return false;
  }
  return true;
}

// from -> to with the object still: releasing arms back off their grasps along the grasp
// frame's -z, the moving arms go by the transit planner, grasping arms come in along +z.
std::optional<Approaches::Way> Approaches::connect(const SystemConfig& from, const SystemConfig& to,
                                                     const std::vector<int>& releasing,
                                                     const std::vector<int>& grasping) {
  SystemConfig from_pre = from, to_pre = to;
  if (!backOff(releasing, from_pre)) return s_.failure = "no retreat from a grasp", std::nullopt;
  if (!backOff(grasping, to_pre)) return s_.failure = "no approach to a grasp", std::nullopt;
  // A person's hand opens as it lets go and comes in open to take hold, where the fingers have
  // room to (else they keep their shape).
  SystemConfig from_open = from_pre, to_open = to_pre;
  const bool opens = openFingers(releasing, from_open), open_in = openFingers(grasping, to_open);
  if (opens && straightFree(from, from_open, releasing))
    from_pre = std::move(from_open);
  else if (!straightFree(from, from_pre, releasing))
    return s_.failure = "a retreat collides", std::nullopt;
  if (open_in && straightFree(to_open, to, grasping))
    to_pre = std::move(to_open);
  else if (!straightFree(to_pre, to, grasping))
    return s_.failure = "an approach collides", std::nullopt;
  const TransitTask task = transitTaskBetween(*s_.problem.cell, from_pre, to_pre);
  Way out;
  out.configs = {from};
  if (!releasing.empty()) out.configs.push_back(from_pre), out.rests.push_back(1);  // the hands pause, clear of the object
  if (auto reach = task.moving.empty() ? std::nullopt : reaches_.humanReach(task, from_pre, to_pre, {!releasing.empty(), !grasping.empty()})) {
    out.configs.insert(out.configs.end(), reach->begin() + 1, reach->end());
  } else if (!task.moving.empty()) {
    auto way = s_.transit.plan(task, s_.rng, s_.stop);
    if (!way) return s_.failure = "no transit path", std::nullopt;
    if (auto one_way = reaches_.fewerTurns(task, *way)) way = std::move(one_way);
    std::vector<SystemConfig> configs{from_pre};
    for (std::size_t i = 1; i < way->size(); ++i) {
      SystemConfig q = from_pre;
      s_.transit.unstack((*way)[i], q.arms);
      configs.push_back(std::move(q));
    }
    // Smoothed (its corners cut) where that turns no joint back more often.
    if (auto smooth = reaches_.smoothed(task, configs);
        smooth && mostReversals(*s_.problem.cell, *smooth) <= std::max(1, mostReversals(*s_.problem.cell, configs)))
      configs = std::move(*smooth);
    if (auto steady = reaches_.steadied(task, configs)) configs = std::move(*steady);
    out.configs.insert(out.configs.end(), configs.begin() + 1, configs.end());
  }
  if (!grasping.empty()) {
    const int before = static_cast<int>(out.configs.size()) - 1;  // to_pre: the hands pause before they take hold
    if (before > 0 && (out.rests.empty() || out.rests.back() < before)) out.rests.push_back(before);
    out.configs.push_back(to);
  }
  out.configs.back() = to;
  return out;
}
}  // namespace planner::plan3d
