#pragma once
// A figure's hand closing onto a test object in each grasp class (docs/humanik.md): a power
// grasp of a 32 mm bar, a pinch of a 24 mm ball, a two-finger hold of a 5 mm rod, flat-palm
// support of a tray; close-ups on one contact sheet, and which fingers touch.

#include <string>
#include <vector>

#include "anim/render/image.hpp"
#include "humanik/hand.hpp"
#include "planner/model/kinematic_model.hpp"

namespace taskanim::render {

struct GraspClassShot {
  std::string what;                  ///< "power grasp, 32 mm bar"
  int touching = 0;                  ///< fingers touching the object
  std::vector<std::string> fingers;  ///< which
};

struct GraspClassesPicture {
  Image sheet;
  std::vector<GraspClassShot> shots;
};

/// Close-ups of `width` x `height` pixels each. Throws planner::Error when the model is not a
/// humanik figure.
GraspClassesPicture drawGraspClasses(const planner::KinematicModelPtr& figure, humanik::Side side, int width,
                                     int height);

}  // namespace taskanim::render
