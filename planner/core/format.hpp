#pragma once
// Text forms of values for messages, chosen so that they paste straight back into a scene file
// or a test.

#include <Eigen/Geometry>
#include <string>

namespace planner {

/// "{xyz: [x, y, z], rpy: [roll, pitch, yaw]}" (metres, degrees about fixed x, y, z), the pose
/// syntax of scene files.
std::string formatPose(const Eigen::Isometry3d& X);

/// A number with up to `significant` significant digits (printf's %g): "0.0196", "97.6", "1e-06".
std::string formatNumber(double v, int significant);

/// "[a, b, c]" with up to 10 significant digits.
std::string formatVector(const Eigen::VectorXd& v);

}  // namespace planner
