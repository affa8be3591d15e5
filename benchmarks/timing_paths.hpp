#pragma once
// Joint paths of the planar3 arm for the timing benchmarks and the robustness study: random
// not-a-knot cubic splines through waypoints, and families with the hard cases (a point where
// the path stops, a stretch that barely moves, a joint that does not move). Deterministic: a
// path is a function of (family, seed). A peer solver run side by side builds its spline
// through the same waypoints (waypoints() is all it needs).

#include <cmath>
#include <string>
#include <vector>

#include "planner/core/random.hpp"
#include "planner/timing/spline.hpp"

namespace bench {

enum class PathFamily { Random, StopsInTheMiddle, BarelyMoves, OneJointStill };

inline const char* familyName(PathFamily f) {
  switch (f) {
    case PathFamily::Random:
      return "random";
    case PathFamily::StopsInTheMiddle:
      return "stops in the middle";
    case PathFamily::BarelyMoves:
      return "barely moves over a stretch";
    case PathFamily::OneJointStill:
      return "one joint still";
  }
  return "?";
}

/// Knots s_k = k / (K - 1) and waypoints (K rows of 3 relative joint angles, radians).
struct Waypoints {
  std::vector<double> s;
  std::vector<std::vector<double>> q;
};

inline Waypoints waypoints(PathFamily family, unsigned seed) {
  planner::Rng rng(0x70BB5A11ULL + 7919ULL * seed + 104729ULL * static_cast<unsigned>(family));
  const int K = family == PathFamily::StopsInTheMiddle ? 7 : 5;
  Waypoints w;
  for (int k = 0; k < K; ++k) {
    w.s.push_back(static_cast<double>(k) / (K - 1));
    std::vector<double> q(3);
    for (double& v : q) v = rng.uniform(-1.5, 1.5);
    w.q.push_back(q);
  }
  if (family == PathFamily::StopsInTheMiddle) {
    // Out and back: symmetric about the middle knot, so q'(0.5) = 0 for every joint.
    for (int k = 0; k < K / 2; ++k) w.q[static_cast<std::size_t>(K - 1 - k)] = w.q[static_cast<std::size_t>(k)];
  } else if (family == PathFamily::BarelyMoves) {
    // Two knots 1e-7 rad apart: a stretch where the arm almost stands still.
    for (int j = 0; j < 3; ++j) w.q[2][static_cast<std::size_t>(j)] = w.q[1][static_cast<std::size_t>(j)] + 1e-7;
  } else if (family == PathFamily::OneJointStill) {
    const auto j = static_cast<std::size_t>(rng.below(3));
    for (auto& q : w.q) q[j] = w.q[0][j];
  }
  return w;
}

/// The not-a-knot spline through the waypoints.
inline planner::timing::CubicSpline spline(const Waypoints& w) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(w.s.size()));
  Eigen::MatrixXd q(static_cast<Eigen::Index>(w.s.size()), 3);
  for (std::size_t k = 0; k < w.s.size(); ++k) {
    s[static_cast<Eigen::Index>(k)] = w.s[k];
    for (int j = 0; j < 3; ++j) q(static_cast<Eigen::Index>(k), j) = w.q[k][static_cast<std::size_t>(j)];
  }
  return planner::timing::CubicSpline(s, q);
}

}  // namespace bench
