#include "planner/ik/ik_solver.hpp"

#include <algorithm>

#include <cmath>
#include <limits>

#include "planner/core/error.hpp"
#include "planner/ik/closed_form.hpp"
#include "planner/ik/numeric_ik.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::Success:
      return "success";
    case IkStatus::OutOfReach:
      return "out of reach";
    case IkStatus::JointLimit:
      return "joint limit";
    case IkStatus::Orientation:
      return "orientation";
    case IkStatus::Singular:
      return "singular";
    case IkStatus::NoConvergence:
      return "no convergence";
  }
  return "?";
}

double wrapAngle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

IkSolver::IkSolver(KinematicModelPtr model, const std::string& frame) : model_(std::move(model)) {
  if (!model_) fail("IkSolver: no model");
  frame_ = model_->linkIndex(frame);
}

std::vector<int> IkSolver::movedJoints() const {
  std::vector<int> q = model_->chainTo(frame_);
  std::sort(q.begin(), q.end());
  return q;
}

double IkSolver::poseError(const Eigen::VectorXd& q, const Eigen::Isometry3d& X_BT) const {
  KinematicData data(*model_);
  const Eigen::Isometry3d X = linkPose(*model_, data, q, frame_);
  const double dp = (X.translation() - X_BT.translation()).norm();
  const double dr = Eigen::AngleAxisd(X.linear().transpose() * X_BT.linear()).angle();
  return dp + std::abs(dr);
}

IkResult IkSolver::finish(Eigen::VectorXd q, const Eigen::Isometry3d& X_BT, const Eigen::VectorXd* near) const {
  IkResult result;
  bool inside = true;
  std::string which;
  for (int i = 0; i < model_->nq(); ++i) {
    const Joint& joint = model_->jointOfQ(i);
    if (joint.type == JointType::Prismatic) {
      if (q[i] < joint.limits.lower - 1e-12 || q[i] > joint.limits.upper + 1e-12) {
        inside = false;
        which = joint.name;
      }
      continue;
    }
    // Revolute or continuous: the same pose for q + 2 pi k. Choose k inside the limits and,
    // among those, nearest to `near` (or nearest to zero).
    const double target = near ? (*near)[i] : 0.0;
    const double base = q[i] + 2.0 * M_PI * std::round((target - q[i]) / (2.0 * M_PI));
    double best = std::numeric_limits<double>::quiet_NaN();
    for (int k = -2; k <= 2; ++k) {
      const double candidate = base + 2.0 * M_PI * k;
      if (candidate < joint.limits.lower - 1e-12 || candidate > joint.limits.upper + 1e-12) continue;
      if (std::isnan(best) || std::abs(candidate - target) < std::abs(best - target)) best = candidate;
    }
    if (std::isnan(best)) {
      inside = false;
      which = joint.name;
      q[i] = wrapAngle(q[i]);
    } else {
      q[i] = best;
    }
  }
  result.q = std::move(q);
  result.residual = poseError(result.q, X_BT);
  if (!inside) {
    result.status = IkStatus::JointLimit;
    result.reason = "joint '" + which + "' would leave its limits";
  } else {
    result.status = IkStatus::Success;
  }
  return result;
}

IkResult IkSolver::track(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q_prev) const {
  if (q_prev.size() != model_->nq())
    fail("IkSolver::track: q_prev has ", q_prev.size(), " entries, model '", model_->name(), "' has ", model_->nq());
  IkResult best;
  best.status = IkStatus::OutOfReach;
  best.reason = "no branch reaches the target";
  double best_distance = std::numeric_limits<double>::infinity();
  for (int b = 0; b < numBranches(); ++b) {
    IkResult r = solve(X_BT, b, q_prev);
    if (r.status != IkStatus::Success) {
      if (best.status != IkStatus::Success && r.status == IkStatus::JointLimit) best = r;
      continue;
    }
    // Closed forms already chose whole turns near `rest` (= q_prev); a solver that did not
    // (numeric from another seed) may be a turn away: bring it next to q_prev.
    if ((r.q - q_prev).cwiseAbs().maxCoeff() > M_PI) {
      r = finish(r.q, X_BT, &q_prev);
      if (!r.ok()) continue;
    }
    const double distance = (r.q - q_prev).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = std::move(r);
    }
  }
  return best;
}

IkSolverPtr makeIkSolver(const std::string& kind, KinematicModelPtr model, const std::string& frame) {
  if (kind == "planar3") return std::make_shared<Planar3Ik>(model, frame);
  if (kind == "scara") return std::make_shared<ScaraIk>(model, frame);
  if (kind == "spherical-wrist" || kind == "puma560") return std::make_shared<SphericalWristIk>(model, frame);
  if (kind == "ur") return std::make_shared<UrIk>(model, frame);
  if (kind == "numeric") return std::make_shared<NumericIk>(model, frame);
  if (kind == "auto") {
    for (const char* closed : {"spherical-wrist", "ur", "scara", "planar3"}) {
      try {
        return makeIkSolver(closed, model, frame);
      } catch (const Error&) {
        // the chain does not have this structure; try the next
      }
    }
    return std::make_shared<NumericIk>(model, frame);
  }
  fail("unknown IK solver '", kind, "' (expected ", listOfIkSolverKinds(), ")");
}

const std::vector<std::string>& ikSolverKinds() {
  static const std::vector<std::string> kinds = {"auto",    "planar3", "scara",  "spherical-wrist",
                                                 "puma560", "ur",      "numeric"};
  return kinds;
}

std::string listOfIkSolverKinds(const std::vector<std::string>& extra) {
  std::vector<std::string> all = ikSolverKinds();
  all.insert(all.end(), extra.begin(), extra.end());
  std::string text;
  for (std::size_t i = 0; i < all.size(); ++i) text += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i];
  return text;
}

}  // namespace planner
