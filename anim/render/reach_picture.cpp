#include "anim/render/reach_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "anim/render/contact_sheet.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/text.hpp"
#include "anim/render/workcell_view.hpp"
#include "humanik/figure.hpp"

namespace taskanim::render {

Eigen::Vector4f heightColour(double t) {
  const Eigen::Vector3f low(0.15f, 0.35f, 0.85f), mid(0.20f, 0.70f, 0.35f), high(0.92f, 0.35f, 0.12f);
  const float u = static_cast<float>(std::clamp(t, 0.0, 1.0));
  const Eigen::Vector3f c =
      u < 0.5f ? Eigen::Vector3f(low + (mid - low) * (2 * u)) : Eigen::Vector3f(mid + (high - mid) * (2 * u - 1));
  return Eigen::Vector4f(c.x(), c.y(), c.z(), 1.0f);
}

namespace {

// The envelope's sections every `slice` metres from the shoulder's height, as traces.
int addContours(const humanik::ReachEnvelope& env, double slice, FrameContent& frame) {
  const auto [z_lo, z_hi] = env.heightRange();
  int lines = 0;
  const int first = static_cast<int>(std::ceil((z_lo - env.shoulder.z()) / slice));
  const int last = static_cast<int>(std::floor((z_hi - env.shoulder.z()) / slice));
  for (int s = first; s <= last; ++s) {
    const double z = env.shoulder.z() + s * slice;
    for (auto& line : env.contours(z)) {
      Trace trace;
      trace.points = std::move(line);
      trace.rgba = heightColour(z_hi > z_lo ? (z - z_lo) / (z_hi - z_lo) : 0.5);
      trace.radius = 0.0035;
      frame.traces.push_back(std::move(trace));
      ++lines;
    }
  }
  return lines;
}

}  // namespace

ReachPicture drawReach(const planner::KinematicModelPtr& model, humanik::Side side, const humanik::ReachEnvelope& env,
                       const ReachPictureOptions& options) {
  const auto [z_lo, z_hi] = env.heightRange();
  // The figure as a one-arm workcell, in the posture the envelope was computed for.
  const planner::Workcell cell = humanik::figureWorkcell(model, side, env.posture);
  planner::SystemConfig config;
  config.arms = {env.posture};
  RenderOptions ro;
  ro.width = options.width;
  ro.height = options.height;
  Renderer renderer(ro);
  WorkcellView view(cell, renderer);
  FrameContent frame = view.frame(config);
  ReachPicture out;
  out.contour_lines = addContours(env, options.slice, frame);
  // Frame the contours and the figure.
  Eigen::AlignedBox3d tight;
  for (const auto& t : frame.traces)
    for (const auto& p : t.points) tight.extend(p);
  tight.extend(renderer.bounds(frame, true));
  const double aspect = double(options.width) / options.height;
  const OverlayFonts fonts;
  std::vector<Image> panels(2);
  const double az = side == humanik::Side::Right ? -35.0 : 35.0;
  renderer.render(frame, Camera::framing(tight, az, 22.0, aspect, 35.0, 1.04), panels[0]);
  renderer.render(frame, Camera::topView(tight, aspect, 1.04), panels[1]);
  char title[160], ca[200], cb[200];
  std::snprintf(title, sizeof title, "Reach of the %s hand: %s", side == humanik::Side::Right ? "right" : "left",
                model->name().c_str());
  std::snprintf(ca, sizeof ca, "%.3f m3, palm heights %.2f .. %.2f m, reach %.2f m from the shoulder", env.volume(),
                z_lo, z_hi, env.max_reach);
  std::snprintf(cb, sizeof cb, "from above: contours every %.0f cm, blue low to red high; %d postures",
                options.slice * 100, env.samples - env.rejected);
  drawOverlay(panels[0], {"(a)", std::nullopt, ca}, fonts);
  drawOverlay(panels[1], {"(b)", std::nullopt, cb}, fonts);
  SheetOptions sheet;
  sheet.columns = 2;
  sheet.title = title;
  out.image = composeSheet(panels, {"", ""}, sheet, fonts);
  return out;
}

}  // namespace taskanim::render
