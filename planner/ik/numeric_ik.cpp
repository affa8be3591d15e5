#include "planner/ik/numeric_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planner/core/error.hpp"
#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {
namespace {

Eigen::Matrix<double, 6, 1> poseResidual(const Eigen::Isometry3d& X, const Eigen::Isometry3d& target) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - X.translation();
  const Eigen::AngleAxisd aa(target.linear() * X.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

double finiteOr(double value, double fallback) {
  return std::isfinite(value) ? value : fallback;
}

}  // namespace

NumericIk::NumericIk(KinematicModelPtr model, const std::string& frame, NumericIkOptions options)
    : IkSolver(std::move(model), frame), options_(options), chain_(model_->chainTo(frame_)) {
  if (chain_.empty()) fail("numeric IK: no movable joint between the root of '", model_->name(), "' and '", frame, "'");
  if (!options_.joints.empty()) {
    for (int i : options_.joints)
      if (std::find(chain_.begin(), chain_.end(), i) == chain_.end())
        fail("numeric IK: joint '", i >= 0 && i < model_->nq() ? model_->jointOfQ(i).name : std::to_string(i),
             "' does not move frame '", frame, "' of '", model_->name(), "'");
    chain_ = options_.joints;
  }
  if (options_.branches < 1) fail("numeric IK: branches must be at least 1, got ", options_.branches);
}

Eigen::VectorXd NumericIk::seed(int branch, const Eigen::VectorXd& rest, int attempt) const {
  if (branch < 0 || branch >= options_.branches)
    fail("numeric IK: branch ", branch, " out of range 0..", options_.branches - 1);
  Eigen::VectorXd q = rest.size() ? rest : Eigen::VectorXd::Zero(model_->nq());
  if (q.size() != model_->nq()) fail("numeric IK: 'rest' has ", q.size(), " entries, expected ", model_->nq());
  Rng rng(options_.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(branch) +
          0x5851F42D4C957F2DULL * static_cast<std::uint64_t>(attempt));
  for (int i : chain_) {
    const JointLimits& lim = model_->jointOfQ(i).limits;
    const double lo = finiteOr(lim.lower, -M_PI);
    const double hi = finiteOr(lim.upper, M_PI);
    if (branch == 0 && attempt == 0) {
      if (rest.size() == 0) q[i] = 0.5 * (lo + hi);
    } else {
      q[i] = lo + (hi - lo) * rng.uniform();
    }
  }
  return q;
}

std::vector<int> NumericIk::movedJoints() const {
  std::vector<int> q = chain_;
  std::sort(q.begin(), q.end());
  return q;
}

IkResult NumericIk::solveFrom(const Eigen::Isometry3d& X_BT, Eigen::VectorXd q) const {
  KinematicData data(*model_);
  const int n = static_cast<int>(chain_.size());
  Eigen::MatrixXd Jc(6, n);
  Matrix6Xd J(6, model_->nq());
  // Joints that turn a full circle or more are not clamped: finish() brings them back into
  // their range by whole turns. Clamping them would strand the search at +-pi.
  auto clampToLimits = [&](Eigen::VectorXd& v) {
    for (int i : chain_) {
      const Joint& joint = model_->jointOfQ(i);
      const JointLimits& lim = joint.limits;
      if (joint.type != JointType::Prismatic && lim.upper - lim.lower >= 2.0 * M_PI - 1e-9) continue;
      v[i] = std::clamp(v[i], lim.lower, lim.upper);
    }
  };
  clampToLimits(q);
  forwardKinematics(*model_, data, q);
  Eigen::Matrix<double, 6, 1> e = poseResidual(data.X_WL[static_cast<std::size_t>(frame_)], X_BT);
  double err = e.head<3>().norm() + e.tail<3>().norm();
  double lambda = 1e-3;
  IkResult result;
  for (int it = 0; it < options_.max_iterations && err > options_.tolerance; ++it) {
    frameJacobian(*model_, data, frame_, Eigen::Vector3d::Zero(), J);
    for (int k = 0; k < n; ++k) Jc.col(k) = J.col(chain_[static_cast<std::size_t>(k)]);
    const Eigen::MatrixXd JtJ = Jc.transpose() * Jc;
    const Eigen::VectorXd g = Jc.transpose() * e;
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      Eigen::MatrixXd H = JtJ;
      H.diagonal().array() += lambda * (1.0 + JtJ.diagonal().array());
      const Eigen::VectorXd dq = H.ldlt().solve(g);
      Eigen::VectorXd q_new = q;
      for (int k = 0; k < n; ++k) q_new[chain_[static_cast<std::size_t>(k)]] += dq[k];
      clampToLimits(q_new);
      forwardKinematics(*model_, data, q_new);
      const Eigen::Matrix<double, 6, 1> e_new = poseResidual(data.X_WL[static_cast<std::size_t>(frame_)], X_BT);
      const double err_new = e_new.head<3>().norm() + e_new.tail<3>().norm();
      if (err_new < err) {
        q = q_new;
        e = e_new;
        err = err_new;
        lambda = std::max(lambda / 5.0, 1e-12);
        improved = true;
      } else {
        lambda *= 8.0;
      }
    }
    if (!improved) break;  // stuck in a local minimum or on a limit
  }
  if (err > options_.tolerance * 100) {
    result.status = IkStatus::NoConvergence;
    result.q = q;
    result.residual = err;
    std::ostringstream msg;
    msg.precision(3);
    msg << "stopped at pose error " << err << " (tolerance " << options_.tolerance << ")";
    result.reason = msg.str();
    return result;
  }
  return finish(q, X_BT, &q);
}

