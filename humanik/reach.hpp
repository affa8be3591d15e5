#pragma once
// The reach envelope of a figure's hand: every place the palm can be put with the arm's joints
// inside their limits and the arm clear of the body and the chair. Computed by sampling the
// seven arm joints uniformly within their limits (seeded), keeping the collision-free postures
// and marking the voxel of the palm frame's origin; a morphological closing fills the gaps that
// sampling leaves. Horizontal sections of the envelope give contour lines to draw.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "humanik/arm_ik.hpp"

namespace humanik {

struct ReachOptions {
  int samples = 100000;    ///< arm postures drawn
  std::uint64_t seed = 1;  ///< the postures' random seed
  double voxel = 0.02;     ///< m, edge of the envelope's cells
  bool collisions = true;  ///< reject postures in which the arm hits the body or the chair
  double chair = 0.0;      ///< rad, the chair's angle while sampling
  int threads = 2;         ///< collision checking threads (the result does not depend on it)
  /// Posture of the rest of the figure (dim nq; empty: the other arm held out to the side).
  Eigen::VectorXd posture;
  /// Called from the calling thread with (postures checked, total).
  std::function<void(int, int)> progress;
};

struct ReachEnvelope {
  Side side = Side::Right;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< corner of cell (0, 0, 0), model root frame
  double voxel = 0.02;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  std::vector<std::uint8_t> filled;                    ///< dims.x * dims.y * dims.z, x fastest
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();  ///< the shoulder centre, model root frame
  Eigen::VectorXd posture;                             ///< the posture of the rest of the figure used
  int samples = 0;                                     ///< postures drawn
  int rejected = 0;                                    ///< of them, in collision with the body or chair
  double max_reach = 0.0;  ///< largest palm distance from the shoulder among accepted postures, m

  bool at(int i, int j, int k) const;
  Eigen::Vector3d centre(int i, int j, int k) const;
  int count() const;      ///< filled cells
  double volume() const;  ///< m^3
  /// Lowest and highest filled cell centre heights.
  std::pair<double, double> heightRange() const;
  /// Closed contour lines (model root frame) of the section at height z: the boundary of the
  /// filled cells of that layer, through the midpoints of cell edges (marching squares), smoothed.
  std::vector<std::vector<Eigen::Vector3d>> contours(double z) const;
};

/// Throws planner::Error for bad options or a rest posture that already collides.
ReachEnvelope computeReach(const planner::KinematicModelPtr& model, Side side, const ReachOptions& options);

/// The figure's non-obstructive posture (thesis 4.6.3): both arms held out to the side.
Eigen::VectorXd armsOutPosture(const planner::KinematicModel& model);

}  // namespace humanik
