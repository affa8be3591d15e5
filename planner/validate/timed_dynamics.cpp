#include "planner/validate/detail/timed_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "planner/core/error.hpp"
#include "planner/core/format.hpp"
#include "planner/dynamics/dynamics.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/timing/constraint_rows.hpp"
#include "planner/timing/path_dynamics.hpp"

namespace planner::detail {

namespace {

using Kind = ValidationProblem::Kind;
using Vector6d = Eigen::Matrix<double, 6, 1>;

std::string number(double v) {
  return formatNumber(v, 4);
}

class TimedCheck {
 public:
  TimedCheck(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options)
      : cell_(cell), path_(path), o_(options) {
    for (const auto& arm : cell.arms) {
      dynamics_.push_back(std::make_unique<Dynamics>(arm.model, cell.gravity, arm.X_WB));
      kin_.emplace_back(*arm.model);
      effort_.push_back(arm.model->effortLimits());
      speed_.push_back(arm.model->velocityLimits());
    }
  }

  TimedDynamics run() {
    for (std::size_t si = 0; si < path_.segments.size(); ++si) {
      const PathSegment& seg = path_.segments[si];
      if (seg.velocities.empty() || seg.configs.size() < 2) continue;
      consistency(si);
      const std::vector<int> arms = movingArms(seg);
      if (arms.empty()) continue;
      std::vector<std::pair<int, int>> holders;  // (manipulator, grasp) carrying the object
      if (seg.kind == PathSegment::Kind::Transfer)
        for (const auto& g : seg.grasps) holders.emplace_back(cell_.findManipulator(g.arm), cell_.object.findGrasp(g.grasp));
      for (const auto& [m, g] : holders)
        if (m < 0 || g < 0) return out_;  // unknown grasps: reported by the validator's grasp checks
      for (std::size_t ci = 0; ci < seg.configs.size(); ++ci) configuration(si, ci, arms, holders);
    }
    return std::move(out_);
  }

 private:
  void finding(Kind kind, std::size_t si, std::size_t ci, const std::string& text, std::vector<std::string> bodies = {}) {
    if (out_.findings.size() < o_.max_problems) out_.findings.push_back({kind, si, ci, text, std::move(bodies)});
  }

  // The stored velocities agree with the positions and times: integrated over the segment
  // (trapezoids between configurations) they give each joint's displacement, to within a
  // fraction of its travel (the law's path acceleration switches on the timing's grid, finer
  // than the configurations, so step by step the trapezoid is only approximate).
  void consistency(std::size_t si) {
    const PathSegment& seg = path_.segments[si];
    for (std::size_t a = 0; a < cell_.arms.size(); ++a) {
      const Eigen::Index n = seg.configs.front().arms[a].size();
      Eigen::ArrayXd integral = Eigen::ArrayXd::Zero(n), travel = Eigen::ArrayXd::Zero(n);
      for (std::size_t ci = 1; ci < seg.configs.size(); ++ci) {
        const double dt = seg.times[ci] - seg.times[ci - 1];
        integral += 0.5 * (seg.velocities[ci][a] + seg.velocities[ci - 1][a]).array() * dt;
        travel += (seg.configs[ci].arms[a] - seg.configs[ci - 1].arms[a]).array().abs();
      }
      const Eigen::ArrayXd moved = (seg.configs.back().arms[a] - seg.configs.front().arms[a]).array();
      Eigen::Index j = 0;
      if (((moved - integral).abs() - o_.velocity_tolerance * travel - 1e-4).maxCoeff(&j) > 0.0)
        finding(Kind::Timing, si, seg.configs.size() - 1,
                "arm '" + cell_.arms[a].name + "' joint " + std::to_string(j) + " moves " + number(moved[j]) +
                    " over the segment, but its stored velocities integrate to " + number(integral[j]),
                {cell_.arms[a].name});
    }
  }

