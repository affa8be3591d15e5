#include "anim/cli/commands.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/option_table.hpp"
#include "humanik/arm_ik.hpp"
#include "humanik/figure.hpp"
#include "planner/core/error.hpp"
#include "planner/plan3d/end_holds.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::cli {
namespace {

const char* kCheckHelp =
    "usage: taskanim check SCENE.yaml [--verbose]\n\n"
    "Loads a workcell scene and checks it: URDFs, meshes and frames exist, values are in range,\n"
    "the initial and goal configurations are collision-free, every grasp they name is reachable\n"
    "by the arm's IK and every home configuration is free; an object some hand reaches at the\n"
    "start and at the goal must also be held there by an assignment of the scene's grasp classes\n"
    "(both hands at once for a two-hand class). Prints every problem as\n"
    "FILE:LINE:COL: error: MESSAGE on stderr, then a summary of a sound scene on stdout;\n"
    "--verbose adds every collision body with its shapes and triangles (what the planner\n"
    "collides with; 'taskanim render --show collision' draws it).\n\n"
    "exit status: 0 the scene is sound, 1 it has problems, 2 usage error\n"
    "format: docs/formats.md\n";

const char* kInfoHelp =
    "usage: taskanim info ROBOT.urdf [--frame LINK]\n\n"
    "Prints a URDF's kinematic tree: links, joints with their types and limits (mimic joints\n"
    "under the joint they follow), masses and collision geometry, and which IK solver 'auto'\n"
    "would choose for the frame LINK (default: the first of tool, tool0, ee_link, flange, tcp).\n\n"
    "exit status: 0 the model loaded, 1 it did not, 2 usage error\n";

// Every collision body: its shapes by kind and the triangles they make.
void printCollisionBodies(const planner::CollisionWorld& world) {
  for (int b = 0; b < world.numBodies(); ++b) {
    const auto& body = world.body(b);
    std::map<std::string, int> kinds;
    std::size_t triangles = 0;
    for (const auto& s : body.shapes) {
      ++kinds[planner::toString(s.shape.type)];
      triangles += s.shape.triangleCount();
    }
    std::string list;
    for (const auto& [kind, count] : kinds) list += (list.empty() ? "" : ", ") + std::to_string(count) + " " + kind;
    std::printf("    body %-28s %-22s %7zu triangles\n", body.name.c_str(), list.c_str(), triangles);
  }
}

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"check", "check a workcell scene and print its summary", runCheck},
      {"info", "print a robot's kinematic tree from its URDF", runInfo},
      {"render", "render a scene offscreen (still, orbit video, contact sheet) or replay a planned path", runRender},
      {"topp", "time-optimal motion along a path: torque, no-slip and closed-chain bounds", runTopp},
      {"plan", "plan a multi-arm manipulation path in 3D: regrasps, hand-overs (thesis chapter 4)", runPlan},
      {"plan2d", "plan a two-arm manipulation path in the plane (resolution-complete)", runPlan2d},
      {"validate", "check a manipulation path against its scene, independently of the planner", runValidate},
      {"motion", "measure a planned path's human motions stroke by stroke: straightness, reversals, jerk", runMotion},
      {"reach", "the reach envelope of a seated figure's hand, drawn around the figure", runReach},
      {"hands", "a figure's hand closing onto test objects in each grasp class", runHands},
      {"grasps", "a hand's grasp locations on a scene's object (written or generated), drawn", runGrasps},
      {"props", "the props library: every prop, or one in full", runProps},
  };
  return list;
}

// The ends of a one-object scene where no motion assignment of its grasp classes holds the
// object (plan3d/end_holds.hpp), one line each, as FILE: error: MESSAGE; "" when both are held.
std::string unheldEnds(const planner::SceneDocument& doc, const std::shared_ptr<planner::Workcell>& cell) {
  if (cell->objectCount() != 1) return {};
  std::string out;
  try {
    const planner::plan3d::Plan3dProblem problem =
        planner::plan3d::loadPlan3dProblem(doc, cell);
    for (const auto& end : planner::plan3d::unheldEnds(problem)) out += doc.file + ": error: " + end.message + "\n";
  } catch (const planner::Error& e) {
    out += std::string(e.what()) + "\n";
  }
  return out;
}

