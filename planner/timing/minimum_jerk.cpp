#include "planner/timing/minimum_jerk.hpp"

#include <algorithm>
#include <cmath>


namespace planner::timing {

double minimumJerkPosition(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 + u * (-15 + 6 * u));
}

double minimumJerkTime(double s) {
  if (s <= 0) return 0.0;
  if (s >= 1) return 1.0;
  double lo = 0, hi = 1;  // the position is increasing on [0, 1]: bisection to 1e-12
  for (int k = 0; k < 40; ++k) (minimumJerkPosition(0.5 * (lo + hi)) < s ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

namespace {

// x (at rest before and after) convolved with a Gaussian of `sigma` samples, padded by 4 sigma
// on both sides.
std::vector<Eigen::Vector3d> lowPass(const std::vector<Eigen::Vector3d>& x, double sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(4 * sigma)));
  std::vector<double> w(static_cast<std::size_t>(2 * r + 1));
  double sum = 0.0;
  for (int k = -r; k <= r; ++k) sum += w[static_cast<std::size_t>(k + r)] = std::exp(-0.5 * k * k / (sigma * sigma));
  const int n = static_cast<int>(x.size());
  auto at = [&](int i) -> const Eigen::Vector3d& { return x[static_cast<std::size_t>(std::clamp(i, 0, n - 1))]; };
  std::vector<Eigen::Vector3d> out;
  for (int i = -r; i < n + r; ++i) {
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (int k = -r; k <= r; ++k) y += w[static_cast<std::size_t>(k + r)] * at(i + k);
    out.push_back(y / sum);
  }
  return out;
}

}  // namespace

double jerkCost(const std::vector<Eigen::Vector3d>& x, double h, double smoothing) {
  if (x.size() < 2 || h <= 0) return 0.0;
  const std::vector<Eigen::Vector3d> y = lowPass(x, std::max(smoothing / h, 0.5));
  double cost = 0.0;
  for (std::size_t i = 3; i < y.size(); ++i) {
    const Eigen::Vector3d j = (y[i] - 3 * y[i - 1] + 3 * y[i - 2] - y[i - 3]) / (h * h * h);
    cost += j.squaredNorm() * h;
  }
  return cost;
}

double minimumJerkCost(double length, double duration, double h, double smoothing) {
  if (duration <= 0 || h <= 0) return 0.0;
  const int n = std::max(1, static_cast<int>(std::lround(duration / h)));
  std::vector<Eigen::Vector3d> x;
  for (int k = 0; k <= n; ++k) x.emplace_back(length * minimumJerkPosition(static_cast<double>(k) / n), 0.0, 0.0);
  return jerkCost(x, duration / n, smoothing);
}

}  // namespace planner::timing
