#include "planner/plan3d/plan3d.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "planner/core/error.hpp"
#include "planner/core/format.hpp"
#include "planner/core/system_config.hpp"
#include "planner/plan3d/extraction.hpp"
#include "planner/plan3d/hand_closing.hpp"
#include "planner/plan3d/nearer_hand.hpp"
#include "planner/plan3d/object_search.hpp"
#include "planner/plan3d/placement.hpp"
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

std::string kg(double mass) {
  char text[32];
  std::snprintf(text, sizeof text, "%g kg", mass);
  return text;
}

// What is wrong with a state's hold of the object: its grasps are no assignment of the grasp set,
// or one that can only hold the object still; "" when it is a motion assignment.
std::string heldProblem(const Plan3dProblem& p, const TaskState& state, const std::string& what) {
  const int g = heldAssignment(p, state);
  if (g < 0)
    return "the " + what + " state's grasps (" + describeGrasps(state) +
           ") are no grasp assignment of the grasp set (plan3d grasp_classes, grasp_assignments)";
  if (p.grasps.kinds[static_cast<std::size_t>(g)] != GraspKind::Motion)
    return "the " + what + " state's grasps (" + describeGrasps(state) + ") can only hold the object's " +
           kg(p.cell->object.mass) + " still, not carry it (plan3d payload)";
  return {};
}

// Where the object's reference point at the state `what` lies outside the object grid's
// workspace, or "".
std::string outsideWorkspace(const Plan3dProblem& p, const Eigen::Vector3d& x, const std::string& what) {
  const Eigen::AlignedBox3d& w = p.settings.workspace;
  if (w.contains(x)) return {};
  return "the object's " + what + " position " + formatVector(x) + " m lies outside the plan3d workspace (" +
         formatVector(w.min()) + " .. " + formatVector(w.max()) + " m): widen plan3d: workspace";
}

// The start and goal the planner can use: the object resting or held by a motion assignment,
// all grasp sets non-empty.
std::string problemWith(const Plan3dProblem& p) {
  const Workcell& cell = *p.cell;
  if (!cell.hasObject()) return "the scene has no movable object to plan for (motions with nothing held: planArmMotion)";
  if (cell.initial.grasps.empty() && cell.initial.resting_on.empty())
    return "the 3D planner starts with the object resting on a support or held (initial: resting_on or grasps)";
  if (cell.goal.grasps.empty() && cell.goal.resting_on.empty())
    return "the 3D planner ends with the object resting on a support or held (goal: resting_on or grasps)";
  if (!cell.initial.grasps.empty())
    if (std::string why = heldProblem(p, cell.initial, "initial"); !why.empty()) return why;
  if (!cell.goal.grasps.empty())
    if (std::string why = heldProblem(p, cell.goal, "goal"); !why.empty()) return why;
  if (p.grasps.size() == 0)
    return p.too_weak > 0
               ? "the grasp set is empty: every one of its " + std::to_string(p.too_weak) +
                     " assignments is too weak for the object's " + kg(cell.object.mass) + " (plan3d payload)"
               : "the grasp set is empty (plan3d grasp_classes and grasp_assignments make none)";
  bool motion = false;
  for (GraspKind k : p.grasps.kinds) motion = motion || k == GraspKind::Motion;
  if (!motion)
    return "no motion grasp assignment: none of the " + std::to_string(p.grasps.size()) + " can carry the object's " +
           kg(cell.object.mass) + " (plan3d payload, acceleration_ratio)";
  if (cell.object.mount.mounted()) return {};  // its goal is a turn, however far, about its mount
  const Eigen::Isometry3d& X0 = cell.initial.config.object;
  const Eigen::Isometry3d goal = cell.searchGoal();
  if (std::string why = outsideWorkspace(p, X0.translation(), "initial"); !why.empty()) return why;
  if (std::string why = outsideWorkspace(p, goal.translation(), "goal"); !why.empty()) return why;
  // Already where its search ends: a goal that takes hold of it there is the hands' approach
  // (PathBuilder::graspInPlace); any other has nothing for the planner to do.
  if (samePose(X0, cell.nearestGoal(goal, X0, nullptr)) && (cell.goal.grasps.empty() || !cell.initial.grasps.empty()))
    return "the object's goal is where it starts and no hand takes hold of it there: nothing to carry";
  return {};
}

}  // namespace

