#include "anim/plot/timing_plots.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "planner/core/error.hpp"

extern char** environ;

namespace taskanim::plot {
namespace fs = std::filesystem;
using planner::fail;
using namespace planner::timing;

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// gnuplot's enhanced text treats _ ^ @ & { } as markup.
std::string plain(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '{' || c == '}') out += '\\';
    out += c;
  }
  return out;
}

void runGnuplot(const fs::path& script, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const std::string script_path = script.string();
  char arg0[] = "gnuplot";
  std::vector<char*> argv = {arg0, const_cast<char*>(script_path.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    fail("plots: cannot run gnuplot (", std::strerror(rc), "); install Debian's gnuplot-nox ('make deps' does)");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    fail("plots: gnuplot failed: ", text.str());
  }
}

}  // namespace

std::vector<std::string> writeTimingPlots(const std::string& dir, const PathDynamics& d, const TimingSolution& sol,
                                          const std::vector<TrajectorySample>& traj, const std::string& title) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail("plots: cannot create the directory '", dir, "': ", ec.message());
  std::string work_template = (fs::path(dir) / ".taskanim-plot-XXXXXX").string();
  if (!mkdtemp(work_template.data()))
    fail("plots: cannot create a work directory in '", dir, "': ", std::strerror(errno));
  const fs::path work(work_template);
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(p, e);
    }
  } cleanup{work};

  const Profile& p = sol.profile;
  const int nj = d.numJoints(), nc = d.numContacts();
  double sd_max = 0.0;
  for (double x : p.x) sd_max = std::max(sd_max, std::sqrt(x));
  {
    std::ofstream f(work / "phase.dat");
    f.precision(12);
    for (std::size_t i = 0; i < p.s.size(); ++i)
      f << p.s[i] << ' ' << std::sqrt(p.x[i]) << ' ' << std::sqrt(p.mvc[i]) << '\n';
    std::ofstream sw(work / "switch.dat");
    sw.precision(12);
    for (int i : p.switching)
      sw << p.s[static_cast<std::size_t>(i)] << ' ' << std::sqrt(p.x[static_cast<std::size_t>(i)]) << '\n';
    if (p.switching.empty()) sw << "NaN NaN\n";
  }
  {
    std::ofstream f(work / "traj.dat");
    f.precision(12);
    for (const auto& r : traj) {
      f << r.t;
      for (int j = 0; j < nj; ++j) f << ' ' << r.tau[j];
      for (int c = 0; c < nc; ++c) {
        for (int k = 0; k < 6; ++k) f << ' ' << r.wrench[6 * c + k];
        f << ' ' << r.shear_limit[c] << ' ' << (std::isfinite(r.torsion_limit[c]) ? r.torsion_limit[c] : NAN);
      }
      f << '\n';
    }
  }
  std::vector<std::string> written;
  std::ostringstream g;
  g << "set terminal pngcairo size 1200,760 enhanced font 'DejaVu Sans,12' linewidth 1.5\n"
    << "set datafile missing 'NaN'\nset grid lc rgb '#dddddd'\nset key box opaque\n"
    << "set border lc rgb '#444444'\n";
  // Phase plane.
  g << "set output " << quoted((work / "phase.png").string()) << "\n"
    << "set title " << quoted(plain(title) + ": velocity profile in the s-ṡ plane") << "\n"
    << "set xlabel 's (path parameter)'\nset ylabel 'ṡ (1/s)'\n"
    << "set yrange [0:" << (sd_max > 0 ? 1.5 * sd_max : 1.0) << "]\nset key top right\n"
    << "plot " << quoted((work / "phase.dat").string())
    << " using 1:3 with lines lw 2 dt 2 lc rgb '#888888' title 'limit curve (largest feasible ṡ)', "
    << "'' using 1:2 with lines lw 3 lc rgb '#1f4e9c' title 'time-optimal profile, T = " << std::fixed
    << std::setprecision(4) << p.time << std::defaultfloat << std::setprecision(6) << " s', "
    << quoted((work / "switch.dat").string())
    << " using 1:2 with points pt 7 ps 1.6 lc rgb '#d62728' title 'switching points'\n"
    << "set autoscale y\nunset output\n";
  written.push_back("phase.png");
  // Torques.
  const int cols = nj > 3 ? 2 : 1;
  const int rows = (nj + cols - 1) / cols;
  g << "set terminal pngcairo size " << (cols == 1 ? 1200 : 1600) << "," << std::max(500, 260 * rows)
    << " enhanced font 'DejaVu Sans,11' linewidth 1.5\n"
    << "set output " << quoted((work / "torques.png").string()) << "\n"
    << "set multiplot layout " << rows << "," << cols << " title "
    << quoted(plain(title) + ": joint torques and their bounds") << "\n"
    << "set xlabel 't (s)'\nset ylabel 'τ (N·m)'\nset key outside right\n";
  for (int j = 0; j < nj; ++j) {
    const double lo = d.torqueLower()[j], hi = d.torqueUpper()[j];
    g << "set title " << quoted(plain(d.jointNames()[static_cast<std::size_t>(j)])) << "\n";
    if (std::isfinite(lo) && std::isfinite(hi))
      g << "set yrange [" << 1.15 * lo << ":" << 1.15 * hi << "]\n";
    else
      g << "set autoscale y\n";
    g << "plot " << quoted((work / "traj.dat").string()) << " using 1:" << 2 + j
      << " with lines lw 2.5 lc rgb '#1f4e9c' title 'τ'";
    if (std::isfinite(hi))
      g << ", " << hi << " with lines dt 2 lw 1.5 lc rgb '#d62728' title 'bounds', " << lo
        << " with lines dt 2 lw 1.5 lc rgb '#d62728' notitle";
    g << "\n";
  }
  g << "unset multiplot\nunset output\nset autoscale y\n";
  written.push_back("torques.png");
  // Friction at the grasps.
  if (nc > 0) {
    bool torsion = false;
    for (const auto& c : d.contacts()) torsion = torsion || c.friction.alpha > 0.0;
    const int panels = torsion ? 2 : 1;
    g << "set terminal pngcairo size 1200," << std::max(500, 300 * nc * panels)
      << " enhanced font 'DejaVu Sans,11' linewidth 1.5\n"
      << "set output " << quoted((work / "friction.png").string()) << "\n"
      << "set multiplot layout " << nc * panels << ",1 title "
      << quoted(plain(title) + ": grasp wrench against the friction bounds (eq. 5.9)") << "\n"
      << "set xlabel 't (s)'\nset key outside right\n";
    for (int c = 0; c < nc; ++c) {
      const int base = 2 + nj + 8 * c;  // columns: fx fy fz mx my mz shear torsion
      const Contact& contact = d.contacts()[static_cast<std::size_t>(c)];
      const std::string state = contact.no_slip ? "no-slip bounds imposed" : "rigid grasp: bounds not imposed";
      g << "set title " << quoted(plain("contact '" + contact.name + "': shear (" + state + ")")) << "\n"
        << "set ylabel 'force (N)'\nset autoscale y\n"
        << "plot " << quoted((work / "traj.dat").string()) << " using 1:" << base
        << " with lines lw 2.5 lc rgb '#1f4e9c' title 'f_x', "
        << "'' using 1:" << base + 1 << " with lines lw 2.5 lc rgb '#2ca02c' title 'f_y', "
        << "'' using 1:" << base + 6 << " with lines dt 2 lw 1.5 lc rgb '#d62728' title 'friction bound', "
        << "'' using 1:(-$" << base + 6 << ") with lines dt 2 lw 1.5 lc rgb '#d62728' notitle\n";
      if (torsion) {
        g << "set title " << quoted(plain("contact '" + contact.name + "': torsion")) << "\n"
          << "set ylabel 'moment (N·m)'\n"
          << "plot " << quoted((work / "traj.dat").string()) << " using 1:" << base + 5
          << " with lines lw 2.5 lc rgb '#9467bd' title 'm_z', "
          << "'' using 1:" << base + 7 << " with lines dt 2 lw 1.5 lc rgb '#d62728' title 'friction bound', "
          << "'' using 1:(-$" << base + 7 << ") with lines dt 2 lw 1.5 lc rgb '#d62728' notitle\n";
      }
    }
    g << "unset multiplot\nunset output\n";
    written.push_back("friction.png");
  }
  {
    std::ofstream script(work / "plots.gp");
    script << g.str();
  }
  runGnuplot(work / "plots.gp", work / "gnuplot.log");
  std::vector<std::string> out;
  for (const auto& name : written) {
    const fs::path target = fs::path(dir) / name;
    fs::rename(work / name, target, ec);
    if (ec) fail("plots: cannot write '", target.string(), "': ", ec.message());
    out.push_back(target.string());
  }
  return out;
}

}  // namespace taskanim::plot
