#include "planner/ik/detail/z_chain.hpp"

#include <cmath>

#include "planner/core/error.hpp"
#include "planner/model/kinematics.hpp"

namespace planner::detail {

Eigen::Isometry3d ZChain::forward(const Eigen::VectorXd& theta) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < size(); ++i) {
    X = X * S[static_cast<std::size_t>(i)];
    if (type[static_cast<std::size_t>(i)] == JointType::Prismatic)
      X.translate(Eigen::Vector3d(0, 0, theta[i]));
    else
      X.rotate(Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()));
  }
  return X * S_T;
}

void ZChain::setJoints(const double* theta, Eigen::VectorXd& q) const {
  for (int i = 0; i < size(); ++i)
    q[q_index[static_cast<std::size_t>(i)]] = sign[static_cast<std::size_t>(i)] * theta[i];
}

bool isZRotation(const Eigen::Matrix3d& R, double tol, double* angle) {
  if (std::abs(R(2, 2) - 1.0) > tol || std::abs(R(0, 2)) > tol || std::abs(R(1, 2)) > tol) return false;
  if (angle) *angle = std::atan2(R(1, 0), R(0, 0));
  return true;
}

ZChain extractZChain(const KinematicModel& model, int frame) {
  ZChain chain;
  if (model.chainHasMimic(frame))
    fail("the chain to '", model.link(frame).name, "' of model '", model.name(),
         "' has a mimic joint: closed forms need independent joints");
  chain.q_index = model.chainTo(frame);
  const int n = chain.size();
  KinematicData data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(model.nq()));
  // z frame of every chain joint, in the root, at q = 0.
  std::vector<Eigen::Isometry3d> Z(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int q = chain.q_index[static_cast<std::size_t>(i)];
    const Joint& joint = model.jointOfQ(q);
    int joint_index = model.link(joint.child_link).parent_joint;
    const Eigen::Vector3d b = data.axis_W[static_cast<std::size_t>(joint_index)];
    Eigen::Isometry3d Zi = Eigen::Isometry3d::Identity();
    Zi.translation() = data.origin_W[static_cast<std::size_t>(joint_index)];
    double sign = 1.0;
    if (i > 0) {
      const Eigen::Matrix3d& Rprev = Z[static_cast<std::size_t>(i - 1)].linear();
      const double c = (Rprev.col(2)).dot(b);
      if (std::abs(std::abs(c) - 1.0) < 1e-12) {
        Zi.linear() = Rprev;  // parallel to the previous axis: share its frame
        sign = c > 0 ? 1.0 : -1.0;
        Z[static_cast<std::size_t>(i)] = Zi;
        chain.type.push_back(joint.type);
        chain.sign.push_back(sign);
        continue;
      }
    }
    // Keep the joint frame's own x direction where it is orthogonal to the axis (true for
    // URDFs written from DH tables), so the S rotations stay the familiar twists.
    const Eigen::Matrix3d R_WJ = data.X_WL[static_cast<std::size_t>(joint.child_link)].linear();
    Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), joint.axis).toRotationMatrix();
    Zi.linear() = R_WJ * R;
    Z[static_cast<std::size_t>(i)] = Zi;
    chain.type.push_back(joint.type);
    chain.sign.push_back(sign);
  }
  for (int i = 0; i < n; ++i)
    chain.S.push_back(i == 0 ? Z[0] : Z[static_cast<std::size_t>(i - 1)].inverse() * Z[static_cast<std::size_t>(i)]);
  const Eigen::Isometry3d X_BT = data.X_WL[static_cast<std::size_t>(frame)];
  chain.S_T = n == 0 ? X_BT : Z[static_cast<std::size_t>(n - 1)].inverse() * X_BT;
  return chain;
}

std::optional<Eigen::Vector2d> solveTwoLink(const Eigen::Vector2d& t1, const Eigen::Vector2d& t2,
                                            const Eigen::Vector2d& w, int branch) {
  // |t1 + Rz(b) t2|^2 = |w|^2  ->  A cos b + B sin b = K
  const double A = t1.x() * t2.x() + t1.y() * t2.y();
  const double B = t1.y() * t2.x() - t1.x() * t2.y();
  const double K = 0.5 * (w.squaredNorm() - t1.squaredNorm() - t2.squaredNorm());
  const double R = std::hypot(A, B);
  if (R < 1e-15) return std::nullopt;
  double c = K / R;
  if (c > 1.0 + 1e-12 || c < -1.0 - 1e-12) return std::nullopt;
  c = std::clamp(c, -1.0, 1.0);
  const double gamma = std::atan2(B, A);
  const double b = gamma + (branch == 0 ? 1.0 : -1.0) * std::acos(c);
  const Eigen::Vector2d v = t1 + Eigen::Rotation2Dd(b) * t2;
  const double a = std::atan2(w.y(), w.x()) - std::atan2(v.y(), v.x());
  return Eigen::Vector2d(a, b);
}

}  // namespace planner::detail
