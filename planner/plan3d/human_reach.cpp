#include "planner/plan3d/human_reach.hpp"

#include <algorithm>
#include <limits>

#include "planner/plan3d/hand_phase.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/redundancy.hpp"
#include "planner/plan3d/stroke_smoothing.hpp"
#include "planner/search/fewest_turns.hpp"

namespace planner::plan3d {

namespace {

// How much longer than the first free reach a steadier one may be (its leading hand's path), and
// how many more free reaches are tried for one.
constexpr double kSteadierLength = 1.2;
constexpr int kSteadierTries = 2;
// Random planner paths tried for one on which no joint of a figure turns back more than once.
constexpr int kTurnTries = 3;
}  // namespace

// A figure's hands move as a person reaches (reach_motion.hpp): the first of its human reaches
// (shortest first) that is free, smoothed where it can be, else the first swing to or from rest
// that is free and steady (firstSteady), else the first free one of the reaches to and from rest
// that follow the joints; nothing when none is (or no hand of a figure moves), and the random
// planner then finds the way.
std::optional<std::vector<SystemConfig>> HumanReaches::humanReach(const TransitTask& task, const SystemConfig& a,
                                                                 const SystemConfig& b, ReachEnds ends) {
  // The moving hands' fingers open on the way: the task moves them too.
  TransitTask with_fingers = task;
  for (std::size_t k = 0; k < task.moving.size() && k < task.joints.size(); ++k)
    for (int m : s_.problem.cell->arms[static_cast<std::size_t>(task.moving[k])].manipulators) {
      const Manipulator& man = s_.problem.cell->manipulator(m);
      auto& joints = with_fingers.joints[k];
      if (std::find(joints.begin(), joints.end(), man.joints.front()) == joints.end()) continue;
      for (int f : fingerJoints(*s_.problem.cell, man))
        if (std::find(joints.begin(), joints.end(), f) == joints.end()) joints.push_back(f);
      std::sort(joints.begin(), joints.end());
    }
  auto way = steadiestFree(with_fingers, humanReaches(*s_.problem.cell, a, b, ends), kSteadierTries);
  if (!way) way = firstSteady(with_fingers, swingReaches(*s_.problem.cell, a, b));
  if (!way) way = steadiestFree(with_fingers, restReaches(*s_.problem.cell, a, b), 0);
  if (!way) return way;
  if (mostReversals(*s_.problem.cell, *way) > 1)
    if (auto one_way = oneWay(with_fingers, *way)) way = std::move(one_way);
  ++s_.stats.reaches;
  if (auto in_phase = phased(with_fingers, *way)) return in_phase;
  return way;
}

// `way` with the figures' hands in phase (handsInPhase) where that is free at the fine step and
// turns no joint back more often; nothing otherwise, or when fewer than two hands move.
std::optional<std::vector<SystemConfig>> HumanReaches::phased(const TransitTask& task, const std::vector<SystemConfig>& way) {
  auto phased = handsInPhase(*s_.problem.cell, way);
  if (!phased || mostReversals(*s_.problem.cell, *phased) > std::max(1, mostReversals(*s_.problem.cell, way)) ||
      !wayFree(task, *phased, TransitPlanner::kFineStep))
    return std::nullopt;
  return phased;
}

// The first of `reaches` that is free and turns no joint of a figure's hand back more than once:
// as it is (smoothed where that keeps it so), or steadied (steadied: a reach made of legs often
// turns a joint back where they meet; smoothing it again, which re-solves the arm along the
// hand's new path, undoes that). Nothing when none is.
std::optional<std::vector<SystemConfig>> HumanReaches::firstSteady(const TransitTask& task,
                                                                  std::vector<std::vector<SystemConfig>> reaches) {
  const Workcell& cell = *s_.problem.cell;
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
std::optional<std::vector<SystemConfig>> HumanReaches::freeReach(const TransitTask& task, std::vector<SystemConfig> reach) {
  if (!wayFree(task, reach, 0.0)) return std::nullopt;
  if (auto smooth = smoothed(task, reach)) return smooth;
  return freeMotion(*s_.problem.cell, s_.problem.settings.arm_step, std::move(reach), HandTurns::kFree,
                    [&](const auto& w) { return wayFree(task, w, TransitPlanner::kFineStep); });
}

// Of `reaches` (shortest first), the first free one (freeReach) in which no joint of a figure's
// hand turns back more than once, among the first free one and up to `tries` more free ones at
// most kSteadierLength x as long; else that first free one steadied (steadied) if it can be, else
// as it is.
std::optional<std::vector<SystemConfig>> HumanReaches::steadiestFree(const TransitTask& task,
                                                                    std::vector<std::vector<SystemConfig>> reaches,
                                                                    int tries) {
  const Workcell& cell = *s_.problem.cell;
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
std::optional<std::vector<SystemConfig>> HumanReaches::steadied(const TransitTask& task,
                                                               const std::vector<SystemConfig>& way) {
  std::vector<SystemConfig> steady = way;
  if (steadyJoints(*s_.problem.cell, steady, s_.problem.settings.arm_step).empty()) return std::nullopt;
  if (mostReversals(*s_.problem.cell, steady) > 1 || !wayFree(task, steady, TransitPlanner::kFineStep)) return std::nullopt;
  return steady;
}

// A figure's stroke `way` made C2 (smoothStroke): the smoothest of its smoothings whose every
// motion is free at the fine step; nothing when none is, or the hands of no figure move.
std::optional<std::vector<SystemConfig>> HumanReaches::smoothed(const TransitTask& task,
                                                               const std::vector<SystemConfig>& way) {
  auto coarse = [&](const std::vector<SystemConfig>& w) { return wayFree(task, w, 0.0); };
  auto fine = [&](const std::vector<SystemConfig>& w) { return wayFree(task, w, TransitPlanner::kFineStep); };
  for (double tolerance : kStrokeTolerances)
    if (auto smooth = smoothStroke(*s_.problem.cell, way, tolerance, coarse))
      if (auto free = freeMotion(*s_.problem.cell, s_.problem.settings.arm_step, std::move(*smooth), HandTurns::kFree, fine)) return free;
  return std::nullopt;
}

// Up to kTurnTries paths: the one given, then new ones from the random planner.
std::optional<std::vector<Eigen::VectorXd>> HumanReaches::fewerTurns(const TransitTask& task,
                                                                     const std::vector<Eigen::VectorXd>& path) {
  bool figure = false;
  for (int arm : task.moving) figure = figure || s_.problem.cell->arms[static_cast<std::size_t>(arm)].posture;
  if (!figure || legTurns(path) <= 1) return std::nullopt;
  s_.transit.bind(task);
  std::optional<std::vector<Eigen::VectorXd>> tried = path;
  for (int attempt = 0; attempt < kTurnTries && !s_.stop.stop(); ++attempt) {
    if (attempt > 0 && !(tried = s_.transit.plan(task, s_.rng, s_.stop))) break;  // plan binds the task again
    if (legTurns(*tried) <= 1) return tried;
    if (auto out = boundOneWay(*tried)) return out;
  }
  return std::nullopt;
}

// fewestTurns over the bound task's composite configurations, each leg certified free.
std::optional<std::vector<Eigen::VectorXd>> HumanReaches::boundOneWay(const std::vector<Eigen::VectorXd>& path) {
  const auto certified = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return s_.transit.certifiedFree(a, b); };
  return fewestTurns(path, certified, s_.transit.stackedDepths());
}

// `way` of a figure's hands as a path on which no joint turns back more than once (fewestTurns
// over the task's joints, each leg certified free), between its own ends; nothing when there is
// none.
std::optional<std::vector<SystemConfig>> HumanReaches::oneWay(const TransitTask& task, const std::vector<SystemConfig>& way) {
  s_.transit.bind(task);
  std::vector<Eigen::VectorXd> path;
  for (const SystemConfig& q : way) path.push_back(s_.transit.stacked(q.arms));
  auto steady = boundOneWay(path);
  if (!steady) return std::nullopt;
  std::vector<SystemConfig> out;
  for (const Eigen::VectorXd& x : *steady) {
    out.push_back(way.front());
    s_.transit.unstack(x, out.back().arms);
  }
  out.back() = way.back();
  return out;
}

// Whether every motion of `way` is free for `task`'s moving joints, checked every `step` (<= 0:
// the transit step).
bool HumanReaches::wayFree(const TransitTask& task, const std::vector<SystemConfig>& way, double step) {
  s_.transit.bind(task);
  // The configurations first (a way that collides mostly does at some of them, found at a check
  // each), then what lies between them.
  for (std::size_t i = 1; i < way.size(); ++i)
    if (!s_.transit.free(s_.transit.stacked(way[i].arms))) return false;
  for (std::size_t i = 1; i < way.size(); ++i) {
    const Eigen::VectorXd a = s_.transit.stacked(way[i - 1].arms), b = s_.transit.stacked(way[i].arms);
    if (!(step == TransitPlanner::kFineStep ? s_.transit.fineFree(a, b) : s_.transit.innerFree(a, b, step))) return false;
  }
  return true;
}
}  // namespace planner::plan3d
