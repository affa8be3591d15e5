#include "planner/plan3d/object_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace planner::plan3d {

namespace {
constexpr int kEscapes = 4;       // K of appendix C.1: random walks per local minimum
constexpr int kShortestWalk = 5;  // RANDOM-TIME: steps of a walk, uniform in [5, 40]
constexpr int kLongestWalk = 40;
constexpr std::size_t kLongestPath = 200000;
}  // namespace

ObjectSearch::ObjectSearch(GraspEvaluator& evaluator, const ObjectPotential& potential, std::uint64_t seed,
                           const Termination& stop, int initial_walk)
    : initial_walk_(initial_walk),
      eval_(evaluator),
      u_(potential),
      rng_(seed),
      stop_(stop),
      goal_(evaluator.problem().cell->searchGoal()),
      dp_(evaluator.problem().settings.positionStep()),
      dr_(evaluator.problem().settings.rotationStep()) {
  // A change of grasp in the air takes a second manipulator holding while the first lets go.
  std::vector<int> hands;
  for (const auto& g : evaluator.problem().grasps.assignments)
    for (const auto& w : g.working)
      if (std::find(hands.begin(), hands.end(), w.manipulator) == hands.end()) hands.push_back(w.manipulator);
  air_regrasps_ = hands.size() >= 2;
}

ObjectCheck& ObjectSearch::check(const Eigen::Isometry3d& X) {
  if (!have_last_ || !samePose(last_.X_WO, X, 0.0)) {
    last_ = ObjectCheck(X);
    have_last_ = true;
  }
  return last_;
}

