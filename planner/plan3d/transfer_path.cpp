#include "planner/plan3d/transfer_path.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "planner/core/format.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/redundancy.hpp"
#include "planner/search/shortcut.hpp"

namespace planner::plan3d {

namespace {
constexpr double kLongestTurn = 0.75 * M_PI;  // rad: a mounted object's longest straight turn
}  // namespace

// What g's working hands may touch: the object.
ContactAllowance Transfers::holdingContacts(const GraspAssignment& g) const {
  ContactAllowance allowed;
  for (const auto& w : g.working) {
    const ContactAllowance h = s_.problem.cell->handContacts(s_.eval.checker().world(), w.manipulator);
    allowed.insert(allowed.end(), h.begin(), h.end());
  }
  return allowed;
}

// `hands` (holdingContacts) and, on the motion a -> b, the object on its support where it rests.
ContactAllowance Transfers::carryContacts(ContactAllowance hands, const SystemConfig& a, const SystemConfig& b) const {
  for (const auto* q : {&a, &b})
    if (const int s = s_.eval.supportAt(q->object); s >= 0) hands.emplace_back(s_.eval.checker().world().objectBody(), s);
  return hands;
}

// Every motion of a transfer path or a slide free as the validator will check it (carryContacts),
// certified rather than sampled (CarryCertifier).
bool Transfers::motionsFree(const GraspAssignment& g, const std::vector<SystemConfig>& configs) {
  const ContactAllowance hands = holdingContacts(g);
  return s_.carry.free(
      *s_.context, configs, [&](const SystemConfig& a, const SystemConfig& b) { return carryContacts(hands, a, b); },
      TransitPlanner::kFineStep);
}

namespace {
bool sameConfig(const SystemConfig& a, const SystemConfig& b) {
  if (a.object.matrix() != b.object.matrix()) return false;
  for (std::size_t k = 0; k < a.arms.size(); ++k)
    if (a.arms[k] != b.arms[k]) return false;
  return true;
}
}  // namespace

// Of a transfer `configs` made from `planned` (free, the same length), the motion that collides
// as motionsFree checks it, as the index of its end; nothing when none does. Only what differs
// from `planned` is checked: the configurations that changed first, then the motions to and
// from them, each from the ends inwards (an object turned otherwise collides mostly near where
// it leaves or arrives).
std::optional<std::size_t> Transfers::changedCollision(const GraspAssignment& g,
                                                         const std::vector<SystemConfig>& configs,
                                                         const std::vector<SystemConfig>& planned) {
  const std::size_t n = configs.size();
  const ContactAllowance hands = holdingContacts(g);
  std::vector<bool> changed(n);
  for (std::size_t i = 0; i < n; ++i) changed[i] = !sameConfig(configs[i], planned[i]);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = k % 2 == 0 ? k / 2 : n - 1 - k / 2;  // 0, n-1, 1, n-2, ...
    if (changed[i] && s_.context->check(configs[i], carryContacts(hands, configs[i], configs[i])).collision)
      return std::max<std::size_t>(i, 1);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const std::size_t i = k % 2 == 0 ? 1 + k / 2 : n - 1 - k / 2;  // 1, n-1, 2, n-2, ...
    if ((changed[i - 1] || changed[i]) &&
        s_.context->checkSegment(configs[i - 1], configs[i], TransitPlanner::kFineStep,
                               carryContacts(hands, configs[i - 1], configs[i]))
            .collision)
      return i;
  }
  return std::nullopt;
}

// The earliest node k >= limit from which g carries the object along the path to node t.
std::size_t Transfers::carryBack(int g, std::size_t t, std::size_t limit) {
  ObjectCheck later(path_[t].X_WO);
  std::size_t k = t;
  while (k > limit && !s_.stop.stop()) {
    ObjectCheck earlier(path_[k - 1].X_WO);
    if (!s_.eval.carries(earlier, later, g)) break;
    later = std::move(earlier);
    --k;
  }
  return k;
}

