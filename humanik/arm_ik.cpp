#include "humanik/arm_ik.hpp"

#include "humanik/hand.hpp"
#include "humanik/posture.hpp"
#include "humanik/steady_arm.hpp"
#include "humanik/swivel_path.hpp"
#include "humanik/wrist_path.hpp"

#include <algorithm>
#include <tuple>

#include <cmath>
#include <limits>
#include <sstream>

#include "planner/core/error.hpp"
#include "planner/model/kinematics.hpp"

namespace humanik {

using planner::IkResult;
using planner::IkStatus;

const char* toString(Side side) {
  return side == Side::Right ? "right" : "left";
}

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kSteadyWrist = 0.5 * kDeg;  // rad a wrist joint may step back and still go steadily (IK jitter)
const char* const kJointSuffix[7] = {"shoulder_flexion", "shoulder_abduction", "shoulder_rotation", "elbow",
                                     "forearm_rotation", "wrist_flexion",      "wrist_deviation"};
const char* const kJointWords[7] = {"shoulder flexion", "shoulder abduction", "humeral rotation", "elbow flexion",
                                    "forearm rotation", "wrist flexion",      "wrist deviation"};
// Joint axes of the right arm in the shoulder frame at zero (module comment of arm_ik.hpp).
const Eigen::Vector3d kRightAxis[7] = {-Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                       -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),  Eigen::Vector3d::UnitX(),
                                       Eigen::Vector3d::UnitY()};

// The mirror through the sagittal plane (y -> -y) and what it does to poses and joint axes.
const Eigen::Matrix3d kMirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
Eigen::Isometry3d mirrored(const Eigen::Isometry3d& X) {
  Eigen::Isometry3d Y = Eigen::Isometry3d::Identity();
  Y.linear() = kMirror * X.linear() * kMirror;
  Y.translation() = kMirror * X.translation();
  return Y;
}
Eigen::Vector3d mirroredAxis(const Eigen::Vector3d& a) {
  return Eigen::Vector3d(-a.x(), a.y(), -a.z());
}

inline Eigen::Matrix3d rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}
inline Eigen::Matrix3d rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}
inline Eigen::Matrix3d rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

// For angles within a few turns of (-pi, pi]: cheaper than std::remainder in the inner loop.
inline double wrapNear(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

std::string num(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}
std::string deg(double rad) {
  return num(std::round(rad / kDeg * 10.0) / 10.0);
}

// The canonical (right-arm) kinematics in S (the hand link has S's axes at zero, checked by
// ArmIk): the upper arm's rotation, and the hand link's pose.
Eigen::Matrix3d shoulderRotation(const ArmAngles& q) {
  return rotY(-q[0]) * rotX(-q[1]) * rotZ(q[2]);
}
Eigen::Isometry3d canonicalHand(const ArmAngles& q, double L1, double L2) {
  const Eigen::Matrix3d Rs = shoulderRotation(q);
  const Eigen::Matrix3d Re = Rs * rotY(-q[3]);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Re * rotZ(q[4]) * rotX(q[5]) * rotY(q[6]);
  X.translation() = Rs * Eigen::Vector3d(0, 0, -L1) + Re * Eigen::Vector3d(0, 0, -L2);
  return X;
}

// The elbow's circle for one wrist centre.
struct Circle {
  Eigen::Vector3d W = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::UnitZ(), c = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = Eigen::Vector3d::UnitY();
  double r = 0.0;
  double elbow = 0.0;  // q4
  Eigen::Vector3d at(double phi) const { return c + r * (std::cos(phi) * u + std::sin(phi) * v); }
  // u, v across the axis n: u points as far down as the circle goes (swivel 0), forward when
  // the axis is vertical.
  void setBasis() {
    u = Eigen::Vector3d(0, 0, -1) - Eigen::Vector3d(0, 0, -1).dot(n) * n;
    if (u.norm() < 1e-6) u = Eigen::Vector3d::UnitX() - n.x() * n;
    u.normalize();
    v = n.cross(u);
  }
  double angleOf(const Eigen::Vector3d& E) const {
    const Eigen::Vector3d p = E - c;
    const double x = p.dot(u), y = p.dot(v);
    return (std::abs(x) + std::abs(y) < 1e-15) ? 0.0 : std::atan2(y, x);
  }
};

// One swivel angle evaluated: the joint values (shoulder branch chosen) and how far outside the
// limits they are.
struct Eval {
  ArmAngles q = ArmAngles::Zero();
  double violation = 0.0;           // sum over joints of the distance outside the limits, rad
  double shoulder_violation = 0.0;  // the same for the three shoulder joints
  int worst = -1;                   // the joint most outside its limits
  bool feasible() const { return violation <= 0.0; }
};

}  // namespace

