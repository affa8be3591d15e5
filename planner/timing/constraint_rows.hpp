#pragma once
// The constraint rows of the time-optimal parameterization at one path point, linear in the
// path acceleration u and the squared speed x (thesis eqs. 5.2, 5.9, 5.33-5.36): one object per
// kind of bound, as toppra's constraint classes are, each reading the point's quantities (a
// PathPoint from PathDynamics::evaluate) and appending its rows. They keep no state: one set
// serves every grid point and thread. Later kinds (ergonomic limits) add a class.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "planner/timing/path_dynamics.hpp"
#include "planner/timing/reachability.hpp"

namespace planner::timing {

/// Which bounds to impose.
struct TimingLimits {
  bool torque = true;
  Eigen::VectorXd velocity;      ///< per joint, rad/s (empty: none; 0 entries: none for that joint)
  Eigen::VectorXd acceleration;  ///< per joint, rad/s^2 (empty: none)
};

class ConstraintRows {
 public:
  virtual ~ConstraintRows() = default;
  /// Appends this kind's rows for point p to `out` (common rows, or the alternatives of a
  /// union of convex pieces).
  virtual void append(const PathDynamics& dynamics, const PathPoint& p, GridConstraints& out) const = 0;
};

/// The joints' torque bounds (the URDFs' efforts, or the closed chain's control-consistent ones).
class TorqueRows final : public ConstraintRows {
 public:
  void append(const PathDynamics& dynamics, const PathPoint& p, GridConstraints& out) const override;
};

/// |q_j'| sd <= v_j per joint.
class VelocityRows final : public ConstraintRows {
 public:
  explicit VelocityRows(Eigen::VectorXd limits) : limits_(std::move(limits)) {}
  void append(const PathDynamics& dynamics, const PathPoint& p, GridConstraints& out) const override;

 private:
  Eigen::VectorXd limits_;
};

/// |q_j' u + q_j'' x| <= a_j per joint.
class AccelerationRows final : public ConstraintRows {
 public:
  explicit AccelerationRows(Eigen::VectorXd limits) : limits_(std::move(limits)) {}
  void append(const PathDynamics& dynamics, const PathPoint& p, GridConstraints& out) const override;

 private:
  Eigen::VectorXd limits_;
};

/// No slip at every no-slip grasp (eq. 5.9): the union over the sign of f_z of convex pieces.
class FrictionRows final : public ConstraintRows {
 public:
  void append(const PathDynamics& dynamics, const PathPoint& p, GridConstraints& out) const override;
};

/// The rows that `limits` asks for, in the order of their row ids.
std::vector<std::unique_ptr<ConstraintRows>> constraintRowsFor(const PathDynamics& dynamics,
                                                               const TimingLimits& limits);

/// Row ids: joint j's torque j, velocity nj + j, acceleration 2 nj + j; contact c's shear x
/// 3 nj + 3 c, shear y + 1, torsion + 2.
std::string rowName(const PathDynamics& dynamics, int id);
/// Clears `out` and appends every row of `rows` for point p.
void buildConstraints(const std::vector<std::unique_ptr<ConstraintRows>>& rows, const PathDynamics& dynamics,
                      const PathPoint& point, GridConstraints& out);
/// The same with the rows `limits` asks for.
void buildConstraints(const PathDynamics& dynamics, const PathPoint& point, const TimingLimits& limits,
                      GridConstraints& out);

/// Friction limits of contact c at a wrench w: the shear bound on |f_x| and |f_y|, and the
/// torsion bound on |m_z| (inf if alpha = 0).
std::pair<double, double> frictionLimits(const FrictionModel& f, const Wrench& w);

}  // namespace planner::timing
