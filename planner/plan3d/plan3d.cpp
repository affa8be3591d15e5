#include "planner/plan3d/plan3d.hpp"

#include <chrono>

#include "planner/core/error.hpp"
#include "planner/plan3d/extraction.hpp"
#include "planner/plan3d/object_search.hpp"
#include "planner/plan3d/potential.hpp"
#include "planner/plan3d/transit.hpp"

namespace planner::plan3d {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PlanStatus statusOf(ObjectSearchStatus s, const Termination& stop) {
  switch (s) {
    case ObjectSearchStatus::Found:
      return PlanStatus::Solved;
    case ObjectSearchStatus::NoGraspAtStart:
    case ObjectSearchStatus::NoGraspAtGoal:
      return PlanStatus::InvalidProblem;
    case ObjectSearchStatus::NotFound:
      return PlanStatus::NoPath;
    case ObjectSearchStatus::Stopped:
      return stop.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut;
  }
  return PlanStatus::NoPath;
}

// The start and goal the planner can use: the object resting, all grasp sets non-empty.
std::string problemWith(const Plan3dProblem& p) {
  const Workcell& cell = *p.cell;
  if (!cell.initial.grasps.empty() || cell.initial.resting_on.empty())
    return "the 3D planner starts with the object resting on a support, no arm holding it (initial: resting_on)";
  if (!cell.goal.grasps.empty() || cell.goal.resting_on.empty())
    return "the 3D planner ends with the object resting on a support, no arm holding it (goal: resting_on)";
  if (p.grasps.size() == 0)
    return p.too_weak > 0 ? "the grasp set is empty: every one of its " + std::to_string(p.too_weak) +
                                " assignments is too weak for the object's " + std::to_string(cell.object.mass) +
                                " kg (plan3d payload)"
                          : "the grasp set is empty (plan3d grasp_classes and grasp_assignments make none)";
  bool motion = false;
  for (GraspKind k : p.grasps.kinds) motion = motion || k == GraspKind::Motion;
  if (!motion)
    return "no motion grasp assignment: none of the " + std::to_string(p.grasps.size()) +
           " can carry the object's " + std::to_string(cell.object.mass) + " kg (plan3d payload, acceleration_ratio)";
  return {};
}

}  // namespace

Plan3dPlanner::Plan3dPlanner(std::shared_ptr<const Plan3dProblem> problem, Plan3dOptions options)
    : problem_(std::move(problem)), options_(std::move(options)) {
  if (!problem_ || !problem_->cell) fail("Plan3dPlanner: no problem");
}

PlanResult Plan3dPlanner::solve(const Termination& stop) {
  PlanResult result;
  auto say = [&](const std::string& stage, const std::string& detail) {
    if (options_.progress) options_.progress(stage, detail);
  };
  if (std::string why = problemWith(*problem_); !why.empty()) {
    result.status = PlanStatus::InvalidProblem;
    result.reason = why;
    return result;
  }
  const Workcell& cell = *problem_->cell;
  auto t0 = std::chrono::steady_clock::now();
  const ObjectPotential potential(*problem_, cell.goal.config.object);
  result.stats["seconds_potential"] = since(t0);
  say("potential", "done");
  const CollisionWorldPtr world = cell.buildCollisionWorld();
  GraspEvaluator evaluator(*problem_, world);
  t0 = std::chrono::steady_clock::now();
  ObjectSearch search(evaluator, potential, options_.seed, stop);
  const ObjectSearchResult found = search.run();
  result.stats["seconds_object_path"] = since(t0);
  result.stats["object_path_nodes"] = static_cast<double>(found.path.size());
  result.stats["resets"] = static_cast<double>(found.resets);
  result.stats["backtracks"] = static_cast<double>(found.backtracks);
  result.stats["object_steps_tried"] = static_cast<double>(found.steps_tried);
  auto finishStats = [&] {
    result.stats["ik_calls"] = static_cast<double>(evaluator.stats().ik_calls);
    result.stats["collision_checks"] = static_cast<double>(evaluator.checker().narrowChecks());
  };
  if (!found.ok()) {
    result.status = statusOf(found.status, stop);
    result.reason = found.reason;
    finishStats();
    return result;
  }
  say("object path", std::to_string(found.path.size()) + " configurations");
  t0 = std::chrono::steady_clock::now();
  TransitPlanner transit(*problem_, evaluator.checker());
  Rng rng(options_.seed * 0x9E3779B97F4A7C15ULL + 1);
  PathBuilder builder(evaluator, transit, found.path, rng, stop);
  std::vector<PathSegment> segments;
  const Outcome<PlanStatus> built = builder.build(segments);
  result.stats["seconds_manipulation_path"] = since(t0);
  result.stats["transit_tasks"] = static_cast<double>(transit.stats().tasks);
  result.stats["transit_failures"] = static_cast<double>(transit.stats().failures);
  result.stats["transfers"] = builder.stats().transfers;
  result.stats["regrasps"] = builder.stats().regrasps;
  result.stats["intermediate_grasps"] = builder.stats().intermediate;
  finishStats();
  if (!built.ok()) {
    result.status = built.status;
    result.reason = built.reason;
    return result;
  }
  say("manipulation path", std::to_string(segments.size()) + " segments");
  result.path.planner = "plan3d";
  result.path.resting_on = cell.initial.resting_on;
  for (const auto& arm : cell.arms) result.path.arms.push_back(arm.name);
  result.path.segments = std::move(segments);
  result.path.stats = result.stats;
  return result;
}

}  // namespace planner::plan3d
