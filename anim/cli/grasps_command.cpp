// taskanim grasps: a hand's grasp locations on a scene's object (written, or generated from its
// shapes: docs/plan3d.md "Generated grasps"), drawn as the hand takes each where the object
// starts, on a contact sheet; and which it reaches there.

#include <cstdio>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "anim/render/grasps_picture.hpp"
#include "anim/render/image.hpp"
#include "humanik/figure.hpp"
#include "planner/scene/scene_io.hpp"

namespace taskanim::cli {
namespace {

const char* kGraspsHelp =
    "usage: taskanim grasps SCENE.yaml --hand NAME -o GRASPS.png [options]\n\n"
    "Draws the grasp locations hand NAME may take on the scene's object: those the scene or its\n"
    "prop lists, or, when it lists none, those generated from the object's shapes for each hand\n"
    "(power grasps round cylinders and over their tops, across a box's narrow faces; the flat\n"
    "palm on upright faces). Each is drawn as the hand takes it where the object starts (the arm\n"
    "solved by its IK, the body posed to the object, the fingers closed); prints every location\n"
    "and whether the hand reaches it there.\n\n"
    "options:\n"
    "  --hand NAME          the manipulator (person.right, robot, ...)\n"
    "  -o, --output FILE    the contact sheet, .png\n"
    "  --count N            at most N close-ups (default 8)\n"
    "  --columns N          close-ups per row (default 4)\n"
    "  --size WxH           size of each close-up (default 400x300)\n\n"
    "exit status: 0 written, 1 the scene cannot be read or the hand reaches none (nothing\n"
    "written), 2 usage error\n"
    "method: docs/plan3d.md\n";

}  // namespace

int runGrasps(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kGraspsHelp, stdout);
    return 0;
  }
  auto usage = [](const std::string& m) { return usageError("grasps", m); };
  std::string scene, hand, output;
  int count = 8, columns = 4, width = 400, height = 300;
  OptionTable table("grasps", "unknown argument '%s'", "unexpected argument '%s' (one scene)");
  table.positional("scene", scene);
  table.text("--hand", hand);
  table.text("-o,--output", output);
  table.integer("--count", 1, 64, count);
  table.integer("--columns", 1, 16, columns);
  table.size("--size", 64, 4096, "400x300", width, height);
  if (auto status = table.parse(args)) return *status;
  if (scene.empty()) return usage("expected SCENE.yaml");
  if (hand.empty()) return usage("expected --hand NAME");
  if (output.empty()) return usage("expected -o GRASPS.png");
  if (!endsWith(output, ".png")) return usage("-o '" + output + "': the file name must end in .png");
  // Read, not checked: a scene where no hand reaches the object is what one looks at here.
  const auto cell = planner::readScene(scene, humanik::makeIkSolver);
  const render::GraspsPicture picture = render::drawGrasps(*cell, hand, count, width, height, columns);
  int reached = 0;
  for (const auto& shot : picture.shots) {
    std::printf("%-44s %s\n", shot.grasp.c_str(), shot.reached ? "reached" : "not reached");
    reached += shot.reached ? 1 : 0;
  }
  std::printf("%s: %d of %zu grasp locations of '%s' reached where it starts\n", hand.c_str(), reached,
              picture.shots.size(), cell->object.name.c_str());
  render::writePng(picture.sheet, output);
  std::fprintf(stderr, "wrote %s\n", output.c_str());
  return 0;
}

}  // namespace taskanim::cli
