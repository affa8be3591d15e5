#pragma once
// A person's reach (observed laws of human reaching: Morasso 1981, Abend, Bizzi & Morasso 1982,
// Flash & Hogan 1985): the hand moves along a nearly straight path between its two poses. For a
// transit of the 3D planner, every moving manipulator of a figure (an arm with a body posture,
// body_posture.hpp) goes along the straight line from its pose at the start to its pose at the
// goal (position linearly, orientation by slerp), its arm solved at every step by the
// manipulator's IK tracking from the step before (humanik: the sensorimotor model's elbow); the
// arm's other joints that move (the chair, trunk and head, fingers) and any other arm that moves
// go straight in joint space. Not yet used by the planner's transits (tried there, it seldom
// found a free straight or arced reach on the glasses scene and made planning slower; docs/humanik.md).

#include <optional>
#include <vector>

#include "planner/core/system_config.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::plan3d {

/// The straight-hand motion from `a` to `b` (the object still), a configuration every `step`
/// metres of the longest hand chord (a and b included; b exactly: the IK's small drift from b's
/// own solution is spread along the way), or nothing when no arm moving is a figure's, an IK step
/// fails, or tracking ends more than `tolerance` rad from b. With `lift` > 0 the hands go along a
/// gentle arc instead, its middle `lift` m above the chord's (over a table's edge, say).
std::optional<std::vector<SystemConfig>> straightReach(const Workcell& cell, const SystemConfig& a, const SystemConfig& b,
                                                       double lift = 0.0, double step = 0.01, double tolerance = 0.1);
/// The lifts the planner tries, straight first (m).
inline constexpr double kReachLifts[] = {0.0, 0.06, 0.12, 0.2, 0.3};

/// How a hand moved along a motion (the measures of human-looking motion, docs/humanik.md):
/// the hand path's length over the straight distance between its ends, and the most direction
/// reversals of any joint of its arm (changes of sign of a joint's motion larger than 0.5 deg).
struct HandMotionMeasure {
  int manipulator = -1;
  double length = 0.0, distance = 0.0;
  double ratio() const { return distance > 1e-9 ? length / distance : 1.0; }
  int reversals = 0;
};
/// The measures of every manipulator of a figure whose hand moves more than 2 cm along `configs`.
std::vector<HandMotionMeasure> measureHands(const Workcell& cell, const std::vector<SystemConfig>& configs);

}  // namespace planner::plan3d
