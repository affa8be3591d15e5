#pragma once
// The FCL geometry of a collision world's bodies (private to planner/collision): one shape list
// per body, each with its placement in the body frame.

#include <fcl/fcl.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace planner::detail {

struct FclShape {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Isometry3d X_BS;
};

struct FclGeometry {
  std::vector<std::vector<FclShape>> bodies;  ///< per body
};

}  // namespace planner::detail
