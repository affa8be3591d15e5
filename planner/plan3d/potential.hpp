#pragma once
// The object's potential (thesis appendix C.2): a bitmap of the workspace with the obstacles
// grown (holes the object cannot pass through plugged), one wavefront potential per control
// point of the object from that point's goal position, staged by the regions the arms reach
// (all N arms, N-1, ..., one, none: each outer region costs more to cross; for a control point
// off the object's centre, each region reaches that much further, since the hands hold the
// object nearer its centre than the point), and the
// configuration-space potential U(q) that sums the control points' potentials (the lowest such
// sum over the goal's look-alikes when the object is symmetric).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "planner/plan3d/plan3d_problem.hpp"

namespace planner::plan3d {

/// The wave's cost of a step into each cell of a WorkspaceBitmap; 0 for walls.
using StepCosts = std::vector<std::uint8_t>;

/// The workspace bitmap: every cell free, in a grown obstacle, or in an obstacle; and the
/// regions the arms reach.
class WorkspaceBitmap {
 public:
  enum : std::uint8_t { Free = 0, Grown = 1, Occupied = 2 };
  WorkspaceBitmap(const Plan3dProblem& problem, const Eigen::AlignedBox3d& box);
  int size(int axis) const { return n_[axis]; }
  std::size_t cells() const { return label_.size(); }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * static_cast<std::size_t>(n_[0]) + i;
  }
  std::uint8_t label(std::size_t c) const { return label_[c]; }
  /// How many arms' regions, each `slack` wider, hold point x.
  int reachedBy(const Eigen::Vector3d& x, double slack) const;
  /// The cost of a step into every cell, with the regions `slack` wider: 2 where all arms
  /// reach, 2 more per arm that does not, 20 more in a grown obstacle; 0 (a wall) in an
  /// obstacle and on the bitmap's border.
  StepCosts costs(double slack) const;
  /// Whether cell c lies at most 0.5 m above an obstacle cell of its column, where a person's
  /// hand works (an arm with an easy reach, ArmReach::easy): there a vertical step of the wave
  /// costs half, as a person lifts a held object over what stands on a surface rather than
  /// take it round. Robots' waves cost the same every way, as the thesis's.
  bool lifts(std::size_t c) const { return lift_[c] != 0; }
  int arms() const { return static_cast<int>(regions_.size()); }
  double cell() const { return cell_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  /// The cell holding p (clamped into the bitmap).
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
  Eigen::Vector3d centre(int i, int j, int k) const {
    return origin_ + cell_ * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
  }
  std::size_t count(std::uint8_t l) const;

 private:
  void markShape(const Shape& shape, const Eigen::Isometry3d& X_WS, double grow);
  void markObstacles(const Plan3dProblem& problem, double grow);
  void markLifts(const Plan3dProblem& problem);
  Eigen::Vector3d origin_;
  double cell_;
  int n_[3];
  std::vector<std::pair<Eigen::Vector3d, double>> regions_;  ///< each arm's: centre, radius
  std::vector<std::uint8_t> label_, lift_;
};

/// One control point's potential: the staged wavefront from its goal position (metres of path,
/// weighted by region), trilinearly interpolated.
class PointPotential {
 public:
  PointPotential(const WorkspaceBitmap& map, const StepCosts& costs, const Eigen::Vector3d& goal);
  /// The wave from every one of `goals` at once (0 in each of their cells).
  PointPotential(const WorkspaceBitmap& map, const StepCosts& costs, const std::vector<Eigen::Vector3d>& goals);
  double operator()(const Eigen::Vector3d& p) const;

 private:
  const WorkspaceBitmap* map_;
  std::vector<float> v_;
};

/// U(q): the sum of the control points' potentials at the object pose X_WO.
class ObjectPotential {
 public:
  /// The potential to `goal` and every pose that looks like it by `symmetry` (the lowest sum
  /// over the look-alikes; for a continuous turn the control points on its axis) and, with a
  /// goal `area`, every one of those moved along its face so that the object's origin is
  /// anywhere in it (each control point's wave starts from all its goal positions at once).
  ObjectPotential(const Plan3dProblem& problem, const Eigen::Isometry3d& goal, const Symmetry& symmetry = Symmetry(),
                  const GoalArea* area = nullptr);
  double operator()(const Eigen::Isometry3d& X_WO) const;
  /// The potential of control point i alone, towards the look-alike `element` of the goal.
  double point(std::size_t i, const Eigen::Isometry3d& X_WO, std::size_t element = 0) const;
  std::size_t points() const { return points_.size(); }
  const Eigen::Vector3d& controlPoint(std::size_t i) const { return points_[i]; }
  const WorkspaceBitmap& bitmap() const { return map_; }

 private:
  WorkspaceBitmap map_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<PointPotential> v_;
  std::vector<std::vector<std::size_t>> wave_;  ///< per look-alike, per control point: its wavefront in v_
};

}  // namespace planner::plan3d