// The steps a transfer's straight object motion a -> b is sampled at: half grid steps. Its
// shortcuts are checked at the same steps (checked coarser, they cut corners the samples then
// find blocked).
int Transfers::transferSteps(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const {
  return objectSteps(a, b, 0.5 * s_.problem.settings.positionStep(), 0.5 * s_.problem.settings.rotationStep());
}

// The working manipulators' arm configurations once g has carried the object along the straight
// motion a -> b, starting from `from` (the same, at a; without it, from the IK's own answers at
// a), checked at transferSteps; nothing where g does not carry it so. Each sample's arms are
// tracked from the last sample's, as the transfer will move them: a redundant arm's IK answer
// at b depends on where it came from.
std::optional<Transfers::Holds> Transfers::carriedFrom(int g, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                                       const Holds* from) {
  // A mounted object's straight motion is the shorter turn: a shortcut over half a turn or more
  // would turn it back the other way.
  if (s_.problem.cell->object.mount.mounted() && Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() > kLongestTurn)
    return std::nullopt;
  // The object alone first, between the samples too: a shortcut that grazes an obstacle's edge
  // between two free samples fails the fine check of the whole motion later.
  if (!s_.eval.sweptFree(a, b)) return std::nullopt;
  const GraspAssignment& holding = s_.assignment(g);
  const auto& working = holding.working;
  const int n = transferSteps(a, b);
  ObjectCheck prev(a);
  if (from)
    for (std::size_t w = 0; w < working.size(); ++w) s_.eval.place(prev, working[w], (*from)[w]);
  for (int k = 1; k <= n; ++k) {
    ObjectCheck next(interpolatePose(a, b, static_cast<double>(k) / n));
    if (!s_.eval.carries(prev, next, g)) return std::nullopt;
    prev = std::move(next);
  }
  Holds out;  // the arms as they hold there (an elbow moved round where the IK's answer collides)
  for (const auto& w : working) out.push_back(s_.eval.arm(prev, s_.problem.cell->manipulator(w.manipulator).arm, holding).q);
  return out;
}

// carriedFrom's arguments as a key (its answer depends on them alone).
std::vector<double> Transfers::carryKey(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Holds* from) {
  std::vector<double> key(a.data(), a.data() + 16);
  key.insert(key.end(), b.data(), b.data() + 16);
  key.push_back(from ? 1.0 : 0.0);
  if (from)
    for (const Eigen::VectorXd& q : *from) key.insert(key.end(), q.data(), q.data() + q.size());
  return key;
}

// The working manipulators' arm configurations in `q`.
Transfers::Holds Transfers::holdsOf(int g, const SystemConfig& q) const {
  Holds out;
  for (const auto& w : s_.assignment(g).working)
    out.push_back(q.arms[static_cast<std::size_t>(s_.problem.cell->manipulator(w.manipulator).arm)]);
  return out;
}

// The transfer path of one layer: its object configurations, shortcut where g carries the object
// straight (appendix B's smoothing), then sampled at half grid steps with g's arms at every one.
std::optional<std::vector<SystemConfig>> Transfers::transfer(int g, std::size_t from, std::size_t to,
                                                               const SystemConfig& at) {
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = from; i <= to; ++i) poses.push_back(path_[i].X_WO);
  // Appendix B's smoothing, each shortcut checked from the arms where the path so far brings
  // them, not from wherever the IK would put them at the shortcut's start; where a step of the
  // path itself does not check from there (the object search checked it from the IK's answers),
  // the rest of that pass is checked from the IK's answers, as the search did.
  // A pass re-tracks the steps the last pass tracked; from the same arms they end the same.
  std::map<std::vector<double>, std::optional<Holds>> tracked;
  shortcutPathFrom(poses, std::optional<Holds>(holdsOf(g, at)),
                   [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Holds* from) {
                     std::vector<double> key = carryKey(a, b, from);
                     if (auto it = tracked.find(key); it != tracked.end()) return it->second;
                     return tracked.emplace(std::move(key), carriedFrom(g, a, b, from)).first->second;
                   });
  std::vector<SystemConfig> out{at};
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const int n = transferSteps(poses[i - 1], poses[i]);
    for (int k = 1; k <= n; ++k) {
      const SystemConfig prev = out.back();
      auto q = s_.configOf(g, interpolatePose(poses[i - 1], poses[i], static_cast<double>(k) / n), prev, &prev);
      if (!q) return s_.failure = "IK fails along a transfer path", std::nullopt;
      for (std::size_t m = 0; m < q->arms.size(); ++m) {
        Eigen::Index j = 0;
        const double jump = (q->arms[m] - prev.arms[m]).cwiseAbs().maxCoeff(&j);
        if (jump > s_.problem.settings.arm_step) {
          const WorkcellArm& arm = s_.problem.cell->arms[m];
          return s_.failure = "an arm jumps along a transfer path (" + arm.name + "'s " +
                              arm.model->jointOfQ(static_cast<int>(j)).name + " by " +
                              formatNumber(jump * 180 / M_PI, 3) + " deg in one step)",
                 std::nullopt;
        }
      }
      out.push_back(std::move(*q));
    }
  }
  const GraspAssignment& holding = s_.assignment(g);
  auto free = freeMotion(*s_.problem.cell, s_.problem.settings.arm_step, std::move(out), HandTurns::kKept, [&](const auto& w) { return motionsFree(holding, w); });
  if (!free) return s_.failure = "a transfer motion collides between its configurations", std::nullopt;
  if (auto steady = steadiedCarry(holding, *free)) return steady;
  return free;
}

