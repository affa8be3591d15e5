#pragma once
// The minimum-jerk profile (Flash & Hogan 1985): the smoothest point-to-point motion, whose
// bell-shaped speed matches that of human reaching; and the jerk cost it minimises, to measure
// how far another motion is from it. Used by the display timing of paths (anim/timeline) and by
// the planner's measures of a person's motion (plan3d/human_motion.hpp).

#include <Eigen/Core>
#include <vector>

namespace planner::timing {

/// The minimum-jerk profile's position at u in [0, 1] (10u^3 - 15u^4 + 6u^5, clamped), and its
/// inverse.
double minimumJerkPosition(double u);
double minimumJerkTime(double s);
/// A minimum-jerk motion's duration over that of the same path at its peak speed.
inline constexpr double kMinimumJerkStretch = 1.875;

/// Motion data is low-passed before its jerk is taken (s: the filter's standard deviation).
inline constexpr double kJerkSmoothing = 0.02;

/// The jerk cost (the integral over time of the squared third derivative) of a motion sampled
/// every `h` seconds (x_0 .. x_n), at rest before and after. It is low-passed first, as measured
/// human motion is, by a Gaussian of standard deviation `smoothing` seconds (sampling noise and
/// IK jitter would otherwise dominate a third derivative), then differenced. A corner of a path
/// still costs much: the motion turns there within the filter's few tens of milliseconds.
double jerkCost(const std::vector<Eigen::Vector3d>& x, double h, double smoothing = kJerkSmoothing);
/// The same cost of the minimum-jerk motion over `length` in `duration`, sampled every h
/// seconds through the same filter: the reference jerkCost is compared to. Without the filter
/// it would be 720 length^2 / duration^5, the least any motion over that length in that time,
/// at rest at both ends, can cost along its path.
double minimumJerkCost(double length, double duration, double h, double smoothing = kJerkSmoothing);

}  // namespace planner::timing
