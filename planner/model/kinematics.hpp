#pragma once
// Forward kinematics and geometric Jacobians over a KinematicModel, with all scratch in a
// KinematicData that each thread owns (model/data split).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "planner/core/random.hpp"
#include "planner/model/kinematic_model.hpp"

namespace planner {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Scratch and results of forwardKinematics for one model. Not shared between threads.
struct KinematicData {
  explicit KinematicData(const KinematicModel& model);

  std::vector<Eigen::Isometry3d> X_WL;    ///< pose of every link in the world (dim numLinks)
  std::vector<Eigen::Vector3d> axis_W;    ///< every joint's axis in the world (dim numJoints)
  std::vector<Eigen::Vector3d> origin_W;  ///< every joint's frame origin in the world
  Eigen::VectorXd q;                      ///< the configuration the results belong to
};

/// Computes every link pose for joint positions q (dim model.nq()), with the model's root
/// placed at X_WB in the world. Throws planner::Error when q has the wrong size.
void forwardKinematics(const KinematicModel& model, KinematicData& data, const Eigen::VectorXd& q,
                       const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

/// Geometric Jacobian (6 x nq) of the point F fixed in `link` at p_LF, in world axes, after
/// forwardKinematics: rows 0-2 the linear velocity of F, rows 3-5 the angular velocity of the
/// link; so [v_WF; w_WL] = J * qdot.
void frameJacobian(const KinematicModel& model, const KinematicData& data, int link, const Eigen::Vector3d& p_LF,
                   Eigen::Ref<Matrix6Xd> J);
Matrix6Xd frameJacobian(const KinematicModel& model, const KinematicData& data, int link,
                        const Eigen::Vector3d& p_LF = Eigen::Vector3d::Zero());

/// Pose of one link for q: a convenience that runs forwardKinematics on `data`.
Eigen::Isometry3d linkPose(const KinematicModel& model, KinematicData& data, const Eigen::VectorXd& q, int link,
                           const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

/// A configuration drawn uniformly within the joint limits, `margin` (rad) inside them for
/// revolute joints; unlimited (continuous) joints draw from (-pi, pi].
Eigen::VectorXd sampleConfiguration(const KinematicModel& model, Rng& rng, double margin = 0.0);

/// The motion of one joint: rotation about (or translation along) its unit axis by q.
Eigen::Isometry3d jointMotion(const Joint& joint, double q);

}  // namespace planner