Plan3dPlanner::Plan3dPlanner(std::shared_ptr<const Plan3dProblem> problem, Plan3dOptions options)
    : problem_(std::move(problem)), options_(std::move(options)) {
  if (!problem_ || !problem_->cell) fail("Plan3dPlanner: no problem");
}

namespace {

void add(std::map<std::string, double>& stats, const std::string& key, double v) {
  stats[key] += v;
}

}  // namespace

void Plan3dPlanner::report(const std::string& stage, const std::string& detail) const {
  if (!options_.progress) return;
  const std::lock_guard<std::mutex> lock(progress_mutex_);
  options_.progress(stage, detail);
}

// One attempt: RPP* from `seed` (after a random walk on restarts), then the extraction. Its
// counts go to run.sums (added over attempts) and run.lasts (the attempt's own).
Outcome<PlanStatus> Plan3dPlanner::attempt(int k, const ObjectPotential& potential, GraspEvaluator& evaluator,
                                           const Termination& stop, AttemptRun& run) const {
  auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t seed = options_.seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(k);
  Rng walk(seed ^ 0xD1B54A32D192ED03ULL);
  ObjectSearch search(evaluator, potential, seed, stop, k == 0 ? 0 : 10 + static_cast<int>(walk.below(40)));
  const ObjectSearchResult found = search.run();
  add(run.sums, "seconds_object_path", since(t0));
  add(run.sums, "resets", static_cast<double>(found.resets));
  add(run.sums, "backtracks", static_cast<double>(found.backtracks));
  add(run.sums, "object_steps_tried", static_cast<double>(found.steps_tried));
  run.lasts["object_path_nodes"] = static_cast<double>(found.path.size());
  Outcome<PlanStatus> out;
  if (!found.ok()) {
    out.status = statusOf(found.status, stop);
    out.reason = found.reason;
    return out;
  }
  report("object path", "attempt " + std::to_string(k + 1) + ": " + std::to_string(found.path.size()) + " configurations");
  t0 = std::chrono::steady_clock::now();
  TransitPlanner transit(*problem_, evaluator.checker());
  Rng rng(seed * 0x9E3779B97F4A7C15ULL + 1);
  PathBuilder builder(evaluator, transit, found.path, rng, stop);
  out = builder.build(run.segments);
  if (!out.ok() && !stop.stop()) report("manipulation path", "attempt " + std::to_string(k + 1) + ": " + out.reason);
  add(run.sums, "seconds_manipulation_path", since(t0));
  add(run.sums, "transit_tasks", static_cast<double>(transit.stats().tasks));
  add(run.sums, "transit_failures", static_cast<double>(transit.stats().failures));
  run.lasts["transfers"] = builder.stats().transfers;
  run.lasts["regrasps"] = builder.stats().regrasps;
  run.lasts["intermediate_grasps"] = builder.stats().intermediate;
  run.lasts["slides"] = builder.stats().slides;
  run.lasts["human_reaches"] = builder.stats().reaches;
  add(run.sums, "layer_candidates_tried", static_cast<double>(builder.stats().candidates_tried));
  return out;
}

