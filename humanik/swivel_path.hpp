#pragma once
// The elbow's swivel chosen along a whole path of hand poses (docs/humanik.md, "Elbows along a
// path"). Solved point by point, the arm IK takes the sensorimotor model's swivel where the
// joint limits allow and the nearest allowed one where they do not, so the elbow lurches where
// a limit starts or stops binding (a wrist reaching its flexion limit swings the whole arm in a
// few millimetres of hand motion). A person's elbow moves ahead of such limits. Here the swivel
// is chosen for the whole path at once: the path of allowed swivel angles that stays nearest the
// model's while turning least, found by dynamic programming over a grid of swivel angles and
// then relaxed off the grid.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "humanik/arm_ik.hpp"

namespace humanik {

struct SwivelPathOptions {
  double grid = 2.0 * M_PI / 180;    ///< swivel grid step (rad)
  double window = 90.0 * M_PI / 180;  ///< how far from the given posture's swivel it may go (rad)
  double max_turn = 6.0 * M_PI / 180;  ///< largest swivel change between samples (rad), or the given path's own
  /// Over how much hand motion the swivel may stray from the model's to turn less (m): the
  /// balance of the two terms of the energy (below).
  double model_length = 0.3;
  int relax_passes = 30;  ///< passes of neighbour averaging off the grid, each kept only where allowed
};

/// Postures for the hand poses X_SH (hand link in the shoulder frame, as ArmIk::solveArm takes
/// them) of a path whose postures now are `q` (within the limits, each close to the one before),
/// the first and last unchanged, with the swivel phi minimising
///   sum_i |q(phi_i+1) - q(phi_i)|^2 / h_i  +  sum_i h_i (phi_i - model_i)^2 / model_length^2
/// (q(phi): the seven joint angles with the elbow at phi; h_i: the wrist's motion between
/// samples, at least 2 mm) over allowed swivels: each joint inside its limits, the shoulder on
/// the branch of `q`. The first term is the joints' motion (least where the joints go straight
/// from posture to posture), the second keeps the elbow near where the model puts it. Nothing when that is no lower than the
/// energy of `q` itself, or no such path lies in the window.
std::optional<std::vector<ArmAngles>> smoothSwivelPath(const ArmIk& ik, const std::vector<Eigen::Isometry3d>& X_SH,
                                                       const std::vector<ArmAngles>& q,
                                                       const SwivelPathOptions& options = {});

}  // namespace humanik
