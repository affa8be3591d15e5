#include "planner/plan3d/extraction.hpp"

#include <algorithm>

#include "planner/plan3d/nearer_hand.hpp"
#include "planner/plan3d/slide.hpp"
#include "planner/scene/object_tasks.hpp"

namespace planner::plan3d {

namespace {
constexpr std::size_t kCandidatesPerLayer = 6;

bool contains(const std::vector<int>& sorted, int g) {
  return std::binary_search(sorted.begin(), sorted.end(), g);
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
    : path_(path),
      s_(evaluator, transit, rng, stop),
      reaches_(s_),
      approaches_(s_, reaches_),
      transfers_(s_, path),
      changes_(s_, approaches_),
      held_start_(heldAssignment(s_.problem, s_.problem.cell->initial)),
      held_goal_(heldAssignment(s_.problem, s_.problem.cell->goal)) {}

PathBuilder::~PathBuilder() = default;

Outcome<PlanStatus> PathBuilder::build(std::vector<PathSegment>& out) {
  Outcome<PlanStatus> result;
  auto layers = layersOf(path_, s_.problem.grasps);
  if (!layers) {
    result.status = PlanStatus::NoPath;
    result.reason = "the object path breaks: some configuration is carried in by no assignment";
    return result;
  }
  layers_ = std::move(*layers);
  // An object path of its start alone: the goal holds the object where it rests (the planner
  // refuses any other such goal, problemWith).
  if (layers_.empty() ? graspInPlace() : start()) {
    out = std::move(s_.segments);
    s_.stats.transfers = static_cast<int>(layers_.size());
    s_.stats.regrasps = static_cast<int>(s_.changes.size());
    for (int k : s_.changes) s_.stats.intermediate += k;
    return result;
  }
  result.status =
      s_.stop.stop() ? (s_.stop.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut) : PlanStatus::NoPath;
  result.reason = s_.stop.stop() ? "stopped while linking the transfer paths"
                               : "no transit paths link the transfer paths of the object path" +
                                     (s_.failure.empty() ? std::string() : " (last: " + s_.failure + ")");
  return result;
}

// The first layer: the transit from the initial state to a candidate's grasp, then the rest. A
// held start has no such transit: its hands carry the object off from where they are, the free
// arms keeping their posture.
bool PathBuilder::start() {
  const Workcell& cell = *s_.problem.cell;
  const SystemConfig& at = cell.initial.config;
  if (held_start_ >= 0) {
    ++s_.stats.candidates_tried;
    return walk(1, held_start_, layers_.front().from, at);
  }
  const std::size_t mark = s_.segments.size();
  const Layer& layer = layers_.front();
  const std::vector<int> candidates = nearerFirst(cell, s_.problem.grasps, at, at.object, layer.candidates);
  for (std::size_t k = 0; k < candidates.size() && k < kCandidatesPerLayer && !s_.stop.stop(); ++k) {
    const int g = candidates[k];
    ++s_.stats.candidates_tried;
    SystemConfig waiting = at;  // the free arms wait at home, but for one that holds a riding object
    for (std::size_t a = 0; a < cell.arms.size(); ++a)
      if (!holdsRider(cell, static_cast<int>(a))) waiting.arms[a] = cell.arms[a].home;
    const std::optional<SystemConfig> grasp = s_.configOf(g, at.object, waiting);
    std::vector<int> grasping;
    for (const auto& x : s_.problem.grasps.assignments[static_cast<std::size_t>(g)].working)
      grasping.push_back(x.manipulator);
    if (auto first = grasp ? approaches_.connect(at, *grasp, {}, grasping) : std::nullopt) {
      s_.pushSegment(PathSegment::Kind::Transit, {}, {}, std::move(first->configs), std::move(first->rests));
      if (walk(1, g, layer.from, *grasp)) return true;
    }
    s_.segments.resize(mark);
  }
  return false;
}

// The goal holds the object where it starts: the goal's hands approach their grasps from the
// initial state and the path ends as the goal holds (a transfer of the goal state alone).
bool PathBuilder::graspInPlace() {
  if (held_goal_ < 0 || held_start_ >= 0) return s_.failure = "the object path has no transfer to make", false;
  const Workcell& cell = *s_.problem.cell;
  std::vector<int> grasping;
  for (const auto& w : s_.assignment(held_goal_).working) grasping.push_back(w.manipulator);
  ++s_.stats.candidates_tried;
  auto way = approaches_.connect(cell.initial.config, cell.goal.config, {}, grasping);
  if (!way) return false;
  s_.pushSegment(PathSegment::Kind::Transit, {}, {}, std::move(way->configs), std::move(way->rests));
  pushTransfer(held_goal_, {cell.goal.config});
  return true;
}

// The last transfer path, to the goal, then the transit to the goal state (or, for a held goal,
// finishHeld).
bool PathBuilder::finish(int carrying, std::size_t since, const SystemConfig& at) {
  auto carry = transfers_.transfer(carrying, since, path_.size() - 1, at);
  if (!carry) return false;
  if (held_goal_ >= 0) {
    const std::size_t mark = s_.segments.size(), changes = s_.changes.size();
    if (finishHeld(carrying, held_goal_, std::move(*carry))) return true;
    s_.segments.resize(mark);
    s_.changes.resize(changes);
    return false;
  }
  const SystemConfig end = carry->back();
  pushTransfer(carrying, std::move(*carry));
  std::vector<int> releasing;
  for (const auto& x : s_.problem.grasps.assignments[static_cast<std::size_t>(carrying)].working)
    releasing.push_back(x.manipulator);
  SystemConfig goal = s_.problem.cell->goal.config;
  goal.object = end.object;  // the goal pose or one that looks like it (Workcell::goalSymmetry)
  auto last = approaches_.connect(end, goal, releasing, {});
  if (!last) return false;
  s_.pushSegment(PathSegment::Kind::Transit, {}, {}, std::move(last->configs), std::move(last->rests));
  return true;
}

// A held goal: after the last transfer the grasp changes to the goal's hands where they differ
// (grasp_change.hpp), those hands take the goal's joints (the same grasps: only the IK's
// redundancy may differ), and the free arms go to their goal posture with the object held.
bool PathBuilder::finishHeld(int carrying, int held, std::vector<SystemConfig> carry) {
  const Workcell& cell = *s_.problem.cell;
  SystemConfig end = carry.back();
  pushTransfer(carrying, std::move(carry));
  if (carrying != held && !changes_.changeGrasp(carrying, held, end)) return false;
  const GraspAssignment& g = s_.assignment(held);
  SystemConfig& last = s_.segments.back().configs.back();
  const SystemConfig before = s_.segments.back().configs.size() > 1
                                  ? s_.segments.back().configs[s_.segments.back().configs.size() - 2]
                                  : last;
  for (const auto& w : g.working) {
    const Manipulator& man = cell.manipulator(w.manipulator);
    const auto a = static_cast<std::size_t>(man.arm);
    copyJoints(man.joints, cell.goal.config.arms[a], last.arms[a]);
    if (cell.arms[a].posture) copyJoints(cell.arms[a].posture->joints(), cell.goal.config.arms[a], last.arms[a]);
    if ((last.arms[a] - before.arms[a]).cwiseAbs().maxCoeff() > s_.problem.settings.arm_step)
      return s_.failure = "the hands that hold at the goal cannot take the goal's joints", false;
  }
  if (!transfers_.motionsFree(g, {before, last}))
    return s_.failure = "the hands that hold at the goal collide taking the goal's joints", false;
  end = last;
  if (!transitTaskBetween(cell, end, cell.goal.config).moving.empty()) {
    auto rest = approaches_.connect(end, cell.goal.config, {}, {});
    if (!rest) return false;
    s_.pushSegment(PathSegment::Kind::Transit, {}, s_.armGrasps(g.working), std::move(rest->configs),
                   std::move(rest->rests));
  }
  // The path ends as the goal holds: with a transfer of the goal's hands (of the goal state
  // alone when the last segment is not one), where the next path that starts held joins it.
  if (s_.segments.back().kind != PathSegment::Kind::Transfer) pushTransfer(held, {s_.segments.back().configs.back()});
  return true;
}

void PathBuilder::pushTransfer(int g, std::vector<SystemConfig> configs) {
  s_.pushSegment(PathSegment::Kind::Transfer, s_.armGrasps(s_.problem.grasps.assignments[static_cast<std::size_t>(g)].working),
              {}, std::move(configs));
}

// Depth-first over the layers. `carrying` holds the object at node `since` in `at` and carries
// it at least to layer li's first node. For each candidate of layer li, the change of grasp may
// happen where the layer starts or earlier, wherever the candidate could already carry the object
// (weakly connectable transfer paths overlap): there, then halfway back, then the earliest node.
bool PathBuilder::walk(std::size_t li, int carrying, std::size_t since, const SystemConfig& at) {
  if (s_.stop.stop()) return false;
  if (li == layers_.size()) return finish(carrying, since, at);
  const Layer& layer = layers_[li];
  const std::size_t mark = s_.segments.size();
  const std::vector<int> order = changes_.byRoom(layer.candidates, carrying);
  for (std::size_t k = 0;
       k < order.size() && k < kCandidatesPerLayer && !s_.stop.stop() && changes_.withinBudget(); ++k) {
    const int g = order[k];
    ++s_.stats.candidates_tried;
    const std::size_t earliest = transfers_.carryBack(g, layer.from, since + 1);
    std::vector<std::size_t> nodes{layer.from};
    if ((earliest + layer.from) / 2 < layer.from) nodes.push_back((earliest + layer.from) / 2);
    if (earliest < nodes.back()) nodes.push_back(earliest);
    for (std::size_t c : nodes) {
      auto carry = transfers_.transfer(carrying, since, c, at);
      if (!carry) continue;
      SystemConfig here = carry->back();
      pushTransfer(carrying, std::move(*carry));
      const auto& slides = s_.problem.slides[static_cast<std::size_t>(carrying)];
      const bool slides_to = std::binary_search(slides.begin(), slides.end(), g);
      if (slides_to ? slideGrasp(s_, transfers_, carrying, g, here) : changes_.changeGrasp(carrying, g, here)) {
        if (walk(li + 1, g, c, here)) return true;
        s_.changes.pop_back();
      }
      s_.segments.resize(mark);
    }
  }
  return false;
}

}  // namespace planner::plan3d
