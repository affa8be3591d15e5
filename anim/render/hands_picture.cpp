#include "anim/render/hands_picture.hpp"

#include <cmath>

#include "anim/render/contact_sheet.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/text.hpp"
#include "anim/render/workcell_view.hpp"
#include "humanik/figure.hpp"
#include "humanik/reach.hpp"
#include "planner/core/error.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::render {
namespace {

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

// The hand held out in front, palm up, where nothing else is near it.
Eigen::VectorXd handOutPosture(const planner::KinematicModel& m, const std::string& arm) {
  Eigen::VectorXd q = humanik::armsOutPosture(m);
  for (const auto& [joint, deg] : std::vector<std::pair<std::string, double>>{{"_shoulder_flexion", 60},
                                                                              {"_shoulder_abduction", 10},
                                                                              {"_shoulder_rotation", 0},
                                                                              {"_elbow", 40},
                                                                              {"_forearm_rotation", -80}}) {
    const auto j = m.findJoint(arm + joint);
    if (!j) planner::fail(m.source(), ": no joint '", arm + joint, "' (not a humanik figure)");
    q[m.joint(*j).q_index] = deg * M_PI / 180;
  }
  return q;
}

// The test object in the figure's frame: in the palm as the grasp class holds it (mirrored for
// the left hand); pinched objects between the thumb and index tips where the closed posture
// brings them together.
Eigen::Isometry3d placeTestObject(const planner::KinematicModel& model, const humanik::HandChain& hand,
                                  humanik::Side side, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_BP,
                                  const TestGrasp& g) {
  const std::string arm = side == humanik::Side::Right ? "right" : "left";
  Eigen::Isometry3d X_BO =
      X_BP * (side == humanik::Side::Right
                  ? g.X_PO
                  : pose(Eigen::Vector3d(g.X_PO.translation().x(), -g.X_PO.translation().y(), g.X_PO.translation().z()),
                         g.X_PO.linear()));
  if (g.grasp == humanik::GraspClass::Pinch || g.grasp == humanik::GraspClass::TwoFinger) {
    Eigen::VectorXd closed = q;
    humanik::setHandPosture(hand, g.grasp, 1.0, closed);
    planner::KinematicData data(model);
    planner::forwardKinematics(model, data, closed);
    X_BO.translation() = 0.5 * (data.X_WL[static_cast<std::size_t>(model.linkIndex(arm + "_thumb_tip"))].translation() +
                                data.X_WL[static_cast<std::size_t>(model.linkIndex(arm + "_index_tip"))].translation());
  }
  return X_BO;
}

}  // namespace

GraspClassesPicture drawGraspClasses(const planner::KinematicModelPtr& model, humanik::Side side, int width,
                                     int height) {
  const std::string arm = side == humanik::Side::Right ? "right" : "left";
  const Eigen::VectorXd q = handOutPosture(*model, arm);
  GraspClassesPicture out;
  planner::KinematicData data(*model);
  const int palm = model->linkIndex(arm + "_palm");
  const Eigen::Isometry3d X_BP = planner::linkPose(*model, data, q, palm);
  const humanik::HandChain hand(*model, side);

  planner::Workcell cell = humanik::figureWorkcell(model, side, q);

  RenderOptions ro;
  ro.width = width;
  ro.height = height;
  ro.ground = false;
  Renderer renderer(ro);
  const OverlayFonts fonts;
  std::vector<Image> panels;
  std::vector<std::string> captions;
  const auto tests = testGrasps();
  for (std::size_t t = 0; t < tests.size(); ++t) {
    const TestGrasp& g = tests[t];
    planner::PlacedShape object = g.shape;
    const Eigen::Isometry3d X_BO = placeTestObject(*model, hand, side, q, X_BP, g);
    const humanik::HandClosure closure = humanik::closeHand(model, q, side, g.grasp, {object}, X_BO);
    cell.object.shapes = {object};
    WorkcellView view(cell, renderer);
    planner::SystemConfig config;
    config.arms = {closure.q};
    config.object = X_BO;
    const FrameContent frame = view.frame(config);
    // A close-up of the hand: from the thumb side, a little above the palm.
    const Eigen::Vector3d centre = X_BP * Eigen::Vector3d(0.05, 0, 0.02);
    const Eigen::Vector3d eye = X_BP * Eigen::Vector3d(0.06, side == humanik::Side::Right ? -0.26 : 0.26, 0.20);
    Image image;
    renderer.render(frame, Camera::lookAt(eye, centre, 35.0), image);
    drawOverlay(image, {panelLabel(static_cast<int>(t)), std::nullopt, ""}, fonts);
    panels.push_back(std::move(image));
    captions.push_back(std::string(g.what));
    GraspClassShot shot{g.what, closure.touchingCount(), {}};
    for (int f = 0; f < humanik::kFingers; ++f)
      if (closure.touching[static_cast<std::size_t>(f)])
        shot.fingers.push_back(humanik::toString(static_cast<humanik::Finger>(f)));
    out.shots.push_back(std::move(shot));
  }
  SheetOptions sheet;
  sheet.columns = 2;
  sheet.title = "Grasp classes of the " + arm + " hand: " + model->name();
  out.sheet = composeSheet(panels, captions, sheet, fonts);
  return out;
}

}  // namespace taskanim::render
