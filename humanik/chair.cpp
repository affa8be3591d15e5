#include "humanik/chair.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/error.hpp"
#include "planner/ik/ik_solver.hpp"
#include "planner/model/kinematics.hpp"

namespace humanik {

SwivelChair::SwivelChair(planner::KinematicModelPtr model, const std::string& joint, double azimuth)
    : model_(std::move(model)), azimuth_(azimuth) {
  const auto j = model_->findJoint(joint);
  if (!j) planner::fail("humanik: ", model_->source(), " has no chair joint '", joint, "'");
  const planner::Joint& J = model_->joint(*j);
  if (J.type != planner::JointType::Revolute && J.type != planner::JointType::Continuous)
    planner::fail("humanik: chair joint '", joint, "' is ", planner::toString(J.type), ", expected revolute");
  q_index_ = J.q_index;
  planner::KinematicData data(*model_);
  planner::forwardKinematics(*model_, data, Eigen::VectorXd::Zero(model_->nq()));
  X_BJ_ = data.X_WL[static_cast<std::size_t>(J.child_link)];
  axis_ = J.axis;
  lower_ = J.limits.lower;
  upper_ = J.limits.upper;
}

double SwivelChair::angleFor(const Eigen::Vector3d& p_B, double previous) const {
  // The point in the joint frame, projected on the plane normal to the axis.
  const Eigen::Vector3d p = X_BJ_.inverse() * p_B;
  const Eigen::Vector3d x = (Eigen::Vector3d::UnitX() - axis_.dot(Eigen::Vector3d::UnitX()) * axis_).normalized();
  const Eigen::Vector3d y = axis_.cross(x);
  const Eigen::Vector3d in_plane = p - p.dot(axis_) * axis_;
  if (in_plane.norm() < 1e-9) return std::clamp(previous, lower_, upper_);
  const double heading = std::atan2(in_plane.dot(y), in_plane.dot(x)) - azimuth_;
  const double angle = previous + planner::wrapAngle(heading - previous);
  return std::clamp(angle, lower_, upper_);
}

void SwivelChair::apply(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const {
  if (q.size() != model_->nq()) planner::fail("humanik: chair: q has ", q.size(), " values, the model ", model_->nq());
  q[q_index_] = angleFor(p_B, q[q_index_]);
}

}  // namespace humanik