// One of the twelve grid moves: +-dp along a world axis, or +-dr about a world axis through `centre`.
Eigen::Isometry3d ObjectSearch::move(const Eigen::Isometry3d& X, int m, const Eigen::Vector3d& centre) const {
  const int axis = (m / 2) % 3;
  const double sign = m % 2 ? -1.0 : 1.0;
  Eigen::Isometry3d out = X;
  if (m < 6) {
    out.translation()[axis] += sign * dp_;
    return out;
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(sign * dr_, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
  out.linear() = R * X.linear();
  out.translation() = centre + R * (X.translation() - centre);
  return out;
}

bool ObjectSearch::step(Path& path, const Eigen::Isometry3d& X) {
  ++result_.steps_tried;
  if (path.size() >= kLongestPath) return false;
  ObjectCheck& from = check(path.back().X_WO);
  candidate_ = ObjectCheck(X);
  std::vector<int> carried = eval_.carried(from, candidate_, path.back().held());
  if (carried.empty()) return false;
  slideIn(candidate_, carried);
  ObjectNode node;
  node.X_WO = X;
  node.carried = std::move(carried);
  path.push_back(std::move(node));
  std::swap(last_, candidate_);
  return true;
}

// Sliding grasps (thesis 4.4): GL at the new configuration also gets the sliding neighbours of
// the assignments that carried the object there, those that hold it there with the sliding arm
// within `sliding.step` of its neighbour's configuration.
void ObjectSearch::slideIn(ObjectCheck& at, std::vector<int>& carried) {
  const Plan3dProblem& p = eval_.problem();
  if (!p.settings.sliding.enabled) return;
  std::vector<int> extra;
  for (int g2 : carried)
    for (int g1 : p.slides[static_cast<std::size_t>(g2)]) {
      if (std::binary_search(carried.begin(), carried.end(), g1) ||
          std::find(extra.begin(), extra.end(), g1) != extra.end() || !eval_.holds(at, g1))
        continue;
      if (eval_.armChange(at, p.grasps.assignments[static_cast<std::size_t>(g2)],
                          p.grasps.assignments[static_cast<std::size_t>(g1)]) <= p.settings.sliding.step)
        extra.push_back(g1);
    }
  carried.insert(carried.end(), extra.begin(), extra.end());
  std::sort(carried.begin(), carried.end());
}

// No grid neighbour of X is free of the obstacles (the object alone).
bool ObjectSearch::stuck(const Eigen::Isometry3d& X) {
  for (int m = 0; m < 12; ++m) {
    ObjectCheck next(move(X, m, X * u_.controlPoint(0)));
    if (eval_.objectFree(next)) return false;
  }
  return true;
}

Eigen::Isometry3d ObjectSearch::goalFor(const Eigen::Isometry3d& X, std::size_t* element) const {
  return eval_.problem().cell->nearestGoal(goal_, X, element);
}

bool ObjectSearch::atGoal(const Path& path) const {
  return samePose(path.back().X_WO, goalFor(path.back().X_WO));
}

// A step along the straight line to the goal in control point `point`'s grid: rotation about
// that point, its translation, both divided into grid steps. Taken when it does not raise the
// point's potential (near the goal: always). The goal is the look-alike of it nearest X.
bool ObjectSearch::lineStep(Path& path, std::size_t point) {
  const Eigen::Isometry3d& X = path.back().X_WO;
  std::size_t element = 0;
  const Eigen::Isometry3d goal = goalFor(X, &element);
  const Eigen::Vector3d a = X * u_.controlPoint(point), a_goal = goal * u_.controlPoint(point);
  const Eigen::AngleAxisd turn(goal.linear() * X.linear().transpose());
  const Eigen::Vector3d d = a_goal - a;
  const int n = static_cast<int>(std::ceil(std::max(d.norm() / dp_, turn.angle() / dr_) - 1e-9));
  if (n <= 0) return false;
  Eigen::Isometry3d next = goal;
  if (n > 1) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(turn.angle() / n, turn.axis()).toRotationMatrix();
    next.linear() = R * X.linear();
    next.translation() = a + d / n + R * (X.translation() - a);
  }
  if (n > 2 && u_.point(point, next, element) > u_.point(point, X, element) + 1e-9) return false;
  if (!step(path, next)) return false;
  ++result_.gradient_steps;
  return true;
}

// Steepest descent of U over the twelve neighbours, rotations about the first control point.
bool ObjectSearch::descend(Path& path) {
  const Eigen::Isometry3d X = path.back().X_WO;
  const double u0 = u_(X);
  const Eigen::Vector3d centre = X * u_.controlPoint(0);
  std::vector<std::pair<double, int>> order;
  for (int m = 0; m < 12; ++m) order.emplace_back(u_(move(X, m, centre)), m);
  std::sort(order.begin(), order.end());
  for (const auto& [u, m] : order) {
    if (u >= u0 - 1e-12) break;
    if (step(path, move(X, m, centre))) {
      ++result_.gradient_steps;
      return true;
    }
  }
  return false;
}

// Stuck: if motion assignments that GL has lost hold the object here, GL becomes all of them
// (a regrasp there). Only where one is possible: the object rests on its support (at the
// scene's start or goal, or on its mount), or more than one manipulator may hold it (one hand
// alone cannot change its grasp in the air).
bool ObjectSearch::resetGl(Path& path) {
  ObjectNode& node = path.back();
  if (node.reset_tried) return false;
  node.reset_tried = true;
  if (!air_regrasps_ && eval_.problem().cell->stateSupport(node.X_WO, 1e-9) < 0) return false;
  std::vector<int> all = eval_.holding(check(node.X_WO), false);
  if (all.size() <= node.held().size()) return false;
  node.reset = std::move(all);
  ++result_.resets;
  return true;
}

void ObjectSearch::gradient(Path& path) {
  while (!stop_.stop() && !atGoal(path)) {
    const double u_start = u_(path.back().X_WO);
    bool moved = false;
    for (std::size_t i = 0; i < u_.points() && !atGoal(path); ++i)
      while (!atGoal(path) && lineStep(path, i)) moved = true;
    while (!atGoal(path) && descend(path)) moved = true;
    if (atGoal(path)) return;
    if (!moved) {
      if (resetGl(path)) continue;
      return;
    }
    if (u_(path.back().X_WO) >= u_start - 1e-9) return;
  }
}

void ObjectSearch::randomWalk(Path& path, int steps) {
  for (int s = 0; s < steps && !stop_.stop(); ++s) {
    bool moved = false;
    for (int attempt = 0; attempt < 12 && !moved; ++attempt) {
      const Eigen::Isometry3d X = path.back().X_WO;
      moved = step(path, move(X, static_cast<int>(rng_.below(12)), X * u_.controlPoint(0)));
    }
    if (!moved) return;
    ++result_.random_steps;
  }
}

// Up to K random walks from the local minimum at the path's end, each followed by gradient
// motion; the first that ends lower is appended. The failed walks are kept for BACKTRACK.
bool ObjectSearch::escape(Path& path, std::vector<Path>& walks) {
  const double u_loc = u_(path.back().X_WO);
  for (int k = 0; k < kEscapes && !stop_.stop(); ++k) {
    Path tail{path.back()};
    randomWalk(tail, kShortestWalk + static_cast<int>(rng_.below(kLongestWalk - kShortestWalk + 1)));
    const std::size_t walked = tail.size();
    gradient(tail);
    if (atGoal(tail) || u_(tail.back().X_WO) < u_loc) {
      path.insert(path.end(), std::make_move_iterator(tail.begin() + 1), std::make_move_iterator(tail.end()));
      ++result_.escapes;
      return true;
    }
    tail.resize(walked);
    walks.push_back(std::move(tail));
  }
  return false;
}

// BACKTRACK: a random point of one of the failed walks or of the path, then gradient motion.
void ObjectSearch::backtrack(Path& path, const std::vector<Path>& walks) {
  if (walks.empty()) return;
  const Path& walk = walks[rng_.below(walks.size())];
  if (walk.size() > 1 && rng_.uniform() < 0.5) {
    const std::size_t keep = 1 + rng_.below(walk.size() - 1);
    path.insert(path.end(), walk.begin() + 1, walk.begin() + static_cast<long>(keep) + 1);
  } else if (path.size() > 1) {
    path.resize(1 + rng_.below(path.size()));
  }
  have_last_ = false;
  gradient(path);
}

// A mounted object turns about its axis only, so its path is the turn from the initial pose to
// the goal (by the goal's `turned`, else the shorter way) in grid steps. Where GL carries it no
// further, GL is reset there (a regrasp: the mount holds the object meanwhile); where a reset
// adds nothing, the search steps back a node for a reset there (each a backtrack).
ObjectSearchResult ObjectSearch::turn() {
  const Workcell& cell = *eval_.problem().cell;
  const Mount& mount = cell.object.mount;
  const Eigen::Isometry3d X0 = cell.initial.config.object;
  const double total = std::isnan(cell.goal.turned) ? mount.turnBetween(X0, goal_).value_or(0.0) : cell.goal.turned;
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(total) / dr_ - 1e-9)));
  auto pose = [&](std::size_t k) {
    return static_cast<int>(k) >= n ? goal_
                                    : Eigen::Isometry3d(X0 * Eigen::AngleAxisd(total * static_cast<double>(k) / n, mount.axis));
  };
  Path path(1);
  path[0].X_WO = X0;
  path[0].reset = eval_.holding(check(X0), false);
  if (path[0].reset.empty()) {
    result_.status = ObjectSearchStatus::NoGraspAtStart;
    result_.reason = "no motion grasp assignment holds the object at its initial configuration";
    return result_;
  }
  while (static_cast<int>(path.size()) <= n && !stop_.stop()) {
    if (step(path, pose(path.size()))) {
      ++result_.gradient_steps;
      continue;
    }
    bool reset = resetGl(path);
    while (!reset && path.size() > 1 &&
           ++result_.backtracks <= static_cast<std::size_t>(eval_.problem().settings.backtracks)) {
      path.pop_back();
      have_last_ = false;
      reset = resetGl(path);
    }
    if (!reset) break;
  }
  const double reached = total * static_cast<double>(path.size() - 1) / n;
  char text[160];
  std::snprintf(text, sizeof text,
                "no motion grasp assignment turns the object on from %.1f deg of the %.1f deg to go, even after "
                "regrasps",
                reached * 180 / M_PI, total * 180 / M_PI);
  return finish(path, static_cast<int>(path.size()) > n, text);
}

