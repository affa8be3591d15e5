// Transit planning against OMPL's RRTConnect (docs/benchmarks.md), with the same collision
// checker, on transit tasks frozen in benchmarks/data/transit_tasks.json: the free part of every
// transit of the shipped 3D examples' seed-1 plans (after the retreat, before the approach), and
// for each a task whose straight line collides (the same start, a free goal drawn at random).
// TaskAnim's TransitPlanner::plan (straight line, RRT-Connect, shortcuts; every motion certified
// free from clearances) against OMPL's RRTConnect (solve only) whose state validity checks call
// the same TransitPlanner::free and whose motion checks sample it (at the problem's transit step
// unless told).
// Both answers are then checked by the validator's checker (CollisionContext::checkSegment, FCL
// broadphase) at 0.001 rad. Built only when OMPL (Debian libompl-dev) is installed; OMPL is a
// peer in this benchmark, never a dependency of TaskAnim.
//
//   taskanim_transit_vs_ompl [--repeat N] [--ompl-limit S] [--ompl-step RAD] [--tasks FILE] [--only K] [--write FILE]
//
// --ompl-step: OMPL's motion checks sample this far apart (default the transit step, 0.01 rad;
// 0.001 is the step at which both answers are checked afterwards). --only K: task K alone.
// --write FILE plans the examples (seed 1) and writes the tasks instead of timing them.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/collision/collision_world.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/plan3d/transit.hpp"

using namespace planner;
using namespace planner::plan3d;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using nlohmann::json;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Task {
  std::string scene;
  std::shared_ptr<Plan3dProblem> problem;
  TransitTask task;
  bool blocked = false;  ///< generated: the straight line collides
};

