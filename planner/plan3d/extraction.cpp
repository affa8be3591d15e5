#include "planner/plan3d/extraction.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "planner/model/kinematics.hpp"
#include "planner/search/shortcut.hpp"

namespace planner::plan3d {

namespace {
constexpr std::size_t kCandidatesPerLayer = 6;
constexpr std::size_t kChangeSequences = 4;
constexpr int kChangeDepth = 6;
constexpr double kRetreatJump = 0.5;  // rad: a retreat farther than this in joint space is refused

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
    for (int g : path[s].held) best = std::max(best, runEnd(path, s, g));
    if (best == s) return std::nullopt;
    Layer layer{s, best, {}};
    for (int g : path[s].held)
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
      context_(std::make_unique<CollisionContext>(evaluator.checker().worldPtr())) {}

PathBuilder::~PathBuilder() = default;

// Every motion of a transfer path checked at the fine step, as the validator will: the working
// arms' hands may touch the object, the object its support where the scene starts or ends.
bool PathBuilder::transferFree(int g, const std::vector<SystemConfig>& configs) {
  const CollisionWorld& world = eval_.checker().world();
  ContactAllowance hands;
  for (const auto& w : problem_.grasps.assignments[static_cast<std::size_t>(g)].working) {
    const ContactAllowance h = problem_.cell->handContacts(world, w.manipulator);
    hands.insert(hands.end(), h.begin(), h.end());
  }
  for (std::size_t i = 1; i < configs.size(); ++i) {
    ContactAllowance allowed = hands;
    for (const auto* q : {&configs[i - 1], &configs[i]})
      if (const int s = eval_.supportAt(q->object); s >= 0) allowed.emplace_back(world.objectBody(), s);
    if (context_->checkSegment(configs[i - 1], configs[i], TransitPlanner::kFineStep, allowed).collision) return false;
  }
  return true;
}

std::vector<ArmGrasp> PathBuilder::armGrasps(const std::vector<ManipulatorGrasp>& working) const {
  std::vector<ArmGrasp> out;
  const Workcell& cell = *problem_.cell;
  for (const auto& w : working)
    out.push_back({cell.arms[static_cast<std::size_t>(w.manipulator)].name,
                   cell.object.grasps[static_cast<std::size_t>(w.location)].name, "branch " + std::to_string(w.branch)});
  return out;
}

// The system configuration with g's working arms at their grasps of the object at X_WO and the
// other arms as in `others`.
std::optional<SystemConfig> PathBuilder::configOf(int g, const Eigen::Isometry3d& X_WO, const SystemConfig& others,
                                                  const SystemConfig* near) {
  return configOf(problem_.grasps.assignments[static_cast<std::size_t>(g)], X_WO, others, near);
}

// Arms already at their grasp keep their joints (a holding arm does not move); the others get
// IK, solved by branch or, with `near`, tracked from it (numeric solvers).
std::optional<SystemConfig> PathBuilder::configOf(const GraspAssignment& g, const Eigen::Isometry3d& X_WO,
                                                  const SystemConfig& others, const SystemConfig* near) {
  const Workcell& cell = *problem_.cell;
  SystemConfig q = others;
  q.object = X_WO;
  ObjectCheck at(X_WO);
  for (const auto& w : g.working) {
    const auto m = static_cast<std::size_t>(w.manipulator);
    const WorkcellArm& arm = cell.arms[m];
    KinematicData data(*arm.model);
    const Eigen::Isometry3d target = cell.graspTarget(w.manipulator, w.location, X_WO);
    const Eigen::Isometry3d X_BT = linkPose(*arm.model, data, others.arms[m], arm.end_effector_link);
    if ((X_BT.translation() - target.translation()).norm() < 1e-9 &&
        Eigen::AngleAxisd(X_BT.linear().transpose() * target.linear()).angle() < 1e-9)
      continue;
    const ArmAtGrasp& a = eval_.arm(at, w, near ? &near->arms[m] : nullptr);
    if (!a.ok) return std::nullopt;
    q.arms[m] = a.q;
  }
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
  if (walk(0, -1, problem_.cell->initial.config)) {
    out = std::move(segments_);
    stats_.transfers = static_cast<int>(layers_.size());
    return result;
  }
  result.status = stop_.stop() ? (stop_.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut) : PlanStatus::NoPath;
  result.reason = stop_.stop() ? "stopped while linking the transfer paths"
                               : "no transit paths link the transfer paths of the object path" +
                                     (failure_.empty() ? std::string() : " (last: " + failure_ + ")");
  return result;
}

// Depth-first over the layers: a candidate, the transit or change of grasp that reaches it from
// `at`, its transfer path, then the next layer; the goal transit after the last.
bool PathBuilder::walk(std::size_t li, int previous, const SystemConfig& at) {
  if (stop_.stop()) return false;
  const Workcell& cell = *problem_.cell;
  if (li == layers_.size()) {
    const auto& w = problem_.grasps.assignments[static_cast<std::size_t>(previous)].working;
    std::vector<int> releasing;
    for (const auto& x : w) releasing.push_back(x.manipulator);
    auto last = connect(at, cell.goal.config, releasing, {});
    if (!last) return false;
    segments_.push_back({PathSegment::Kind::Transit, {}, {}, std::move(*last)});
    return true;
  }
  const Layer& layer = layers_[li];
  const std::size_t mark = segments_.size();
  for (std::size_t k = 0; k < layer.candidates.size() && k < kCandidatesPerLayer && !stop_.stop(); ++k) {
    const int g = layer.candidates[k];
    ++stats_.candidates_tried;
    SystemConfig here = at;
    bool reached = false;
    if (previous < 0) {
      SystemConfig waiting = at;  // the free arms wait at home
      for (std::size_t a = 0; a < cell.arms.size(); ++a) waiting.arms[a] = cell.arms[a].home;
      const std::optional<SystemConfig> grasp = configOf(g, at.object, waiting);
      std::vector<int> grasping;
      for (const auto& x : problem_.grasps.assignments[static_cast<std::size_t>(g)].working)
        grasping.push_back(x.manipulator);
      if (auto first = grasp ? connect(at, *grasp, {}, grasping) : std::nullopt) {
        segments_.push_back({PathSegment::Kind::Transit, {}, {}, std::move(*first)});
        here = *grasp;
        reached = true;
      }
    } else {
      reached = changeGrasp(previous, g, here);
    }
    std::optional<std::vector<SystemConfig>> carry;
    if (reached) carry = transfer(g, layer, here);
    if (carry) {
      const SystemConfig end = carry->back();
      segments_.push_back({PathSegment::Kind::Transfer,
                           armGrasps(problem_.grasps.assignments[static_cast<std::size_t>(g)].working), {},
                           std::move(*carry)});
      if (walk(li + 1, g, end)) return true;
    }
    segments_.resize(mark);
  }
  return false;
}

std::optional<Eigen::VectorXd> PathBuilder::retreat(int arm, const Eigen::VectorXd& q) {
  const WorkcellArm& a = problem_.cell->arms[static_cast<std::size_t>(arm)];
  KinematicData data(*a.model);
  const Eigen::Isometry3d X_BT =
      linkPose(*a.model, data, q, a.end_effector_link) * Eigen::Translation3d(0, 0, -problem_.settings.approach);
  const IkResult r = a.ik->track(X_BT, q);
  if (!r.ok() || (r.q - q).cwiseAbs().maxCoeff() > kRetreatJump) return std::nullopt;
  return r.q;
}

// from -> to with the object still: releasing arms back off their grasps along the grasp
// frame's -z, the moving arms go by the transit planner, grasping arms come in along +z.
std::optional<std::vector<SystemConfig>> PathBuilder::connect(const SystemConfig& from, const SystemConfig& to,
                                                              const std::vector<int>& releasing,
                                                              const std::vector<int>& grasping) {
  SystemConfig from_pre = from, to_pre = to;
  for (int a : releasing)
    if (auto r = retreat(a, from.arms[static_cast<std::size_t>(a)])) from_pre.arms[static_cast<std::size_t>(a)] = *r;
    else return failure_ = "no retreat from a grasp", std::nullopt;
  for (int a : grasping)
    if (auto r = retreat(a, to.arms[static_cast<std::size_t>(a)])) to_pre.arms[static_cast<std::size_t>(a)] = *r;
    else return failure_ = "no approach to a grasp", std::nullopt;
  auto straight = [&](const SystemConfig& a, const SystemConfig& b, const std::vector<int>& arms) {
    TransitTask t{a.object, a.arms, arms, {}};
    Eigen::VectorXd x, y;
    for (int m : arms) t.goal.push_back(b.arms[static_cast<std::size_t>(m)]);
    transit_.bind(t, arms);
    std::vector<Eigen::VectorXd> xa, xb;
    for (int m : arms) xa.push_back(a.arms[static_cast<std::size_t>(m)]), xb.push_back(b.arms[static_cast<std::size_t>(m)]);
    auto cat = [](const std::vector<Eigen::VectorXd>& v) {
      Eigen::Index n = 0;
      for (const auto& e : v) n += e.size();
      Eigen::VectorXd out(n);
      n = 0;
      for (const auto& e : v) out.segment(n, e.size()) = e, n += e.size();
      return out;
    };
    return arms.empty() || transit_.motionFree(cat(xa), cat(xb), TransitPlanner::kFineStep);
  };
  if (!straight(from, from_pre, releasing)) return failure_ = "a retreat collides", std::nullopt;
  if (!straight(to_pre, to, grasping)) return failure_ = "an approach collides", std::nullopt;
  TransitTask task{from.object, from_pre.arms, {}, {}};
  for (int a = 0; a < static_cast<int>(from.arms.size()); ++a)
    if ((from_pre.arms[static_cast<std::size_t>(a)] - to_pre.arms[static_cast<std::size_t>(a)]).cwiseAbs().maxCoeff() > 0) {
      task.moving.push_back(a);
      task.goal.push_back(to_pre.arms[static_cast<std::size_t>(a)]);
    }
  std::vector<SystemConfig> out{from};
  if (!releasing.empty()) out.push_back(from_pre);
  if (!task.moving.empty()) {
    auto way = transit_.plan(task, rng_, stop_);
    if (!way) return failure_ = "no transit path", std::nullopt;
    for (std::size_t i = 1; i < way->size(); ++i) {
      SystemConfig q = from_pre;
      Eigen::Index off = 0;
      for (int a : task.moving) {
        const auto n = q.arms[static_cast<std::size_t>(a)].size();
        q.arms[static_cast<std::size_t>(a)] = (*way)[i].segment(off, n);
        off += n;
      }
      out.push_back(q);
    }
  }
  if (!grasping.empty()) out.push_back(to);
  out.back() = to;
  return out;
}

// The arms of `s` other than m hold the object still (by payload), or it rests on its support.
bool PathBuilder::restHolds(const GraspAssignment& s, int m, bool resting) const {
  GraspAssignment rest;
  for (const auto& w : s.working)
    if (w.manipulator != m) rest.working.push_back(w);
  if (rest.working.empty()) return resting;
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
// hold the object (or it rests): a working arm moves to its grasp in `goal` or lets go; a free
// arm takes its grasp in `goal`, or, if `goal` does not use it, any free location as a helper
// (the third arm that holds while two rearrange, figure 4.2).
std::vector<GraspAssignment> PathBuilder::changesFrom(const GraspAssignment& s, const GraspAssignment& goal,
                                                      bool resting, ObjectCheck& at) {
  std::vector<GraspAssignment> out;
  const int arms = static_cast<int>(problem_.cell->arms.size());
  auto consider = [&](GraspAssignment n) {
    if ((!n.working.empty() || resting) && eval_.holds(at, n)) out.push_back(std::move(n));
  };
  for (int m = 0; m < arms; ++m) {
    const ManipulatorGrasp* now = s.of(m);
    const ManipulatorGrasp* target = goal.of(m);
    if (now && target && *now == *target) continue;
    if (now) {
      if (!restHolds(s, m, resting)) continue;
      if (target && !locationTaken(s, target->location)) consider(with(s, m, target));
      if (!target) consider(with(s, m, nullptr));
    } else if (target) {
      if (!locationTaken(s, target->location)) consider(with(s, m, target));
    } else {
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
    branches_.resize(problem_.cell->arms.size());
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
  for (const auto& w : A.working) eval_.place(at, w, now.arms[static_cast<std::size_t>(w.manipulator)]);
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
  for (int m : releasing) target.arms[static_cast<std::size_t>(m)] = problem_.cell->arms[static_cast<std::size_t>(m)].home;
  const std::optional<SystemConfig> grasped = configOf(B, at.object, target);
  if (!grasped) return failure_ = "no IK for an intermediate grasp", false;
  auto way = connect(at, *grasped, releasing, grasping);
  if (!way) return false;
  segments_.push_back({PathSegment::Kind::Transit, {}, armGrasps(keep), std::move(*way)});
  at = *grasped;
  return true;
}

bool PathBuilder::changeGrasp(int from, int to, SystemConfig& at) {
  const std::size_t mark = segments_.size();
  for (const auto& seq : changeSequences(from, to, at)) {
    SystemConfig here = at;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < seq.size() && ok && !stop_.stop(); ++i) ok = changeStep(seq[i], seq[i + 1], here);
    if (ok && !stop_.stop()) {
      ++stats_.regrasps;
      stats_.intermediate += static_cast<int>(seq.size()) - 2;
      at = here;
      return true;
    }
    segments_.resize(mark);
  }
  if (failure_.empty()) failure_ = "no change of grasp";
  return false;
}

// Whether g carries the object along the straight motion a -> b, checked at grid steps.
bool PathBuilder::carriedAlong(int g, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double dp = problem_.settings.positionStep(), dr = problem_.settings.rotationStep();
  const Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
  const int n = std::max(1, static_cast<int>(std::ceil(std::max((b.translation() - a.translation()).norm() / dp,
                                                                turn.angle() / dr))));
  ObjectCheck prev(a);
  for (int k = 1; k <= n; ++k) {
    SystemConfig ends[2];
    ends[0].object = a;
    ends[1].object = b;
    ObjectCheck next(interpolate(ends[0], ends[1], static_cast<double>(k) / n).object);
    if (!eval_.carries(prev, next, g)) return false;
    prev = std::move(next);
  }
  return true;
}

// The transfer path of one layer: its object configurations, shortcut where g carries the object
// straight (appendix B's smoothing), then sampled at half grid steps with g's arms at every one.
std::optional<std::vector<SystemConfig>> PathBuilder::transfer(int g, const Layer& layer, const SystemConfig& at) {
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = layer.from; i <= layer.to; ++i) poses.push_back(path_[i].X_WO);
  shortcutPath(poses, [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return carriedAlong(g, a, b); });
  const double dp = 0.5 * problem_.settings.positionStep(), dr = 0.5 * problem_.settings.rotationStep();
  std::vector<SystemConfig> out{at};
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Eigen::AngleAxisd turn(poses[i].linear() * poses[i - 1].linear().transpose());
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(
                                  (poses[i].translation() - poses[i - 1].translation()).norm() / dp, turn.angle() / dr))));
    SystemConfig a = at, b = at;
    a.object = poses[i - 1];
    b.object = poses[i];
    for (int k = 1; k <= n; ++k) {
      const SystemConfig prev = out.back();
      auto q = configOf(g, interpolate(a, b, static_cast<double>(k) / n).object, prev, &prev);
      if (!q) return failure_ = "IK fails along a transfer path", std::nullopt;
      out.push_back(std::move(*q));
    }
  }
  if (!transferFree(g, out)) return failure_ = "a transfer motion collides between its configurations", std::nullopt;
  return out;
}

}  // namespace planner::plan3d