// The attempts on `threads` threads, each with its own evaluator and checker. Attempt k's result
// depends on k alone, and the lowest attempt that succeeds wins (those above it are stopped), so
// the answer and its counts are those of attempts 0..k run one after another, on any number of
// threads.
std::vector<Plan3dPlanner::AttemptRun> Plan3dPlanner::attempts(const ObjectPotential& potential,
                                                               const CollisionWorldPtr& world,
                                                               const Termination& stop) const {
  const int n = std::clamp(options_.attempts, 1, kAttempts);
  std::vector<AttemptRun> runs(static_cast<std::size_t>(n));
  std::atomic<int> next{0}, won{n};
  auto work = [&] {
    for (int k = next++; k < n && k < won.load() && !stop.stop(); k = next++) {
      Termination mine = stop;
      mine.orWhen([&won, k] { return won.load() < k; });
      GraspEvaluator evaluator(*problem_, world);
      AttemptRun& run = runs[static_cast<std::size_t>(k)];
      run.out = attempt(k, potential, evaluator, mine, run);
      add(run.sums, "ik_calls", static_cast<double>(evaluator.stats().ik_calls));
      add(run.sums, "collision_checks", static_cast<double>(evaluator.checker().narrowChecks()));
      run.done = !(won.load() < k);
      if (run.out.ok() || run.out.status == PlanStatus::InvalidProblem)
        for (int w = won.load(); k < w && !won.compare_exchange_weak(w, k);) {
        }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, options_.threads); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return runs;
}

PlanResult Plan3dPlanner::solve(const Termination& stop) {
  // The nearer hand first (nearer_hand.hpp), unless it cannot.
  if (options_.nearer_hand)
    if (auto nearer = nearerHandProblem(*problem_)) {
      Plan3dOptions o = options_;
      o.nearer_hand = false;
      o.placements = false;
      o.attempts = 1;  // one object path: where that hand cannot, every hand is tried
      report("nearer hand", "trying the hand nearest the object alone first");
      PlanResult r = Plan3dPlanner(std::make_shared<Plan3dProblem>(std::move(*nearer)), o).solve(stop);
      if (r.ok() || stop.stop()) return r;
    }
  PlanResult direct = solveDirect(stop);
  if (direct.ok() || direct.status != PlanStatus::NoPath || stop.stop() || !options_.placements ||
      problem_->cell->supports.empty())
    return direct;
  return throughPlacement(direct, stop);
}

// No change of grasp in the air linked the object's path: put it down on a support and take it
// up again, each leg planned on its own (the nearest placements first).
PlanResult Plan3dPlanner::throughPlacement(const PlanResult& direct, const Termination& stop) const {
  GraspEvaluator evaluator(*problem_, problem_->cell->buildCollisionWorld());
  const std::vector<PlacementPose> poses = placementPoses(evaluator, kPlacementPoses);
  PlanResult out = direct;
  std::string last;
  std::size_t tried = 0;
  for (const PlacementPose& pose : poses) {
    if (stop.stop()) break;
    ++tried;
    report("placement", "put down " + pose.name);
    PlanResult legs[2];
    PlacementPose down = pose;
    for (int leg = 0; leg < 2; ++leg) {
      auto sub = std::make_shared<Plan3dProblem>(*problem_);
      sub->cell = std::make_shared<const Workcell>(withObjectPutDown(*problem_->cell, down, leg == 0));
      Plan3dOptions o = options_;
      o.placements = false;
      legs[leg] = Plan3dPlanner(sub, o).solve(stop);
      for (const auto& [k, v] : legs[leg].stats) out.stats[k] += v;
      if (!legs[leg].ok()) {
        last = (leg == 0 ? "to " : "from ") + pose.name + ": " + legs[leg].reason;
        break;
      }
      // Put down as a look-alike of the pose (the object's symmetry): taken up from there.
      if (leg == 0) down.X_WO = legs[0].path.segments.back().configs.back().object;
    }
    if (!legs[0].ok() || !legs[1].ok()) continue;
    out.status = PlanStatus::Solved;
    out.reason.clear();
    out.path = joinPaths(std::move(legs[0].path), legs[1].path);
    out.path.scene = direct.path.scene;
    out.path.resting_on = problem_->cell->initial.resting_on;
    // The counts of the whole path: both legs' transfers, their changes of grasp and the put-down.
    out.stats["transfers"] = out.path.stats["transfers"] = out.path.transferCount();
    out.stats["regrasps"] = out.path.stats["regrasps"] = legs[0].stats["regrasps"] + legs[1].stats["regrasps"] + 1;
    out.stats["placements"] = out.path.stats["placements"] = 1;
    out.stats["placement_poses_tried"] = out.path.stats["placement_poses_tried"] = static_cast<double>(tried);
    return out;
  }
  out.status = stop.stop() ? (stop.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut) : PlanStatus::NoPath;
  out.reason = direct.reason + "; nor through a placement: " +
               (poses.empty() ? std::string("no support surface offers one that a motion grasp assignment holds")
                              : std::to_string(tried) + " of the nearest tried (last: " + last + ")");
  return out;
}

namespace {

// The figures' fingers closed over their holds of the planned path (hand_closing.hpp), checked
// at the validator's step; its time is part of the manipulation path's.
void closeFingers(const Workcell& cell, PlanResult& result) {
  const auto t0 = std::chrono::steady_clock::now();
  const HandClosingStats hands = closeHands(cell, result.path.segments, kFingerStep);
  const double seconds = since(t0);
  result.stats["seconds_hand_closing"] = seconds;
  result.stats["seconds_manipulation_path"] += seconds;
  if (hands.holds == 0) return;
  result.stats["hand_holds"] = hands.holds;
  result.stats["hands_closed"] = hands.closed;
  result.stats["hands_partly_closed"] = hands.partly;
  result.stats["hands_left_open"] = hands.left_open;
  result.stats["finger_checks"] = static_cast<double>(hands.checks);
}

}  // namespace

PlanResult Plan3dPlanner::solveDirect(const Termination& stop) const {
  PlanResult result;
  if (std::string why = problemWith(*problem_); !why.empty()) {
    result.status = PlanStatus::InvalidProblem;
    result.reason = why;
    return result;
  }
  const Workcell& cell = *problem_->cell;
  const auto t0 = std::chrono::steady_clock::now();
  const ObjectPotential potential(*problem_, cell.searchGoal(), cell.goalSymmetry(), cell.goal.area ? &*cell.goal.area : nullptr);
  result.stats["seconds_potential"] = since(t0);
  report("potential", "done");
  std::vector<AttemptRun> runs = attempts(potential, cell.buildCollisionWorld(), stop);
  // The attempts in order up to the first that succeeds, as if run one after another.
  Outcome<PlanStatus> last;
  int k = 0;
  const int n = static_cast<int>(runs.size());
  for (; k < n && runs[static_cast<std::size_t>(k)].done; ++k) {
    AttemptRun& run = runs[static_cast<std::size_t>(k)];
    for (const auto& [key, v] : run.sums) add(result.stats, key, v);
    for (const auto& [key, v] : run.lasts) result.stats[key] = v;
    last = run.out;
    if (last.ok() || last.status == PlanStatus::InvalidProblem) {
      result.path.segments = std::move(run.segments);
      break;
    }
  }
  result.stats["attempts"] = k + (k < n && last.ok() ? 1 : 0);
  if (!last.ok() || stop.stop()) {
    result.status = last.ok() ? (stop.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut) : last.status;
    if (stop.timedOut() && result.status != PlanStatus::InvalidProblem) result.status = PlanStatus::TimedOut;
    result.reason = (result.status == PlanStatus::TimedOut
                         ? "the time limit passed after " + std::to_string(k) + " attempts; the last: "
                         : std::string()) +
                    (last.reason.empty() ? "stopped" : last.reason);
    result.path.segments.clear();
    return result;
  }
  if (options_.close_fingers) closeFingers(cell, result);
  report("manipulation path", std::to_string(result.path.segments.size()) + " segments");
  result.path.planner = "plan3d";
  result.path.resting_on = cell.initial.resting_on;
  for (const auto& arm : cell.arms) result.path.arms.push_back(arm.name);
  // The file keeps the counts, not the times: same scene and seed, same bytes.
  for (const auto& [key, v] : result.stats)
    if (key.rfind("seconds_", 0) != 0 && !((key == "slides" || key == "human_reaches") && v == 0)) result.path.stats[key] = v;
  return result;
}

}  // namespace planner::plan3d
