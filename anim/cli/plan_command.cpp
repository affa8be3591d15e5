// taskanim plan: the 3D multi-arm manipulation planner of thesis chapter 4.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "anim/cli/playback_options.hpp"
#include "humanik/figure.hpp"
#include "planner/core/error.hpp"
#include "planner/core/format.hpp"
#include "planner/plan3d/path_timing.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/nearer_hand.hpp"

namespace taskanim::cli {
namespace {

const char* kPlanHelp =
    "usage: taskanim plan SCENE.yaml -o RESULT.json [--seed N] [--time-limit S] [--threads N] [--timing]\n"
    "                     [--video OUT.mp4] [--sheet OUT.png]\n\n"
    "Plans a manipulation path for any number of arms with IK and one movable object in 3D (thesis\n"
    "chapter 4): RPP* finds the object's path over its configuration grid such that motion grasp\n"
    "assignments can carry it, the transfer paths are extracted into a layered graph, and transit paths\n"
    "(RRT-Connect or RPP) link them, changing grasps through intermediate grasp assignments so that the\n"
    "object is always held or resting. The scene's plan3d: section sets grasp classes, payloads and\n"
    "resolutions (docs/formats.md, docs/plan3d.md).\n\n"
    "options:\n"
    "  -o, --output FILE   the manipulation path (JSON, docs/formats.md \"Manipulation paths\")\n"
    "  --seed N            seed of every random choice (default 1); same scene and seed, same bytes\n"
    "  --time-limit S      give up after S seconds (default 60)\n"
    "  --threads N         object path attempts run at once (default 1); the result is the same on any\n"
    "                      number of threads (the lowest attempt that succeeds wins)\n"
    "  --timing            time-optimal times for every configuration (torque limits; one-arm transfers\n"
    "                      keep the object from slipping; several arms: the closed chain), played at\n"
    "                      real speed by --video and taskanim render --path\n"
    "  --video FILE.mp4    the path played in the scene's view, grasps captioned\n"
    "  --sheet FILE.png    a contact sheet of the start, every grasp and regrasp, and the goal\n"
    "  --size WxH          video size (default 1280x720; sheet panels a third of it)\n"
    "  --fps N             video frames per second (default 30)\n"
    "  --deterministic     bit-exact video: same input, same bytes\n"
    "  --quiet             no progress on stderr\n\n"
    "exit status: 0 planned and written, 1 no path (with the reason) or bad input (nothing written),\n"
    "2 usage error\n";

void printSummary(const std::string& scene, const planner::PlanResult& r, const std::string& output) {
  auto stat = [&](const char* k) {
    const auto it = r.stats.find(k);
    return it == r.stats.end() ? 0.0 : it->second;
  };
  // Slides and put-downs only when the plan has them (sliding grasps, supports).
  std::string extra;
  if (const int n = static_cast<int>(stat("slides"))) extra += ", " + std::to_string(n) + (n == 1 ? " slide" : " slides");
  if (const int n = static_cast<int>(stat("placements")))
    extra += ", " + std::to_string(n) + (n == 1 ? " put-down" : " put-downs");
  // Several objects: how many tasks, and how many objects were put aside to free a goal.
  std::string tasks;
  if (const int n = static_cast<int>(stat("tasks")))
    tasks = std::to_string(n) + " object tasks (" + std::to_string(static_cast<int>(stat("parked"))) + " parked), ";
  std::printf("%s: %s%d transfer paths, %d regrasps (%d intermediate grasp assignments%s), %zu configurations -> %s\n",
              scene.c_str(), tasks.c_str(), static_cast<int>(stat("transfers")), static_cast<int>(stat("regrasps")),
              static_cast<int>(stat("intermediate_grasps")), extra.c_str(), r.path.configCount(), output.c_str());
  std::printf(
      "times: potential %.3f s, object path %.3f s, manipulation path %.3f s; IK calls %.0f, collision "
      "checks %.0f, transit tasks %.0f (%.0f failed)\n",
      stat("seconds_potential"), stat("seconds_object_path"), stat("seconds_manipulation_path"), stat("ik_calls"),
      stat("collision_checks"), stat("transit_tasks"), stat("transit_failures"));
  // A person's fingers over their holds (planner/plan3d/hand_closing.hpp).
  if (const int holds = static_cast<int>(stat("hand_holds")))
    std::printf("fingers: %d holds: %d closed onto the object, %d partly (where closed they would collide), %d left as "
                "planned; %.0f finger checks in %.3f s\n",
                holds, static_cast<int>(stat("hands_closed")), static_cast<int>(stat("hands_partly_closed")),
                static_cast<int>(stat("hands_left_open")), stat("finger_checks"), stat("seconds_hand_closing"));
}

// Which hand takes the object first when one does alone, and whether it is the nearer
// (nearer_hand.hpp).
void printFirstHand(const planner::Workcell& cell, const planner::ManipulationPath& path) {
  const planner::plan3d::FirstHand h = planner::plan3d::firstHand(cell, path);
  if (h.manipulator < 0 || h.other < 0) return;
  std::printf("first hand: %s, %.2f m from the object (%s %s, %.2f m)\n", cell.manipulator(h.manipulator).name.c_str(),
              h.distance, h.distance <= h.other_distance + 5e-4 ? "the nearer; then" : "the farther, the nearer",
              cell.manipulator(h.other).name.c_str(), h.other_distance);
}

// Where the object ends when that is a look-alike of the written goal (Workcell::goalSymmetry),
// and where in a goal area (TaskState::area).
void printGoalLookAlike(const planner::Workcell& cell, const planner::ManipulationPath& path) {
  if (path.segments.empty() || path.segments.back().configs.empty()) return;
  const Eigen::Isometry3d& end = path.segments.back().configs.back().object;
  const Eigen::Isometry3d& goal = cell.goal.config.object;
  if (planner::samePose(end, goal, 1e-6)) return;
  const Eigen::AngleAxisd turn(goal.linear().transpose() * end.linear());
  if (turn.angle() > 1e-6)
    std::printf("goal: reached turned %.0f deg about [%.2g, %.2g, %.2g] (the object's symmetry: %s)\n",
                turn.angle() * 180 / M_PI, turn.axis().x(), turn.axis().y(), turn.axis().z(),
                planner::describeSymmetry(cell.goalSymmetry()).c_str());
  if (const auto& area = cell.goal.area) {
    const Eigen::Vector3d at = area->X_WA.inverse() * end.translation();
    std::printf("goal: set down in %s at [%.3f, %.3f] m from its centre (%.2f x %.2f m)\n", area->place.c_str(), at.x(),
                at.y(), 2 * area->half.x(), 2 * area->half.y());
  }
}

// The figure's hand motions (human_motion.hpp), for plans with a person in them.
void printHumanMotion(const planner::Workcell& cell, const planner::ManipulationPath& path) {
  const planner::plan3d::HumanMotionSummary h = planner::plan3d::summarizeHumanMotion(cell, path);
  if (h.motions == 0) return;
  std::printf(
      "human motion: %d hand motions; hand path / straight distance median %.2f, worst %.2f (%d of %d within "
      "%.1f; %d of the %d whose straight way nothing obstructs); joint reversals at most %d (%d of %d with at most one); jerk / the minimum-jerk profile along the "
      "same path median %.2f, worst %.2f (%d of %d within %.0fx); / a straight minimum-jerk reach of the same "
      "length median %.2f, worst %.2f (%d of %d within %.0fx)\n",
      h.motions, h.median_ratio, h.worst_ratio, h.straight, h.motions, planner::plan3d::kStraightRatio,
      h.clear_straight, h.clear, h.worst_reversals, h.steady, h.motions, h.median_path_jerk, h.worst_path_jerk, h.timed, h.motions,
      planner::plan3d::kSmoothJerk, h.median_jerk, h.worst_jerk, h.smooth, h.motions, planner::plan3d::kSmoothJerk);
}

// --timing: every segment's time law; a segment no law fits ends the command (nothing written).
bool timePlannedPath(const planner::Workcell& cell, planner::ManipulationPath& path, bool quiet) {
  const auto t0 = std::chrono::steady_clock::now();
  const planner::plan3d::PathTimingResult t = planner::plan3d::timePath(cell, path);
  if (!t.ok()) {
    std::fprintf(stderr, "taskanim plan: the path was planned but cannot be timed (%s): %s\n",
                 planner::timing::toString(t.status), t.reason.c_str());
    return false;
  }
  if (!quiet) {
    std::fprintf(stderr, "timing: %.2f s of motion in %zu segments (%.2f s to compute)\n", t.duration,
                 t.segments.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (std::size_t i = 0; i < t.segments.size(); ++i) {
      const int n = t.segments[i].stops;
      const std::string stops = n > 0 ? ", stops at " + std::to_string(n) + (n == 1 ? " corner" : " corners") : "";
      std::fprintf(stderr, "  segment %zu: %6.2f s  %s%s\n", i, t.segments[i].duration, t.segments[i].dynamics.c_str(),
                   stops.c_str());
    }
  }
  return true;
}

// Says what is about to be planned: the grasp set and resolutions of one object's problem, or
// the objects of a scene with several (their problems are read task by task).
void printHeader(const std::string& scene_path, const planner::Workcell& cell,
                 const planner::plan3d::Plan3dProblem* problem) {
  if (!problem) {
    std::fprintf(stderr, "plan: %s: %zu arms, %d movable objects, one moved per task\n", scene_path.c_str(),
                 cell.arms.size(), cell.objectCount());
    return;
  }
  const auto& st = problem->settings;
  std::fprintf(stderr,
               "plan: %s: %zu arms, %zu grasp assignments (%zu classes), object grid %.1f mm / %.2f deg, arm "
               "step %.1f deg, transit %s\n",
               scene_path.c_str(), cell.arms.size(), problem->grasps.size(), problem->classes.size(),
               1000 * st.positionStep(), st.rotationStep() * 180 / M_PI, st.arm_step * 180 / M_PI,
               st.transit_planner.c_str());
}

struct PlanArgs {
  std::string scene, output;
  bool quiet = false, timed = false;
  double time_limit = 60.0;
  planner::plan3d::Plan3dOptions options;
  PlaybackTargets play;
};

// The command line into `a`; an exit status when the command ends here (help, usage error).
std::optional<int> readPlanArgs(const Args& args, PlanArgs& a) {
  OptionTable table("plan", "unknown option '%s'", "unexpected argument '%s' (one scene file)");
  table.text("-o,--output", a.output);
  table.value("--seed", [&](const std::string& v) {
    const auto n = toInt(v);
    if (!n || *n < 0) return "--seed '" + v + "': expected a whole number >= 0";
    a.options.seed = static_cast<std::uint64_t>(*n);
    return std::string();
  });
  table.value("--time-limit", [&](const std::string& v) {
    const auto s = toDouble(v);
    if (!s || *s <= 0 || *s > 86400) return "--time-limit '" + v + "': expected seconds in (0, 86400]";
    a.time_limit = *s;
    return std::string();
  });
  table.value("--threads", [&](const std::string& v) {
    const auto n = toInt(v);
    if (!n || *n < 1 || *n > 64) return "--threads '" + v + "': expected a whole number in 1..64";
    a.options.threads = *n;
    return std::string();
  });
  addPlaybackOptions(table, a.play);
  table.flag("--timing", a.timed);
  table.flag("--quiet", a.quiet);
  table.positional("scene", a.scene);
  if (auto status = table.parse(args)) return *status;
  if (a.scene.empty()) return usageError("plan", "expected a scene file");
  if (a.output.empty()) return usageError("plan", "expected -o RESULT.json");
  return std::nullopt;
}

}  // namespace

int runPlan(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kPlanHelp, stdout);
    return 0;
  }
  PlanArgs a;
  if (auto status = readPlanArgs(args, a)) return *status;
  const std::string& scene_path = a.scene;
  const bool quiet = a.quiet;
  planner::plan3d::Plan3dOptions& options = a.options;
  video::PathPlaybackOptions& ro = a.play.options;