// ---------------------------------------------------------------------------------------------
ArmChain::ArmChain(const planner::KinematicModel& model, Side side_) : side(side_) {
  const std::string prefix = std::string(toString(side)) + "_";
  std::array<int, 7> joint_index{};
  for (int k = 0; k < 7; ++k) {
    const std::string name = prefix + kJointSuffix[k];
    const auto j = model.findJoint(name);
    if (!j) planner::fail("humanik: ", model.source(), " has no joint '", name, "' (the ", toString(side), " arm)");
    const planner::Joint& joint = model.joint(*j);
    if (joint.type != planner::JointType::Revolute)
      planner::fail("humanik: joint '", name, "' of ", model.source(), " is ", planner::toString(joint.type),
                    ", expected revolute");
    joint_index[static_cast<std::size_t>(k)] = *j;
    q_index[static_cast<std::size_t>(k)] = joint.q_index;
    lower[k] = joint.limits.lower;
    upper[k] = joint.limits.upper;
  }
  hand_link = model.joint(joint_index[6]).child_link;
  const std::vector<int> chain = model.chainTo(hand_link);
  if (chain.size() < 7)
    planner::fail("humanik: the ", toString(side), " hand of ", model.source(), " is moved by ", chain.size(),
                  " joints; expected the 7 arm joints (and the chair's and trunk's before them)");
  const std::size_t off = chain.size() - 7;
  for (int k = 0; k < 7; ++k)
    if (chain[off + static_cast<std::size_t>(k)] != q_index[static_cast<std::size_t>(k)])
      planner::fail("humanik: the joints from the root to the ", toString(side), " hand of ", model.source(),
                    " are not in the order shoulder flexion, abduction, rotation, elbow, forearm rotation, wrist "
                    "flexion, wrist deviation");

  planner::KinematicData data(model);
  planner::forwardKinematics(model, data, Eigen::VectorXd::Zero(model.nq()));
  const int shoulder_link = model.joint(joint_index[0]).child_link;
  const Eigen::Isometry3d X_BS = data.X_WL[static_cast<std::size_t>(shoulder_link)];
  Eigen::Isometry3d X_B_prev = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < off; ++k) {
    const planner::Joint& J = model.jointOfQ(chain[k]);
    if (J.type != planner::JointType::Revolute)
      planner::fail("humanik: joint '", J.name, "' before the ", toString(side), " arm is ",
                    planner::toString(J.type), ", expected revolute (the chair, the trunk)");
    const Eigen::Isometry3d X_BC = data.X_WL[static_cast<std::size_t>(J.child_link)];
    body.push_back({chain[k], X_B_prev.inverse() * X_BC, J.axis});
    X_B_prev = X_BC;
  }
  if (!body.empty()) chair_q = body.front().q;
  X_JS = X_B_prev.inverse() * X_BS;

  // Structure: axes and joint centres in S at zero.
  const Eigen::Matrix3d R_SB = X_BS.linear().transpose();
  Eigen::Vector3d origin[7];
  for (int k = 0; k < 7; ++k) {
    const int j = joint_index[static_cast<std::size_t>(k)];
    const Eigen::Vector3d axis = R_SB * data.axis_W[static_cast<std::size_t>(j)];
    origin[k] = X_BS.inverse() * data.origin_W[static_cast<std::size_t>(j)];
    const Eigen::Vector3d expect = side == Side::Right ? kRightAxis[k] : mirroredAxis(kRightAxis[k]);
    if ((axis - expect).norm() > 1e-6) {
      std::ostringstream out;
      out << "humanik: joint '" << prefix << kJointSuffix[k] << "' of " << model.source() << " turns about ("
          << axis.transpose() << ") in the shoulder frame; expected (" << expect.transpose() << ")";
      throw planner::Error(out.str());
    }
  }
  for (int k = 1; k < 3; ++k)
    if (origin[k].norm() > 1e-6)
      planner::fail("humanik: the ", toString(side), " shoulder's three axes do not meet (joint '", prefix,
                    kJointSuffix[k], "' is ", origin[k].norm(), " m from the first)");
  upper_arm = -origin[3].z();
  forearm = -(origin[5].z() - origin[3].z());
  if (origin[3].head<2>().norm() > 1e-6 || upper_arm <= 0 || origin[4].head<2>().norm() > 1e-6 ||
      origin[5].head<2>().norm() > 1e-6 || forearm <= 0 || (origin[6] - origin[5]).norm() > 1e-6)
    planner::fail("humanik: the ", toString(side), " arm of ", model.source(),
                  " does not hang straight down at zero with the elbow, forearm axis and wrist centre on one line");
}