// The search's end: the path when found, else why not (stopped, or `not_found`).
ObjectSearchResult ObjectSearch::finish(Path& path, bool found, const std::string& not_found) {
  if (found) {
    result_.status = ObjectSearchStatus::Found;
    result_.path = std::move(path);
  } else if (stop_.stop()) {
    result_.status = ObjectSearchStatus::Stopped;
    result_.reason = "stopped before the object reached its goal";
  } else {
    result_.status = ObjectSearchStatus::NotFound;
    result_.reason = not_found;
  }
  return result_;
}

// Why the object cannot end at its goal or at any of the goal's look-alikes, or "".
std::string ObjectSearch::goalProblem() {
  const Workcell& cell = *eval_.problem().cell;
  bool free = false;
  for (const Eigen::Isometry3d& X : cell.goalSymmetry().lookAlikes(goal_)) {
    if (stuck(X)) continue;
    free = true;
    ObjectCheck at(X);
    if (!eval_.holding(at, false).empty()) return {};
  }
  if (!free)
    return "the object cannot reach its goal configuration: none of the goal's twelve grid neighbours is free "
           "of the obstacles (does it sink into its support?)";
  return "no motion grasp assignment holds the object at its goal configuration";
}

ObjectSearchResult ObjectSearch::run() {
  const Workcell& cell = *eval_.problem().cell;
  if (cell.object.mount.mounted()) return turn();
  ObjectCheck start(cell.initial.config.object);
  ObjectNode first;
  first.X_WO = start.X_WO;
  const int held = heldAssignment(eval_.problem(), cell.initial);
  if (held >= 0) {  // a held start: the hands that hold carry the object off, from where they are
    for (const auto& w : eval_.problem().grasps.assignments[static_cast<std::size_t>(held)].working)
      eval_.place(start, w, cell.initial.config.arms[static_cast<std::size_t>(cell.manipulator(w.manipulator).arm)]);
    if (!eval_.holds(start, held)) {
      result_.status = ObjectSearchStatus::NoGraspAtStart;
      result_.reason = "the initial state's grasps (" + describeGrasps(cell.initial) +
                       ") do not hold the object there: an arm collides or its joints are off the grasp";
      return result_;
    }
    first.reset = {held};
  } else {
    first.reset = eval_.holding(start, false);
  }
  if (first.reset.empty()) {
    result_.status = ObjectSearchStatus::NoGraspAtStart;
    result_.reason = "no motion grasp assignment holds the object at its initial configuration";
    return result_;
  }
  if (stuck(start.X_WO)) {
    result_.status = ObjectSearchStatus::NoGraspAtStart;
    result_.reason =
        "the object cannot leave its initial configuration: none of its twelve grid neighbours is free of "
        "the obstacles (does it sink into its support?)";
    return result_;
  }
  if (std::string why = goalProblem(); !why.empty()) {
    result_.status = ObjectSearchStatus::NoGraspAtGoal;
    result_.reason = why;
    return result_;
  }
  Path path{first};
  if (initial_walk_ > 0) randomWalk(path, initial_walk_);
  gradient(path);
  while (!atGoal(path) && !stop_.stop()) {
    std::vector<Path> walks;
    if (escape(path, walks) || stop_.stop()) continue;
    if (++result_.backtracks > static_cast<std::size_t>(eval_.problem().settings.backtracks)) break;
    backtrack(path, walks);
  }
  const bool found = atGoal(path);
  if (found && !stop_.stop() && !approach(path))
    return finish(path, false,
                  "the object reached the start of its approach to the wearer, but no motion grasp assignment "
                  "carries it along the approach to the worn pose");
  return finish(path, found,
                "RPP* found no object path along which motion grasp assignments carry the object to its goal (" +
                    std::to_string(result_.backtracks - 1) + " backtracks)");
}

// A worn goal's last stretch: straight from the search's goal (the approach's start) to the worn
// pose in grid steps; where GL runs out, it is reset to every motion assignment holding there
// (a regrasp), once per node.
bool ObjectSearch::approach(Path& path) {
  const Eigen::Isometry3d& worn = eval_.problem().cell->goal.config.object;
  const Eigen::Vector3d a = goal_.translation(), b = worn.translation();
  if ((b - a).norm() < 1e-12) return true;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / dp_)));
  for (int k = 1; k <= n; ++k) {
    Eigen::Isometry3d X = worn;
    X.translation() = a + (b - a) * (static_cast<double>(k) / n);
    if (step(path, X)) continue;
    ObjectNode& here = path.back();
    if (!here.reset.empty()) return false;
    here.reset = eval_.holding(check(here.X_WO), false);
    here.reset_tried = true;
    ++result_.resets;
    if (here.reset.empty() || !step(path, X)) return false;
  }
  return true;
}

}  // namespace planner::plan3d
