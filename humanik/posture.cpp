#include "humanik/posture.hpp"

#include <algorithm>
#include <cmath>

#include "planner/model/kinematics.hpp"

namespace humanik {

FigurePosture::FigurePosture(planner::KinematicModelPtr model, PostureOptions options)
    : model_(std::move(model)),
      options_(options),
      chair_(model_),
      right_(*model_, Side::Right),
      left_(*model_, Side::Left) {
  flexion_ = qOf("trunk_flexion");
  lateral_ = qOf("trunk_lateral");
  neck_rotation_ = qOf("neck_rotation");
  neck_flexion_ = qOf("neck_flexion");
  if (auto l = model_->findLink("eyes")) eyes_ = *l;
  if (flexion_ >= 0) {
    seat_ = model_->joint(*model_->findJoint("trunk_flexion")).parent_link;
    right_ik_ = std::make_shared<ArmIk>(model_, model_->link(right_.hand_link).name, false);
    left_ik_ = std::make_shared<ArmIk>(model_, model_->link(left_.hand_link).name, false);
  }
  if (auto l = model_->findLink("head")) head_ = *l;
  reach_ = options_.reach >= 0 ? options_.reach : right_.upper_arm + right_.forearm;
  for (int q : {chair_.qIndex(), flexion_, lateral_, neck_rotation_, neck_flexion_})
    if (q >= 0) joints_.push_back(q);
  std::sort(joints_.begin(), joints_.end());
}

int FigurePosture::qOf(const char* joint) const {
  const auto j = model_->findJoint(joint);
  return j ? model_->joint(*j).q_index : -1;
}

double FigurePosture::clampTo(int q_index, double value) const {
  const auto& limits = model_->jointOfQ(q_index).limits;
  return std::clamp(value, limits.lower, limits.upper);
}

void FigurePosture::apply(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const { applyLooking(q, p_B, p_B); }

void FigurePosture::applyLooking(Eigen::VectorXd& q, const Eigen::Vector3d& p_B, const Eigen::Vector3d& look_B) const {
  const Eigen::VectorXd before = q;
  turnChair(q, p_B);
  lean(q, p_B);
  look(q, look_B);
  keepHands(before, q);
}

namespace {
// A hand lower than this above the seat link's origin rests (on the thigh, the lap), m.
constexpr double kRestingHeight = 0.18;
// The lean (rad) from which a resting hand leaves its thigh, and by which it goes with the trunk.
constexpr double kLiftFrom = 20.0 * M_PI / 180.0, kLiftBy = 30.0 * M_PI / 180.0;
}  // namespace

void FigurePosture::keepHands(const Eigen::VectorXd& before, Eigen::VectorXd& q) const {
  if (seat_ < 0) return;
  if (q[flexion_] == before[flexion_] && (lateral_ < 0 || q[lateral_] == before[lateral_])) return;
  planner::KinematicData was(*model_), now(*model_);
  planner::forwardKinematics(*model_, was, before);
  planner::forwardKinematics(*model_, now, q);
  const Eigen::Isometry3d& X_BP0 = was.X_WL[static_cast<std::size_t>(seat_)];
  const Eigen::Isometry3d& X_BP = now.X_WL[static_cast<std::size_t>(seat_)];
  // Leaning far, the resting hands go with the trunk instead, held above the thighs where they
  // rested (a person leaning far over the table lifts the idle hand off the thigh; kept there,
  // its forearm would pass through the thigh): blended in from 20 to 30 deg of lean (forward
  // and sideways together), so the hands move continuously as the lean grows.
  const double lean = std::abs(q[flexion_]) + (lateral_ < 0 ? 0.0 : std::abs(q[lateral_]));
  const double w = std::clamp((lean - kLiftFrom) / (kLiftBy - kLiftFrom), 0.0, 1.0);
  for (const auto* arm : {right_ik_.get(), left_ik_.get()}) {
    const auto hand = static_cast<std::size_t>(arm->chain().hand_link);
    const Eigen::Isometry3d rest = X_BP * X_BP0.inverse() * was.X_WL[hand];
    std::vector<Eigen::Isometry3d> targets;
    // Only a hand low by the seat (resting on the lap, not working over the table) goes with it.
    const bool resting = X_BP0.linear().col(2).dot(was.X_WL[hand].translation() - X_BP0.translation()) < kRestingHeight;
    if (w > 0.0 && resting) {
      Eigen::Isometry3d carried = now.X_WL[hand];  // the arm's joints kept, moved with the trunk
      const Eigen::Vector3d up = X_BP.linear().col(2);
      const double below = up.dot(rest.translation() - carried.translation()) + 0.09;
      if (below > 0) carried.translation() += below * up;
      Eigen::Isometry3d blend = rest;
      blend.translation() = (1.0 - w) * rest.translation() + w * carried.translation();
      blend.linear() = Eigen::Quaterniond(rest.linear()).slerp(w, Eigen::Quaterniond(carried.linear())).toRotationMatrix();
      targets.push_back(blend);
    }
    for (double lift = 0.0; lift <= 0.121; lift += 0.03) {  // else on the thigh, or lifted off it
      Eigen::Isometry3d up = rest;
      up.translation() += lift * X_BP.linear().col(2);
      targets.push_back(up);
    }
    for (const Eigen::Isometry3d& target : targets) {
      const planner::IkResult r = arm->track(target, q);
      if (!r.ok()) continue;
      for (int j : arm->movedJoints()) q[j] = r.q[j];
      break;
    }
  }
}

void FigurePosture::turnChair(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const {
  chair_.apply(q, p_B);
}

Eigen::Vector3d FigurePosture::shoulderMidpoint(const Eigen::VectorXd& q) const {
  return 0.5 * (right_.shoulderPose(q).translation() + left_.shoulderPose(q).translation());
}

// The smallest lean, towards the object, that brings the shoulders' midpoint within reach of it:
// flexion for the object's forward part, lateral bending for its sideways part (bisection on
// the lean's size, 30 halvings: well under a millidegree).
void FigurePosture::lean(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const {
  if (flexion_ < 0) return;
  q[flexion_] = 0.0;
  if (lateral_ >= 0) q[lateral_] = 0.0;
  const Eigen::Vector3d upright = p_B - shoulderMidpoint(q);
  if (upright.norm() <= reach_) return;
  // The object's direction in the seat's frame (the chair turned), horizontal.
  const Eigen::Vector3d d = Eigen::AngleAxisd(-q[chair_.qIndex()], Eigen::Vector3d::UnitZ()) * upright;
  Eigen::Vector2d u(d.x(), d.y());
  if (u.norm() < 1e-9) return;
  u.normalize();
  auto set = [&](double s) {
    q[flexion_] = clampTo(flexion_, s * u.x());
    if (lateral_ >= 0) q[lateral_] = clampTo(lateral_, -s * u.y());  // positive bends to the right
  };
  double lo = 0.0, hi = M_PI / 2;
  set(hi);
  if ((p_B - shoulderMidpoint(q)).norm() > reach_) return;  // leaning as far as it can
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    set(mid);
    ((p_B - shoulderMidpoint(q)).norm() > reach_ ? lo : hi) = mid;
  }
  set(hi);
}

// The head turns (neck rotation) and nods (neck flexion) to face the object from the eyes, within
// the neck's range; nearer than look_far it turns back towards straight ahead. The eyes sit in
// front of the neck's axes, so the turn is corrected from where the eyes went, a few times.
void FigurePosture::look(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const {
  if (neck_rotation_ < 0 || neck_flexion_ < 0 || eyes_ < 0 || head_ < 0) return;
  q[neck_rotation_] = q[neck_flexion_] = 0.0;
  planner::KinematicData data(*model_);
  double yaw = 0.0, pitch = 0.0, w = 0.0;
  for (int pass = 0; pass < 8; ++pass) {
    planner::forwardKinematics(*model_, data, q);
    const Eigen::Isometry3d& X_BH = data.X_WL[static_cast<std::size_t>(head_)];
    const Eigen::Vector3d eyes = data.X_WL[static_cast<std::size_t>(eyes_)].translation();
    const Eigen::Vector3d d = X_BH.linear().transpose() * (p_B - eyes);
    if (pass == 0) {
      w = std::clamp((d.norm() - options_.look_near) / (options_.look_far - options_.look_near), 0.0, 1.0);
      if (w <= 0.0) return;
    }
    const double dy = std::atan2(d.y(), d.x()), dp = std::atan2(-d.z(), std::hypot(d.x(), d.y()));  // dp > 0: down
    if (pass > 0 && std::abs(dy) + std::abs(dp) < 1e-5) return;
    yaw += dy;
    pitch += dp;
    q[neck_rotation_] = clampTo(neck_rotation_, w * yaw);
    q[neck_flexion_] = clampTo(neck_flexion_, w * pitch);
    if (w < 1.0) return;  // blending towards straight ahead: the first estimate is enough
  }
}

}  // namespace humanik
