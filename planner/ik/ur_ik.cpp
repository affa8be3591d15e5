// Closed-form IK for arms with three parallel middle axes (the Universal Robots family).
//
// In the frames of the chain's z axes (detail::ZChain), with Y the target in joint 1's frame:
//   Y = Rz(t1) S1 Rz(t2) S2 Rz(t3) S3 Rz(t4) S4 Rz(t5) S5 Rz(t6) S_T,
// where S2 and S3 are pure translations (axes 2, 3, 4 parallel). Let P = Rz(t1) S1, the frame
// whose z is the common direction of the parallel axes.
// 1. Axis 5 is perpendicular to that direction, so every point of it, and W where axis 6 meets
//    it, lies at the same height c5 along P's z, whatever t2..t5. W is known from the target
//    (back from joint 6's frame along axis 6 by d6): P_z . W = c5 gives t1 (two branches).
// 2. The height of axis 6's direction along P's z is cos(t5 + beta - gamma): t5 (two branches).
// 3. The last row of R_P^T R_Y = Rz(phi) N Rz(t6) does not depend on phi: t6; then phi.
// 4. The position of joint 4 in P is a planar two-link problem in t2, t3 (two branches), and
//    t4 = phi - t2 - t3.
#include <cmath>

#include "planner/core/error.hpp"
#include "planner/ik/closed_form.hpp"
#include "planner/ik/detail/chain_checks.hpp"

namespace planner {
namespace {

using detail::kStructureTol;

Eigen::Matrix3d rotZ(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Isometry3d turnZ(double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotZ(angle);
  return X;
}

}  // namespace

UrIk::UrIk(KinematicModelPtr model, const std::string& frame) : IkSolver(std::move(model), frame) {
  chain_ = detail::extractZChain(*model_, frame_);
  const std::string who = "ur IK: model '" + model_->name() + "'";
  if (chain_.size() != 6) fail(who, ": the chain to '", frame, "' has ", chain_.size(), " joints, expected 6");
  for (int i = 0; i < 6; ++i) detail::requireRevolute(*model_, chain_, i, "ur");
  detail::requireParallel(*model_, chain_, 2, "ur");
  detail::requireParallel(*model_, chain_, 3, "ur");
  const auto& S = chain_.S;
  if (std::abs(S[1].linear().col(2).z()) > 1.0 - 1e-6) fail(who, ": axis 2 is parallel to axis 1");
  if (std::abs(S[4].linear().col(2).z()) > kStructureTol) fail(who, ": axis 5 is not perpendicular to axis 4");
  const Eigen::Vector3d n6 = S[5].linear().col(2);
  if (std::abs(n6.z()) > kStructureTol) fail(who, ": axis 6 is not perpendicular to axis 5");
  const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ().cross(n6).normalized();
  if (std::abs(S[5].translation().dot(normal)) > kStructureTol) fail(who, ": axis 6 does not meet axis 5");
  c5_ = S[2].translation().z() + S[3].translation().z() + S[4].translation().z();
  d6_ = S[5].translation().dot(n6);
  const Eigen::Vector3d u = S[4].linear().transpose() * Eigen::Vector3d::UnitZ();
  gamma_ = std::atan2(u.y(), u.x());
  beta_ = std::atan2(n6.y(), n6.x());
}

IkResult UrIk::solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest) const {
  detail::checkBranch(branch, 8, "ur");
  Eigen::VectorXd q = detail::startVector(*model_, rest);
  const auto& S = chain_.S;
  const Eigen::Isometry3d Y = S[0].inverse() * X_BT;
  const Eigen::Isometry3d F6 = Y * chain_.S_T.inverse();  // joint 6's z frame, turned by t6
  const Eigen::Vector3d z6 = F6.linear().col(2);
  const Eigen::Vector3d W = F6.translation() - d6_ * z6;
  // 1. Shoulder.
  const Eigen::Vector3d a = S[1].linear().col(2);
  const double A = a.x() * W.x() + a.y() * W.y();
  const double B = a.x() * W.y() - a.y() * W.x();
  const double rhs = c5_ + a.dot(S[1].translation()) - a.z() * W.z();
  const double R = std::hypot(A, B);
  if (R < 1e-12) return detail::failure(IkStatus::Singular, "the wrist lies on the axis of joint 1");
  if (std::abs(rhs) > R * (1.0 + 1e-12))
    return detail::failure(IkStatus::OutOfReach, "the wrist is closer to the axis of joint 1 than the shoulder offset");
  const double t1 = std::atan2(B, A) + ((branch & 1) ? -1.0 : 1.0) * std::acos(std::clamp(rhs / R, -1.0, 1.0));
  // 2. Joint 5 from the height of axis 6 along the parallel axes.
  const Eigen::Matrix3d R_P = rotZ(t1) * S[1].linear();
  const double cz = std::clamp(R_P.col(2).dot(z6), -1.0, 1.0);
  const double t5 = gamma_ - beta_ + ((branch & 4) ? -1.0 : 1.0) * std::acos(cz);
  // 3. Joint 6, then phi = t2 + t3 + t4.
  const Eigen::Matrix3d M = R_P.transpose() * Y.linear() * chain_.S_T.linear().transpose();
  const Eigen::Matrix3d N = S[4].linear() * rotZ(t5) * S[5].linear();
  const Eigen::Vector3d k = N.row(2).transpose();
  const Eigen::Vector3d m = M.row(2).transpose();
  double t6;
  if (std::hypot(k.x(), k.y()) < 1e-10) {
    // Axis 6 parallel to the middle axes: t6 and phi turn about the same direction; keep t6.
    t6 = rest.size() ? chain_.sign[5] * rest[chain_.q_index[5]] : 0.0;
  } else {
    t6 = std::atan2(k.y(), k.x()) - std::atan2(m.y(), m.x());
  }
  const Eigen::Matrix3d R_phi = M * rotZ(t6).transpose() * N.transpose();
  const double phi = std::atan2(R_phi(1, 0), R_phi(0, 0));
  // 4. The planar two-link problem of joints 2 and 3.
  Eigen::Isometry3d P = turnZ(t1) * S[1];
  const Eigen::Isometry3d tail = S[4] * turnZ(t5) * S[5] * turnZ(t6) * chain_.S_T;
  const Eigen::Isometry3d T4 = P.inverse() * Y * tail.inverse();
  const auto bc = detail::solveTwoLink(S[2].translation().head<2>(), S[3].translation().head<2>(),
                                       T4.translation().head<2>(), (branch >> 1) & 1);
  if (!bc) return detail::failure(IkStatus::OutOfReach, "the wrist is out of the arm's reach");
  const double theta[6] = {t1, (*bc)[0], (*bc)[1], phi - (*bc)[0] - (*bc)[1], t5, t6};
  chain_.setJoints(theta, q);
  return finish(q, X_BT, rest.size() ? &rest : nullptr);
}

}  // namespace planner
