#include "planner/plan3d/extraction.hpp"
#include "planner/plan3d/redundancy.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>

#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/reach_motion.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/search/shortcut.hpp"

namespace planner::plan3d {

namespace {
constexpr std::size_t kCandidatesPerLayer = 6;
constexpr std::size_t kChangeSequences = 4;
constexpr int kChangeDepth = 6;
// Changes of grasp tried per object path before the planner gives it up for another: the
// depth-first walk over layers grows as (candidates x change points) ^ layers otherwise.
constexpr int kChangeBudget = 20;
constexpr double kRetreatJump = 0.5;
constexpr double kLongestTurn = 0.75 * M_PI;  // rad: a mounted object's longest straight turn
constexpr double kSlideStep = 0.005;          // m (and 0.05 rad): a sliding hand's steps on the object  // rad: a retreat farther than this in joint space is refused

// Steps of at most dp (m) and dr (rad) for the straight object motion a -> b; at least one.
int stepsBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double dp, double dr) {
  const Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
  return std::max(
      1, static_cast<int>(std::ceil(std::max((b.translation() - a.translation()).norm() / dp, turn.angle() / dr))));
}

// The object pose a fraction t along a -> b (as SystemConfig's interpolation moves the object).
Eigen::Isometry3d between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  SystemConfig ends[2];
  ends[0].object = a;
  ends[1].object = b;
  return interpolate(ends[0], ends[1], t).object;
}

bool contains(const std::vector<int>& sorted, int g) {
  return std::binary_search(sorted.begin(), sorted.end(), g);
}

std::vector<ManipulatorGrasp> common(const GraspAssignment& a, const GraspAssignment& b) {
  std::vector<ManipulatorGrasp> out;
  for (const auto& w : a.working)
    if (const ManipulatorGrasp* o = b.of(w.manipulator); o && *o == w) out.push_back(w);
  return out;
}

std::vector<int> movers(const GraspAssignment& a, const std::vector<ManipulatorGrasp>& keep) {
  std::vector<int> out;
  for (const auto& w : a.working)
    if (std::find(keep.begin(), keep.end(), w) == keep.end()) out.push_back(w.manipulator);
  return out;
}

// How far an assignment carries the object on from node s.
std::size_t runEnd(const std::vector<ObjectNode>& path, std::size_t s, int g) {
  std::size_t t = s;
  while (t + 1 < path.size() && contains(path[t + 1].carried, g)) ++t;
  return t;
}

}  // namespace

std::optional<std::vector<Layer>> layersOf(const std::vector<ObjectNode>& path, const GraspSet& grasps) {
  std::vector<Layer> layers;
  for (std::size_t s = 0; s + 1 < path.size();) {
    std::size_t best = s;
    for (int g : path[s].held()) best = std::max(best, runEnd(path, s, g));
    if (best == s) return std::nullopt;
    Layer layer{s, best, {}};
    for (int g : path[s].held())
      if (runEnd(path, s, g) >= best) layer.candidates.push_back(g);
    std::stable_sort(layer.candidates.begin(), layer.candidates.end(), [&](int a, int b) {
      return grasps.assignments[static_cast<std::size_t>(a)].working.size() <
             grasps.assignments[static_cast<std::size_t>(b)].working.size();
    });
    layers.push_back(std::move(layer));
    s = best;
  }
  return layers;
}

PathBuilder::PathBuilder(GraspEvaluator& evaluator, TransitPlanner& transit, const std::vector<ObjectNode>& path,
                         Rng& rng, const Termination& stop)
    : eval_(evaluator),
      transit_(transit),
      path_(path),
      rng_(rng),
      stop_(stop),
      problem_(evaluator.problem()),
      context_(std::make_unique<CollisionContext>(evaluator.checker().worldPtr())) {
  for (const auto& arm : problem_.cell->arms) kin_.emplace_back(*arm.model);
}

PathBuilder::~PathBuilder() = default;

// What g's working hands may touch: the object.
ContactAllowance PathBuilder::holdingContacts(const GraspAssignment& g) const {
  ContactAllowance allowed;
  for (const auto& w : g.working) {
    const ContactAllowance h = problem_.cell->handContacts(eval_.checker().world(), w.manipulator);
    allowed.insert(allowed.end(), h.begin(), h.end());
  }
  return allowed;
}

// `hands` (holdingContacts) and, on the motion a -> b, the object on its support where it rests.
ContactAllowance PathBuilder::carryContacts(ContactAllowance hands, const SystemConfig& a, const SystemConfig& b) const {
  for (const auto* q : {&a, &b})
    if (const int s = eval_.supportAt(q->object); s >= 0) hands.emplace_back(eval_.checker().world().objectBody(), s);
  return hands;
}

// Every motion of a transfer path or a slide checked at the fine step, as the validator will
// (carryContacts).
bool PathBuilder::motionsFree(const GraspAssignment& g, const std::vector<SystemConfig>& configs) {
  const ContactAllowance hands = holdingContacts(g);
  for (std::size_t i = 1; i < configs.size(); ++i)
    if (context_->checkSegment(configs[i - 1], configs[i], TransitPlanner::kFineStep,
                               carryContacts(hands, configs[i - 1], configs[i]))
            .collision)
      return false;
  return true;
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
std::optional<std::size_t> PathBuilder::changedCollision(const GraspAssignment& g,
                                                         const std::vector<SystemConfig>& configs,
                                                         const std::vector<SystemConfig>& planned) {
  const std::size_t n = configs.size();
  const ContactAllowance hands = holdingContacts(g);
  std::vector<bool> changed(n);
  for (std::size_t i = 0; i < n; ++i) changed[i] = !sameConfig(configs[i], planned[i]);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = k % 2 == 0 ? k / 2 : n - 1 - k / 2;  // 0, n-1, 1, n-2, ...
    if (changed[i] && context_->check(configs[i], carryContacts(hands, configs[i], configs[i])).collision)
      return std::max<std::size_t>(i, 1);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const std::size_t i = k % 2 == 0 ? 1 + k / 2 : n - 1 - k / 2;  // 1, n-1, 2, n-2, ...
    if ((changed[i - 1] || changed[i]) &&
        context_->checkSegment(configs[i - 1], configs[i], TransitPlanner::kFineStep,
                               carryContacts(hands, configs[i - 1], configs[i]))
            .collision)
      return i;
  }
  return std::nullopt;
}

