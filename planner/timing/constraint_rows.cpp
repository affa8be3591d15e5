#include "planner/timing/constraint_rows.hpp"

#include <cmath>
#include <limits>

namespace planner::timing {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kHalfSqrt2 = std::sqrt(0.5);  // the thesis's 0.707: splits the shear bound between x and y
}  // namespace

std::string rowName(const PathDynamics& d, int id) {
  const int nj = d.numJoints();
  if (id < 0) return "the speeds reachable from the next grid point";
  if (id < nj) return "joint '" + d.jointNames()[static_cast<std::size_t>(id)] + "' torque bound";
  if (id < 2 * nj) return "joint '" + d.jointNames()[static_cast<std::size_t>(id - nj)] + "' velocity limit";
  if (id < 3 * nj) return "joint '" + d.jointNames()[static_cast<std::size_t>(id - 2 * nj)] + "' acceleration limit";
  const int c = (id - 3 * nj) / 3, k = (id - 3 * nj) % 3;
  if (c < d.numContacts()) {
    const char* what[] = {"shear x friction bound", "shear y friction bound", "torsion friction bound"};
    return "contact '" + d.contacts()[static_cast<std::size_t>(c)].name + "' " + what[k];
  }
  return "constraint " + std::to_string(id);
}

std::pair<double, double> frictionLimits(const FrictionModel& f, const Wrench& w) {
  const double normal = f.grip_force + std::abs(w[2]);
  const double shear = kHalfSqrt2 * (f.mu * normal - f.alpha * std::abs(w[5]));
  const double torsion = f.alpha > 0.0 ? f.mu * normal / f.alpha : kInf;
  return {shear, torsion};
}

void TorqueRows::append(const PathDynamics& d, const PathPoint& p, GridConstraints& out) const {
  for (int j = 0; j < d.numJoints(); ++j)
    if (std::isfinite(d.torqueLower()[j]) || std::isfinite(d.torqueUpper()[j]))
      out.common.add(p.tau(j, 0), p.tau(j, 1), p.tau(j, 2), d.torqueLower()[j], d.torqueUpper()[j], j);
}

void VelocityRows::append(const PathDynamics& d, const PathPoint& p, GridConstraints& out) const {
  const int nj = d.numJoints();
  for (int j = 0; j < nj; ++j)
    if (limits_[j] > 0.0 && p.dq[j] != 0.0)
      out.common.add(0.0, p.dq[j] * p.dq[j], 0.0, -kInf, limits_[j] * limits_[j], nj + j);
}

void AccelerationRows::append(const PathDynamics& d, const PathPoint& p, GridConstraints& out) const {
  const int nj = d.numJoints();
  for (int j = 0; j < nj; ++j)
    if (limits_[j] > 0.0) out.common.add(p.dq[j], p.ddq[j], 0.0, -limits_[j], limits_[j], 2 * nj + j);
}

namespace {

// Friction: the union over the sign of f_z (|f_z| = max(f_z, -f_z)) of convex pieces; the signs
// of f_x, f_y and m_z only add rows. f_z that is rounding noise (a planar grasp, normal out of
// the plane) does not split.
bool splitsOnNormalSign(const PathDynamics& d, const PathPoint& p) {
  for (int c = 0; c < d.numContacts(); ++c) {
    if (!d.contacts()[static_cast<std::size_t>(c)].no_slip) continue;
    const double scale = p.wrench.block(6 * c, 0, 6, 3).cwiseAbs().maxCoeff() +
                         d.contacts()[static_cast<std::size_t>(c)].friction.grip_force;
    if (p.wrench.row(6 * c + 2).cwiseAbs().maxCoeff() > 1e-12 * scale) return true;
  }
  return false;
}

// The rows of contact c for the sign phi of f_z.
void contactRows(const PathDynamics& d, const PathPoint& p, int c, double phi, Rows& rows) {
  const Contact& contact = d.contacts()[static_cast<std::size_t>(c)];
  const FrictionModel& f = contact.friction;
  const Eigen::RowVector3d fx = p.wrench.row(6 * c), fy = p.wrench.row(6 * c + 1), fz = p.wrench.row(6 * c + 2),
                           mz = p.wrench.row(6 * c + 5);
  const int base = 3 * d.numJoints() + 3 * c;
  const double k = kHalfSqrt2;
  const double psis[2] = {1.0, -1.0};
  const int npsi = f.alpha > 0.0 ? 2 : 1;
  for (int ip = 0; ip < npsi; ++ip) {
    const double psi = f.alpha > 0.0 ? psis[ip] : 0.0;
    for (double sigma : {1.0, -1.0}) {
      const Eigen::RowVector3d rx = sigma * fx - k * f.mu * phi * fz + k * f.alpha * psi * mz;
      rows.add(rx[0], rx[1], rx[2], -kInf, k * f.mu * f.grip_force, base);
      const Eigen::RowVector3d ry = sigma * fy - k * f.mu * phi * fz + k * f.alpha * psi * mz;
      rows.add(ry[0], ry[1], ry[2], -kInf, k * f.mu * f.grip_force, base + 1);
    }
    if (f.alpha > 0.0) {
      const Eigen::RowVector3d rt = psi * mz - (f.mu / f.alpha) * phi * fz;
      rows.add(rt[0], rt[1], rt[2], -kInf, f.mu * f.grip_force / f.alpha, base + 2);
    }
  }
}

}  // namespace

void FrictionRows::append(const PathDynamics& d, const PathPoint& p, GridConstraints& out) const {
  const bool split = splitsOnNormalSign(d, p);
  const int pieces = split ? 2 : 1;
  if (split) out.alternatives.resize(2);
  for (int piece = 0; piece < pieces; ++piece) {
    Rows& rows = split ? out.alternatives[static_cast<std::size_t>(piece)] : out.common;
    const double phi = piece == 0 ? 1.0 : -1.0;
    for (int c = 0; c < d.numContacts(); ++c)
      if (d.contacts()[static_cast<std::size_t>(c)].no_slip) contactRows(d, p, c, phi, rows);
  }
}

std::vector<std::unique_ptr<ConstraintRows>> constraintRowsFor(const PathDynamics& d, const TimingLimits& limits) {
  std::vector<std::unique_ptr<ConstraintRows>> rows;
  if (limits.torque) rows.push_back(std::make_unique<TorqueRows>());
  if (limits.velocity.size() == d.numJoints()) rows.push_back(std::make_unique<VelocityRows>(limits.velocity));
  if (limits.acceleration.size() == d.numJoints())
    rows.push_back(std::make_unique<AccelerationRows>(limits.acceleration));
  rows.push_back(std::make_unique<FrictionRows>());
  return rows;
}

void buildConstraints(const std::vector<std::unique_ptr<ConstraintRows>>& rows, const PathDynamics& d,
                      const PathPoint& p, GridConstraints& out) {
  out.common.clear();
  out.alternatives.clear();
  out.common.reserve(static_cast<std::size_t>(3 * d.numJoints() + 10 * d.numContacts()));
  for (const auto& r : rows) r->append(d, p, out);
}

void buildConstraints(const PathDynamics& d, const PathPoint& p, const TimingLimits& limits, GridConstraints& out) {
  buildConstraints(constraintRowsFor(d, limits), d, p, out);
}

}  // namespace planner::timing