Eigen::Isometry3d ArmChain::shoulderPose(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const BodyJoint& b : body) {
    Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
    R.linear() = Eigen::AngleAxisd(q.size() > b.q ? q[b.q] : 0.0, b.axis).toRotationMatrix();
    X = X * b.X_prev_child * R;
  }
  return X * X_JS;
}

Eigen::Isometry3d ArmChain::shoulderPose(double chair_angle) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(body.empty() ? 0 : chair_q + 1);
  if (chair_q >= 0) q[chair_q] = chair_angle;
  return shoulderPose(q);
}

ArmAngles ArmChain::anglesOf(const Eigen::VectorXd& q) const {
  ArmAngles a;
  for (int k = 0; k < 7; ++k) a[k] = q[q_index[static_cast<std::size_t>(k)]];
  return a;
}

bool ArmChain::withinLimits(const ArmAngles& q, double tolerance) const {
  for (int k = 0; k < 7; ++k)
    if (q[k] < lower[k] - tolerance || q[k] > upper[k] + tolerance) return false;
  return true;
}

Eigen::Isometry3d ArmChain::handPose(const ArmAngles& q) const {
  const Eigen::Isometry3d X = canonicalHand(q, upper_arm, forearm);
  return side == Side::Right ? X : mirrored(X);
}

Eigen::Vector3d ArmChain::elbow(const ArmAngles& q) const {
  const Eigen::Vector3d E = shoulderRotation(q) * Eigen::Vector3d(0, 0, -upper_arm);
  return side == Side::Right ? E : Eigen::Vector3d(kMirror * E);
}

Eigen::Vector3d ArmChain::wrist(const ArmAngles& q) const {
  return handPose(q).translation();
}

// ---------------------------------------------------------------------------------------------
SensorimotorAngles sensorimotorAngles(const Eigen::Vector3d& p) {
  // S frame (x forward, y left, z up) to the model's (x lateral right, y forward, z up), cm.
  const double x = -p.y() * 100.0, y = p.x() * 100.0, z = p.z() * 100.0;
  const double R = std::sqrt(x * x + y * y + z * z);
  const double chi = std::atan2(x, y) / kDeg;
  const double psi = std::atan2(z, std::sqrt(x * x + y * y)) / kDeg;
  SensorimotorAngles a;
  a.upper_elevation = -4.0 + 1.10 * R + 0.90 * psi;
  a.forearm_elevation = 39.4 + 0.54 * R - 1.06 * psi;
  a.upper_yaw = 13.2 + 0.86 * chi + 0.11 * psi;
  a.forearm_yaw = -10.0 + 1.08 * chi - 0.35 * psi;
  return a;
}

Eigen::Vector3d sensorimotorElbow(const Eigen::Vector3d& target, double upper_arm) {
  const SensorimotorAngles a = sensorimotorAngles(target);
  const double th = a.upper_elevation * kDeg, eta = a.upper_yaw * kDeg;
  // Rz(-eta) Rx(theta) (0, 0, -1) in the model's axes, then back to S.
  const double xm = std::sin(th) * std::sin(eta), ym = std::sin(th) * std::cos(eta), zm = -std::cos(th);
  return upper_arm * Eigen::Vector3d(ym, -xm, zm);
}

// ---------------------------------------------------------------------------------------------
namespace {

struct Problem {
  const ArmChain& chain;
  Circle circle;
  Eigen::Matrix3d R_H;  // the hand link's rotation, canonical frame
  const ArmAngles* prev = nullptr;
  bool lock_branch = false;  // keep the shoulder's Euler branch nearest prev even if infeasible

  double violationOf(int k, double value) const {
    if (value < chain.lower[k]) return chain.lower[k] - value;
    if (value > chain.upper[k]) return value - chain.upper[k];
    return 0.0;
  }

  // The shoulder rotation for an elbow at swivel phi, and the two Euler branches of it.
  void shoulderAt(double phi, Eigen::Matrix3d& Rs, ArmAngles branch[2]) const {
    const double L1 = chain.upper_arm, L2 = chain.forearm;
    const Eigen::Vector3d E = circle.at(phi);
    const Eigen::Vector3d a = E / L1;
    const Eigen::Vector3d f = (circle.W - E) / L2;
    Eigen::Vector3d x = f - f.dot(a) * a;
    if (x.norm() < 1e-9) {
      // Straight arm: bend towards the line from the elbow's side (the swivel still decides).
      const Eigen::Vector3d e = (E - circle.c).norm() > 1e-12
                                    ? Eigen::Vector3d((E - circle.c).normalized())
                                    : Eigen::Vector3d(std::cos(phi) * circle.u + std::sin(phi) * circle.v);
      x = -(e - e.dot(a) * a);
    }
    x.normalize();
    const Eigen::Vector3d z = -a;
    Rs.col(0) = x;
    Rs.col(1) = z.cross(x);
    Rs.col(2) = z;
    // Rs = Ry(-q1) Rx(-q2) Rz(q3): two Euler branches.
    const double beta = std::asin(std::clamp(-Rs(1, 2), -1.0, 1.0));
    double alpha = std::atan2(Rs(0, 2), Rs(2, 2));
    double gamma = std::atan2(Rs(1, 0), Rs(1, 1));
    if (std::abs(std::cos(beta)) < 1e-9) {  // gimbal lock: keep the rotation on alpha
      gamma = 0.0;
      alpha = std::atan2(-Rs(2, 0), Rs(0, 0));
    }
    branch[0] << -alpha, -beta, gamma, circle.elbow, 0, 0, 0;
    branch[1] << -wrapNear(alpha + M_PI), -wrapNear(M_PI - beta), wrapNear(gamma + M_PI), circle.elbow, 0, 0, 0;
  }

