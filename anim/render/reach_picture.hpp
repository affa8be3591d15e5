#pragma once
// A reach envelope drawn around its figure (docs/humanik.md): contour lines of horizontal
// sections, coloured by height, in a view from the front and side and one from above, as one
// captioned sheet.

#include "anim/render/image.hpp"
#include "humanik/reach.hpp"

namespace taskanim::render {

struct ReachPictureOptions {
  int width = 800, height = 600;  ///< each of the two views
  double slice = 0.08;            ///< height between contour lines (m)
};

struct ReachPicture {
  Image image;
  int contour_lines = 0;
};

/// Renders the figure in the envelope's posture with the envelope's contour lines.
ReachPicture drawReach(const planner::KinematicModelPtr& figure, humanik::Side side, const humanik::ReachEnvelope& env,
                       const ReachPictureOptions& options);

/// Blue (low) through green to orange-red (high), for t in [0, 1].
Eigen::Vector4f heightColour(double t);

}  // namespace taskanim::render
