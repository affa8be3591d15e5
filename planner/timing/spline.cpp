#include "planner/timing/spline.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "planner/core/error.hpp"

namespace planner::timing {

const char* toString(SplineEnds ends) {
  switch (ends) {
    case SplineEnds::NotAKnot:
      return "not-a-knot";
    case SplineEnds::Natural:
      return "natural";
    case SplineEnds::Clamped:
      return "clamped";
  }
  return "?";
}

CubicSpline::CubicSpline(const Eigen::VectorXd& knots, const Eigen::MatrixXd& values, SplineEnds ends)
    : knots_(knots), values_(values) {
  const int K = static_cast<int>(knots.size());
  if (K < 2) fail("cubic spline: needs at least 2 samples, got ", K);
  if (values.rows() != K) fail("cubic spline: ", K, " knots but ", values.rows(), " rows of values");
  for (int k = 0; k < K; ++k) {
    if (!std::isfinite(knots[k])) fail("cubic spline: knot ", k, " is not finite (", knots[k], ")");
    if (k > 0 && !(knots[k] > knots[k - 1]))
      fail("cubic spline: knots must increase strictly, but s[", k, "] = ", knots[k], " follows s[", k - 1,
           "] = ", knots[k - 1]);
  }
  if (!values.allFinite()) fail("cubic spline: a value is not finite");
  const int n = static_cast<int>(values.cols());
  second_ = Eigen::MatrixXd::Zero(K, n);

  // Unknowns: the second derivatives M_k. Interior rows are the C2 conditions
  //   h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1} = 6 (d_k - d_{k-1}),
  // d_k = (q_{k+1} - q_k) / h_k; the first and last rows are the end conditions.
  Eigen::VectorXd h(K - 1);
  Eigen::MatrixXd d(K - 1, n);
  for (int k = 0; k + 1 < K; ++k) {
    h[k] = knots[k + 1] - knots[k];
    d.row(k) = (values.row(k + 1) - values.row(k)) / h[k];
  }
  if (K == 2) {
    if (ends == SplineEnds::Clamped) {
      // The cubic Hermite with zero end slopes: M_0 = 6 d / h, M_1 = -6 d / h.
      second_.row(0) = 6.0 * d.row(0) / h[0];
      second_.row(1) = -6.0 * d.row(0) / h[0];
    }
    return;  // NotAKnot and Natural: the straight line
  }
  if (K == 3 && ends == SplineEnds::NotAKnot) {
    // The parabola through the three points: one constant second derivative.
    const Eigen::RowVectorXd M = 2.0 * (d.row(1) - d.row(0)) / (h[0] + h[1]);
    for (int k = 0; k < 3; ++k) second_.row(k) = M;
    return;
  }
  std::vector<Eigen::Triplet<double>> A;
  A.reserve(static_cast<std::size_t>(3 * K + 2));
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(K, n);
  for (int k = 1; k + 1 < K; ++k) {
    A.emplace_back(k, k - 1, h[k - 1]);
    A.emplace_back(k, k, 2.0 * (h[k - 1] + h[k]));
    A.emplace_back(k, k + 1, h[k]);
    rhs.row(k) = 6.0 * (d.row(k) - d.row(k - 1));
  }
  switch (ends) {
    case SplineEnds::Natural:
      A.emplace_back(0, 0, 1.0);
      A.emplace_back(K - 1, K - 1, 1.0);
      break;
    case SplineEnds::Clamped:
      // q'(s_0) = d_0 - h_0 (2 M_0 + M_1) / 6 = 0, q'(s_K) = d + h (M_{K-2} + 2 M_{K-1}) / 6 = 0.
      A.emplace_back(0, 0, 2.0 * h[0]);
      A.emplace_back(0, 1, h[0]);
      rhs.row(0) = 6.0 * d.row(0);
      A.emplace_back(K - 1, K - 2, h[K - 2]);
      A.emplace_back(K - 1, K - 1, 2.0 * h[K - 2]);
      rhs.row(K - 1) = -6.0 * d.row(K - 2);
      break;
    case SplineEnds::NotAKnot:
      // (M_1 - M_0) / h_0 = (M_2 - M_1) / h_1, and the same at the other end.
      A.emplace_back(0, 0, h[1]);
      A.emplace_back(0, 1, -(h[0] + h[1]));
      A.emplace_back(0, 2, h[0]);
      A.emplace_back(K - 1, K - 3, h[K - 2]);
      A.emplace_back(K - 1, K - 2, -(h[K - 3] + h[K - 2]));
      A.emplace_back(K - 1, K - 1, h[K - 3]);
      break;
  }
  Eigen::SparseMatrix<double> S(K, K);
  S.setFromTriplets(A.begin(), A.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(S);
  if (lu.info() != Eigen::Success) fail("cubic spline: the knot spacing gives a singular system");
  second_ = lu.solve(rhs);
  if (!second_.allFinite()) fail("cubic spline: the knot spacing gives a singular system");
}

int CubicSpline::segment(double s) const {
  const int K = numKnots();
  const double* begin = knots_.data();
  const double* it = std::upper_bound(begin, begin + K, s);
  int k = static_cast<int>(it - begin) - 1;
  return std::clamp(k, 0, K - 2);
}

void CubicSpline::evaluate(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                           Eigen::Ref<Eigen::VectorXd> ddq) const {
  s = std::clamp(s, begin(), end());
  const int k = segment(s);
  const double h = knots_[k + 1] - knots_[k];
  const double a = (knots_[k + 1] - s) / h;  // weight of the left knot
  const double b = (s - knots_[k]) / h;      // weight of the right knot
  const auto y0 = values_.row(k).transpose();
  const auto y1 = values_.row(k + 1).transpose();
  const auto m0 = second_.row(k).transpose();
  const auto m1 = second_.row(k + 1).transpose();
  q = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h / 6.0);
  dq = (y1 - y0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * (h / 6.0);
  ddq = a * m0 + b * m1;
}

Eigen::VectorXd CubicSpline::value(double s) const {
  Eigen::VectorXd q(dim()), dq(dim()), ddq(dim());
  evaluate(s, q, dq, ddq);
  return q;
}
Eigen::VectorXd CubicSpline::derivative(double s) const {
  Eigen::VectorXd q(dim()), dq(dim()), ddq(dim());
  evaluate(s, q, dq, ddq);
  return dq;
}
Eigen::VectorXd CubicSpline::secondDerivative(double s) const {
  Eigen::VectorXd q(dim()), dq(dim()), ddq(dim());
  evaluate(s, q, dq, ddq);
  return ddq;
}

}  // namespace planner::timing