IkResult NumericIk::solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest) const {
  // A descent that stalls in a local minimum restarts from other seeded points of the same
  // branch; the answer is deterministic for a given target, branch and `rest`.
  IkResult best = solveFrom(X_BT, seed(branch, rest));
  for (int attempt = 1; attempt <= options_.restarts && best.status == IkStatus::NoConvergence; ++attempt) {
    IkResult r = solveFrom(X_BT, seed(branch, rest, attempt));
    if (r.status != IkStatus::NoConvergence || r.residual < best.residual) best = std::move(r);
  }
  return best;
}

IkResult NumericIk::track(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q_prev) const {
  if (q_prev.size() != model_->nq())
    fail("numeric IK track: q_prev has ", q_prev.size(), " entries, expected ", model_->nq());
  IkResult r = solveFrom(X_BT, q_prev);
  if (r.ok() && chain_.size() > 6) r = awayFromLimits(std::move(r), X_BT);
  if (r.ok()) return r;
  return IkSolver::track(X_BT, q_prev);
}

namespace {
// A joint whose limits bound it to less than a turn, and so count in the joint-limit measure.
bool bounded(const JointLimits& lim) {
  const double range = lim.upper - lim.lower;
  return std::isfinite(range) && range < 2.0 * M_PI - 1e-9;
}
}  // namespace

// Zghal, Dubey and Euler's joint-limit measure over the chain's bounded joints: the sum of
// range^2 / (4 (upper - q)(q - lower)), 1 a joint at mid-range, unbounded at a limit.
double NumericIk::limitMeasure(const Eigen::VectorXd& q) const {
  double m = 0;
  for (int i : chain_) {
    const JointLimits& lim = model_->jointOfQ(i).limits;
    if (!bounded(lim)) continue;
    const double range = lim.upper - lim.lower;
    m += range * range / (4 * std::max(lim.upper - q[i], 1e-9) * std::max(q[i] - lim.lower, 1e-9));
  }
  return m;
}

// limitMeasure's gradient over the chain (in its order).
Eigen::VectorXd NumericIk::limitGradient(const Eigen::VectorXd& q) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(chain_.size()));
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    const JointLimits& lim = model_->jointOfQ(chain_[k]).limits;
    if (!bounded(lim)) continue;
    const double range = lim.upper - lim.lower, x = q[chain_[k]];
    const double up = std::max(lim.upper - x, 1e-9), down = std::max(x - lim.lower, 1e-9);
    g[static_cast<Eigen::Index>(k)] = range * range * (2 * x - lim.upper - lim.lower) / (4 * up * up * down * down);
  }
  return g;
}

// A redundant chain's answer moved along its self-motion (the null space of the frame's
// Jacobian, where the hand stays put) down the joint-limit measure by at most kSelfMotionStep
// rad per joint, then settled on the target again: tracked along a path, the arm keeps its
// joints off their limits instead of running into one and jumping to another branch. The
// answer as it was where the move does not settle or gains nothing.
IkResult NumericIk::awayFromLimits(IkResult r, const Eigen::Isometry3d& X_BT) const {
  constexpr double kSelfMotionStep = 0.01;
  KinematicData data(*model_);
  forwardKinematics(*model_, data, r.q);
  Matrix6Xd J(6, model_->nq());
  frameJacobian(*model_, data, frame_, Eigen::Vector3d::Zero(), J);
  const auto n = static_cast<Eigen::Index>(chain_.size());
  Eigen::MatrixXd Jc(6, n);
  for (Eigen::Index k = 0; k < n; ++k) Jc.col(k) = J.col(chain_[static_cast<std::size_t>(k)]);
  const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) - Jc.completeOrthogonalDecomposition().pseudoInverse() * Jc;
  const Eigen::VectorXd g = limitGradient(r.q);
  Eigen::VectorXd dq = -(N * g);
  const double largest = dq.cwiseAbs().maxCoeff();
  if (!(largest > 1e-12)) return r;
  dq *= kSelfMotionStep / largest;
  Eigen::VectorXd q = r.q;
  for (Eigen::Index k = 0; k < n; ++k) q[chain_[static_cast<std::size_t>(k)]] += dq[k];
  IkResult moved = solveFrom(X_BT, q);
  if (!moved.ok() || (moved.q - r.q).cwiseAbs().maxCoeff() > 2 * kSelfMotionStep) return r;
  return limitMeasure(moved.q) < limitMeasure(r.q) ? moved : r;
}

}  // namespace planner
