// taskanim props: the props library (docs/formats.md, "Props"): every prop with its mass,
// placements and named frames, or one prop in full.

#include <cstdio>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "planner/model/geometry.hpp"
#include "planner/scene/prop.hpp"

namespace taskanim::cli {
namespace {

const char* kPropsHelp =
    "usage: taskanim props [NAME]\n\n"
    "Lists the props a scene or task script can place by name (object: {prop: NAME}): those in\n"
    "the folders of TASKANIM_PROPS (colon-separated), ./props, ../props and the source tree's\n"
    "assets/props, each with its mass, placements and named frames. With NAME, that prop in full:\n"
    "its file, shapes, size, mass, placements, frames, symmetry and the grasps it lists (without any, a\n"
    "person's grasps are generated from its shapes when a scene places it: docs/plan3d.md).\n\n"
    "exit status: 0 listed, 1 no such prop or a prop file with problems (each listed), 2 usage error\n"
    "format: docs/formats.md\n";

std::string names(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "-" : out;
}

std::vector<std::string> placementNames(const planner::MovableObject& o) {
  std::vector<std::string> out;
  for (const auto& p : o.placements) out.push_back(p.name);
  return out;
}

std::vector<std::string> frameNames(const planner::MovableObject& o) {
  std::vector<std::string> out;
  for (const auto& [name, X] : o.frames) out.push_back(name);
  return out;
}

void printProp(const planner::Prop& p) {
  const planner::MovableObject& o = p.object;
  const Eigen::Vector3d size = planner::shapesBounds(o.shapes).sizes();
  std::printf("prop '%s': %s\n  file        %s\n", o.name.c_str(), p.description.c_str(), p.file.c_str());
  std::printf("  shapes      %zu, %.3f x %.3f x %.3f m\n  mass        %.3f kg\n", o.shapes.size(), size.x(), size.y(),
              size.z(), o.mass);
  std::printf("  placements  %s\n  frames      %s\n", names(placementNames(o)).c_str(), names(frameNames(o)).c_str());
  std::printf("  symmetry    %s\n", describeSymmetry(o.symmetry).c_str());
  std::printf("  grasps      %zu%s\n", o.grasps.size(), o.grasps.empty() ? " (generated for a person's hands where placed)" : "");
}

}  // namespace

int runProps(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kPropsHelp, stdout);
    return 0;
  }
  std::string name;
  OptionTable table("props", "unknown option '%s'", "unexpected argument '%s' (one prop name)");
  table.positional("name", name);
  if (auto status = table.parse(args)) return *status;
  if (!name.empty()) {
    printProp(planner::loadProp(name, "."));
    return 0;
  }
  const std::vector<std::string> all = planner::propNames(".");
  std::printf("%-12s %8s  %-22s %s\n", "prop", "mass kg", "placements", "frames");
  for (const std::string& n : all) {
    const planner::Prop p = planner::loadProp(n, ".");
    std::printf("%-12s %8.3f  %-22s %s\n", n.c_str(), p.object.mass, names(placementNames(p.object)).c_str(),
                names(frameNames(p.object)).c_str());
  }
  std::printf("%zu props\n", all.size());
  return 0;
}

}  // namespace taskanim::cli
