#pragma once
// A C2 cubic spline q(s) through samples of a joint path, with its first and second
// derivatives: the path representation of the time-optimal parameterization (thesis ch. 5).

#include <Eigen/Core>
#include <vector>

namespace planner::timing {

enum class SplineEnds {
  NotAKnot,  ///< third derivative continuous at the second and the last-but-one knot (scipy's default)
  Natural,   ///< zero second derivative at both ends
  Clamped,   ///< zero first derivative at both ends (the path starts and ends at rest in s)
};
const char* toString(SplineEnds ends);

/// Vector-valued cubic spline through (s_k, q_k), k = 0..K-1, with s strictly increasing.
/// Two knots give the straight line, three with NotAKnot the parabola through them.
class CubicSpline {
 public:
  CubicSpline() = default;
  /// knots: K values, strictly increasing; values: K x n (row k is q(s_k)).
  CubicSpline(const Eigen::VectorXd& knots, const Eigen::MatrixXd& values, SplineEnds ends = SplineEnds::NotAKnot);

  int dim() const { return static_cast<int>(values_.cols()); }
  int numKnots() const { return static_cast<int>(knots_.size()); }
  double begin() const { return knots_[0]; }
  double end() const { return knots_[knots_.size() - 1]; }
  const Eigen::VectorXd& knots() const { return knots_; }

  /// q(s), q'(s), q''(s); s is clamped to [begin, end] (the ends are evaluated exactly).
  void evaluate(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                Eigen::Ref<Eigen::VectorXd> ddq) const;
  Eigen::VectorXd value(double s) const;
  Eigen::VectorXd derivative(double s) const;
  Eigen::VectorXd secondDerivative(double s) const;

 private:
  int segment(double s) const;

  Eigen::VectorXd knots_;
  Eigen::MatrixXd values_;  ///< K x n
  Eigen::MatrixXd second_;  ///< K x n second derivatives at the knots
};

}  // namespace planner::timing
