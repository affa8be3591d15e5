// taskanim topp: time-optimal parameterization of a joint path (thesis chapter 5).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/export/timing_export.hpp"
#include "anim/plot/timing_plots.hpp"
#include "anim/render/atomic_file.hpp"
#include "planner/core/error.hpp"
#include "planner/timing/problem_file.hpp"
#include "planner/timing/switching.hpp"
#include "planner/timing/timing.hpp"

namespace taskanim::cli {
namespace {
using namespace planner::timing;

const char* kToppHelp =
    "usage: taskanim topp --robot ROBOT.urdf --path PATH.csv -o TRAJ.csv [options]\n"
    "       taskanim topp PROBLEM.yaml -o TRAJ.csv [options]\n\n"
    "Finds the fastest motion along a joint path that the actuators can produce (torque bounds\n"
    "from the URDF's effort limits), by reachability analysis on a grid in s with every\n"
    "two-variable LP solved exactly. PROBLEM.yaml adds a held payload (rigid, or with the no-slip\n"
    "friction bounds of a soft-finger grasp) or a closed chain of arms holding one object with\n"
    "control-consistent torques (docs/formats.md, 'Timing problems').\n\n"
    "PATH.csv: a header 's,<joint>,...' (URDF joint names in URDF order), then one row per sample:\n"
    "s strictly increasing, joint values in rad (m for prismatic joints). A not-a-knot cubic\n"
    "spline goes through the samples.\n\n"
    "options:\n"
    "  -o, --output FILE     trajectory CSV: t,s,sd,sdd, then q_, qd_, qdd_, tau_ per joint\n"
    "                        (and f_x_, ..., m_z_, shear_limit_, torsion_limit_ per grasp)\n"
    "  --grid N              grid intervals (default 1000, or the problem file's grid)\n"
    "  --start-speed V       path speed ds/dt at the start (default 0)\n"
    "  --end-speed V         path speed at the end (default 0)\n"
    "  --rate HZ             one row every 1/HZ s instead of one per grid point\n"
    "  --velocity-limits     also impose the URDF's joint velocity limits\n"
    "  --accel-limit A       also bound every joint's acceleration by A (rad/s^2)\n"
    "  --plot DIR            PNG plots: phase.png (s-sd plane), torques.png, friction.png\n"
    "  --profile FILE        the phase plane as CSV: s, sd, sd_limit (the limit curve), sdd,\n"
    "                        max_accel (1 where sdd is the largest feasible), switching (1 at a switch)\n"
    "  --cross-check         also solve by the thesis's switching-point integration (20 steps per\n"
    "                        grid interval) and print both times\n"
    "  --quiet               no summary on stdout\n\n"
    "exit status: 0 written, 1 bad input or no feasible motion (nothing written), 2 usage error\n"
    "docs: docs/timing.md, docs/formats.md\n";

int usage(const std::string& message) {
  return usageError("topp", message);
}

struct ToppOptions {
  std::string problem_path, robot, path_csv, output, plot_dir, profile_csv;
  std::optional<int> grid;
  std::optional<double> start_speed, end_speed, rate, accel;
  bool velocity_limits = false, quiet = false, cross_check = false;
};

// The option table: options with a value (text, or a number >= 0, > 0 where zero makes no
// sense, or --grid), flags, then the problem file. Returns an exit status on a usage error.
std::optional<int> parseToppOptions(const Args& args, ToppOptions& o) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const std::pair<const char*, std::string*> text_options[] = {
        {"-o", &o.output},       {"--output", &o.output},       {"--robot", &o.robot},
        {"--path", &o.path_csv}, {"--profile", &o.profile_csv}, {"--plot", &o.plot_dir}};
    struct NumberOption {
      const char* name;
      std::optional<double>* into;
      bool positive;
    };
    const NumberOption number_options[] = {{"--start-speed", &o.start_speed, false},
                                           {"--end-speed", &o.end_speed, false},
                                           {"--rate", &o.rate, true},
                                           {"--accel-limit", &o.accel, true}};
    const std::pair<const char*, bool*> flags[] = {
        {"--velocity-limits", &o.velocity_limits}, {"--cross-check", &o.cross_check}, {"--quiet", &o.quiet}};
    std::string* text_target = nullptr;
    for (const auto& [name, target] : text_options)
      if (a == name) text_target = target;
    const NumberOption* number_target = nullptr;
    for (const auto& option : number_options)
      if (a == option.name) number_target = &option;
    bool* flag = nullptr;
    for (const auto& [name, target] : flags)
      if (a == name) flag = target;
    if (text_target || number_target || a == "--grid") {
      if (i + 1 >= args.size()) return usage(a + " needs a value");
      const std::string& v = args[++i];
      if (text_target) {
        *text_target = v;
      } else if (number_target) {
        const auto x = toDouble(v);
        if (!x || *x < 0.0 || (number_target->positive && *x == 0.0))
          return usage(a + " expects a number " + (number_target->positive ? "> 0" : ">= 0") + ", got '" + v + "'");
        *number_target->into = *x;
      } else {
        const auto n = toInt(v);
        if (!n || *n < 1) return usage("--grid expects a whole number of intervals >= 1, got '" + v + "'");
        o.grid = *n;
      }
    } else if (flag) {
      *flag = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else if (o.problem_path.empty()) {
      o.problem_path = a;
    } else {
      return usage("unexpected argument '" + a + "'");
    }
  }
  if (o.output.empty()) return usage("no output: give -o TRAJ.csv");
  if (!o.problem_path.empty() && (!o.robot.empty() || !o.path_csv.empty()))
    return usage("give either PROBLEM.yaml or --robot and --path, not both");
  if (o.problem_path.empty() && (o.robot.empty() || o.path_csv.empty()))
    return usage("give PROBLEM.yaml, or --robot ROBOT.urdf and --path PATH.csv");
  return std::nullopt;
}

// The problem file, or a robot and a path CSV as an open chain; `name` for messages.
TimingProblem loadProblem(const ToppOptions& o, std::string& name) {
  if (!o.problem_path.empty()) {
    name = o.problem_path;
    return loadTimingProblem(o.problem_path);
  }
  TimingProblem problem;
  auto model = planner::KinematicModel::fromUrdfFile(o.robot);
  ArmPath arm{"", model, Eigen::Isometry3d::Identity(), readPathCsv(o.path_csv, *model)};
  problem.dynamics = std::make_unique<OpenChainPath>(std::move(arm));
  problem.kind = "one arm (open chain)";
  name = o.path_csv;
  return problem;
}

void printCrossCheck(PathDynamics& d, const TimingLimits& limits, int N, double sd0, double sd1, double time) {
  SwitchingOptions so;
  so.steps = std::min(20 * N, 2000000);
  so.sd_start = sd0;
  so.sd_end = sd1;
  try {
    const SwitchingProfile sp = solveSwitchingPoints(d, limits, so);
    std::printf("cross-check: switching-point integration (%d steps) %.6f s, %.2g relative to reachability\n",
                so.steps, sp.time, (sp.time - time) / time);
  } catch (const planner::Error& e) {
    std::printf("cross-check: switching-point integration failed: %s\n", e.what());
  }
}

void printSwitching(const Profile& p, double solve_ms) {
  std::printf("time-optimal traversal: %.6f s (solved in %.1f ms); %zu switching point%s", p.time, solve_ms,
              p.switching.size(), p.switching.size() == 1 ? "" : "s");
  for (std::size_t k = 0; k < p.switching.size() && k < 6; ++k)
    std::printf("%s s = %.4f", k == 0 ? " at" : ",", p.s[static_cast<std::size_t>(p.switching[k])]);
  std::printf("%s\n", p.switching.size() > 6 ? ", ..." : "");
}

void printFrictionUse(const PathDynamics& d, const std::vector<TrajectorySample>& at_grid) {
  for (int c = 0; c < d.numContacts(); ++c) {
    const exporting::FrictionUse use = exporting::frictionUse(at_grid, c);
    const auto& contact = d.contacts()[static_cast<std::size_t>(c)];
    std::printf("grasp '%s': friction bounds %s (largest use %.1f%% at t = %.3f s)%s\n", contact.name.c_str(),
                use.worst <= 1.0 + 1e-9 ? "held" : "VIOLATED", 100.0 * use.worst, use.at,
                contact.no_slip ? "" : " [rigid grasp: bounds not imposed]");
  }
}

}  // namespace

