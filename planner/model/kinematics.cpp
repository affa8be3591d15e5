#include "planner/model/kinematics.hpp"

#include <cmath>

#include "planner/core/error.hpp"

namespace planner {

KinematicData::KinematicData(const KinematicModel& model)
    : X_WL(static_cast<std::size_t>(model.numLinks()), Eigen::Isometry3d::Identity()),
      axis_W(static_cast<std::size_t>(model.numJoints()), Eigen::Vector3d::Zero()),
      origin_W(static_cast<std::size_t>(model.numJoints()), Eigen::Vector3d::Zero()),
      q(Eigen::VectorXd::Zero(model.nq())) {}

Eigen::Isometry3d jointMotion(const Joint& joint, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous:
      X.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
      break;
    case JointType::Prismatic:
      X.translation() = q * joint.axis;
      break;
    case JointType::Fixed:
      break;
  }
  return X;
}

void forwardKinematics(const KinematicModel& model, KinematicData& data, const Eigen::VectorXd& q,
                       const Eigen::Isometry3d& X_WB) {
  if (q.size() != model.nq())
    fail("forwardKinematics: model '", model.name(), "' has ", model.nq(), " joints but q has ", q.size(), " entries");
  if (static_cast<int>(data.X_WL.size()) != model.numLinks())
    fail("forwardKinematics: KinematicData was made for another model than '", model.name(), "'");
  data.q = q;
  data.X_WL[0] = X_WB;
  for (int j = 0; j < model.numJoints(); ++j) {
    const Joint& joint = model.joint(j);
    const Eigen::Isometry3d X_WJ = data.X_WL[static_cast<std::size_t>(joint.parent_link)] * joint.X_PJ;
    data.axis_W[static_cast<std::size_t>(j)] = X_WJ.linear() * joint.axis;
    data.origin_W[static_cast<std::size_t>(j)] = X_WJ.translation();
    data.X_WL[static_cast<std::size_t>(joint.child_link)] = X_WJ * jointMotion(joint, joint.position(q));
  }
}

void frameJacobian(const KinematicModel& model, const KinematicData& data, int link, const Eigen::Vector3d& p_LF,
                   Eigen::Ref<Matrix6Xd> J) {
  if (J.cols() != model.nq()) fail("frameJacobian: J has ", J.cols(), " columns, expected ", model.nq());
  if (link < 0 || link >= model.numLinks()) fail("frameJacobian: link index ", link, " out of range");
  J.setZero();
  const Eigen::Vector3d p_WF = data.X_WL[static_cast<std::size_t>(link)] * p_LF;
  auto column = [&](int j, const Joint& joint) {
    const Eigen::Vector3d& a = data.axis_W[static_cast<std::size_t>(j)];
    Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
    if (joint.type == JointType::Prismatic) {
      c.head<3>() = a;
    } else {
      c.head<3>() = a.cross(p_WF - data.origin_W[static_cast<std::size_t>(j)]);
      c.tail<3>() = a;
    }
    return c;
  };
  // Joints of their own first; then each mimic joint adds its column, scaled, to its leader's.
  for (const bool mimics : {false, true})
    for (int l = link; l > 0; l = model.link(l).parent_link) {
      const int j = model.link(l).parent_joint;
      const Joint& joint = model.joint(j);
      if (joint.q_index < 0 || joint.isMimic() != mimics) continue;
      if (mimics)
        J.col(joint.q_index) += joint.rate() * column(j, joint);
      else
        J.col(joint.q_index) = column(j, joint);
    }
}

Matrix6Xd frameJacobian(const KinematicModel& model, const KinematicData& data, int link, const Eigen::Vector3d& p_LF) {
  Matrix6Xd J(6, model.nq());
  frameJacobian(model, data, link, p_LF, J);
  return J;
}

Eigen::Isometry3d linkPose(const KinematicModel& model, KinematicData& data, const Eigen::VectorXd& q, int link,
                           const Eigen::Isometry3d& X_WB) {
  forwardKinematics(model, data, q, X_WB);
  return data.X_WL.at(static_cast<std::size_t>(link));
}

Eigen::VectorXd sampleConfiguration(const KinematicModel& model, Rng& rng, double margin) {
  Eigen::VectorXd q(model.nq());
  for (int i = 0; i < model.nq(); ++i) {
    const Joint& joint = model.jointOfQ(i);
    const double m = joint.type == JointType::Prismatic ? 0.0 : margin;
    const double lo = std::isfinite(joint.limits.lower) ? joint.limits.lower + m : -M_PI;
    const double hi = std::isfinite(joint.limits.upper) ? joint.limits.upper - m : M_PI;
    q[i] = rng.uniform(lo, std::max(lo, hi));
  }
  return q;
}

}  // namespace planner
