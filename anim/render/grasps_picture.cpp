#include "anim/render/grasps_picture.hpp"

#include <algorithm>

#include "anim/render/camera.hpp"
#include "anim/render/contact_sheet.hpp"
#include "anim/render/text.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/workcell_view.hpp"
#include "humanik/figure.hpp"
#include "planner/core/error.hpp"
#include "planner/model/geometry.hpp"
#include "planner/scene/hold.hpp"

namespace taskanim::render {

namespace {

// The state in which `m` holds the object where it starts at grasp g (planner::holdAt, the arm
// posed as `posed`); nothing when the IK fails or the arm then collides.
std::optional<planner::TaskState> holding(const planner::Workcell& cell, planner::CollisionContext& context, int m,
                                          const Eigen::VectorXd& posed, int g) {
  const planner::GraspLocation& location = cell.object.grasps[static_cast<std::size_t>(g)];
  planner::HoldAttempt hold = planner::holdAt(cell, context, m, cell.initial, posed, location.X_OG, location.name);
  if (!hold.ok()) return std::nullopt;
  return std::move(hold.held);
}

}  // namespace

GraspsPicture drawGrasps(const planner::Workcell& cell, const std::string& hand, int count, int width, int height,
                         int columns) {
  const int m = cell.findManipulator(hand);
  if (m < 0) planner::fail("no hand '", hand, "' in ", cell.name);
  RenderOptions ro;
  ro.width = width;
  ro.height = height;
  Renderer renderer(ro);
  WorkcellView view(cell, renderer);
  const OverlayFonts fonts;
  GraspsPicture out;
  std::vector<Image> panels;
  std::vector<std::string> captions;
  planner::CollisionContext context(cell.buildCollisionWorld());
  const planner::WorkcellArm& arm = cell.armOf(m);
  const Eigen::VectorXd posed = arm.posed(arm.home, cell.initial.config.object);
  const Eigen::Vector3d centre = cell.initial.config.object * cell.object.p_OC;
  // Farther back for objects larger than a mug, so that the hand stays in the picture.
  const double scale = std::max(1.0, planner::shapesBounds(cell.object.shapes).sizes().norm() / 0.17);
  for (int g = 0; g < static_cast<int>(cell.object.grasps.size()); ++g) {
    const planner::GraspLocation& location = cell.object.grasps[static_cast<std::size_t>(g)];
    if (!location.manipulator.empty() && location.manipulator != hand) continue;
    const std::optional<planner::TaskState> s = holding(cell, context, m, posed, g);
    out.shots.push_back({location.name, s.has_value()});
    if (!s || static_cast<int>(panels.size()) >= count) continue;
    const FrameContent frame = view.frame(humanik::withHandsClosed(cell, *s));
    // From in front of the object, a little to the hand's side and above.
    const Eigen::Vector3d hand_at = cell.graspTarget(m, g, s->config.object).translation();
    const Eigen::Vector3d side = (hand_at - centre).normalized();
    const Eigen::Vector3d eye = centre + scale * (Eigen::Vector3d(0.30, 0, 0.22) + 0.15 * side);
    Image image;
    renderer.render(frame, Camera::lookAt(eye, centre, 35.0), image);
    drawOverlay(image, {panelLabel(static_cast<int>(panels.size())), std::nullopt, ""}, fonts);
    panels.push_back(std::move(image));
    captions.push_back(location.name);
  }
  if (panels.empty()) planner::fail(hand, " reaches none of the grasp locations of '", cell.object.name, "' where it starts");
  SheetOptions so;
  so.columns = columns;
  so.title = cell.object.name + ": " + hand + "'s grasps";
  out.sheet = composeSheet(panels, captions, so, fonts);
  return out;
}

}  // namespace taskanim::render