  planner::SceneDocument doc = planner::readSceneDocument(scene_path);
  doc.visuals = !a.play.video.empty() || !a.play.sheet.empty();  // the figures' meshes only to draw them
  std::shared_ptr<const planner::Workcell> cell;
  std::unique_ptr<planner::ManipulationPlanner> planner3d;
  StatusLine status(quiet);
  if (!quiet)
    options.progress = [&](const std::string& stage, const std::string& detail) {
      status.show("  " + stage + ": " + detail + " (" + std::to_string(status.elapsed()).substr(0, 5) + " s)", true);
    };
  try {
    cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
    std::shared_ptr<const planner::plan3d::Plan3dProblem> problem;
    planner3d = planner::plan3d::scenePlanner(doc, cell, options, &problem);
    if (!quiet) printHeader(scene_path, *cell, problem.get());
  } catch (const planner::Error& e) {
    std::fprintf(stderr, "%s\n%s: not planned\n", e.what(), scene_path.c_str());
    return 1;
  }
  planner::PlanResult res = planner3d->solve(planner::Termination::after(a.time_limit));
  if (!res.ok()) {
    if (!quiet) {
      std::string counts;
      for (const auto& [k, v] : res.stats) {
        char text[64];
        std::snprintf(text, sizeof text, " %s=%g", k.c_str(), v);
        counts += text;
      }
      std::fprintf(stderr, "plan: stopped with%s\n", counts.c_str());
    }
    std::fprintf(stderr, "taskanim plan: no manipulation path (%s): %s\n", planner::toString(res.status),
                 res.reason.c_str());
    return 1;
  }
  if (a.timed && !timePlannedPath(*cell, res.path, quiet)) return 1;
  res.path.scene = absolutePath(scene_path);
  writeAtomically(a.output, "manipulation path", [&](std::ostream& out) { out << planner::toJson(res.path); });
  printSummary(scene_path, res, a.output);
  printFirstHand(*cell, res.path);
  printGoalLookAlike(*cell, res.path);
  printHumanMotion(*cell, res.path);
  std::fflush(stdout);
  ro.caption = cell->name;
  if (!a.play.video.empty() || !a.play.sheet.empty()) ro.view = render::readViewSettings(doc);
  if (!a.play.video.empty()) playPath(*cell, res.path, a.play.video, ro, quiet);
  if (!a.play.sheet.empty()) playPath(*cell, res.path, a.play.sheet, ro, quiet);
  return 0;
}

}  // namespace taskanim::cli
