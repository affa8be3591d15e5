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

// Writes a text file under a temporary name and renames it once complete: a failure leaves
// nothing behind.
void writeCsv(const std::string& path, const PathDynamics& d, const std::vector<TrajectorySample>& rows) {
  writeAtomically(path, "trajectory", [&](std::ostream& out) {
    out << "t,s,sd,sdd";
    for (const char* prefix : {"q_", "qd_", "qdd_", "tau_"})
      for (const auto& j : d.jointNames()) out << ',' << prefix << j;
    for (const auto& c : d.contacts())
      for (const char* q : {"f_x_", "f_y_", "f_z_", "m_x_", "m_y_", "m_z_", "shear_limit_", "torsion_limit_"})
        out << ',' << q << c.name;
    out << '\n';
    char buf[40];
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.17g", v);
      out << buf;
    };
    for (const auto& r : rows) {
      std::snprintf(buf, sizeof buf, "%.17g", r.t);
      out << buf;
      put(r.s);
      put(r.sd);
      put(r.sdd);
      for (const Eigen::VectorXd* v : {&r.q, &r.qd, &r.qdd, &r.tau})
        for (int j = 0; j < v->size(); ++j) put((*v)[j]);
      for (int c = 0; c < d.numContacts(); ++c) {
        for (int k = 0; k < 6; ++k) put(r.wrench[6 * c + k]);
        put(r.shear_limit[c]);
        put(r.torsion_limit[c]);
      }
      out << '\n';
    }
  });
}

void writeProfileCsv(const std::string& path, const Profile& p) {
  writeAtomically(path, "profile", [&](std::ostream& out) {
    out << "s,sd,sd_limit,sdd,max_accel,switching\n";
    std::size_t next_switch = 0;
    char buf[160];
    for (std::size_t i = 0; i < p.s.size(); ++i) {
      const bool sw = next_switch < p.switching.size() && static_cast<std::size_t>(p.switching[next_switch]) == i;
      if (sw) ++next_switch;
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%d,%d\n", p.s[i], std::sqrt(p.x[i]), std::sqrt(p.mvc[i]),
                    p.u[i], p.saturated[i] ? 1 : 0, sw ? 1 : 0);
      out << buf;
    }
  });
}

}  // namespace