int runTopp(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kToppHelp, stdout);
    return 0;
  }
  ToppOptions o;
  if (auto status = parseToppOptions(args, o)) return *status;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    std::string name;
    TimingProblem problem = loadProblem(o, name);
    PathDynamics& d = *problem.dynamics;
    TimingLimits limits = problem.limits;
    if (o.velocity_limits) limits.velocity = d.velocityLimits();
    if (o.accel) limits.acceleration = Eigen::VectorXd::Constant(d.numJoints(), *o.accel);
    const int N = o.grid ? *o.grid : (problem.grid > 0 ? problem.grid : 1000);
    const double sd0 = o.start_speed ? *o.start_speed : problem.start_speed;
    const double sd1 = o.end_speed ? *o.end_speed : problem.end_speed;
    // Progress on stderr once the work has taken more than a second.
    double last_print = 0.0;
    auto progress = [&](double fraction) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (o.quiet || elapsed < 1.0 || (elapsed - last_print < 1.0 && fraction < 1.0)) return;
      last_print = elapsed;
      std::fprintf(stderr, "topp: constraint rows %.0f%% (%.1f s, about %.1f s left)%s\n", 100.0 * fraction, elapsed,
                   fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0, fraction >= 1.0 ? ", solving" : "");
    };
    const TimingSolution sol = solveTiming(d, uniformGrid(d.begin(), d.end(), N), limits, sd0, sd1, progress);
    if (!sol.ok()) throw planner::Error(sol.reason);  // reported below, as bad input is
    const auto t1 = std::chrono::steady_clock::now();
    const std::vector<TrajectorySample> at_grid = gridTrajectory(d, sol);
    const std::vector<TrajectorySample> resampled =
        o.rate ? resampleTrajectory(d, sol, *o.rate) : std::vector<TrajectorySample>{};
    const std::vector<TrajectorySample>& rows = o.rate ? resampled : at_grid;
    exporting::writeTrajectoryCsv(o.output, d, rows);
    if (!o.profile_csv.empty()) exporting::writeProfileCsv(o.profile_csv, sol.profile);
    std::vector<std::string> plots;
    if (!o.plot_dir.empty()) {
      std::string title = name;
      const auto slash = title.find_last_of('/');
      if (slash != std::string::npos) title = title.substr(slash + 1);
      plots = plot::writeTimingPlots(o.plot_dir, d, sol, at_grid, title);
    }
    if (o.quiet) return 0;
    std::printf("topp: %s: %s, %d joints, grid %d intervals over s in [%g, %g]\n", name.c_str(), problem.kind.c_str(),
                d.numJoints(), N, d.begin(), d.end());
    printSwitching(sol.profile, std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (o.cross_check) printCrossCheck(d, limits, N, sd0, sd1, sol.profile.time);
    if (auto* chain = dynamic_cast<ClosedChainPath*>(problem.dynamics.get())) {
      const auto [dp, dr] = chain->closureError(N);
      std::printf("closed chain: the arms' paths agree on the object's pose to %.2g m and %.2g rad\n", dp, dr);
    }
    printFrictionUse(d, at_grid);
    std::printf("wrote %s (%zu rows)\n", o.output.c_str(), rows.size());
    if (!plots.empty()) {
      std::printf("plots:");
      for (const auto& f : plots) std::printf(" %s", f.c_str());
      std::printf("\n");
    }
    return 0;
  } catch (const planner::Error& e) {
    std::fprintf(stderr, "taskanim topp: %s\n", e.what());
    std::fprintf(stderr, "taskanim topp: nothing written\n");
    return 1;
  }
}

}  // namespace taskanim::cli
