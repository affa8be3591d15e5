#include "planner/ik/closed_form.hpp"

#include <cmath>

#include "planner/core/error.hpp"
#include "planner/ik/detail/chain_checks.hpp"

namespace planner {
using detail::checkBranch;
using detail::failure;
using detail::isZRotation;
using detail::kStructureTol;
using detail::requireParallel;
using detail::requireRevolute;
using detail::startVector;

// --------------------------------------------------------------------------------------------
Planar3Ik::Planar3Ik(KinematicModelPtr model, const std::string& frame) : IkSolver(std::move(model), frame) {
  chain_ = detail::extractZChain(*model_, frame_);
  if (chain_.size() != 3)
    fail("planar3 IK: the chain to '", frame, "' of model '", model_->name(), "' has ", chain_.size(),
         " joints, expected 3");
  for (int i = 0; i < 3; ++i) requireRevolute(*model_, chain_, i, "planar3");
  for (int i = 1; i < 3; ++i) requireParallel(*model_, chain_, i, "planar3");
}

IkResult Planar3Ik::solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest) const {
  checkBranch(branch, 2, "planar3");
  Eigen::VectorXd q = startVector(*model_, rest);
  const Eigen::Isometry3d Y = chain_.S[0].inverse() * X_BT;
  const Eigen::Isometry3d T = chain_.S[1] * chain_.S[2] * chain_.S_T;  // everything at theta = 0
  double phi;
  const double plane_offset = Y.translation().z() - T.translation().z();
  const Eigen::Matrix3d R_rel = Y.linear() * chain_.S_T.linear().transpose();
  if (!isZRotation(R_rel, 1e-9, &phi) || std::abs(plane_offset) > 1e-9)
    return failure(IkStatus::OutOfReach,
                   "the target is not in the arm's plane (off by " + std::to_string(plane_offset) + " m or tilted)");
  // With theta1+theta2+theta3 = phi the tool offset turns with phi: subtract it to get the wrist.
  const Eigen::Vector2d tT = chain_.S_T.translation().head<2>();
  const Eigen::Vector2d w = Y.translation().head<2>() - Eigen::Rotation2Dd(phi) * tT;
  const auto ab =
      detail::solveTwoLink(chain_.S[1].translation().head<2>(), chain_.S[2].translation().head<2>(), w, branch);
  if (!ab) return failure(IkStatus::OutOfReach, "the wrist point is out of the arm's reach");
  const double t3 = phi - (*ab)[0] - (*ab)[1];
  const double theta[3] = {(*ab)[0], (*ab)[1], t3};
  chain_.setJoints(theta, q);
  return finish(q, X_BT, rest.size() ? &rest : nullptr);
}

// --------------------------------------------------------------------------------------------
ScaraIk::ScaraIk(KinematicModelPtr model, const std::string& frame) : IkSolver(std::move(model), frame) {
  chain_ = detail::extractZChain(*model_, frame_);
  if (chain_.size() != 4)
    fail("scara IK: the chain to '", frame, "' of model '", model_->name(), "' has ", chain_.size(),
         " joints, expected 4");
  for (int i = 0; i < 3; ++i) requireRevolute(*model_, chain_, i, "scara");
  if (chain_.type[3] != JointType::Prismatic)
    fail("scara IK: the fourth joint of model '", model_->name(), "' must be prismatic");
  for (int i = 1; i < 4; ++i) requireParallel(*model_, chain_, i, "scara");
}

IkResult ScaraIk::solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest) const {
  checkBranch(branch, 2, "scara");
  Eigen::VectorXd q = startVector(*model_, rest);
  const Eigen::Isometry3d Y = chain_.S[0].inverse() * X_BT;
  double phi;
  const Eigen::Matrix3d R_rel = Y.linear() * chain_.S_T.linear().transpose();
  if (!isZRotation(R_rel, 1e-9, &phi))
    return failure(IkStatus::OutOfReach, "a SCARA tool can only turn about the vertical axis");
  const double z0 = chain_.S[1].translation().z() + chain_.S[2].translation().z() + chain_.S[3].translation().z() +
                    chain_.S_T.translation().z();
  const double d = Y.translation().z() - z0;
  const Eigen::Vector2d e = chain_.S[3].translation().head<2>() + chain_.S_T.translation().head<2>();
  const Eigen::Vector2d w = Y.translation().head<2>() - Eigen::Rotation2Dd(phi) * e;
  const auto ab =
      detail::solveTwoLink(chain_.S[1].translation().head<2>(), chain_.S[2].translation().head<2>(), w, branch);
  if (!ab) return failure(IkStatus::OutOfReach, "the target is out of the arm's horizontal reach");
  const double theta[4] = {(*ab)[0], (*ab)[1], phi - (*ab)[0] - (*ab)[1], d};
  chain_.setJoints(theta, q);
  return finish(q, X_BT, rest.size() ? &rest : nullptr);
}