int runCheck(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kCheckHelp, stdout);
    return 0;
  }
  std::string path;
  bool verbose = false;
  OptionTable table("check", "unexpected argument '%s'", "unexpected argument '%s'");
  table.flag("-v,--verbose", verbose);
  table.positional("scene", path);
  if (auto status = table.parse(args)) return *status;
  if (path.empty()) return usageError("check", "expected one scene file");
  const planner::SceneDocument doc = planner::readSceneDocument(path);
  const planner::SceneCheck check = planner::checkSceneDocument(doc, humanik::makeIkSolver);
  if (!check.ok()) {
    for (const auto& p : check.problems) std::fprintf(stderr, "%s\n", p.toString().c_str());
    std::fprintf(stderr, "%s: %zu problem%s\n", path.c_str(), check.problems.size(),
                 check.problems.size() == 1 ? "" : "s");
    return 1;
  }
  if (const std::string unheld = unheldEnds(doc, check.workcell); !unheld.empty()) {
    std::fputs(unheld.c_str(), stderr);
    return 1;
  }
  const planner::Workcell& cell = *check.workcell;
  const auto& world = check.world;
  std::printf("%s: scene '%s'\n", path.c_str(), cell.name.c_str());
  int arm_dof = 0;
  for (const auto& arm : cell.arms) arm_dof += arm.model->nq();
  std::printf("  arms       %zu\n", cell.arms.size());
  for (const auto& arm : cell.arms) {
    const auto p = arm.X_WB.translation();
    std::printf("    %-10s %-10s %d dof, IK %s (%d branches) at %s, base at [%.3f, %.3f, %.3f] m\n", arm.name.c_str(),
                arm.model->name().c_str(), arm.model->nq(), arm.ik->method().c_str(), arm.ik->numBranches(),
                arm.end_effector.c_str(), p.x(), p.y(), p.z());
  }
  if (cell.hasObject())
    std::printf("  dof        %d (arms %d + object 6)\n", cell.dof(), arm_dof);
  else
    std::printf("  dof        %d (arms; no movable object)\n", cell.dof());
  for (int k = 0; k < cell.objectCount(); ++k) {
    const auto& o = cell.movable(k);
    std::printf("  %-10s %s: %zu shape%s, %.3g kg, %zu grasp%s, %zu placement%s, inertia %s\n", k ? "" : "object",
                o.name.c_str(), o.shapes.size(), o.shapes.size() == 1 ? "" : "s", o.mass, o.grasps.size(),
                o.grasps.size() == 1 ? "" : "s", o.placements.size(), o.placements.size() == 1 ? "" : "s",
                o.inertia_from_bounds ? "from its bounding box" : "given");
  }
  std::printf("  obstacles  %zu\n", cell.obstacles.size());
  for (const auto& ob : cell.obstacles)
    std::printf("    %s (%zu shape%s)\n", ob.name.c_str(), ob.shapes.size(), ob.shapes.size() == 1 ? "" : "s");
  std::printf("  bodies     %d collision bodies, %zu triangles, %zu allowed pairs\n", world->numBodies(),
              world->triangleCount(), world->allowedPairs().size());
  if (verbose) printCollisionBodies(*world);
  for (const auto& note : check.notes) std::printf("  check      %s\n", note.c_str());
  std::printf("OK\n");
  return 0;
}

namespace {

void printJointLine(const planner::KinematicModel& model, const planner::Joint& joint, const char* indent) {
  std::printf("%s%-16s %-10s %s -> %s", indent, joint.name.c_str(), planner::toString(joint.type),
              model.link(joint.parent_link).name.c_str(), model.link(joint.child_link).name.c_str());
  if (joint.isMimic()) {
    std::printf("  mimics %s: %g x %s%+g%s\n", model.joint(joint.mimic_of).name.c_str(), joint.multiplier,
                model.joint(joint.mimic_of).name.c_str(), joint.offset,
                joint.type == planner::JointType::Prismatic ? " m" : " rad");
    return;
  }
  if (joint.type == planner::JointType::Revolute)
    std::printf("  [%.1f, %.1f] deg, %.3g rad/s, %.4g N·m", joint.limits.lower * 180 / M_PI,
                joint.limits.upper * 180 / M_PI, joint.limits.velocity, joint.limits.effort);
  else if (joint.type == planner::JointType::Prismatic)
    std::printf("  [%.3f, %.3f] m, %.3g m/s, %.4g N", joint.limits.lower, joint.limits.upper, joint.limits.velocity,
                joint.limits.effort);
  else if (joint.type == planner::JointType::Continuous)
    std::printf("  unlimited, %.3g rad/s, %.4g N·m", joint.limits.velocity, joint.limits.effort);
  std::printf("\n");
}

// The frame whose IK info reports: the one asked for, else the first of the usual tool names.
std::string ikFrameOf(const planner::KinematicModel& model, const std::string& asked) {
  if (!asked.empty()) {
    model.linkIndex(asked);  // throws, listing the links, when there is none
    return asked;
  }
  for (const char* name : {"tool", "tool0", "ee_link", "flange", "tcp"})
    if (model.findLink(name)) return name;
  return "";
}

}  // namespace

int runInfo(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kInfoHelp, stdout);
    return 0;
  }
  std::string urdf, frame;
  OptionTable table("info", "unexpected argument '%s'", "unexpected argument '%s'");
  table.text("--frame", frame);
  table.positional("urdf", urdf);
  if (auto status = table.parse(args)) return *status;
  if (urdf.empty()) return usageError("info", "expected one URDF file");
  const auto model = planner::KinematicModel::fromUrdfFile(urdf);
  std::printf("%s: robot '%s', %d links, %d joints, %d dof, %.3f kg, %zu collision triangles\n", urdf.c_str(),
              model->name().c_str(), model->numLinks(), model->numJoints(), model->nq(), model->totalMass(),
              model->triangleCount(false));
  // Mimic joints are listed under the joint they follow: they are not degrees of freedom.
  for (int j = 0; j < model->numJoints(); ++j) {
    const auto& joint = model->joint(j);
    if (joint.isMimic()) continue;
    printJointLine(*model, joint, "  ");
    for (int f : model->followersOf(j)) printJointLine(*model, model->joint(f), "    + ");
  }
  const std::string ik_frame = ikFrameOf(*model, frame);
  if (!ik_frame.empty()) {
    const auto solver = planner::makeIkSolver("auto", model, ik_frame);
    std::printf("  IK for '%s': %s, %d branches\n", ik_frame.c_str(), solver->method().c_str(), solver->numBranches());
  }
  // A seated figure: its palms take the human arm IK (docs/humanik.md).
  for (const char* palm : {"right_palm", "left_palm"}) {
    if (!model->findLink(palm)) continue;
    try {
      const humanik::ArmIk ik(model, palm);
      std::printf("  IK for '%s': humanik (upper arm %.4f m, forearm %.4f m%s)\n", palm, ik.chain().upper_arm,
                  ik.chain().forearm, ik.chain().chair_q >= 0 ? ", on the chair's swivel" : "");
    } catch (const planner::Error& e) {
      std::printf("  IK for '%s': not a humanik arm (%s)\n", palm, e.what());
    }
  }
  return 0;
}

}  // namespace taskanim::cli