namespace {
constexpr int kCarryTries = 3;     // steadied carries tried, each keeping more of the planned one
constexpr std::size_t kKeptMargin = 3;  // configurations kept beyond one that collided

// `kept` marked from the motion that ends at configuration `hit` (less kKeptMargin) to the end
// of the path nearer it.
void keepTowardsEnd(std::vector<bool>& kept, std::size_t hit) {
  const std::size_t n = kept.size();
  if (2 * hit >= n)
    std::fill(kept.begin() + static_cast<std::ptrdiff_t>(hit > kKeptMargin + 1 ? hit - 1 - kKeptMargin : 0), kept.end(), true);
  else
    std::fill(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(std::min(n, hit + kKeptMargin + 1)), true);
}
}  // namespace

// A transfer `way` of one hand alone (no other holds the object) whose arm turns a joint back more
// than once, with that arm steadied (steadyJoints: the palm's path kept, its turn free between the
// ends) and the object turned with the hand, if that leaves no joint of a figure's hand turning
// back more than once and is free at the fine step. Where the steadied carry collides (the object
// turned into what it passes near its start or end), the configurations from there to that end
// are kept as planned and it is steadied again. Nothing otherwise, or for more hands.
std::optional<std::vector<SystemConfig>> Transfers::steadiedCarry(const GraspAssignment& g,
                                                                    const std::vector<SystemConfig>& way) {
  const Workcell& cell = *s_.problem.cell;
  if (g.working.size() != 1 || mostReversals(cell, way) <= 1) return std::nullopt;
  const int m = g.working.front().manipulator, location = g.working.front().location;
  const Manipulator& man = cell.manipulator(m);
  const auto a = static_cast<std::size_t>(man.arm);
  std::vector<bool> kept(way.size(), false);
  for (int attempt = 0; attempt < kCarryTries; ++attempt) {
    std::vector<SystemConfig> steady = way;
    const std::vector<int> changed = steadyJoints(cell, steady, s_.problem.settings.arm_step, kept);
    if (std::find(changed.begin(), changed.end(), m) == changed.end()) return std::nullopt;
    for (std::size_t i = 1; i + 1 < steady.size(); ++i)
      steady[i].object = cell.heldObject(m, location, linkPose(*cell.arms[a].model, s_.kin[a], steady[i].arms[a], man.link));
    if (mostReversals(cell, steady) > 1) return std::nullopt;
    const std::optional<std::size_t> hit = changedCollision(g, steady, way);
    if (!hit) return steady;
    keepTowardsEnd(kept, *hit);
  }
  return std::nullopt;
}
}  // namespace planner::plan3d