std::shared_ptr<Plan3dProblem> problemOf(const std::string& name) {
  static std::map<std::string, std::shared_ptr<Plan3dProblem>> loaded;
  auto& p = loaded[name];
  if (!p)
    p = std::make_shared<Plan3dProblem>(
        loadPlan3dProblem(std::string(TASKANIM_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml"));
  return p;
}

// The free part of every transit segment of a plan, over the joints that change (as the planner
// makes its tasks: a hand that holds keeps its joints).
std::vector<Task> tasksOf(const std::string& name) {
  auto problem = problemOf(name);
  const PlanResult r = Plan3dPlanner(problem).solve(Termination::after(60));
  std::vector<Task> out;
  if (!r.ok()) return out;
  for (const auto& seg : r.path.segments) {
    if (seg.kind != PathSegment::Kind::Transit || seg.configs.size() < 4) continue;
    TransitTask t = transitTaskBetween(*problem->cell, seg.configs[1], seg.configs[seg.configs.size() - 2]);
    if (!t.moving.empty()) out.push_back({name, problem, std::move(t)});
  }
  return out;
}

// The task with the same start and moving joints and a goal drawn free at random whose straight
// line from the start collides (nothing after 200 draws).
std::optional<Task> blockedVariant(const Task& t, Rng& rng) {
  BodyChecker checker(t.problem->cell->buildCollisionWorld());
  TransitPlanner planner(*t.problem, checker);
  planner.bind(t.task);
  const Eigen::VectorXd a = planner.stacked(t.task.start);
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd x(a.size());
    for (int i = 0; i < x.size(); ++i) x[i] = rng.uniform(planner.lower()[i], planner.upper()[i]);
    if (!planner.free(x) || planner.motionFree(a, x)) continue;
    Task v = t;
    std::vector<Eigen::VectorXd> arms = t.task.start;
    planner.unstack(x, arms);
    for (std::size_t j = 0; j < v.task.moving.size(); ++j) v.task.goal[j] = arms[static_cast<std::size_t>(v.task.moving[j])];
    v.blocked = true;
    return v;
  }
  return std::nullopt;
}

json vectorJson(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
Eigen::VectorXd jsonVector(const json& j) {
  const auto v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<long>(v.size()));
}

json taskJson(const Task& t) {
  json j{{"scene", t.scene}, {"blocked", t.blocked}, {"moving", t.task.moving}, {"joints", t.task.joints}};
  j["X_WO"] = std::vector<double>(t.task.X_WO.matrix().data(), t.task.X_WO.matrix().data() + 16);
  for (const auto& q : t.task.start) j["start"].push_back(vectorJson(q));
  for (const auto& q : t.task.goal) j["goal"].push_back(vectorJson(q));
  return j;
}

Task jsonTask(const json& j) {
  Task t{j.at("scene").get<std::string>(), problemOf(j.at("scene").get<std::string>()), {}, j.at("blocked").get<bool>()};
  const auto m = j.at("X_WO").get<std::vector<double>>();
  t.task.X_WO.matrix() = Eigen::Map<const Eigen::Matrix4d>(m.data());
  for (const auto& q : j.at("start")) t.task.start.push_back(jsonVector(q));
  for (const auto& q : j.at("goal")) t.task.goal.push_back(jsonVector(q));
  t.task.moving = j.at("moving").get<std::vector<int>>();
  t.task.joints = j.at("joints").get<std::vector<std::vector<int>>>();
  return t;
}

const char* kScenes[] = {"general6r_window", "general6r_bar",  "general6r_tee",      "general6r_slide",    "general6r_wheel",
                         "puma_handover",    "three_puma_box", "dual_puma_handover", "puma_table_handover"};

int writeTasks(const std::string& file) {
  json all = json::array();
  Rng rng(1);
  for (const char* s : kScenes)
    for (auto& t : tasksOf(s)) {
      all.push_back(taskJson(t));
      if (auto v = blockedVariant(t, rng)) all.push_back(taskJson(*v));
    }
  std::ofstream(file) << all.dump(1) << "\n";
  std::printf("%zu tasks written to %s\n", all.size(), file.c_str());
  return 0;
}

std::vector<Task> readTasks(const std::string& file) {
  std::ifstream in(file);
  if (!in) {
    std::fprintf(stderr, "taskanim_transit_vs_ompl: cannot read %s\n", file.c_str());
    std::exit(1);
  }
  std::vector<Task> out;
  for (const auto& j : json::parse(in)) out.push_back(jsonTask(j));
  return out;
}

// The validator's check of a composite path: every motion by the FCL broadphase context at
// `resolution`, the hands that stay allowed to touch the object and the object its support.
bool validated(const Task& t, TransitPlanner& planner, const std::vector<Eigen::VectorXd>& path, double resolution) {
  const Workcell& cell = *t.problem->cell;
  CollisionContext ctx(t.problem->cell->buildCollisionWorld());
  ContactAllowance allowed;
  const int object = ctx.world().objectBody();
  for (int b = 0; b < ctx.world().numBodies(); ++b)
    if (ctx.world().body(b).kind == BodyKind::Obstacle && object >= 0) allowed.emplace_back(std::min(b, object), std::max(b, object));
  planner.bind(t.task);
  for (int m = 0; m < static_cast<int>(cell.manipulators.size()); ++m) {
    bool moves = false;
    for (std::size_t k = 0; k < t.task.moving.size(); ++k)
      for (int j : cell.manipulator(m).joints)
        if (cell.manipulator(m).arm == t.task.moving[k] &&
            std::find(t.task.joints[k].begin(), t.task.joints[k].end(), j) != t.task.joints[k].end())
          moves = true;
    if (!moves)
      for (const auto& p : cell.handContacts(ctx.world(), m)) allowed.push_back(p);
  }
  SystemConfig a{t.task.start, t.task.X_WO}, b = a;
  for (std::size_t i = 1; i < path.size(); ++i) {
    planner.unstack(path[i - 1], a.arms);
    planner.unstack(path[i], b.arms);
    if (ctx.checkSegment(a, b, resolution, allowed).collision) return false;
  }
  return true;
}

class SameMotions : public ob::MotionValidator {
 public:
  SameMotions(const ob::SpaceInformationPtr& si, TransitPlanner& p, int n, double step)
      : ob::MotionValidator(si), p_(p), n_(n), step_(step) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return p_.motionFree(vec(s1), vec(s2), step_);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    const bool ok = checkMotion(s1, s2);
    if (!ok) last.second = 0.0;
    return ok;
  }
  Eigen::VectorXd vec(const ob::State* s) const {
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    return Eigen::Map<const Eigen::VectorXd>(r->values, n_);
  }

 private:
  TransitPlanner& p_;
  int n_;
  double step_;  ///< rad between samples (<= 0: the problem's transit step)
};

struct Answer {
  double seconds = 0;
  bool solved = false;
  std::vector<Eigen::VectorXd> path;
};

// OMPL's RRTConnect on the task, solve only.
Answer solveWithOmpl(const Task& t, TransitPlanner& planner, double limit, unsigned seed, double step) {
  planner.bind(t.task);
  std::vector<Eigen::VectorXd> goal_arms = t.task.start;
  for (std::size_t j = 0; j < t.task.moving.size(); ++j)
    goal_arms[static_cast<std::size_t>(t.task.moving[j])] = t.task.goal[j];
  const Eigen::VectorXd a = planner.stacked(t.task.start), b = planner.stacked(goal_arms);
  const int n = static_cast<int>(a.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {  // the bounds hold start and goal
    bounds.setLow(i, std::min({planner.lower()[i], a[i], b[i]}));
    bounds.setHigh(i, std::max({planner.upper()[i], a[i], b[i]}));
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  auto si = ss.getSpaceInformation();
  auto motions = std::make_shared<SameMotions>(si, planner, n, step);
  ss.setStateValidityChecker([&](const ob::State* s) { return planner.free(motions->vec(s)); });
  si->setMotionValidator(motions);
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < n; ++i) start[static_cast<unsigned>(i)] = a[i], goal[static_cast<unsigned>(i)] = b[i];
  ss.setStartAndGoalStates(start, goal);
  auto rrt = std::make_shared<og::RRTConnect>(si);
  rrt->setRange(0.4);  // TaskAnim's extension step
  ss.setPlanner(rrt);
  ompl::RNG::setSeed(seed);
  ss.setup();  // not timed
  const auto t0 = std::chrono::steady_clock::now();
  // Not SimpleSetup::solve(seconds): for a second or more it checks the time from a thread of its own.
  const ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(limit));
  Answer out{seconds(t0), status == ob::PlannerStatus::EXACT_SOLUTION, {}};
  if (out.solved)
    for (const ob::State* s : ss.getSolutionPath().getStates()) out.path.push_back(motions->vec(s));
  return out;
}

struct Tally {
  std::vector<double> medians;
  int failed = 0, invalid = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5, only = -1;
  double limit = 20, ompl_step = 0;
  std::string file = std::string(TASKANIM_SOURCE_DIR) + "/benchmarks/data/transit_tasks.json";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--ompl-limit" && i + 1 < argc)
      limit = std::atof(argv[++i]);
    else if (a == "--ompl-step" && i + 1 < argc)
      ompl_step = std::atof(argv[++i]);
    else if (a == "--only" && i + 1 < argc)
      only = std::atoi(argv[++i]);
    else if (a == "--tasks" && i + 1 < argc)
      file = argv[++i];
    else if (a == "--write" && i + 1 < argc)
      return writeTasks(argv[++i]);
    else {
      std::fprintf(stderr, "usage: taskanim_transit_vs_ompl [--repeat N] [--ompl-limit S] [--ompl-step RAD] [--tasks FILE] [--only K] [--write FILE]\n");
      return 2;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::vector<Task> tasks = readTasks(file);
  if (only >= 0) tasks = {tasks.at(static_cast<std::size_t>(only))};
  Tally ours, theirs;
  double search = 0;
  std::size_t lazy_failures = 0;
  std::size_t certified_configs = 0, pair_bounds = 0, distances = 0, checks_ompl = 0;
  std::printf(
      "| task | scene | kind | moving joints | TaskAnim median ms | OMPL RRTConnect median ms | "
      "TaskAnim failed / invalid | OMPL failed / invalid |\n|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    std::vector<double> a, b;
    int fa = 0, fb = 0, ia = 0, ib = 0;
    std::size_t joints = 0;
    for (const auto& j : t.task.joints) joints += j.size();
    for (int r = 0; r < repeat; ++r) {
      BodyChecker checker(t.problem->cell->buildCollisionWorld());
      TransitPlanner planner(*t.problem, checker);
      Rng rng(static_cast<std::uint64_t>(r + 1));
      const auto t0 = std::chrono::steady_clock::now();
      const auto path = planner.plan(t.task, rng, Termination::after(limit));
      a.push_back(seconds(t0));
      search += planner.stats().search_seconds;
      lazy_failures += planner.stats().lazy_failures;
      certified_configs += planner.certifierStats().configurations;
      pair_bounds += planner.certifierStats().pair_bounds;
      distances += checker.distanceQueries();
      if (!path) ++fa;
      else if (!validated(t, planner, *path, TransitPlanner::kFineStep)) ++ia;
      const std::size_t before = planner.stats().configuration_checks;
      const Answer o = solveWithOmpl(t, planner, limit, static_cast<unsigned>(r + 1), ompl_step);
      checks_ompl += planner.stats().configuration_checks - before;
      b.push_back(o.seconds);
      if (!o.solved) ++fb;
      else if (!validated(t, planner, o.path, TransitPlanner::kFineStep)) ++ib;
    }
    ours.medians.push_back(median(a));
    theirs.medians.push_back(median(b));
    ours.failed += fa, ours.invalid += ia, theirs.failed += fb, theirs.invalid += ib;
    std::printf("| %zu | %s | %s | %zu | %.3f | %.3f | %d / %d | %d / %d |\n", i, t.scene.c_str(),
                t.blocked ? "straight line collides" : "plan's", joints, 1e3 * median(a), 1e3 * median(b), fa, ia, fb, ib);
    std::fflush(stdout);
  }
  for (const bool blocked : {false, true}) {
    std::vector<double> a, b;
    for (std::size_t i = 0; i < tasks.size(); ++i)
      if (tasks[i].blocked == blocked) a.push_back(ours.medians[i]), b.push_back(theirs.medians[i]);
    std::printf("the %zu tasks %s: TaskAnim %.3f ms, OMPL %.3f ms median\n", a.size(),
                blocked ? "whose straight line collides" : "of the plans", 1e3 * median(a), 1e3 * median(b));
  }
  const std::size_t runs = tasks.size() * static_cast<std::size_t>(repeat);
  std::printf(
      "\nmedian over %zu tasks: TaskAnim %.3f ms, OMPL RRTConnect %.3f ms (OMPL / TaskAnim %.1fx)\n"
      "of %zu runs: TaskAnim failed %d, invalid at %.3f rad %d; OMPL failed %d, invalid %d\n",
      tasks.size(), 1e3 * median(ours.medians), 1e3 * median(theirs.medians),
      median(theirs.medians) / std::max(1e-12, median(ours.medians)), runs, ours.failed, TransitPlanner::kFineStep,
      ours.invalid, theirs.failed, theirs.invalid);
  std::printf(
      "TaskAnim: search and shortcuts %.3f s, %zu lazy paths not certified; %zu certified configurations, %zu pair "
      "bounds, %zu FCL distances; OMPL's state checks %zu\n",
      search, lazy_failures, certified_configs, pair_bounds, distances, checks_ompl);
  return 0;
}