std::vector<ArmGrasp> PathBuilder::armGrasps(const std::vector<ManipulatorGrasp>& working) const {
  std::vector<ArmGrasp> out;
  const Workcell& cell = *problem_.cell;
  for (const auto& w : working)
    out.push_back({cell.manipulator(w.manipulator).name,
                   cell.object.grasps[static_cast<std::size_t>(w.location)].name,
                   "branch " + std::to_string(w.branch)});
  return out;
}

// The system configuration with g's working manipulators at their grasps of the object at X_WO
// and every other joint as in `others`.
std::optional<SystemConfig> PathBuilder::configOf(int g, const Eigen::Isometry3d& X_WO, const SystemConfig& others,
                                                  const SystemConfig* near) {
  return configOf(problem_.grasps.assignments[static_cast<std::size_t>(g)], X_WO, others, near);
}

// Manipulators already at their grasp keep their joints (a holding hand does not move); the
// others get IK, solved by branch or, with `near`, tracked from it (numeric solvers). Every arm
// they move must be free of the obstacles, itself and the object.
std::optional<SystemConfig> PathBuilder::configOf(const GraspAssignment& g, const Eigen::Isometry3d& X_WO,
                                                  const SystemConfig& others, const SystemConfig* near) {
  const Workcell& cell = *problem_.cell;
  SystemConfig q = others;
  q.object = X_WO;
  ObjectCheck at(X_WO);
  std::vector<int> moved;
  for (const auto& w : g.working) {
    const Manipulator& man = cell.manipulator(w.manipulator);
    const auto a = static_cast<std::size_t>(man.arm);
    const Eigen::Isometry3d target = cell.graspTarget(w.manipulator, w.location, X_WO);
    if (samePose(linkPose(*cell.arms[a].model, kin_[a], others.arms[a], man.link), target)) continue;
    const ManipulatorIk& r = eval_.ik(at, w, near ? &near->arms[a] : nullptr);
    if (!r.ok) return std::nullopt;
    if (std::find(moved.begin(), moved.end(), man.arm) == moved.end()) {
      q.arms[a] = cell.arms[a].posed(q.arms[a], X_WO);  // a person's chair, trunk and head follow
      moved.push_back(man.arm);
    }
    copyJoints(man.joints, r.q, q.arms[a]);
  }
  for (int a : moved)
    if (!eval_.armFree(a, q.arms[static_cast<std::size_t>(a)], X_WO, g)) return std::nullopt;
  return q;
}

Outcome<PlanStatus> PathBuilder::build(std::vector<PathSegment>& out) {
  Outcome<PlanStatus> result;
  auto layers = layersOf(path_, problem_.grasps);
  if (!layers) {
    result.status = PlanStatus::NoPath;
    result.reason = "the object path breaks: some configuration is carried in by no assignment";
    return result;
  }
  layers_ = std::move(*layers);
  if (start()) {
    out = std::move(segments_);
    stats_.transfers = static_cast<int>(layers_.size());
    stats_.regrasps = static_cast<int>(changes_.size());
    for (int k : changes_) stats_.intermediate += k;
    return result;
  }
  result.status =
      stop_.stop() ? (stop_.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut) : PlanStatus::NoPath;
  result.reason = stop_.stop() ? "stopped while linking the transfer paths"
                               : "no transit paths link the transfer paths of the object path" +
                                     (failure_.empty() ? std::string() : " (last: " + failure_ + ")");
  return result;
}

// The first layer: the transit from the initial state to a candidate's grasp, then the rest.
bool PathBuilder::start() {
  const Workcell& cell = *problem_.cell;
  const SystemConfig& at = cell.initial.config;
  const std::size_t mark = segments_.size();
  const Layer& layer = layers_.front();
  for (std::size_t k = 0; k < layer.candidates.size() && k < kCandidatesPerLayer && !stop_.stop(); ++k) {
    const int g = layer.candidates[k];
    ++stats_.candidates_tried;
    SystemConfig waiting = at;  // the free arms wait at home
    for (std::size_t a = 0; a < cell.arms.size(); ++a) waiting.arms[a] = cell.arms[a].home;
    const std::optional<SystemConfig> grasp = configOf(g, at.object, waiting);
    std::vector<int> grasping;
    for (const auto& x : problem_.grasps.assignments[static_cast<std::size_t>(g)].working)
      grasping.push_back(x.manipulator);
    if (auto first = grasp ? connect(at, *grasp, {}, grasping) : std::nullopt) {
      pushSegment(PathSegment::Kind::Transit, {}, {}, std::move(first->configs), std::move(first->rests));
      if (walk(1, g, layer.from, *grasp)) return true;
    }
    segments_.resize(mark);
  }
  return false;
}

