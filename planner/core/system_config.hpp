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

/// The largest joint change between a and b (rad or m), and the object's translation (m) and
/// rotation (rad), whichever is largest: the step measure of segment checks.
double maxStep(const SystemConfig& a, const SystemConfig& b);

}  // namespace planner