  // The branch to use: the one nearest the previous posture when locked to it.
  int lockedBranch(const ArmAngles branch[2]) const {
    double d[2] = {0, 0};
    for (int b = 0; b < 2; ++b)
      for (int k = 0; k < 3; ++k) d[b] += std::abs(wrapNear(branch[b][k] - (*prev)[k]));
    return d[1] < d[0] ? 1 : 0;
  }

  bool inLimits(const ArmAngles& q, int from, int to) const {
    for (int k = from; k < to; ++k)
      if (q[k] < chain.lower[k] || q[k] > chain.upper[k]) return false;
    return true;
  }

  // Forearm and wrist angles for a shoulder rotation: (Rs Ry(-q4))^T R_H = Rz(q5) Rx(q6) Ry(q7).
  void wristFor(const Eigen::Matrix3d& Rs, ArmAngles& q) const {
    const Eigen::Matrix3d Rw = (Rs * rotY(-circle.elbow)).transpose() * R_H;
    q[5] = std::asin(std::clamp(Rw(2, 1), -1.0, 1.0));
    q[6] = std::atan2(-Rw(2, 0), Rw(2, 2));
    q[4] = std::atan2(-Rw(0, 1), Rw(1, 1));
  }

  // Whether every joint is inside its limits at swivel phi (early outs; the inner loop).
  bool feasible(double phi) const {
    Eigen::Matrix3d Rs;
    ArmAngles branch[2];
    shoulderAt(phi, Rs, branch);
    bool any = false;
    if (lock_branch) {
      any = inLimits(branch[lockedBranch(branch)], 0, 3);
    } else {
      any = inLimits(branch[0], 0, 3) || inLimits(branch[1], 0, 3);
    }
    if (!any) return false;
    ArmAngles q = branch[0];
    wristFor(Rs, q);
    return inLimits(q, 4, 7);
  }

  Eval evaluate(double phi) const {
    Eigen::Matrix3d Rs;
    ArmAngles branch[2];
    shoulderAt(phi, Rs, branch);
    ArmAngles wrist = branch[0];
    wristFor(Rs, wrist);
    Eval best;
    double best_score = std::numeric_limits<double>::infinity();
    const int locked = lock_branch ? lockedBranch(branch) : -1;
    for (int b = 0; b < 2; ++b) {
      if (locked >= 0 && b != locked) continue;
      Eval e;
      e.q = branch[b];
      e.q.tail<3>() = wrist.tail<3>();
      double worst = 0.0;
      for (int k = 0; k < 7; ++k) {
        const double v = violationOf(k, e.q[k]);
        e.violation += v;
        if (k < 3) e.shoulder_violation += v;
        if (v > worst) worst = v, e.worst = k;
      }
      // Feasible first; then the one nearest the previous posture, else the smaller violation.
      double score = e.violation * 1e3;
      if (prev)
        for (int k = 0; k < 3; ++k) score += std::abs(wrapNear(e.q[k] - (*prev)[k]));
      else
        score += 1e-3 * b;
      if (score < best_score) best_score = score, best = e;
    }
    return best;
  }

  // Between a feasible and an infeasible swivel angle: the feasible one nearest the boundary.
  double boundary(double feasible, double infeasible) const {
    for (int i = 0; i < 13; ++i) {  // 10 degrees / 2^13: 0.001 degree
      const double mid = 0.5 * (feasible + infeasible);
      (this->feasible(mid) ? feasible : infeasible) = mid;
    }
    return feasible;
  }

