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
#include "anim/cli/option_table.hpp"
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

// A number >= 0 (> 0 where zero makes no sense) into `into`.
std::function<std::string(const std::string&)> number(const char* name, std::optional<double>& into, bool positive) {
  return [name, &into, positive](const std::string& v) {
    const auto x = toDouble(v);
    if (!x || *x < 0.0 || (positive && *x == 0.0))
      return std::string(name) + " expects a number " + (positive ? "> 0" : ">= 0") + ", got '" + v + "'";
    into = *x;
    return std::string();
  };
}

// The option table: a usage error's exit status, or nothing when the arguments are sound.
std::optional<int> parseToppOptions(const Args& args, ToppOptions& o) {
  OptionTable table("topp");
  table.text("-o,--output", o.output);
  table.text("--robot", o.robot);
  table.text("--path", o.path_csv);
  table.text("--profile", o.profile_csv);
  table.text("--plot", o.plot_dir);
  table.value("--start-speed", number("--start-speed", o.start_speed, false));
  table.value("--end-speed", number("--end-speed", o.end_speed, false));
  table.value("--rate", number("--rate", o.rate, true));
  table.value("--accel-limit", number("--accel-limit", o.accel, true));
  table.value("--grid", [&o](const std::string& v) {
    const auto n = toInt(v);
    if (!n || *n < 1) return "--grid expects a whole number of intervals >= 1, got '" + v + "'";
    o.grid = *n;
    return std::string();
  });
  table.flag("--velocity-limits", o.velocity_limits);
  table.flag("--cross-check", o.cross_check);
  table.flag("--quiet", o.quiet);
  table.positional("problem", o.problem_path);
  if (auto status = table.parse(args)) return status;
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
    std::printf("cross-check: switching-point integration (%d steps) %.6f s, %.2g relative to reachability\n", so.steps,
                sp.time, (sp.time - time) / time);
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
