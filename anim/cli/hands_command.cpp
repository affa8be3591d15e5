// taskanim hands: a figure's hand closing onto test objects in each grasp class, as a contact
// sheet (power grasp of a bar, pinch of a ball, two-finger hold of a thin rod, flat-palm support
// of a tray), with how many fingers touch.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "anim/render/hands_picture.hpp"
#include "anim/render/image.hpp"
#include "planner/core/error.hpp"

namespace taskanim::cli {
namespace {

const char* kHandsHelp =
    "usage: taskanim hands --figure FIGURE.urdf [--arm right|left] -o HANDS.png [options]\n\n"
    "Closes a figure's hand onto a test object in each grasp class (humanik): a power grasp of\n"
    "a 32 mm bar, a pinch of a 24 mm ball, a two-finger hold of a 5 mm rod (a temple of the\n"
    "glasses), flat-palm support of a tray. Each finger closes until one of its phalanges touches\n"
    "the object. Writes a contact sheet of close-ups and prints which fingers touch.\n\n"
    "options:\n"
    "  --figure FILE        the figure's URDF\n"
    "  --arm right|left     which hand (default right)\n"
    "  -o, --output FILE    the picture, .png\n"
    "  --size WxH           size of each close-up (default 480x400)\n\n"
    "exit status: 0 written, 1 the figure failed to load or render (nothing written), 2 usage error\n"
    "method: docs/humanik.md\n";

}  // namespace

int runHands(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kHandsHelp, stdout);
    return 0;
  }
  auto usage = [](const std::string& m) { return usageError("hands", m); };
  std::string figure, arm = "right", output;
  int width = 480, height = 400;
  OptionTable table("hands", "unknown argument '%s'", "unknown argument '%s'");
  table.text("--figure", figure);
  table.text("--arm", arm);
  table.text("-o,--output", output);
  table.size("--size", 64, 4096, "480x400", width, height);
  if (auto status = table.parse(args)) return *status;
  if (figure.empty()) return usage("expected --figure FIGURE.urdf");
  if (arm != "right" && arm != "left") return usage("--arm '" + arm + "': expected right or left");
  if (output.empty()) return usage("expected -o HANDS.png");
  if (!endsWith(output, ".png")) return usage("-o '" + output + "': the file name must end in .png");
  const humanik::Side side = arm == "right" ? humanik::Side::Right : humanik::Side::Left;

  const auto model = planner::KinematicModel::fromUrdfFile(figure);
  const render::GraspClassesPicture picture = render::drawGraspClasses(model, side, width, height);
  for (const auto& shot : picture.shots) {
    std::string touching;
    for (const auto& f : shot.fingers) touching += (touching.empty() ? "" : ", ") + f;
    std::printf("%-28s %d fingers touch%s%s\n", shot.what.c_str(), shot.touching, touching.empty() ? "" : ": ",
                touching.c_str());
  }
  render::writePng(picture.sheet, output);
  std::fprintf(stderr, "wrote %s\n", output.c_str());
  return 0;
}

}  // namespace taskanim::cli
