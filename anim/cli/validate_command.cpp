// taskanim validate: an independent check of a manipulation path.

#include <unistd.h>

#include <cstdio>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "humanik/figure.hpp"
#include "planner/core/error.hpp"
#include "planner/validate/validator.hpp"

namespace taskanim::cli {
namespace {

const char* kValidateHelp =
    "usage: taskanim validate RESULT.json [--scene SCENE.yaml] [--resolution STEP]\n\n"
    "Checks a manipulation path against its scene with the URDF kinematics and the 3D collision\n"
    "geometry, independently of the planner that made it: it starts at the scene's initial state and\n"
    "ends at its goal; transit and transfer paths alternate and meet; joints stay within their\n"
    "limits; the object moves only in transfer paths, where every working manipulator's frame is at\n"
    "its grasp (forward kinematics against the object pose, to 1e-6); every configuration and every\n"
    "straight motion between consecutive ones (sampled at STEP) is collision-free; in 3D plans the\n"
    "object is never unsupported, and a mounted object only turns about its axis, by the goal's turn.\n\n"
    "options:\n"
    "  --scene FILE        the scene (default: the one the path names)\n"
    "  --resolution STEP   largest joint step (rad, m) between checked samples (default 0.005)\n"
    "  --quiet             no progress on stderr\n\n"
    "exit status: 0 valid, 1 invalid (every problem listed) or unreadable, 2 usage error\n";

int usage(const std::string& message) {
  return usageError("validate", message);
}

}  // namespace

int runValidate(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kValidateHelp, stdout);
    return 0;
  }
  std::string file, scene_path;
  planner::ValidationOptions options;
  bool quiet = false;
  OptionTable table("validate", "unknown option '%s'", "unexpected argument '%s' (one path file)");
  table.text("--scene", scene_path);
  table.value("--resolution", [&](const std::string& v) {
    const auto r = toDouble(v);
    if (!r || *r <= 0 || *r > 0.5) return "--resolution '" + v + "': expected a step in (0, 0.5]";
    options.resolution = *r;
    return std::string();
  });
  table.flag("--quiet", quiet);
  table.positional("path", file);
  if (auto status = table.parse(args)) return *status;
  if (file.empty()) return usage("expected a manipulation path file");
  const planner::ManipulationPath path = planner::readManipulationPath(file);
  if (scene_path.empty()) scene_path = planner::sceneFileOf(path, file);
  const auto cell = planner::loadScene(scene_path, humanik::makeIkSolver);
  StatusLine status(quiet);
  const planner::ValidationReport report =
      planner::validatePath(*cell, path, options, [&](std::size_t done, std::size_t total) {
        char text[96];
        std::snprintf(text, sizeof text, "validate: configuration %zu/%zu", done, total);
        status.show(text, done == total);
      });
  if (!report.ok()) {
    for (const auto& p : report.problems) std::fprintf(stderr, "%s: %s\n", file.c_str(), p.message.c_str());
    std::fprintf(stderr, "%s: INVALID: %zu problem%s found (listing at most %zu)\n", file.c_str(),
                 report.problems.size(), report.problems.size() == 1 ? "" : "s", options.max_problems);
    return 1;
  }
  std::printf(
      "%s: valid: %zu segments (%d transfer paths), %zu configurations, %zu motions checked with %zu samples "
      "(step %g); grasps held to %.1e (halfway between configurations: %.1f mm)\n",
      file.c_str(), path.segments.size(), path.transferCount(), report.configurations, report.segments, report.samples,
      options.resolution, report.worst_grasp_error, 1000 * report.worst_midstep_error);
  if (report.dynamics_checked > 0)
    std::printf("%s: timed: torques (Simbody) at most %.0f %% of their limits, no-slip grips at most %.0f %% of their "
                "friction, at %zu configurations\n",
                file.c_str(), 100 * report.worst_torque, 100 * report.worst_friction, report.dynamics_checked);
  return 0;
}

}  // namespace taskanim::cli
