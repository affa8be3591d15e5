#pragma once
// How often a joint turns back along a path: the measure of back-and-forth motion that the
// human-motion report takes (plan3d/human_motion.hpp) and that the figure's arm IK steadies its
// paths against (humanik/steady_arm.hpp).

#include <cmath>
#include <vector>

namespace planner {

/// Smaller turns back than this are jitter, not reversals (rad).
inline constexpr double kReversal = 0.5 * M_PI / 180;

/// A joint's direction reversals along its values: turning points after which it goes back more
/// than kReversal (hysteresis: smaller wiggles are jitter, and a small step back after a long run
/// is no reversal until it grows past that).
int jointReversals(const std::vector<double>& values);

}  // namespace planner
