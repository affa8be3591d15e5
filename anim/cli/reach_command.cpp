// taskanim reach: the reach envelope of a seated figure's hand, drawn as contour lines around the
// figure (a view from the front and side, and one from above).

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "anim/export/reach_export.hpp"
#include "anim/render/image.hpp"
#include "anim/render/reach_picture.hpp"
#include "humanik/reach.hpp"
#include "planner/core/error.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::cli {
namespace {

const char* kReachHelp =
    "usage: taskanim reach --figure FIGURE.urdf --arm right|left -o REACH.png [options]\n\n"
    "Computes the reach envelope of a seated figure's hand: the places the palm can be put with\n"
    "the arm's seven joints inside their limits and the arm clear of the body and the chair\n"
    "(postures drawn uniformly within the limits, seeded), and draws it as contour lines of its\n"
    "horizontal sections around the figure: a view from the front and side, and one from above.\n"
    "Prints the envelope's volume, its height range and the largest reach; progress on stderr.\n\n"
    "options:\n"
    "  --figure FILE        the figure's URDF (assets/figures/seated_human.urdf, for instance)\n"
    "  --arm right|left     which hand\n"
    "  -o, --output FILE    the picture, .png\n"
    "  --samples N          arm postures drawn (default 150000)\n"
    "  --seed N             their random seed (default 1): same seed, same envelope\n"
    "  --voxel M            edge of the envelope's cells in metres (default 0.02)\n"
    "  --slice M            height between contour lines in metres (default 0.08)\n"
    "  --chair DEG          the swivel chair's angle (default 0)\n"
    "  --no-collisions      keep postures in which the arm passes through the body\n"
    "  --csv FILE           also write the filled cells' centres (x,y,z in metres, figure frame)\n"
    "  --size WxH           size of each of the two views (default 800x600)\n"
    "  --threads N          collision-checking threads (default 2)\n"
    "  --quiet              no progress on stderr\n\n"
    "exit status: 0 written, 1 the figure or computation failed (nothing written), 2 usage error\n"
    "method and figures: docs/humanik.md\n";

// "0.005 .. 0.2", as the ranges of the messages are written.
std::string formatRange(double lo, double hi) {
  char text[64];
  std::snprintf(text, sizeof text, "%g .. %g", lo, hi);
  return text;
}

}  // namespace

int runReach(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kReachHelp, stdout);
    return 0;
  }
  auto usage = [](const std::string& m) { return usageError("reach", m); };
  std::string figure, arm, output, csv;
  humanik::ReachOptions options;
  options.samples = 150000;
  double slice = 0.08;
  int width = 800, height = 600;
  bool quiet = false;
  OptionTable table("reach", "unknown argument '%s'", "unknown argument '%s'");
  table.text("--figure", figure);
  table.text("--arm", arm);
  table.text("-o,--output", output);
  table.text("--csv", csv);
  auto count = [](const char* name, int& into) {
    return [name, &into](const std::string& v) {
      const auto n = toInt(v);
      if (!n || *n < 1) return std::string(name) + " '" + v + "': expected a positive whole number";
      into = *n;
      return std::string();
    };
  };
  table.value("--samples", count("--samples", options.samples));
  table.value("--threads", count("--threads", options.threads));
  table.value("--seed", [&](const std::string& v) {
    const auto n = toInt(v);
    if (!n || *n < 0) return "--seed '" + v + "': expected a whole number >= 0";
    options.seed = static_cast<std::uint64_t>(*n);
    return std::string();
  });
  auto metres = [](const char* name, double lo, double hi, double& into) {
    return [=, &into](const std::string& v) {
      const auto x = toDouble(v);
      if (!x) return std::string(name) + " '" + v + "': expected a number";
      if (*x < lo || *x > hi) return std::string(name) + " " + v + ": expected " + formatRange(lo, hi) + " m";
      into = *x;
      return std::string();
    };
  };
  table.value("--voxel", metres("--voxel", 0.005, 0.2, options.voxel));
  table.value("--slice", metres("--slice", 0.01, 0.5, slice));
  table.value("--chair", [&](const std::string& v) {
    const auto x = toDouble(v);
    if (!x) return "--chair '" + v + "': expected a number";
    options.chair = *x * M_PI / 180.0;
    return std::string();
  });
  table.size("--size", 64, 4096, "800x600", width, height);
  bool collisions = true;
  table.flag("--no-collisions", collisions, false);
  table.flag("--quiet", quiet);
  if (auto status = table.parse(args)) return *status;
  options.collisions = collisions;
  if (figure.empty()) return usage("expected --figure FIGURE.urdf");
  if (arm != "right" && arm != "left")
    return usage(arm.empty() ? "expected --arm right or --arm left" : "--arm '" + arm + "': expected right or left");
  if (output.empty()) return usage("expected -o REACH.png");
  if (!endsWith(output, ".png")) return usage("-o '" + output + "': the file name must end in .png");
  const humanik::Side side = arm == "right" ? humanik::Side::Right : humanik::Side::Left;

  StatusLine status(quiet);
  const auto model = planner::KinematicModel::fromUrdfFile(figure);
  if (!quiet)
    options.progress = [&](int done, int total) {
      char text[96];
      std::snprintf(text, sizeof text, "reach: %d/%d postures  %.1f s", done, total, status.elapsed());
      status.show(text, done >= total);
    };
  const humanik::ReachEnvelope env = humanik::computeReach(model, side, options);
  const auto [z_lo, z_hi] = env.heightRange();
  if (env.count() == 0) planner::fail("reach: no collision-free posture among ", env.samples, " samples");

  render::ReachPictureOptions po;
  po.width = width;
  po.height = height;
  po.slice = slice;
  const render::ReachPicture picture = render::drawReach(model, side, env, po);
  const int lines = picture.contour_lines;
  const render::Image& image = picture.image;
  if (!csv.empty()) exporting::writeReachCells(csv, env);
  render::writePng(image, output);
  std::printf(
      "%s hand of %s: %d of %d postures clear of the body; envelope %.3f m3 (%d cells of %.0f mm), "
      "heights %.3f .. %.3f m, largest reach %.3f m from the shoulder; %d contour lines\n",
      arm.c_str(), model->name().c_str(), env.samples - env.rejected, env.samples, env.volume(), env.count(),
      env.voxel * 1000, z_lo, z_hi, env.max_reach, lines);
  if (!quiet)
    std::fprintf(stderr, "wrote %s%s%s in %.1f s\n", output.c_str(), csv.empty() ? "" : " and ", csv.c_str(),
                 status.elapsed());
  return 0;
}

}  // namespace taskanim::cli
