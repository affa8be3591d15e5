// Transit planning against OMPL's RRTConnect (docs/benchmarks.md), with the same collision
// checker: every transit task of the shipped 3D examples' plans (seed 1), from the first to the
// last configuration of the transit's free part (after the retreat, before the approach), solved
// by TaskAnim's RRT-Connect (TransitPlanner::plan: search, shortcut, fine re-check) and by
// OMPL's RRTConnect (solve only) whose state validity and motion checks call the same
// TransitPlanner::free / motionFree. Built only when OMPL (Debian libompl-dev) is installed;
// OMPL is a peer in this benchmark, never a dependency of TaskAnim.
//
//   taskanim_transit_vs_ompl [--repeat N] [--ompl-limit S]

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "planner/plan3d/plan3d.hpp"
#include "planner/plan3d/transit.hpp"

using namespace planner;
using namespace planner::plan3d;
namespace ob = ompl::base;
namespace og = ompl::geometric;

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
};

// The free part of every transit segment of a plan, over the joints that change (as the planner
// makes its tasks: a hand that holds keeps its joints).
std::vector<Task> tasksOf(const std::string& name) {
  auto problem = std::make_shared<Plan3dProblem>(
      loadPlan3dProblem(std::string(TASKANIM_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml"));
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

class SameMotions : public ob::MotionValidator {
 public:
  SameMotions(const ob::SpaceInformationPtr& si, TransitPlanner& p, int n) : ob::MotionValidator(si), p_(p), n_(n) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override { return p_.motionFree(vec(s1), vec(s2)); }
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
};

// OMPL's RRTConnect on the task; seconds, or a negative number when it failed within the limit.
double solveWithOmpl(const Task& t, TransitPlanner& planner, double limit, unsigned seed) {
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
  auto motions = std::make_shared<SameMotions>(si, planner, n);
  ss.setStateValidityChecker([&](const ob::State* s) { return planner.free(motions->vec(s)); });
  si->setMotionValidator(motions);
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < n; ++i) start[static_cast<unsigned>(i)] = a[i], goal[static_cast<unsigned>(i)] = b[i];
  ss.setStartAndGoalStates(start, goal);
  auto rrt = std::make_shared<og::RRTConnect>(si);
  rrt->setRange(0.4);  // TaskAnim's extension step
  ss.setPlanner(rrt);
  ompl::RNG::setSeed(seed);
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = ss.solve(limit);
  const double s = seconds(t0);
  return status == ob::PlannerStatus::EXACT_SOLUTION ? s : -s;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  double limit = 20;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--ompl-limit" && i + 1 < argc)
      limit = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: taskanim_transit_vs_ompl [--repeat N] [--ompl-limit S]\n");
      return 2;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::vector<Task> tasks;
  for (const char* s : {"general6r_window", "general6r_bar", "general6r_tee", "general6r_slide", "general6r_wheel", "puma_handover", "three_puma_box", "dual_puma_handover", "puma_table_handover"})
    for (auto& t : tasksOf(s)) tasks.push_back(std::move(t));
  std::vector<double> ours, theirs;
  double search = 0, smooth = 0, verify = 0;
  std::size_t checks_ours = 0, narrow_ours = 0;
  int ours_failed = 0, theirs_failed = 0;
  std::printf(
      "| task | scene | moving arms | TaskAnim RRT-Connect median s | OMPL RRTConnect median s | OMPL failures "
      "|\n|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    std::vector<double> a, b;
    int fails = 0;
    for (int r = 0; r < repeat; ++r) {
      BodyChecker checker(t.problem->cell->buildCollisionWorld());
      TransitPlanner planner(*t.problem, checker);
      Rng rng(static_cast<std::uint64_t>(r + 1));
      const auto t0 = std::chrono::steady_clock::now();
      const bool ok = planner.plan(t.task, rng, Termination::after(limit)).has_value();
      a.push_back(seconds(t0));
      ours_failed += ok ? 0 : 1;
      search += planner.stats().search_seconds;
      smooth += planner.stats().smooth_seconds;
      verify += planner.stats().verify_seconds;
      checks_ours += planner.stats().configuration_checks;
      narrow_ours += checker.narrowChecks();
      const double s = solveWithOmpl(t, planner, limit, static_cast<unsigned>(r + 1));
      b.push_back(std::abs(s));
      if (s < 0) ++fails;
    }
    theirs_failed += fails;
    ours.push_back(median(a));
    theirs.push_back(median(b));
    std::printf("| %zu | %s | %zu | %.4f | %.4f | %d/%d |\n", i, t.scene.c_str(), t.task.moving.size(), median(a),
                median(b), fails, repeat);
    std::fflush(stdout);
  }
  std::printf(
      "\nmedian over %zu tasks: TaskAnim %.4f s, OMPL RRTConnect %.4f s (ratio %.1fx); failures %d and %d of %zu "
      "runs\n",
      tasks.size(), median(ours), median(theirs), median(theirs) / std::max(1e-9, median(ours)), ours_failed,
      theirs_failed, tasks.size() * static_cast<std::size_t>(repeat));
  std::printf(
      "TaskAnim's time: search %.3f s, shortcut %.3f s, fine re-check %.3f s; %zu configuration checks, "
      "%zu narrow-phase (FCL) shape pairs\n",
      search, smooth, verify, checks_ours, narrow_ours);
  return 0;
}