// The last transfer path, to the goal, then the transit to the goal state.
bool PathBuilder::finish(int carrying, std::size_t since, const SystemConfig& at) {
  auto carry = transfer(carrying, since, path_.size() - 1, at);
  if (!carry) return false;
  const SystemConfig end = carry->back();
  pushTransfer(carrying, std::move(*carry));
  std::vector<int> releasing;
  for (const auto& x : problem_.grasps.assignments[static_cast<std::size_t>(carrying)].working)
    releasing.push_back(x.manipulator);
  auto last = connect(end, problem_.cell->goal.config, releasing, {});
  if (!last) return false;
  pushSegment(PathSegment::Kind::Transit, {}, {}, std::move(last->configs), std::move(last->rests));
  return true;
}

void PathBuilder::pushSegment(PathSegment::Kind kind, std::vector<ArmGrasp> grasps, std::vector<ArmGrasp> holding,
                              std::vector<SystemConfig> configs, std::vector<int> rests) {
  PathSegment seg;
  seg.kind = kind;
  seg.grasps = std::move(grasps);
  seg.holding = std::move(holding);
  seg.configs = std::move(configs);
  seg.rests = std::move(rests);
  segments_.push_back(std::move(seg));
}

void PathBuilder::pushTransfer(int g, std::vector<SystemConfig> configs) {
  pushSegment(PathSegment::Kind::Transfer, armGrasps(problem_.grasps.assignments[static_cast<std::size_t>(g)].working),
              {}, std::move(configs));
}

// The earliest node k >= limit from which g carries the object along the path to node t.
std::size_t PathBuilder::carryBack(int g, std::size_t t, std::size_t limit) {
  ObjectCheck later(path_[t].X_WO);
  std::size_t k = t;
  while (k > limit && !stop_.stop()) {
    ObjectCheck earlier(path_[k - 1].X_WO);
    if (!eval_.carries(earlier, later, g)) break;
    later = std::move(earlier);
    --k;
  }
  return k;
}

// Depth-first over the layers. `carrying` holds the object at node `since` in `at` and carries
// it at least to layer li's first node. For each candidate of layer li, the change of grasp may
// happen where the layer starts or earlier, wherever the candidate could already carry the object
// (weakly connectable transfer paths overlap): there, then halfway back, then the earliest node.
bool PathBuilder::walk(std::size_t li, int carrying, std::size_t since, const SystemConfig& at) {
  if (stop_.stop()) return false;
  if (li == layers_.size()) return finish(carrying, since, at);
  const Layer& layer = layers_[li];
  const std::size_t mark = segments_.size();
  const std::vector<int> order = byRoom(layer.candidates, carrying);
  for (std::size_t k = 0;
       k < order.size() && k < kCandidatesPerLayer && !stop_.stop() && changes_tried_ <= kChangeBudget; ++k) {
    const int g = order[k];
    ++stats_.candidates_tried;
    const std::size_t earliest = carryBack(g, layer.from, since + 1);
    std::vector<std::size_t> nodes{layer.from};
    if ((earliest + layer.from) / 2 < layer.from) nodes.push_back((earliest + layer.from) / 2);
    if (earliest < nodes.back()) nodes.push_back(earliest);
    for (std::size_t c : nodes) {
      auto carry = transfer(carrying, since, c, at);
      if (!carry) continue;
      SystemConfig here = carry->back();
      pushTransfer(carrying, std::move(*carry));
      const auto& slides = problem_.slides[static_cast<std::size_t>(carrying)];
      const bool slides_to = std::binary_search(slides.begin(), slides.end(), g);
      if (slides_to ? slide(carrying, g, here) : changeGrasp(carrying, g, here)) {
        if (walk(li + 1, g, c, here)) return true;
        changes_.pop_back();
      }
      segments_.resize(mark);
    }
  }
  return false;
}

