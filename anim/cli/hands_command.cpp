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
#include "anim/render/contact_sheet.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/text.hpp"
#include "anim/render/workcell_view.hpp"
#include "humanik/figure.hpp"
#include "humanik/hand.hpp"
#include "humanik/reach.hpp"
#include "planner/core/error.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/workcell.hpp"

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

struct TestGrasp {
  humanik::GraspClass grasp;
  const char* what;
  planner::PlacedShape shape;
  Eigen::Isometry3d X_PO;  // the object in the palm frame
};

Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

std::vector<TestGrasp> testGrasps() {
  // Palm frame: z out of the palm, x along the fingers, y across the hand.
  const Eigen::Matrix3d across = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<TestGrasp> out;
  auto shape = [](planner::Shape s, Eigen::Vector4d rgba) {
    planner::PlacedShape p;
    p.shape = std::move(s);
    p.rgba = rgba;
    return p;
  };
  out.push_back({humanik::GraspClass::Power, "power grasp, 32 mm bar",
                 shape(planner::Shape::cylinder(0.016, 0.16), {0.80, 0.45, 0.15, 1}),
                 pose({0.045, 0.0, 0.024}, across)});
  out.push_back({humanik::GraspClass::Pinch, "pinch, 24 mm ball",
                 shape(planner::Shape::sphere(0.012), {0.85, 0.2, 0.2, 1}), pose({0.105, -0.028, 0.038})});
  out.push_back(
      {humanik::GraspClass::TwoFinger, "two-finger hold, 5 mm rod",
       shape(planner::Shape::cylinder(0.0025, 0.16), {0.12, 0.12, 0.14, 1}),
       pose({0.07, -0.030, 0.028}, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix())});
  out.push_back({humanik::GraspClass::FlatPalm, "flat-palm support, tray",
                 shape(planner::Shape::box({0.20, 0.16, 0.008}), {0.55, 0.62, 0.70, 1}), pose({0.06, 0.0, 0.0065})});
  return out;
}

}  // namespace

int runHands(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kHandsHelp, stdout);
    return 0;
  }
  auto usage = [](const std::string& m) { return usageError("hands", m); };
  std::string figure, arm = "right", output;
  int width = 480, height = 400;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--figure" || a == "--arm" || a == "-o" || a == "--output" || a == "--size") {
      if (i + 1 >= args.size()) return usage(a + " needs a value");
      const std::string v = args[++i];
      if (a == "--figure") {
        figure = v;
      } else if (a == "--arm") {
        arm = v;
      } else if (a == "--size") {
        const auto size = toSize(v, 64, 4096);
        if (!size) return usage("--size '" + v + "': expected WIDTHxHEIGHT within 64 .. 4096, e.g. 480x400");
        width = size->first;
        height = size->second;
      } else {
        output = v;
      }
    } else {
      return usage("unknown argument '" + a + "'");
    }
  }
  if (figure.empty()) return usage("expected --figure FIGURE.urdf");
  if (arm != "right" && arm != "left") return usage("--arm '" + arm + "': expected right or left");
  if (output.empty()) return usage("expected -o HANDS.png");
  if (!endsWith(output, ".png")) return usage("-o '" + output + "': the file name must end in .png");
  const humanik::Side side = arm == "right" ? humanik::Side::Right : humanik::Side::Left;

  const auto model = planner::KinematicModel::fromUrdfFile(figure);
  // The hand held out in front, palm up, where nothing else is near it.
  Eigen::VectorXd q = humanik::armsOutPosture(*model);
  for (const auto& [joint, deg] : std::vector<std::pair<std::string, double>>{{"_shoulder_flexion", 60},
                                                                              {"_shoulder_abduction", 10},
                                                                              {"_shoulder_rotation", 0},
                                                                              {"_elbow", 40},
                                                                              {"_forearm_rotation", -80}}) {
    const auto j = model->findJoint(arm + joint);
    if (!j) planner::fail(figure, ": no joint '", arm + joint, "' (not a humanik figure)");
    q[model->joint(*j).q_index] = deg * M_PI / 180;
  }
  planner::KinematicData data(*model);
  const int palm = model->linkIndex(arm + "_palm");
  const Eigen::Isometry3d X_BP = planner::linkPose(*model, data, q, palm);
  const humanik::HandChain hand(*model, side);

  planner::Workcell cell = humanik::figureWorkcell(model, side, q);

  render::RenderOptions ro;
  ro.width = width;
  ro.height = height;
  ro.ground = false;
  render::Renderer renderer(ro);
  const render::OverlayFonts fonts;
  std::vector<render::Image> panels;
  std::vector<std::string> captions;
  const auto tests = testGrasps();
  for (std::size_t t = 0; t < tests.size(); ++t) {
    const TestGrasp& g = tests[t];
    planner::PlacedShape object = g.shape;
    Eigen::Isometry3d X_BO =
        X_BP *
        (side == humanik::Side::Right
             ? g.X_PO
             : pose(Eigen::Vector3d(g.X_PO.translation().x(), -g.X_PO.translation().y(), g.X_PO.translation().z()),
                    g.X_PO.linear()));
    if (g.grasp == humanik::GraspClass::Pinch || g.grasp == humanik::GraspClass::TwoFinger) {
      // Between the thumb and index tips where the closed posture brings them together.
      Eigen::VectorXd closed = q;
      humanik::setHandPosture(hand, g.grasp, 1.0, closed);
      planner::forwardKinematics(*model, data, closed);
      const Eigen::Vector3d mid =
          0.5 * (data.X_WL[static_cast<std::size_t>(model->linkIndex(arm + "_thumb_tip"))].translation() +
                 data.X_WL[static_cast<std::size_t>(model->linkIndex(arm + "_index_tip"))].translation());
      X_BO.translation() = mid;
    }
    const humanik::HandClosure closure = humanik::closeHand(model, q, side, g.grasp, {object}, X_BO);
    cell.object.shapes = {object};
    render::WorkcellView view(cell, renderer);
    planner::SystemConfig config;
    config.arms = {closure.q};
    config.object = X_BO;
    const render::FrameContent frame = view.frame(config);
    // A close-up of the hand: from the thumb side, a little above the palm.
    const Eigen::Vector3d centre = X_BP * Eigen::Vector3d(0.05, 0, 0.02);
    const Eigen::Vector3d eye = X_BP * Eigen::Vector3d(0.06, side == humanik::Side::Right ? -0.26 : 0.26, 0.20);
    render::Image image;
    renderer.render(frame, render::Camera::lookAt(eye, centre, 35.0), image);
    std::string touching;
    for (int f = 0; f < humanik::kFingers; ++f)
      if (closure.touching[static_cast<std::size_t>(f)])
        touching += std::string(touching.empty() ? "" : ", ") + humanik::toString(static_cast<humanik::Finger>(f));
    render::drawOverlay(image, {render::panelLabel(static_cast<int>(t)), std::nullopt, ""}, fonts);
    panels.push_back(std::move(image));
    captions.push_back(std::string(g.what));
    std::printf("%-28s %d fingers touch%s%s\n", g.what, closure.touchingCount(), touching.empty() ? "" : ": ",
                touching.c_str());
  }
  render::SheetOptions sheet;
  sheet.columns = 2;
  sheet.title = "Grasp classes of the " + arm + " hand: " + model->name();
  render::writePng(render::composeSheet(panels, captions, sheet, fonts), output);
  std::fprintf(stderr, "wrote %s\n", output.c_str());
  return 0;
}

}  // namespace taskanim::cli