  // [a; alpha]: the acceleration of point p_L fixed in `link` and the link's angular acceleration
  // (world axes), J qdd + Jdot qd with Jdot qd by a central difference along qd.
  Vector6d pointAcceleration(std::size_t a, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd, int link, const Eigen::Vector3d& p_L) {
    const WorkcellArm& arm = cell_.arms[a];
    KinematicData& k = kin_[a];
    const double h = 1e-5;
    forwardKinematics(*arm.model, k, q + h * qd, arm.X_WB);
    const Vector6d ahead = frameJacobian(*arm.model, k, link, p_L) * qd;
    forwardKinematics(*arm.model, k, q - h * qd, arm.X_WB);
    const Vector6d behind = frameJacobian(*arm.model, k, link, p_L) * qd;
    forwardKinematics(*arm.model, k, q, arm.X_WB);
    return frameJacobian(*arm.model, k, link, p_L) * qdd + (ahead - behind) / (2 * h);
  }

  // The wrench each holder applies to the object (world axes, about its grasp point): the
  // object's Newton-Euler wrench from the first holder's motion, shared with no internal force.
  std::vector<Vector6d> holderWrenches(std::size_t si, std::size_t ci, const std::vector<std::pair<int, int>>& holders) {
    const PathSegment& seg = path_.segments[si];
    const MovableObject& obj = cell_.object;
    const Manipulator& m0 = cell_.manipulator(holders[0].first);
    const auto a0 = static_cast<std::size_t>(m0.arm);
    const SystemConfig& q = seg.configs[ci];
    KinematicData& k = kin_[a0];
    forwardKinematics(*cell_.arms[a0].model, k, q.arms[a0], cell_.arms[a0].X_WB);
    const Eigen::Isometry3d X_WL = k.X_WL[static_cast<std::size_t>(m0.link)];
    const Eigen::Isometry3d X_WO = X_WL * obj.grasps[static_cast<std::size_t>(holders[0].second)].X_OG.inverse();
    const Eigen::Vector3d p_L = X_WL.inverse() * (X_WO * obj.p_OC);
    const Vector6d v = frameJacobian(*cell_.arms[a0].model, k, m0.link, p_L) * seg.velocities[ci][a0];
    const Vector6d acc = pointAcceleration(a0, q.arms[a0], seg.velocities[ci][a0], seg.accelerations[ci][a0], m0.link, p_L);
    const Eigen::Matrix3d R = X_WO.linear(), I_W = R * obj.I_C * R.transpose();
    const Eigen::Vector3d w = v.tail<3>();
    // A mounted object's mount bears its weight and holds its centre (as the timing assumes).
    const double mass = obj.mount.mounted() ? 0.0 : obj.mass;
    Vector6d eta;  // object axes, about its centre of mass
    eta.head<3>() = R.transpose() * (mass * (acc.head<3>() - cell_.gravity));
    eta.tail<3>() = R.transpose() * (I_W * acc.tail<3>() + w.cross(I_W * w));
    std::vector<Eigen::Vector3d> p_CG;
    for (const auto& [m, g] : holders) p_CG.push_back(obj.grasps[static_cast<std::size_t>(g)].X_OG.translation() - obj.p_OC);
    const Eigen::VectorXd shares = timing::virtualLinkagePartition(p_CG) * eta;
    std::vector<Vector6d> out;
    for (std::size_t i = 0; i < holders.size(); ++i) {
      Vector6d wi;
      wi.head<3>() = R * shares.segment<3>(static_cast<Eigen::Index>(6 * i));
      wi.tail<3>() = R * shares.segment<3>(static_cast<Eigen::Index>(6 * i + 3));
      out.push_back(wi);
    }
    return out;
  }

  // A one-arm carry that must not slip: its wrench on the object, in the grasp frame, within
  // the soft-finger bounds of the path's friction.
  void friction(std::size_t si, std::size_t ci, int m, const Vector6d& w_W) {
    const Manipulator& man = cell_.manipulator(m);
    const Eigen::Matrix3d R_GW = kin_[static_cast<std::size_t>(man.arm)].X_WL[static_cast<std::size_t>(man.link)].linear().transpose();
    Wrench w;
    w.head<3>() = R_GW * w_W.head<3>();
    w.tail<3>() = R_GW * w_W.tail<3>();
    const timing::FrictionModel f{path_.friction.mu, path_.friction.alpha, path_.friction.grip_force};
    const auto [shear, torsion] = timing::frictionLimits(f, w);
    const double use = std::max({std::abs(w[0]) / std::max(shear, 1e-12), std::abs(w[1]) / std::max(shear, 1e-12),
                                 std::isfinite(torsion) ? std::abs(w[5]) / std::max(torsion, 1e-12) : 0.0});
    out_.worst_friction = std::max(out_.worst_friction, use);
    if (use > 1.0 + o_.friction_tolerance)
      finding(Kind::Friction, si, ci,
              man.name + "'s grip slips: shear (" + number(w[0]) + ", " + number(w[1]) + ") N and torsion " +
                  number(w[5]) + " N m against a bound of " + number(shear) + " N and " + number(torsion) + " N m",
              {cell_.armOf(m).name});
  }

