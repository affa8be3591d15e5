#pragma once
// The wrist's joints along a free hand's motion (docs/humanik.md, "Wrists along a path"). A hand
// that carries nothing may turn as it likes between the ends of its motion, and a person's wrist
// then turns one way from the one end's angles to the other's. The IK, given the hand's
// orientation sample by sample (slerped, or blended along a curve), makes the wrist swing back
// and forth where the forearm turns under it. Here each wrist joint (forearm rotation, flexion,
// deviation) that turns back is replaced by the one-way sequence nearest it (least squares: it
// pauses where the joint went back and forth), and the arm is solved again for the palm where
// it was with the hand turned as that wrist turns it, until the two agree. The palm's path
// stays; the elbow keeps its swivel, or the nearest one within 10 deg that the limits allow.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "humanik/arm_ik.hpp"

namespace humanik {

/// The index of the first wrist joint in ArmAngles: forearm rotation, then wrist flexion and deviation.
inline constexpr int kFirstWristJoint = 4;

/// Whether `values` never go back by more than `tolerance` against the way from the first to the
/// last (never more than `tolerance` from the first when the two are that close).
bool steady(const std::vector<double>& values, double tolerance);

/// The postures `q` of a path (first and last kept) with every wrist joint that is not steady
/// within `tolerance` rad made steady (the one-way sequence nearest it), each posture solved by
/// `ik` for the palm (its target frame) where it was. Nothing when every wrist joint is steady,
/// the hand does not move relative to the shoulder (within 1 cm and 2 deg along the whole path: a
/// hand at rest), or a posture cannot be solved within the limits.
std::optional<std::vector<ArmAngles>> steadyWrist(const ArmIk& ik, const std::vector<ArmAngles>& q, double tolerance);

}  // namespace humanik
