#pragma once
// The FCL geometry of a collision world's bodies (private to planner/collision): one shape list
// per body, each with its placement in the body frame.

#include <fcl/fcl.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace planner::detail {

struct FclShape {
  FclShape(std::shared_ptr<fcl::CollisionGeometryd> g, const Eigen::Isometry3d& X) : geometry(g), narrow(g), X_BS(X) {}
  std::shared_ptr<fcl::CollisionGeometryd> geometry;  ///< for collision objects and distances
  std::shared_ptr<fcl::CollisionGeometryd> narrow;    ///< the same shape for pairwise collision tests
  Eigen::Isometry3d X_BS;
};

struct FclGeometry {
  std::vector<std::vector<FclShape>> bodies;  ///< per body
};

}  // namespace planner::detail
