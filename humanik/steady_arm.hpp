#pragma once
// An arm's joints along a free hand's motion made steady (docs/humanik.md, "Arms along a free hand's motion"). A
// person moving a hand that carries nothing turns each joint one way, or out and back once (an
// elbow that bends to clear the body and straightens again), not back and forth. Solved pose by
// pose, with the hand's orientation turned on a slerp and the elbow where the sensorimotor model
// puts it, a shoulder joint may swing back and forth where the wrist's limits push the elbow
// round. A free hand may take any orientation between its motion's ends, so only its palm's path
// is kept: each joint that turns back more than once is replaced by the nearest sequence that
// turns back at most once (least squares), and every posture along the way is solved again as
// the one nearest those joints (and the other joints' own values) with the palm where it was;
// then again from the new path, until no joint turns back more than once. Where that does not
// settle (the wrist's limits hold the joints where they swing), the path starts again from the
// postures nearest the straight line in joint space between its ends (palms kept), first with the
// planned postures kept towards the ends (blended into the line as sin(pi t)), then the line
// alone: the joints then go nearly straight from the one posture to the other, as a person's do.

#include <optional>
#include <vector>

#include "humanik/arm_ik.hpp"

namespace humanik {

/// The sequence nearest `values` (least squares) that turns at most once: rises then falls, or
/// falls then rises (either part may be empty: one-way sequences are among them). It passes
/// through the first and last values and those that `kept` marks (weighted 1e6).
std::vector<double> nearestOneTurn(const std::vector<double>& values, const std::vector<bool>& kept = {});

/// The posture nearest `wanted` (the least sum of squared joint differences, each weighted by
/// `weight`) with the target frame's origin at `palm` (shoulder frame), inside the joint limits:
/// Gauss-Newton from `start` onto the palm's point, then steps along the constraint towards
/// `wanted` (the nearest such posture locally, from where `start` lies). Nothing when `start`
/// cannot be brought within 1e-6 m of `palm`.
std::optional<ArmAngles> nearestWithPalm(const ArmIk& ik, const Eigen::Vector3d& palm, const ArmAngles& wanted,
                                         const ArmAngles& weight, ArmAngles start);

/// The postures `q` of a free hand's path (the first and last kept, and those that `kept` marks;
/// consecutive ones close) with no arm joint turning back more than once
/// (planner::jointReversals), the target frame's positions kept and its orientation free: from q
/// itself, else from the joint-space line with q's ends kept, else from the line alone (above).
/// Nothing when no joint turns back more than once already, or `rounds` of re-solving from every
/// start leave a joint that still does, a posture that cannot be solved, or a joint that steps
/// farther between consecutive postures than q's do (or 0.2 rad, if that is more).
std::optional<std::vector<ArmAngles>> steadyArm(const ArmIk& ik, const std::vector<ArmAngles>& q,
                                                const std::vector<bool>& kept = {}, int rounds = 6);

}  // namespace humanik
