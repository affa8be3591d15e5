// taskanim plan2d: the 2D manipulation planner of thesis chapter 3.

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "anim/cli/playback_options.hpp"
#include "planner/core/error.hpp"
#include "planner/plan2d/plan2d.hpp"

namespace taskanim::cli {
namespace {

const char* kPlan2dHelp =
    "usage: taskanim plan2d SCENE.yaml -o RESULT.json [--min-regrasps] [--video OUT.mp4] [--sheet OUT.png]\n\n"
    "Plans a manipulation path for two SCARA-type arms and an object in the plane (thesis chapter 3):\n"
    "labels every cell of the arms' 4D configuration grid and finds its connected components, then\n"
    "searches the object's (x, y, theta) grid best-first (BFP*) for a path on which both arms can always\n"
    "hold the object, and extracts the fewest transfer paths from it, linked by transit paths. The\n"
    "planner is resolution-complete: when no path exists on the grids it says why.\n\n"
    "options:\n"
    "  -o, --output FILE   the manipulation path (JSON, docs/formats.md \"Manipulation paths\")\n"
    "  --min-regrasps      search for the path with the fewest regrasps (section 3.7)\n"
    "  --video FILE.mp4    the path played in the scene's view (top view for 2D scenes)\n"
    "  --sheet FILE.png    a contact sheet of the start, every grasp and regrasp, and the goal\n"
    "  --size WxH          video size (default 1280x720; sheet panels a third of it)\n"
    "  --fps N             video frames per second (default 30)\n"
    "  --deterministic     bit-exact video: same input, same bytes\n"
    "  --threads N         threads for the arm grid (default: all cores)\n"
    "  --quiet             no progress on stderr\n\n"
    "exit status: 0 planned and written, 1 no path (with the reason) or bad input (nothing written),\n"
    "2 usage error\n";

int usage(const std::string& message) {
  return usageError("plan2d", message);
}

std::string mib(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MiB", bytes / 1048576.0);
  return text;
}

}  // namespace

int runPlan2d(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kPlan2dHelp, stdout);
    return 0;
  }
  std::string scene_path, output;
  bool min_regrasps = false, quiet = false;
  int threads = 0;
  PlaybackTargets play;
  video::PathPlaybackOptions& ro = play.options;
  OptionTable table("plan2d", "unknown option '%s'", "unexpected argument '%s' (one scene file)");
  table.text("-o,--output", output);
  addPlaybackOptions(table, play);
  table.value("--threads", [&](const std::string& v) {
    const auto n = toInt(v);
    if (!n || *n < 1 || *n > 256) return "--threads '" + v + "': expected 1 .. 256";
    threads = *n;
    return std::string();
  });
  table.flag("--min-regrasps", min_regrasps);
  table.flag("--quiet", quiet);
  table.positional("scene", scene_path);
  if (auto status = table.parse(args)) return *status;
  if (scene_path.empty()) return usage("expected a scene file");
  if (output.empty()) return usage("expected -o RESULT.json");

  planner::plan2d::PlanarScene scene;
  const planner::SceneDocument doc = planner::readSceneDocument(scene_path);
  try {
    scene = planner::plan2d::loadPlanarScene(doc);
  } catch (const planner::Error& e) {
    std::fprintf(stderr, "%s\n%s: not planned\n", e.what(), scene_path.c_str());
    return 1;
  }
  const int n = scene.arm_steps;
  if (!quiet)
    std::fprintf(stderr,
                 "plan2d: %s: arms '%s' and '%s', %zu obstacles, %zu grasp assignments; object grid %dx%dx%d, arm "
                 "grid %d^4 (%.4f rad), clearance %.1f mm\n",
                 scene_path.c_str(), scene.arms[0].name.c_str(), scene.arms[1].name.c_str(), scene.obstacles.size(),
                 scene.grasps.size(), scene.nx, scene.ny, scene.rotations, n, 2 * M_PI / n, scene.margin * 1000);
  StatusLine status(quiet);
  planner::plan2d::Plan2dOptions options;
  options.min_regrasps = min_regrasps;
  options.threads = threads;
  if (!quiet)
    options.progress = [&](double f, const char* stage) {
      char text[96];
      std::snprintf(text, sizeof text, "  %-26s %3.0f%%", stage, 100 * f);
      status.show(text, f >= 1.0);
    };
  const planner::plan2d::ArmGrid grid(scene, options.progress, threads);
  if (!quiet)
    options.search_progress = [&](std::size_t expanded) {
      status.show("  search: " + std::to_string(expanded) + " configurations expanded");
    };
  const auto& g = grid.stats();
  if (!quiet)
    std::fprintf(stderr,
                 "arm grid: %lld cells, %.1f%% free, %d components (largest %.1f%% of the free cells), %zu runs; "
                 "labels %.2f s + components %.2f s = %.2f s, %s\n",
                 g.cells, 100.0 * g.free_cells / g.cells, g.components,
                 g.free_cells ? 100.0 * g.largest_component / g.free_cells : 0.0, g.runs, g.label_seconds,
                 g.component_seconds, g.label_seconds + g.component_seconds, mib(g.bytes).c_str());
  const planner::plan2d::Plan2dResult res = planner::plan2d::plan(scene, grid, options);
  if (!quiet && status.tty() && res.expanded >= 8192) std::fprintf(stderr, "\r%60s\r", "");
  if (res.status != planner::plan2d::Plan2dStatus::Success) {
    if (!quiet && res.expanded > 0)
      std::fprintf(stderr, "search: %zu configurations expanded, %zu in the tree, %.3f s\n", res.expanded, res.tree,
                   res.search_seconds);
    std::fprintf(stderr, "taskanim plan2d: no manipulation path (%s): %s\n", planner::plan2d::toString(res.status),
                 res.reason.c_str());
    return 1;
  }
  if (!quiet) {
    std::fprintf(stderr, "potential (NF1): %.3f s\n", res.potential_seconds);
    std::fprintf(stderr, "search (BFP*%s): %zu configurations expanded, %zu in the tree, object path %zu, %.3f s\n",
                 min_regrasps ? ", minimising regrasps" : "", res.expanded, res.tree, res.object_path,
                 res.search_seconds);
    std::fprintf(stderr, "extraction: transfer and transit paths, smoothing: %.3f s\n", res.extract_seconds);
  }
  planner::ManipulationPath path = res.path;
  path.scene = absolutePath(scene_path);
  writeAtomically(output, "manipulation path", [&](std::ostream& out) { out << planner::toJson(path); });
  std::printf("%s: %d transfer path%s, %d regrasp%s, %zu configurations -> %s\n", scene_path.c_str(), res.transfers,
              res.transfers == 1 ? "" : "s", res.regrasps, res.regrasps == 1 ? "" : "s", path.configCount(),
              output.c_str());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf(
      "times: arm grid %.2f s, potential %.3f s, search %.3f s, extraction %.3f s; memory: arm grid %s, "
      "peak %.0f MiB\n",
      res.arm_grid.seconds(), res.potential_seconds, res.search_seconds, res.extract_seconds,
      mib(res.arm_grid.bytes).c_str(), usage.ru_maxrss / 1024.0);
  std::fflush(stdout);
  ro.caption = scene.cell->name + ": " + std::to_string(res.regrasps) + " regrasp" + (res.regrasps == 1 ? "" : "s") +
               (min_regrasps ? " (minimised)" : "");
  if (!play.video.empty() || !play.sheet.empty()) ro.view = render::readViewSettings(doc);
  if (!play.video.empty()) playPath(*scene.cell, path, play.video, ro, quiet);
  if (!play.sheet.empty()) playPath(*scene.cell, path, play.sheet, ro, quiet);
  return 0;
}

}  // namespace taskanim::cli