int runTopp(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kToppHelp, stdout);
    return 0;
  }
  std::string problem_path, robot, path_csv, output, plot_dir, profile_csv;
  std::optional<int> grid;
  std::optional<double> start_speed, end_speed, rate, accel;
  bool velocity_limits = false, quiet = false, cross_check = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      return args[++i];
    };
    // Options with a value: text, or a number >= 0 (> 0 where zero makes no sense).
    const std::pair<const char*, std::string*> text_options[] = {
        {"-o", &output},       {"--output", &output},       {"--robot", &robot},
        {"--path", &path_csv}, {"--profile", &profile_csv}, {"--plot", &plot_dir}};
    struct NumberOption {
      const char* name;
      std::optional<double>* into;
      bool positive;
    };
    const NumberOption number_options[] = {{"--start-speed", &start_speed, false},
                                           {"--end-speed", &end_speed, false},
                                           {"--rate", &rate, true},
                                           {"--accel-limit", &accel, true}};
    std::string* text_target = nullptr;
    for (const auto& [name, target] : text_options)
      if (a == name) text_target = target;
    const NumberOption* number_target = nullptr;
    for (const auto& option : number_options)
      if (a == option.name) number_target = &option;
    if (text_target || number_target || a == "--grid") {
      auto v = value();
      if (!v) return usage(a + " needs a value");
      if (text_target) {
        *text_target = *v;
      } else if (number_target) {
        const auto x = toDouble(*v);
        if (!x || *x < 0.0 || (number_target->positive && *x == 0.0))
          return usage(a + " expects a number " + (number_target->positive ? "> 0" : ">= 0") + ", got '" + *v + "'");
        *number_target->into = *x;
      } else {
        const auto n = toInt(*v);
        if (!n || *n < 1) return usage("--grid expects a whole number of intervals >= 1, got '" + *v + "'");
        grid = *n;
      }
    } else if (a == "--velocity-limits") {
      velocity_limits = true;
    } else if (a == "--cross-check") {
      cross_check = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else if (problem_path.empty()) {
      problem_path = a;
    } else {
      return usage("unexpected argument '" + a + "'");
    }
  }
  if (output.empty()) return usage("no output: give -o TRAJ.csv");
  if (!problem_path.empty() && (!robot.empty() || !path_csv.empty()))
    return usage("give either PROBLEM.yaml or --robot and --path, not both");
  if (problem_path.empty() && (robot.empty() || path_csv.empty()))
    return usage("give PROBLEM.yaml, or --robot ROBOT.urdf and --path PATH.csv");

  try {
    const auto t0 = std::chrono::steady_clock::now();
    TimingProblem problem;
    std::string name;
    if (!problem_path.empty()) {
      problem = loadTimingProblem(problem_path);
      name = problem_path;
    } else {
      auto model = planner::KinematicModel::fromUrdfFile(robot);
      ArmPath arm{"", model, Eigen::Isometry3d::Identity(), readPathCsv(path_csv, *model)};
      problem.dynamics = std::make_unique<OpenChainPath>(std::move(arm));
      problem.kind = "one arm (open chain)";
      name = path_csv;
    }
    PathDynamics& d = *problem.dynamics;
    TimingLimits limits = problem.limits;
    if (velocity_limits) limits.velocity = d.velocityLimits();
    if (accel) limits.acceleration = Eigen::VectorXd::Constant(d.numJoints(), *accel);
    const int N = grid ? *grid : (problem.grid > 0 ? problem.grid : 1000);
    const double sd0 = start_speed ? *start_speed : problem.start_speed;
    const double sd1 = end_speed ? *end_speed : problem.end_speed;
    // Progress on stderr once the work has taken more than a second.
    double last_print = 0.0;
    auto progress = [&](double fraction) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (quiet || elapsed < 1.0 || (elapsed - last_print < 1.0 && fraction < 1.0)) return;
      last_print = elapsed;
      std::fprintf(stderr, "topp: constraint rows %.0f%% (%.1f s, about %.1f s left)%s\n", 100.0 * fraction, elapsed,
                   fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0, fraction >= 1.0 ? ", solving" : "");
    };
    const TimingSolution sol = solveTiming(d, uniformGrid(d.begin(), d.end(), N), limits, sd0, sd1, progress);
    const auto t1 = std::chrono::steady_clock::now();
    const std::vector<TrajectorySample> at_grid = gridTrajectory(d, sol);
    const std::vector<TrajectorySample> resampled =
        rate ? resampleTrajectory(d, sol, *rate) : std::vector<TrajectorySample>{};
    const std::vector<TrajectorySample>& rows = rate ? resampled : at_grid;
    writeCsv(output, d, rows);
    if (!profile_csv.empty()) writeProfileCsv(profile_csv, sol.profile);
    std::vector<std::string> plots;
    if (!plot_dir.empty()) {
      std::string title = name;
      const auto slash = title.find_last_of('/');
      if (slash != std::string::npos) title = title.substr(slash + 1);
      plots = plot::writeTimingPlots(plot_dir, d, sol, at_grid, title);
    }
    if (!quiet) {
      const Profile& p = sol.profile;
      std::printf("topp: %s: %s, %d joints, grid %d intervals over s in [%g, %g]\n", name.c_str(), problem.kind.c_str(),
                  d.numJoints(), N, d.begin(), d.end());
      std::printf("time-optimal traversal: %.6f s (solved in %.1f ms); %zu switching point%s", p.time,
                  std::chrono::duration<double, std::milli>(t1 - t0).count(), p.switching.size(),
                  p.switching.size() == 1 ? "" : "s");
      for (std::size_t k = 0; k < p.switching.size() && k < 6; ++k)
        std::printf("%s s = %.4f", k == 0 ? " at" : ",", p.s[static_cast<std::size_t>(p.switching[k])]);
      std::printf("%s\n", p.switching.size() > 6 ? ", ..." : "");
      if (cross_check) {
        SwitchingOptions so;
        so.steps = std::min(20 * N, 2000000);
        so.sd_start = sd0;
        so.sd_end = sd1;
        try {
          const SwitchingProfile sp = solveSwitchingPoints(d, limits, so);
          std::printf("cross-check: switching-point integration (%d steps) %.6f s, %.2g relative to reachability\n",
                      so.steps, sp.time, (sp.time - p.time) / p.time);
        } catch (const planner::Error& e) {
          std::printf("cross-check: switching-point integration failed: %s\n", e.what());
        }
      }
      if (auto* chain = dynamic_cast<ClosedChainPath*>(problem.dynamics.get())) {
        const auto [dp, dr] = chain->closureError(N);
        std::printf("closed chain: the arms' paths agree on the object's pose to %.2g m and %.2g rad\n", dp, dr);
      }
      const std::vector<TrajectorySample>& g = at_grid;
      for (int c = 0; c < d.numContacts(); ++c) {
        double worst = 0.0, at = 0.0;
        for (const auto& r : g) {
          const double use =
              std::max({std::abs(r.wrench[6 * c]), std::abs(r.wrench[6 * c + 1])}) / std::max(1e-12, r.shear_limit[c]);
          const double tuse = std::isfinite(r.torsion_limit[c])
                                  ? std::abs(r.wrench[6 * c + 5]) / std::max(1e-12, r.torsion_limit[c])
                                  : 0.0;
          const double u = r.shear_limit[c] <= 0.0 ? 1e9 : std::max(use, tuse);
          if (u > worst) {
            worst = u;
            at = r.t;
          }
        }
        const auto& contact = d.contacts()[static_cast<std::size_t>(c)];
        std::printf("grasp '%s': friction bounds %s (largest use %.1f%% at t = %.3f s)%s\n", contact.name.c_str(),
                    worst <= 1.0 + 1e-9 ? "held" : "VIOLATED", 100.0 * worst, at,
                    contact.no_slip ? "" : " [rigid grasp: bounds not imposed]");
      }
      std::printf("wrote %s (%zu rows)\n", output.c_str(), rows.size());
      if (!plots.empty()) {
        std::printf("plots:");
        for (const auto& f : plots) std::printf(" %s", f.c_str());
        std::printf("\n");
      }
    }
    return 0;
  } catch (const planner::Error& e) {
    std::fprintf(stderr, "taskanim topp: %s\n", e.what());
    std::fprintf(stderr, "taskanim topp: nothing written\n");
    return 1;
  }
}

}  // namespace taskanim::cli