// --------------------------------------------------------------------------------------------
SphericalWristIk::SphericalWristIk(KinematicModelPtr model, const std::string& frame)
    : IkSolver(std::move(model), frame) {
  chain_ = detail::extractZChain(*model_, frame_);
  const std::string who = "spherical-wrist IK: model '" + model_->name() + "'";
  if (chain_.size() != 6) fail(who, ": the chain to '", frame, "' has ", chain_.size(), " joints, expected 6");
  for (int i = 0; i < 6; ++i) requireRevolute(*model_, chain_, i, "spherical-wrist");
  requireParallel(*model_, chain_, 2, "spherical-wrist");
  if (chain_.S[4].translation().norm() > kStructureTol || chain_.S[5].translation().norm() > kStructureTol)
    fail(who, ": joints 4, 5 and 6 do not share one wrist centre");
  const Eigen::Vector3d n5 = chain_.S[4].linear().col(2);
  if (std::abs(n5.z()) > kStructureTol) fail(who, ": axis 5 is not perpendicular to axis 4");
  if (!isZRotation(chain_.S[4].linear() * chain_.S[5].linear(), kStructureTol, &wrist_psi_))
    fail(who, ": axis 6 does not line up with axis 4 when joint 5 is at zero");
  const Eigen::Vector3d a2 = chain_.S[1].linear().col(2);
  if (std::abs(a2.z()) > 1.0 - 1e-6) fail(who, ": axis 2 is parallel to axis 1");
  // n5 = Rz(beta0) * ey
  wrist_twist_ = std::atan2(-n5.x(), n5.y());
}

IkResult SphericalWristIk::solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest) const {
  checkBranch(branch, 8, "spherical-wrist");
  Eigen::VectorXd q = startVector(*model_, rest);
  const auto& S = chain_.S;
  const Eigen::Isometry3d Y = S[0].inverse() * X_BT;
  // Wrist centre in the frame of joint 1.
  const Eigen::Vector3d w = (Y * chain_.S_T.inverse()).translation();
  // 1. Shoulder: axis 2 (a, turned by theta1) must see the wrist at its fixed offset c.
  const Eigen::Vector3d a = S[1].linear().col(2);
  const Eigen::Vector3d t4 = S[3].translation();
  const double u_z = S[2].translation().z() + t4.z();
  const double c = S[1].translation().dot(a) + u_z;
  const double A = a.x() * w.x() + a.y() * w.y();
  const double B = a.x() * w.y() - a.y() * w.x();
  const double rhs = c - a.z() * w.z();
  const double R = std::hypot(A, B);
  if (R < 1e-12) return failure(IkStatus::Singular, "the wrist centre lies on the axis of joint 1");
  if (std::abs(rhs) > R * (1.0 + 1e-12))
    return failure(IkStatus::OutOfReach, "the wrist centre is closer to the axis of joint 1 than the shoulder offset");
  const double theta1 = std::atan2(B, A) + ((branch & 1) ? -1.0 : 1.0) * std::acos(std::clamp(rhs / R, -1.0, 1.0));
  // 2. Elbow and upper arm in the plane of joints 2 and 3.
  const Eigen::Vector3d w1 = Eigen::AngleAxisd(-theta1, Eigen::Vector3d::UnitZ()) * w;
  const Eigen::Vector3d P2 = S[1].linear().transpose() * (w1 - S[1].translation());
  const Eigen::Vector2d t3 = S[2].translation().head<2>();
  const Eigen::Vector2d t4xy = t4.head<2>();
  const auto bc = detail::solveTwoLink(t3, t4xy, P2.head<2>(), (branch >> 1) & 1);
  if (!bc) return failure(IkStatus::OutOfReach, "the wrist centre is out of the arm's reach");
  const double theta2 = (*bc)[0];
  const double theta3 = (*bc)[1];
  // 3. Wrist: M = Rz(th4 + b0) Ry(th5) Rz(psi + th6 - b0).
  const double th[3] = {theta1, theta2, theta3};
  Eigen::Matrix3d R_B3 = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i)
    R_B3 = R_B3 * S[static_cast<std::size_t>(i)].linear() *
           Eigen::AngleAxisd(th[i], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R_B6 = X_BT.linear() * chain_.S_T.linear().transpose();
  const Eigen::Matrix3d M = S[3].linear().transpose() * R_B3.transpose() * R_B6;
  const double sb = std::hypot(M(0, 2), M(1, 2));
  double beta = std::atan2(sb, M(2, 2));
  double phi1, phi2;
  if (sb < 1e-10) {
    // Wrist singular: axes 4 and 6 line up; keep joint 4 where `rest` has it and turn joint 6.
    const double keep4 = rest.size() ? chain_.sign[3] * rest[chain_.q_index[3]] : 0.0;
    phi1 = keep4 + wrist_twist_;
    if (M(2, 2) > 0) {
      phi2 = std::atan2(M(1, 0), M(0, 0)) - phi1;
    } else {
      // Rz(p1) Ry(pi) Rz(p2) = Rz(p1 - p2) Ry(pi)
      const Eigen::Matrix3d N = M * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix().transpose();
      phi2 = phi1 - std::atan2(N(1, 0), N(0, 0));
    }
    if (branch & 4) {
      // the flipped twin of a singular wrist is the same pose with joint 4 and 6 half a turn on
      beta = -beta;
      phi1 += M_PI;
      phi2 += M_PI;
    }
  } else {
    if (branch & 4) beta = -beta;
    const double s = std::sin(beta);
    phi1 = std::atan2(M(1, 2) / s, M(0, 2) / s);
    phi2 = std::atan2(M(2, 1) / s, -M(2, 0) / s);
  }
  const double theta[6] = {theta1, theta2, theta3, phi1 - wrist_twist_, beta, phi2 + wrist_twist_ - wrist_psi_};
  chain_.setJoints(theta, q);
  return finish(q, X_BT, rest.size() ? &rest : nullptr);
}

}  // namespace planner