  // The feasible swivel angle nearest phi0 (in angle), NaN if there is none. Coarse to fine:
  // near the shoulder's gimbal lock (abduction 90 degrees) the feasible range of the swivel can
  // be a small fraction of a degree, so the last pass steps 0.1 degree.
  double nearestFeasible(double phi0) const {
    for (const double step : {10.0 * kDeg, 1.0 * kDeg, 0.1 * kDeg}) {
      const int n = static_cast<int>(std::ceil(M_PI / step));
      for (int k = 1; k <= n; ++k) {
        double found = std::numeric_limits<double>::quiet_NaN(), dist = std::numeric_limits<double>::infinity();
        for (const int s : {1, -1}) {
          const double phi = phi0 + s * k * step;
          if (!feasible(phi)) continue;
          const double b = boundary(phi, phi0 + s * (k - 1) * step);
          if (std::abs(b - phi0) < dist) dist = std::abs(b - phi0), found = b;
        }
        if (!std::isnan(found)) return found;
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace

ArmIk::ArmIk(planner::KinematicModelPtr model, const std::string& frame, bool posture)
    : IkSolver(model, frame), chain_(*model, [&] {
        // The side whose hand carries the frame.
        for (const Side side : {Side::Right, Side::Left}) {
          const auto j = model->findJoint(std::string(toString(side)) + "_wrist_deviation");
          if (j && model->isAncestorOrSelf(model->joint(*j).child_link, model->linkIndex(frame))) return side;
        }
        planner::fail("humanik: frame '", frame, "' of ", model->source(),
                      " is not on a hand (expected a frame fixed to right_hand or left_hand, such as right_palm)");
      }()) {
  // The frame must be fixed to the hand link: finger joints would move it.
  for (int l = frame_; l != chain_.hand_link; l = model_->link(l).parent_link)
    if (model_->joint(model_->link(l).parent_joint).type != planner::JointType::Fixed)
      planner::fail("humanik: frame '", frame, "' moves with joint '", model_->joint(model_->link(l).parent_joint).name,
                    "'; the arm IK places frames fixed to the hand (such as ", toString(chain_.side), "_palm)");
  planner::KinematicData data(*model_);
  planner::forwardKinematics(*model_, data, Eigen::VectorXd::Zero(model_->nq()));
  const Eigen::Isometry3d X_BH = data.X_WL[static_cast<std::size_t>(chain_.hand_link)];
  X_HT_ = X_BH.inverse() * data.X_WL[static_cast<std::size_t>(frame_)];
  const Eigen::Isometry3d X_SH = chain_.shoulderPose(0.0).inverse() * X_BH;
  if (!X_SH.linear().isIdentity(1e-9))
    planner::fail("humanik: the ", toString(chain_.side), " hand link of ", model_->source(),
                  " must have the shoulder frame's axes at zero");
  // A whole figure (both arms, on a chair) turns, leans and looks as the object moves.
  if (posture && model_->findJoint("chair_swivel") && model_->findJoint("left_wrist_deviation") &&
      model_->findJoint("right_wrist_deviation"))
    posture_ = std::make_shared<FigurePosture>(model_);
}

double ArmIk::swivelOf(const ArmAngles& q) const {
  Circle c;
  c.n = canonicalHand(q, chain_.upper_arm, chain_.forearm).translation().normalized();
  c.setBasis();
  return c.angleOf(shoulderRotation(q) * Eigen::Vector3d(0, 0, -chain_.upper_arm));
}

namespace {
// The problem in the canonical (right-arm) frame: the left arm's target is mirrored.
Problem canonicalProblem(const ArmChain& chain, const Eigen::Isometry3d& X_SH_in, const ArmAngles* previous) {
  const Eigen::Isometry3d X_SH = chain.side == Side::Right ? X_SH_in : mirrored(X_SH_in);
  Problem p{chain, {}, X_SH.linear(), previous};
  p.circle.W = X_SH.translation();
  return p;
}

// The circle of the elbow for a hand pose (canonical frame); false with the reason when the
// wrist centre cannot be reached at any swivel angle.
bool setUp(const ArmChain& chain, Problem& p, ArmSolution& out) {
  const double L1 = chain.upper_arm, L2 = chain.forearm;
  Circle& c = p.circle;
  const double d = c.W.norm();
  if (d > L1 + L2) {
    out.status = IkStatus::OutOfReach;
    out.reason =
        "too far: the wrist centre is " + num(d) + " m from the shoulder, the arm reaches " + num(L1 + L2) + " m";
    return false;
  }
  if (d < std::abs(L1 - L2) + 1e-9) {
    out.status = IkStatus::OutOfReach;
    out.reason = "too close: the wrist centre is " + num(d) + " m from the shoulder";
    return false;
  }
  c.elbow = std::acos(std::clamp((d * d - L1 * L1 - L2 * L2) / (2 * L1 * L2), -1.0, 1.0));
  if (c.elbow > chain.upper[3] || c.elbow < chain.lower[3]) {
    out.status = IkStatus::JointLimit;
    out.reason = "too close to the shoulder: the wrist needs elbow flexion " + deg(c.elbow) + " deg (limits " +
                 deg(chain.lower[3]) + " .. " + deg(chain.upper[3]) + ")";
    return false;
  }
  c.n = c.W / d;
  const double cos_a = std::clamp((L1 * L1 + d * d - L2 * L2) / (2 * L1 * d), -1.0, 1.0);
  c.c = c.n * (L1 * cos_a);
  c.r = L1 * std::sqrt(std::max(0.0, 1 - cos_a * cos_a));
  c.setBasis();
  return true;
}
}  // namespace

ArmSolution ArmIk::solveAtSwivel(const Eigen::Isometry3d& X_SH, double swivel, const ArmAngles* previous) const {
  ArmSolution out;
  Problem p = canonicalProblem(chain_, X_SH, previous);
  p.lock_branch = previous != nullptr;
  if (!setUp(chain_, p, out)) return out;
  const Eval e = p.evaluate(swivel);
  out.q = e.q;
  out.swivel = planner::wrapAngle(swivel);
  out.model_swivel = out.swivel;
  out.status = e.feasible() ? IkStatus::Success : IkStatus::JointLimit;
  if (!e.feasible())
    out.reason = std::string(kJointWords[e.worst]) + " would be " + deg(e.q[e.worst]) + " deg (limits " +
                 deg(chain_.lower[e.worst]) + " .. " + deg(chain_.upper[e.worst]) + ")";
  return out;
}

std::vector<std::optional<ArmAngles>> ArmIk::posturesAt(const Eigen::Isometry3d& X_SH,
                                                        const std::vector<double>& swivels,
                                                        const ArmAngles* previous) const {
  std::vector<std::optional<ArmAngles>> out(swivels.size());
  ArmSolution unused;
  Problem p = canonicalProblem(chain_, X_SH, previous);
  p.lock_branch = previous != nullptr;
  if (!setUp(chain_, p, unused)) return out;
  for (std::size_t k = 0; k < swivels.size(); ++k)
    if (const Eval e = p.evaluate(swivels[k]); e.feasible()) out[k] = e.q;
  return out;
}

double ArmIk::modelSwivel(const Eigen::Isometry3d& X_SH) const {
  ArmSolution unused;
  Problem p = canonicalProblem(chain_, X_SH, nullptr);
  if (!setUp(chain_, p, unused)) return std::numeric_limits<double>::quiet_NaN();
  return p.circle.angleOf(sensorimotorElbow(p.circle.W, chain_.upper_arm));
}

ArmSolution ArmIk::solveArm(const Eigen::Isometry3d& X_SH, const ArmAngles* previous) const {
  ArmSolution out;
  Problem p = canonicalProblem(chain_, X_SH, previous);
  const double L1 = chain_.upper_arm;
  Circle& c = p.circle;
  if (!setUp(chain_, p, out)) return out;

  // The model's swivel: its predicted elbow seen on the circle.
  const Eigen::Vector3d E_model = sensorimotorElbow(c.W, L1);
  out.model_swivel = c.angleOf(E_model);

  double phi = out.model_swivel;
  bool moved = false;
  bool tracked = false;
  if (previous) {
    // Continue the previous posture: its shoulder branch, and the elbow from where it was,
    // walked towards the model's swivel until a limit stops it.
    p.lock_branch = true;
    const double phi_prev = c.angleOf(shoulderRotation(*previous) * Eigen::Vector3d(0, 0, -L1));
    double start = phi_prev;
    if (!p.feasible(start)) start = p.nearestFeasible(phi_prev);
    if (!std::isnan(start)) {
      tracked = true;
      const double delta = planner::wrapAngle(out.model_swivel - start);
      const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / (2.0 * kDeg))));
      double last = start;
      phi = out.model_swivel;
      for (int k = 1; k <= steps; ++k) {
        const double next = start + delta * k / steps;
        if (!p.feasible(next)) {
          phi = p.boundary(last, next);
          moved = true;
          break;
        }
        last = next;
      }
    } else {
      p.lock_branch = false;  // the previous branch is infeasible everywhere: allow the other
    }
  }
  if (!tracked && !p.feasible(phi)) {
    phi = p.nearestFeasible(out.model_swivel);
    moved = true;
  }

  if (std::isnan(phi)) {
    // No swivel angle works: find the least bad one to say why. If the shoulder alone cannot
    // place the elbow anywhere, name its worst joint; else the forearm's or wrist's.
    Eval best, best_shoulder;
    double best_v = std::numeric_limits<double>::infinity(), best_sv = best_v, best_phi = 0, best_sphi = 0;
    for (int k = 0; k < 360; ++k) {
      const double at = k * kDeg - M_PI;
      const Eval e = p.evaluate(at);
      if (e.violation < best_v) best_v = e.violation, best = e, best_phi = at;
      if (e.shoulder_violation < best_sv) best_sv = e.shoulder_violation, best_shoulder = e, best_sphi = at;
    }
    const bool shoulder_ok_somewhere = best_sv <= 0;
    const Eval& shown = shoulder_ok_somewhere ? best : best_shoulder;
    int k = 0;
    double worst = -1;
    for (int j = 0; j < (shoulder_ok_somewhere ? 7 : 3); ++j)
      if (p.violationOf(j, shown.q[j]) > worst) worst = p.violationOf(j, shown.q[j]), k = j;
    out.q = shown.q;
    out.swivel = shoulder_ok_somewhere ? best_phi : best_sphi;
    out.status = shoulder_ok_somewhere ? IkStatus::Orientation : IkStatus::JointLimit;
    out.reason = std::string(shoulder_ok_somewhere ? "orientation: the hand cannot take this orientation"
                                                   : "joint limit: the shoulder cannot put the elbow anywhere on "
                                                     "its circle") +
                 " within the joint limits; at the best elbow posture (swivel " + deg(out.swivel) + " deg) " +
                 kJointWords[k] + " would be " + deg(shown.q[k]) + " deg (limits " + deg(chain_.lower[k]) + " .. " +
                 deg(chain_.upper[k]) + ")";
    return out;
  }
  const Eval e = p.evaluate(phi);
  out.q = e.q;
  out.swivel = planner::wrapAngle(phi);
  out.limit_active = moved;
  out.status = IkStatus::Success;
  return out;
}

IkResult ArmIk::toResult(const ArmSolution& s, const Eigen::VectorXd& base, const Eigen::Isometry3d& X_ST) const {
  IkResult r;
  r.status = s.status;
  r.reason = s.reason;
  if (s.status != IkStatus::Success && s.status != IkStatus::JointLimit && s.status != IkStatus::Orientation) return r;
  r.q = base;
  for (int k = 0; k < 7; ++k) r.q[chain_.q_index[static_cast<std::size_t>(k)]] = s.q[k];
  const Eigen::Isometry3d X = chain_.handPose(s.q) * X_HT_;
  r.residual =
      (X.translation() - X_ST.translation()).norm() + Eigen::AngleAxisd(X.linear().transpose() * X_ST.linear()).angle();
  return r;
}

IkResult ArmIk::run(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& base, const Eigen::VectorXd* prev) const {
  const Eigen::Isometry3d X_ST = chain_.shoulderPose(base).inverse() * X_BT;
  ArmAngles previous;
  if (prev) previous = chain_.anglesOf(*prev);
  const ArmSolution s = solveArm(X_ST * X_HT_.inverse(), prev ? &previous : nullptr);
  return toResult(s, base, X_ST);
}

std::vector<Eigen::VectorXd> ArmIk::alternatives(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q) const {
  constexpr double kSwivelStep = 15 * M_PI / 180, kSwivelReach = 90 * M_PI / 180;
  if (q.size() != model_->nq()) planner::fail("humanik: q has ", q.size(), " values, the model ", model_->nq());
  const Eigen::Isometry3d X_SH = chain_.shoulderPose(q).inverse() * X_BT * X_HT_.inverse();
  const ArmAngles now = chain_.anglesOf(q);
  const ArmSolution at = solveArm(X_SH, &now);
  if (!at.ok()) return {};
  std::vector<double> swivels;
  for (double d = kSwivelStep; d <= kSwivelReach + 1e-9; d += kSwivelStep) swivels.insert(swivels.end(), {at.swivel + d, at.swivel - d});
  std::vector<Eigen::VectorXd> out;
  for (const std::optional<ArmAngles>& a : posturesAt(X_SH, swivels, &now)) {
    if (!a) continue;
    Eigen::VectorXd r = q;
    for (int k = 0; k < 7; ++k) r[chain_.q_index[static_cast<std::size_t>(k)]] = (*a)[k];
    out.push_back(std::move(r));
  }
  return out;
}

std::optional<std::pair<Eigen::Vector3d, double>> ArmIk::easyReach(const Eigen::VectorXd& q) const {
  return std::make_pair(Eigen::Vector3d(chain_.shoulderPose(q).translation()), chain_.upper_arm + chain_.forearm + 0.1);
}

std::vector<int> ArmIk::movedJoints() const {
  std::vector<int> q(chain_.q_index.begin(), chain_.q_index.end());
  std::sort(q.begin(), q.end());
  return q;
}

IkResult ArmIk::solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest) const {
  if (branch != 0) planner::fail("humanik: branch ", branch, " does not exist (the arm IK has one)");
  if (rest.size() != 0 && rest.size() != model_->nq())
    planner::fail("humanik: rest has ", rest.size(), " values, the model ", model_->nq());
  const Eigen::VectorXd base = rest.size() ? rest : Eigen::VectorXd(Eigen::VectorXd::Zero(model_->nq()));
  return run(X_BT, base, nullptr);
}

IkResult ArmIk::track(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q_prev) const {
  if (q_prev.size() != model_->nq())
    planner::fail("humanik: q_prev has ", q_prev.size(), " values, the model ", model_->nq());
  return run(X_BT, q_prev, &q_prev);
}

std::vector<ArmAngles> ArmIk::anglesAlong(const std::vector<Eigen::VectorXd>& path) const {
  std::vector<ArmAngles> q;
  for (const Eigen::VectorXd& c : path) {
    if (c.size() != model_->nq()) planner::fail("humanik: a path configuration has ", c.size(), " values, the model ", model_->nq());
    q.push_back(chain_.anglesOf(c));
  }
  return q;
}

bool ArmIk::setAngles(const std::optional<std::vector<ArmAngles>>& q, std::vector<Eigen::VectorXd>& path) const {
  if (!q) return false;
  for (std::size_t i = 0; i < path.size(); ++i)
    for (int k = 0; k < 7; ++k) path[i][chain_.q_index[static_cast<std::size_t>(k)]] = (*q)[i][k];
  return true;
}

bool ArmIk::smoothRedundancy(std::vector<Eigen::VectorXd>& path) const {
  const std::vector<ArmAngles> q = anglesAlong(path);
  std::vector<Eigen::Isometry3d> X_SH;
  for (const ArmAngles& a : q) X_SH.push_back(chain_.handPose(a));
  return setAngles(smoothSwivelPath(*this, X_SH, q), path);
}

bool ArmIk::steadyTurns(std::vector<Eigen::VectorXd>& path) const {
  return setAngles(steadyWrist(*this, anglesAlong(path), kSteadyWrist), path);
}

bool ArmIk::steadyJoints(std::vector<Eigen::VectorXd>& path, const std::vector<bool>& kept) const {
  return setAngles(steadyArm(*this, anglesAlong(path), kept), path);
}

std::optional<Eigen::VectorXd> ArmIk::closedHand(const Eigen::VectorXd& q, const std::string& hand) const {
  if (hand.empty()) return std::nullopt;
  Eigen::VectorXd out = q;
  setHandPosture(HandChain(model(), side()), graspClassFromString(hand), 1.0, out);
  return out;
}

namespace {

// Two frames of `model` at q in the frame `in`.
std::pair<Eigen::Vector3d, Eigen::Vector3d> framesIn(const planner::KinematicModel& model, const Eigen::VectorXd& q,
                                                     int in, int a, int b) {
  planner::KinematicData data(model);
  const Eigen::Isometry3d X_FW = planner::linkPose(model, data, q, in).inverse();
  return {X_FW * planner::linkPose(model, data, q, a).translation(), X_FW * planner::linkPose(model, data, q, b).translation()};
}

// Where the thumb tip meets frame `other` closed in `grasp`, and the way it closes on it half closed.
std::pair<Eigen::Vector3d, Eigen::Vector3d> meeting(const planner::KinematicModel& m, const HandChain& hand,
                                                    GraspClass grasp, int frame, int thumb, int other) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  setHandPosture(hand, grasp, 1.0, q);
  const auto closed = framesIn(m, q, frame, thumb, other);
  q.setZero();
  setHandPosture(hand, grasp, 0.5, q);
  const auto half = framesIn(m, q, frame, thumb, other);
  Eigen::Vector3d axis = half.second - half.first;
  axis.z() = 0.0;  // across the palm: the closing the grasp generator lays across a part
  return {0.5 * (closed.first + closed.second), axis.normalized()};
}

}  // namespace

std::optional<planner::HandLayout> ArmIk::handLayout() const {
  const std::string side_name = toString(side());
  const planner::KinematicModel& m = model();
  const int frame = frame_, thumb = m.linkIndex(side_name + "_thumb_tip"),
            index = m.linkIndex(side_name + "_index_tip"), index_middle = m.linkIndex(side_name + "_index_middle");
  planner::HandLayout out;
  out.thumb = Eigen::Vector3d(0, side() == Side::Right ? -1.0 : 1.0, 0);
  const HandChain hand(m, side());
  std::tie(out.pinch, out.pinch_axis) = meeting(m, hand, GraspClass::Pinch, frame, thumb, index);
  std::tie(out.two_finger, out.two_finger_axis) = meeting(m, hand, GraspClass::TwoFinger, frame, thumb, index_middle);
  return out;
}

planner::BodyPosturePtr ArmIk::bodyPosture() const {
  return posture_;
}

}  // namespace humanik
