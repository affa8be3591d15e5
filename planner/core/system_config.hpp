#pragma once
// A configuration of the whole system (thesis section 2.1): every arm's joint vector and the
// movable object's pose.

#include <Eigen/Geometry>
#include <vector>

namespace planner {

struct SystemConfig {
  std::vector<Eigen::VectorXd> arms;                         ///< q of arm i (dim of that arm's model)
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();  ///< X_WO, the object's pose in the world
};

/// Linear interpolation of joints and of the object's position, slerp of its orientation.
/// Throws planner::Error when a and b do not have the same shape.
SystemConfig interpolate(const SystemConfig& a, const SystemConfig& b, double t);
/// The pose a fraction t along a -> b as interpolate() moves the object: its origin along the
/// line, its turn by slerp.
Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t);

/// How far apart two poses are: the translation (m) or the rotation (rad), whichever is larger.
double poseDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
/// Whether two poses are the same to `tolerance` (m and rad).
inline bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance = 1e-9) {
  return poseDifference(a, b) <= tolerance;
}

/// The largest joint change between a and b (rad or m), and the object's translation (m) and
/// rotation (rad), whichever is largest: the step measure of segment checks.
double maxStep(const SystemConfig& a, const SystemConfig& b);

}  // namespace planner