// Where the hand backs off a grasp to: along the grasp frame's -z by the approach distance, or
// by half of it where the arm cannot reach that far (at the edge of its workspace).
// A layer's candidates for taking over from `previous`: its sliding neighbours first, then those
// that keep its grasps (fewer arms move), then those whose new grasps lie farthest from the ones
// let go (room for the hands).
std::vector<int> PathBuilder::byRoom(const std::vector<int>& candidates, int previous) const {
  const auto& G = problem_.grasps.assignments;
  const auto& grasps = problem_.cell->object.grasps;
  const GraspAssignment& A = G[static_cast<std::size_t>(previous)];
  std::vector<std::pair<std::pair<int, double>, int>> keyed;
  for (int g : candidates) {
    const GraspAssignment& B = G[static_cast<std::size_t>(g)];
    int kept = 0;
    double room = 1e9;
    for (const auto& w : B.working) {
      if (const ManipulatorGrasp* x = A.of(w.manipulator); x && *x == w) {
        ++kept;
        continue;
      }
      for (const auto& x : A.working)
        room = std::min(room, (grasps[static_cast<std::size_t>(w.location)].X_OG.translation() -
                               grasps[static_cast<std::size_t>(x.location)].X_OG.translation())
                                  .norm());
    }
    // A sliding neighbour first: its hand need not leave the object (thesis 4.4 glues the two).
    const auto& slides = problem_.slides[static_cast<std::size_t>(previous)];
    if (std::binary_search(slides.begin(), slides.end(), g)) kept = static_cast<int>(B.working.size()) + 1;
    keyed.push_back({{-kept, -room}, g});
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> out;
  for (const auto& k : keyed) out.push_back(k.second);
  return out;
}

std::optional<Eigen::VectorXd> PathBuilder::retreat(int m, const Eigen::VectorXd& q) {
  const Manipulator& man = problem_.cell->manipulator(m);
  const WorkcellArm& a = problem_.cell->arms[static_cast<std::size_t>(man.arm)];
  const Eigen::Isometry3d X_BE = linkPose(*a.model, kin_[static_cast<std::size_t>(man.arm)], q, man.link);
  const double d = problem_.settings.approach;
  // Back along the grasp frame's -z, by the whole approach or half of it; failing that (an arm at
  // the edge of its reach), straight up off the object, or level towards the arm's base.
  const Eigen::Vector3d up_B = a.X_WB.linear().transpose() * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d home_B = -X_BE.translation();
  home_B -= home_B.dot(up_B) * up_B;
  if (home_B.norm() > 1e-9) home_B.normalize();
  const Eigen::Vector3d moves[] = {-d * X_BE.linear().col(2), -0.5 * d * X_BE.linear().col(2), d * up_B, d * home_B,
                                   0.5 * d * (up_B + home_B)};
  for (const Eigen::Vector3d& move : moves) {
    Eigen::Isometry3d target = X_BE;
    target.translation() += move;
    const IkResult r = man.ik->track(target, q);
    if (!r.ok() || (r.q - q).cwiseAbs().maxCoeff() > kRetreatJump) continue;
    Eigen::VectorXd out = q;
    copyJoints(man.joints, r.q, out);
    return out;
  }
  return std::nullopt;
}

// The fingers of the figures' hands among `hands` straightened (to zero, or their nearest
// limit) in q; false when none of them has fingers.
bool PathBuilder::openFingers(const std::vector<int>& hands, SystemConfig& q) const {
  bool any = false;
  for (int m : hands) {
    const Manipulator& man = problem_.cell->manipulator(m);
    const WorkcellArm& arm = problem_.cell->arms[static_cast<std::size_t>(man.arm)];
    if (!arm.posture) continue;
    Eigen::VectorXd& x = q.arms[static_cast<std::size_t>(man.arm)];
    for (int j : fingerJoints(*problem_.cell, man)) {
      x[j] = std::clamp(0.0, arm.model->lowerLimits()[j], arm.model->upperLimits()[j]);
      any = true;
    }
  }
  return any;
}

// Every hand of `hands` backed off its grasp in q (retreat()); false when one cannot.
bool PathBuilder::backOff(const std::vector<int>& hands, SystemConfig& q) {
  for (int m : hands) {
    auto& arm = q.arms[static_cast<std::size_t>(problem_.cell->manipulator(m).arm)];
    auto r = retreat(m, arm);
    if (!r) return false;
    arm = *r;
  }
  return true;
}

// from -> to with the object still: releasing arms back off their grasps along the grasp
// frame's -z, the moving arms go by the transit planner, grasping arms come in along +z.
std::optional<PathBuilder::Way> PathBuilder::connect(const SystemConfig& from, const SystemConfig& to,
                                                     const std::vector<int>& releasing,
                                                     const std::vector<int>& grasping) {
  SystemConfig from_pre = from, to_pre = to;
  if (!backOff(releasing, from_pre)) return failure_ = "no retreat from a grasp", std::nullopt;
  if (!backOff(grasping, to_pre)) return failure_ = "no approach to a grasp", std::nullopt;
  auto straight = [&](const SystemConfig& a, const SystemConfig& b, const std::vector<int>& hands) {
    if (hands.empty()) return true;
    const TransitTask t = transitTaskBetween(*problem_.cell, a, b);
    if (t.moving.empty()) return true;
    transit_.bind(t, hands);
    return transit_.motionFree(transit_.stacked(a.arms), transit_.stacked(b.arms), TransitPlanner::kFineStep);
  };
  // A person's hand opens as it lets go and comes in open to take hold, where the fingers have
  // room to (else they keep their shape).
  SystemConfig from_open = from_pre, to_open = to_pre;
  const bool opens = openFingers(releasing, from_open), open_in = openFingers(grasping, to_open);
  if (opens && straight(from, from_open, releasing))
    from_pre = std::move(from_open);
  else if (!straight(from, from_pre, releasing))
    return failure_ = "a retreat collides", std::nullopt;
  if (open_in && straight(to_open, to, grasping))
    to_pre = std::move(to_open);
  else if (!straight(to_pre, to, grasping))
    return failure_ = "an approach collides", std::nullopt;
  const TransitTask task = transitTaskBetween(*problem_.cell, from_pre, to_pre);
  Way out;
  out.configs = {from};
  if (!releasing.empty()) out.configs.push_back(from_pre), out.rests.push_back(1);  // the hands pause, clear of the object
  if (auto reach = task.moving.empty() ? std::nullopt : humanReach(task, from_pre, to_pre, {!releasing.empty(), !grasping.empty()})) {
    out.configs.insert(out.configs.end(), reach->begin() + 1, reach->end());
  } else if (!task.moving.empty()) {
    auto way = transit_.plan(task, rng_, stop_);
    if (!way) return failure_ = "no transit path", std::nullopt;
    std::vector<SystemConfig> configs{from_pre};
    for (std::size_t i = 1; i < way->size(); ++i) {
      SystemConfig q = from_pre;
      transit_.unstack((*way)[i], q.arms);
      configs.push_back(std::move(q));
    }
    if (auto smooth = smoothed(task, configs)) configs = std::move(*smooth);
    if (auto steady = steadied(task, configs)) configs = std::move(*steady);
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

namespace {

// How much longer than the first free reach a steadier one may be (its leading hand's path), and
// how many more free reaches are tried for one.
constexpr double kSteadierLength = 1.2;
constexpr int kSteadierTries = 2;
}  // namespace

// A figure's hands move as a person reaches (reach_motion.hpp): the first of its human reaches
// (shortest first) that is free, smoothed where it can be, else the first swing to or from rest
// that is free and steady (firstSteady), else the first free one of the reaches to and from rest
// that follow the joints; nothing when none is (or no hand of a figure moves), and the random
// planner then finds the way.
std::optional<std::vector<SystemConfig>> PathBuilder::humanReach(const TransitTask& task, const SystemConfig& a,
                                                                 const SystemConfig& b, ReachEnds ends) {
  // The moving hands' fingers open on the way: the task moves them too.
  TransitTask with_fingers = task;
  for (std::size_t k = 0; k < task.moving.size() && k < task.joints.size(); ++k)
    for (int m : problem_.cell->arms[static_cast<std::size_t>(task.moving[k])].manipulators) {
      const Manipulator& man = problem_.cell->manipulator(m);
      auto& joints = with_fingers.joints[k];
      if (std::find(joints.begin(), joints.end(), man.joints.front()) == joints.end()) continue;
      for (int f : fingerJoints(*problem_.cell, man))
        if (std::find(joints.begin(), joints.end(), f) == joints.end()) joints.push_back(f);
      std::sort(joints.begin(), joints.end());
    }
  auto way = steadiestFree(with_fingers, humanReaches(*problem_.cell, a, b, ends), kSteadierTries);
  if (!way) way = firstSteady(with_fingers, swingReaches(*problem_.cell, a, b));
  if (!way) way = steadiestFree(with_fingers, restReaches(*problem_.cell, a, b), 0);
  if (way) ++stats_.reaches;
  return way;
}

// The first of `reaches` that is free and turns no joint of a figure's hand back more than once:
// as it is (smoothed where that keeps it so), or steadied (steadied: a reach made of legs often
// turns a joint back where they meet; smoothing it again, which re-solves the arm along the
// hand's new path, undoes that). Nothing when none is.
std::optional<std::vector<SystemConfig>> PathBuilder::firstSteady(const TransitTask& task,
                                                                  std::vector<std::vector<SystemConfig>> reaches) {
  const Workcell& cell = *problem_.cell;
  for (auto& reach : reaches) {
    if (!wayFree(task, reach, 0.0)) continue;
    if (mostReversals(cell, reach) > 1) {
      if (auto steady = steadied(task, reach)) return steady;  // free at the fine step too
      continue;
    }
    if (auto smooth = smoothed(task, reach); smooth && mostReversals(cell, *smooth) <= 1) return smooth;
    if (wayFree(task, reach, TransitPlanner::kFineStep)) return reach;
  }
  return std::nullopt;
}

// A reach blocked at the transit step is passed over (nothing); one that is free is smoothed if
// it can be (its corners cut), else taken as it is if free at the fine step.
std::optional<std::vector<SystemConfig>> PathBuilder::freeReach(const TransitTask& task, std::vector<SystemConfig> reach) {
  if (!wayFree(task, reach, 0.0)) return std::nullopt;
  if (auto smooth = smoothed(task, reach)) return smooth;
  return freeMotion(std::move(reach), HandTurns::kFree,
                    [&](const auto& w) { return wayFree(task, w, TransitPlanner::kFineStep); });
}

// Of `reaches` (shortest first), the first free one (freeReach) in which no joint of a figure's
// hand turns back more than once, among the first free one and up to `tries` more free ones at
// most kSteadierLength x as long; else that first free one steadied (steadied) if it can be, else
// as it is.
std::optional<std::vector<SystemConfig>> PathBuilder::steadiestFree(const TransitTask& task,
                                                                    std::vector<std::vector<SystemConfig>> reaches,
                                                                    int tries) {
  const Workcell& cell = *problem_.cell;
  std::optional<std::vector<SystemConfig>> first;
  double limit = std::numeric_limits<double>::infinity();
  for (auto& reach : reaches) {
    if (first && (tries <= 0 || reachLength(cell, reach) > limit)) break;
    std::optional<std::vector<SystemConfig>> free = freeReach(task, std::move(reach));
    if (!free) continue;
    if (mostReversals(cell, *free) <= 1) return free;
    if (first) --tries;
    else first = std::move(free), limit = kSteadierLength * reachLength(cell, *first);
  }
  if (!first) return first;
  if (auto steady = steadied(task, *first)) return steady;
  return first;
}

// A free motion `way` of figures' hands with every arm that turns a joint back more than once
// steadied (steadyJoints), if that leaves no joint of a figure's hand turning back more than once
// and is free at the fine step; nothing otherwise.
std::optional<std::vector<SystemConfig>> PathBuilder::steadied(const TransitTask& task,
                                                               const std::vector<SystemConfig>& way) {
  std::vector<SystemConfig> steady = way;
  if (steadyJoints(*problem_.cell, steady, problem_.settings.arm_step).empty()) return std::nullopt;
  if (mostReversals(*problem_.cell, steady) > 1 || !wayFree(task, steady, TransitPlanner::kFineStep)) return std::nullopt;
  return steady;
}

// A figure's stroke `way` made C2 (smoothStroke): the smoothest of its smoothings whose every
// motion is free at the fine step; nothing when none is, or the hands of no figure move.
std::optional<std::vector<SystemConfig>> PathBuilder::smoothed(const TransitTask& task,
                                                               const std::vector<SystemConfig>& way) {
  auto coarse = [&](const std::vector<SystemConfig>& w) { return wayFree(task, w, 0.0); };
  auto fine = [&](const std::vector<SystemConfig>& w) { return wayFree(task, w, TransitPlanner::kFineStep); };
  for (double tolerance : kStrokeTolerances)
    if (auto smooth = smoothStroke(*problem_.cell, way, tolerance, coarse))
      if (auto free = freeMotion(std::move(*smooth), HandTurns::kFree, fine)) return free;
  return std::nullopt;
}

// One motion with its figures' elbows moving smoothly (smoothRedundancy) if that is `free`, else
// as it is if that is; nothing when neither. For free hands (kFree) the wrists also turning
// steadily (steadyTurns) are tried first: all the hands', then each hand's alone.
std::optional<std::vector<SystemConfig>> PathBuilder::freeMotion(
    std::vector<SystemConfig> way, HandTurns turns, const std::function<bool(const std::vector<SystemConfig>&)>& free) {
  const double step = problem_.settings.arm_step;
  std::vector<SystemConfig> relaxed = way;
  const bool swivelled = !smoothRedundancy(*problem_.cell, relaxed, step).empty();
  if (turns == HandTurns::kFree) {
    std::vector<SystemConfig> turned = relaxed;
    const std::vector<int> changed = steadyTurns(*problem_.cell, turned, step);
    if (!changed.empty() && free(turned)) return turned;
    for (std::size_t k = 0; k < changed.size() && changed.size() > 1; ++k) {
      // One hand's steady wrist alone: its joints from `turned`, the others' as relaxed.
      const Manipulator& man = problem_.cell->manipulator(changed[k]);
      std::vector<SystemConfig> alone = relaxed;
      for (std::size_t i = 0; i < alone.size(); ++i)
        copyJoints(man.joints, turned[i].arms[static_cast<std::size_t>(man.arm)], alone[i].arms[static_cast<std::size_t>(man.arm)]);
      if (free(alone)) return alone;
    }
  }
  if (swivelled && free(relaxed)) return relaxed;
  if (free(way)) return way;
  return std::nullopt;
}

// Whether every motion of `way` is free for `task`'s moving joints, checked every `step` (<= 0:
// the transit step).
bool PathBuilder::wayFree(const TransitTask& task, const std::vector<SystemConfig>& way, double step) {
  transit_.bind(task);
  // The configurations first (a way that collides mostly does at some of them, found at a check
  // each), then what lies between them.
  for (std::size_t i = 1; i < way.size(); ++i)
    if (!transit_.free(transit_.stacked(way[i].arms))) return false;
  for (std::size_t i = 1; i < way.size(); ++i)
    if (!transit_.innerFree(transit_.stacked(way[i - 1].arms), transit_.stacked(way[i].arms), step)) return false;
  return true;
}

// The object rests on its support, or the arms of `s` other than m hold it still (by payload).
bool PathBuilder::restHolds(const GraspAssignment& s, int m, bool resting) const {
  if (resting) return true;  // the support holds it whoever lets go
  GraspAssignment rest;
  for (const auto& w : s.working)
    if (w.manipulator != m) rest.working.push_back(w);
  if (rest.working.empty()) return false;
  return problem_.payload.classify(rest).has_value();
}

namespace {

std::string keyOf(const GraspAssignment& g) {
  std::string k;
  for (const auto& w : g.working)
    k += std::to_string(w.manipulator) + "@" + std::to_string(w.location) + "/" + std::to_string(w.branch) + " ";
  return k;
}

GraspAssignment with(const GraspAssignment& s, int m, const ManipulatorGrasp* grasp) {
  GraspAssignment out;
  for (const auto& w : s.working)
    if (w.manipulator != m) out.working.push_back(w);
  if (grasp) out.working.push_back(*grasp);
  std::sort(out.working.begin(), out.working.end(),
            [](const ManipulatorGrasp& x, const ManipulatorGrasp& y) { return x.manipulator < y.manipulator; });
  return out;
}

bool locationTaken(const GraspAssignment& s, int location) {
  for (const auto& w : s.working)
    if (w.location == location) return true;
  return false;
}

}  // namespace

// The changes of grasp one step from `s` toward `goal`, one arm at a time, while the others
// hold the object (or it rests): a working arm moves to its grasp in `goal` or, when `goal`
// does not use it or its grasp there is taken, lets go; a free
// arm takes its grasp in `goal`, or, if `goal` does not use it, any free location as a helper
// (the third arm that holds while two rearrange, figure 4.2).
std::vector<GraspAssignment> PathBuilder::changesFrom(const GraspAssignment& s, const GraspAssignment& goal,
                                                      bool resting, ObjectCheck& at) {
  std::vector<GraspAssignment> out;
  const int arms = static_cast<int>(problem_.cell->manipulators.size());
  auto consider = [&](GraspAssignment n) {
    if ((!n.working.empty() || resting) && eval_.holds(at, n)) out.push_back(std::move(n));
  };
  // A helper is needed only when no working arm may let go (the others could not hold on).
  bool someone_may_let_go = false;
  for (const auto& w : s.working) someone_may_let_go = someone_may_let_go || restHolds(s, w.manipulator, resting);
  for (int m = 0; m < arms; ++m) {
    const ManipulatorGrasp* now = s.of(m);
    const ManipulatorGrasp* target = goal.of(m);
    if (now && target && *now == *target) continue;
    if (now) {
      if (!restHolds(s, m, resting)) continue;
      if (target && !locationTaken(s, target->location))
        consider(with(s, m, target));
      else  // not wanted in `goal`, or its place there is taken: it lets go (and comes back later)
        consider(with(s, m, nullptr));
    } else if (target) {
      if (!locationTaken(s, target->location)) consider(with(s, m, target));
    } else if (!someone_may_let_go) {
      for (int loc = 0; loc < static_cast<int>(problem_.cell->object.grasps.size()); ++loc)
        if (!locationTaken(s, loc))
          for (int b : branchesOf(m)) {
            const ManipulatorGrasp helper{m, loc, b};
            consider(with(s, m, &helper));
          }
    }
  }
  return out;
}

// The arm's IK branches the grasp set uses.
const std::vector<int>& PathBuilder::branchesOf(int m) {
  if (branches_.empty()) {
    branches_.resize(problem_.cell->manipulators.size());
    for (const auto& g : problem_.grasps.assignments)
      for (const auto& w : g.working) {
        auto& list = branches_[static_cast<std::size_t>(w.manipulator)];
        if (std::find(list.begin(), list.end(), w.branch) == list.end()) list.push_back(w.branch);
      }
    for (auto& list : branches_) std::sort(list.begin(), list.end());
  }
  return branches_[static_cast<std::size_t>(m)];
}

// Breadth-first over changes of grasp from `from` to `to` at the object's present pose (one arm
// a step), shortest first; each further sequence avoids the first step of those before it.
std::vector<std::vector<GraspAssignment>> PathBuilder::changeSequences(int from, int to, const SystemConfig& now) {
  const GraspAssignment& A = problem_.grasps.assignments[static_cast<std::size_t>(from)];
  const GraspAssignment& B = problem_.grasps.assignments[static_cast<std::size_t>(to)];
  ObjectCheck at(now.object);
  // The arms holding now are where they are (a numeric solver's tracked solution is not its
  // branch's fresh one).
  for (const auto& w : A.working)
    eval_.place(at, w, now.arms[static_cast<std::size_t>(problem_.cell->manipulator(w.manipulator).arm)]);
  const bool resting = eval_.supportAt(now.object) >= 0;
  std::vector<std::vector<GraspAssignment>> out;
  std::set<std::string> banned;
  for (std::size_t attempt = 0; attempt < kChangeSequences; ++attempt) {
    std::map<std::string, std::pair<std::string, GraspAssignment>> parent{{keyOf(A), {"", A}}};
    std::deque<std::pair<GraspAssignment, int>> queue{{A, 0}};
    const std::string goal = keyOf(B);
    bool found = false;
    while (!queue.empty() && !found && !stop_.stop()) {
      auto [s, depth] = queue.front();
      queue.pop_front();
      if (depth >= kChangeDepth) continue;
      for (auto& n : changesFrom(s, B, resting, at)) {
        const std::string k = keyOf(n);
        if (parent.count(k) || (depth == 0 && banned.count(k))) continue;
        parent[k] = {keyOf(s), n};
        if (k == goal) found = true;
        queue.emplace_back(std::move(n), depth + 1);
        if (found) break;
      }
    }
    if (!found) break;
    std::vector<GraspAssignment> seq;
    for (std::string k = goal; !k.empty(); k = parent[k].first) seq.push_back(parent[k].second);
    std::reverse(seq.begin(), seq.end());
    banned.insert(keyOf(seq[1]));
    out.push_back(std::move(seq));
  }
  return out;
}

// One change of grasp at the object's pose in `at`: leavers back off (home unless they take
// another grasp), takers come in, the shared arms hold still.
bool PathBuilder::changeStep(const GraspAssignment& A, const GraspAssignment& B, SystemConfig& at) {
  const std::vector<ManipulatorGrasp> keep = common(A, B);
  const std::vector<int> releasing = movers(A, keep), grasping = movers(B, keep);
  SystemConfig target = at;
  for (int m : releasing) {
    const Manipulator& man = problem_.cell->manipulator(m);
    copyJoints(man.joints, problem_.cell->arms[static_cast<std::size_t>(man.arm)].home,
               target.arms[static_cast<std::size_t>(man.arm)]);
  }
  const std::optional<SystemConfig> grasped = configOf(B, at.object, target);
  if (!grasped) return failure_ = "no IK for an intermediate grasp", false;
  auto way = connect(at, *grasped, releasing, grasping);
  if (!way) return false;
  std::vector<ArmGrasp> holding = armGrasps(keep);
  PathSegment* last = segments_.empty() ? nullptr : &segments_.back();
  if (last && last->kind == PathSegment::Kind::Transit && sameHolders(last->holding, holding)) {
    // The same arms hold on: one segment, at rest where one change of grasp ends.
    const int joint = static_cast<int>(last->configs.size()) - 1;
    if (joint > 0) last->rests.push_back(joint);
    for (int r : way->rests) last->rests.push_back(joint + r);
    last->configs.insert(last->configs.end(), way->configs.begin() + 1, way->configs.end());
  } else {
    pushSegment(PathSegment::Kind::Transit, {}, std::move(holding), std::move(way->configs), std::move(way->rests));
  }
  at = *grasped;
  return true;
}

bool PathBuilder::changeGrasp(int from, int to, SystemConfig& at) {
  if (++changes_tried_ > kChangeBudget) return failure_ = "too many changes of grasp tried on this object path", false;
  const std::size_t mark = segments_.size();
  for (const auto& seq : changeSequences(from, to, at)) {
    SystemConfig here = at;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < seq.size() && ok && !stop_.stop(); ++i) ok = changeStep(seq[i], seq[i + 1], here);
    if (ok && !stop_.stop()) {
      changes_.push_back(static_cast<int>(seq.size()) - 2);
      at = here;
      return true;
    }
    segments_.resize(mark);
  }
  if (failure_.empty()) failure_ = "no change of grasp";
  return false;
}

// A sliding grasp (thesis 4.4): from `from` to its neighbour `to` at the object's pose in `at`,
// the one hand that differs slides along the object, its frame on the straight line (and the
// shorter turn) between the two locations in 5 mm / 0.05 rad steps, solved by tracking IK; the
// others hold still. Checked motion by motion at the fine step, the hands allowed on the object.
bool PathBuilder::slide(int from, int to, SystemConfig& at) {
  const Workcell& cell = *problem_.cell;
  const GraspAssignment& A = problem_.grasps.assignments[static_cast<std::size_t>(from)];
  const GraspAssignment& B = problem_.grasps.assignments[static_cast<std::size_t>(to)];
  const int m = problem_.slider(from, to);
  const Manipulator& man = cell.manipulator(m);
  const auto a = static_cast<std::size_t>(man.arm);
  const GraspLocation& g1 = cell.object.grasps[static_cast<std::size_t>(A.of(m)->location)];
  const GraspLocation& g2 = cell.object.grasps[static_cast<std::size_t>(B.of(m)->location)];
  const int n = stepsBetween(g1.X_OG, g2.X_OG, kSlideStep, 10 * kSlideStep);
  std::vector<SystemConfig> out{at};
  for (int k = 1; k <= n; ++k) {
    const Eigen::Isometry3d X_OG = between(g1.X_OG, g2.X_OG, static_cast<double>(k) / n);
    const IkResult r = man.ik->track(cell.handTarget(m, at.object, X_OG), out.back().arms[a]);
    if (!r.ok()) return failure_ = "IK fails along a slide", false;
    SystemConfig q = out.back();
    copyJoints(man.joints, r.q, q.arms[a]);
    if ((q.arms[a] - out.back().arms[a]).cwiseAbs().maxCoeff() > problem_.settings.arm_step)
      return failure_ = "an arm jumps along a slide", false;
    out.push_back(std::move(q));
  }
  GraspAssignment both = A;  // the sliding hand touches the object at both ends and between
  for (const auto& w : B.working)
    if (!A.of(w.manipulator)) both.working.push_back(w);
  if (!motionsFree(both, out)) return failure_ = "a slide collides", false;
  pushSegment(PathSegment::Kind::Transit, {}, armGrasps(common(A, B)), out);
  segments_.back().slide = {man.name, g1.name, g2.name};
  changes_.push_back(0);
  ++stats_.slides;
  at = out.back();
  return true;
}

// The steps a transfer's straight object motion a -> b is sampled at: half grid steps. Its
// shortcuts are checked at the same steps (checked coarser, they cut corners the samples then
// find blocked).
int PathBuilder::transferSteps(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const {
  return stepsBetween(a, b, 0.5 * problem_.settings.positionStep(), 0.5 * problem_.settings.rotationStep());
}

// Whether g carries the object along the straight motion a -> b, checked at transferSteps.
bool PathBuilder::carriedAlong(int g, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  // A mounted object's straight motion is the shorter turn: a shortcut over half a turn or more
  // would turn it back the other way.
  if (problem_.cell->object.mount.mounted() && Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() > kLongestTurn)
    return false;
  const int n = transferSteps(a, b);
  ObjectCheck prev(a);
  for (int k = 1; k <= n; ++k) {
    ObjectCheck next(between(a, b, static_cast<double>(k) / n));
    if (!eval_.carries(prev, next, g)) return false;
    prev = std::move(next);
  }
  return true;
}

// The transfer path of one layer: its object configurations, shortcut where g carries the object
// straight (appendix B's smoothing), then sampled at half grid steps with g's arms at every one.
std::optional<std::vector<SystemConfig>> PathBuilder::transfer(int g, std::size_t from, std::size_t to,
                                                               const SystemConfig& at) {
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = from; i <= to; ++i) poses.push_back(path_[i].X_WO);
  shortcutPath(poses, [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return carriedAlong(g, a, b); });
  std::vector<SystemConfig> out{at};
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const int n = transferSteps(poses[i - 1], poses[i]);
    for (int k = 1; k <= n; ++k) {
      const SystemConfig prev = out.back();
      auto q = configOf(g, between(poses[i - 1], poses[i], static_cast<double>(k) / n), prev, &prev);
      if (!q) return failure_ = "IK fails along a transfer path", std::nullopt;
      for (std::size_t m = 0; m < q->arms.size(); ++m)
        if ((q->arms[m] - prev.arms[m]).cwiseAbs().maxCoeff() > problem_.settings.arm_step)
          return failure_ = "an arm jumps along a transfer path", std::nullopt;
      out.push_back(std::move(*q));
    }
  }
  const GraspAssignment& holding = problem_.grasps.assignments[static_cast<std::size_t>(g)];
  auto free = freeMotion(std::move(out), HandTurns::kKept, [&](const auto& w) { return motionsFree(holding, w); });
  if (!free) return failure_ = "a transfer motion collides between its configurations", std::nullopt;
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
std::optional<std::vector<SystemConfig>> PathBuilder::steadiedCarry(const GraspAssignment& g,
                                                                    const std::vector<SystemConfig>& way) {
  const Workcell& cell = *problem_.cell;
  if (g.working.size() != 1 || mostReversals(cell, way) <= 1) return std::nullopt;
  const int m = g.working.front().manipulator, location = g.working.front().location;
  const Manipulator& man = cell.manipulator(m);
  const auto a = static_cast<std::size_t>(man.arm);
  std::vector<bool> kept(way.size(), false);
  for (int attempt = 0; attempt < kCarryTries; ++attempt) {
    std::vector<SystemConfig> steady = way;
    const std::vector<int> changed = steadyJoints(cell, steady, problem_.settings.arm_step, kept);
    if (std::find(changed.begin(), changed.end(), m) == changed.end()) return std::nullopt;
    for (std::size_t i = 1; i + 1 < steady.size(); ++i)
      steady[i].object = cell.heldObject(m, location, linkPose(*cell.arms[a].model, kin_[a], steady[i].arms[a], man.link));
    if (mostReversals(cell, steady) > 1) return std::nullopt;
    const std::optional<std::size_t> hit = changedCollision(g, steady, way);
    if (!hit) return steady;
    keepTowardsEnd(kept, *hit);
  }
  return std::nullopt;
}

}  // namespace planner::plan3d