  // The stored velocities within the URDF velocity limits.
  void speeds(std::size_t si, std::size_t ci) {
    for (std::size_t a = 0; a < cell_.arms.size(); ++a) {
      const Eigen::VectorXd& qd = path_.segments[si].velocities[ci][a];
      for (Eigen::Index j = 0; j < qd.size(); ++j)
        if (speed_[a][j] > 0.0 && std::abs(qd[j]) > speed_[a][j] * (1.0 + o_.speed_tolerance))
          finding(Kind::Timing, si, ci,
                  "arm '" + cell_.arms[a].name + "' joint " + std::to_string(j) + " moves at " + number(qd[j]) +
                      " (stored velocity), over its limit of " + number(speed_[a][j]),
                  {cell_.arms[a].name});
    }
  }

  void configuration(std::size_t si, std::size_t ci, const std::vector<int>& arms,
                     const std::vector<std::pair<int, int>>& holders) {
    const PathSegment& seg = path_.segments[si];
    ++out_.configurations;
    speeds(si, ci);
    std::vector<Eigen::VectorXd> tau(cell_.arms.size());
    for (const int m : arms) {
      const auto a = static_cast<std::size_t>(m);
      tau[a] = dynamics_[a]->inverseDynamics(seg.configs[ci].arms[a], seg.velocities[ci][a], seg.accelerations[ci][a]);
    }
    if (!holders.empty()) {
      const std::vector<Vector6d> w = holderWrenches(si, ci, holders);
      for (std::size_t i = 0; i < holders.size(); ++i) {
        const Manipulator& man = cell_.manipulator(holders[i].first);
        const auto a = static_cast<std::size_t>(man.arm);
        forwardKinematics(*cell_.arms[a].model, kin_[a], seg.configs[ci].arms[a], cell_.arms[a].X_WB);
        if (tau[a].size() == 0) tau[a] = Eigen::VectorXd::Zero(cell_.arms[a].model->nq());
        tau[a] += frameJacobian(*cell_.arms[a].model, kin_[a], man.link).transpose() * w[i];
        if (holders.size() == 1 && path_.friction.given && path_.friction.no_slip) friction(si, ci, holders[i].first, w[i]);
      }
    }
    for (std::size_t a = 0; a < tau.size(); ++a) torques(si, ci, a, tau[a]);
  }

  void torques(std::size_t si, std::size_t ci, std::size_t a, const Eigen::VectorXd& tau) {
    for (Eigen::Index j = 0; j < tau.size(); ++j) {
      const double limit = effort_[a][j];
      if (!(limit > 0.0)) continue;
      const double use = std::abs(tau[j]) / limit;
      out_.worst_torque = std::max(out_.worst_torque, use);
      if (use > 1.0 + o_.torque_tolerance)
        finding(Kind::Torque, si, ci,
                "arm '" + cell_.arms[a].name + "' joint " + std::to_string(j) + " needs " + number(tau[j]) +
                    " N m (Simbody), over its limit of " + number(limit),
                {cell_.arms[a].name});
    }
  }

  const Workcell& cell_;
  const ManipulationPath& path_;
  const ValidationOptions& o_;
  std::vector<std::unique_ptr<Dynamics>> dynamics_;
  std::vector<KinematicData> kin_;
  std::vector<Eigen::VectorXd> effort_, speed_;
  TimedDynamics out_;
};

}  // namespace

TimedDynamics checkTimedDynamics(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options) {
  return TimedCheck(cell, path, options).run();
}

}  // namespace planner::detail
