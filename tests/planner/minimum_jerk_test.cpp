// The minimum-jerk profile and the jerk cost that measures a motion against it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "planner/timing/minimum_jerk.hpp"

using namespace planner::timing;

TEST(MinimumJerk, ProfileAndInverse) {
  EXPECT_DOUBLE_EQ(minimumJerkPosition(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minimumJerkPosition(0.5), 0.5);
  EXPECT_DOUBLE_EQ(minimumJerkPosition(1.0), 1.0);
  for (double s : {0.01, 0.2, 0.5, 0.77, 0.999}) EXPECT_NEAR(minimumJerkPosition(minimumJerkTime(s)), s, 1e-10) << s;
}

namespace {

// The motion along `path` (s in [0, 1] -> point) timed by the minimum-jerk profile over
// `duration`, sampled every h seconds.
std::vector<Eigen::Vector3d> minimumJerkAlong(const std::function<Eigen::Vector3d(double)>& path, double duration,
                                              double h) {
  std::vector<Eigen::Vector3d> x;
  const int n = static_cast<int>(std::lround(duration / h));
  for (int k = 0; k <= n; ++k) x.push_back(path(minimumJerkPosition(static_cast<double>(k) / n)));
  return x;
}

}  // namespace

TEST(MinimumJerk, TheFilteredCostOfAReachIsNearTheProfilesOwn) {
  // 0.4 m in 0.8 s: 720 x 0.16 / 0.8^5 unfiltered; the low-pass takes a little off at the ends,
  // where the profile's jerk starts and stops at once.
  const double ideal = 720 * 0.16 / std::pow(0.8, 5);
  const double filtered = minimumJerkCost(0.4, 0.8, 0.005);
  EXPECT_LT(filtered, ideal);
  EXPECT_GT(filtered, 0.8 * ideal);
  EXPECT_NEAR(minimumJerkCost(0.4, 0.8, 0.001, 0.0), ideal, 0.02 * ideal);  // unfiltered, fine steps
  // The same reach in other directions, and with a little jitter, costs the same.
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, -2) / 3;
  std::vector<Eigen::Vector3d> x = minimumJerkAlong([&](double s) -> Eigen::Vector3d { return Eigen::Vector3d(0.1, 0, 0.8) + 0.4 * s * dir; }, 0.8, 0.005);
  EXPECT_NEAR(jerkCost(x, 0.005) / filtered, 1.0, 1e-6);
  for (std::size_t k = 0; k < x.size(); ++k) x[k].y() += 2e-5 * ((k * 7919) % 13 - 6.0) / 6.0;
  EXPECT_NEAR(jerkCost(x, 0.005) / filtered, 1.0, 0.1);
}

TEST(MinimumJerk, ACornerCostsMuchMoreThanAGentleArc) {
  const double T = 1.0, h = 0.005;
  // An arc that turns by 45 deg over 0.47 m (radius 0.6 m), and two legs of the same total
  // length at a right angle.
  const double L = 0.6 * M_PI / 4;
  const auto arc = minimumJerkAlong(
      [](double s) { return Eigen::Vector3d(0.6 * std::sin(s * M_PI / 4), 0.6 - 0.6 * std::cos(s * M_PI / 4), 0); }, T, h);
  const auto corner = minimumJerkAlong([&](double s) {
    const double d = s * L;
    return d < L / 2 ? Eigen::Vector3d(d, 0, 0) : Eigen::Vector3d(L / 2, d - L / 2, 0);
  }, T, h);
  const double ref = minimumJerkCost(L, T, h);
  EXPECT_GT(jerkCost(arc, h) / ref, 1.0);  // the turn adds ...
  EXPECT_LT(jerkCost(arc, h) / ref, 1.5);  // ... a little
  EXPECT_GT(jerkCost(corner, h) / ref, 20.0);
  EXPECT_EQ(jerkCost({Eigen::Vector3d::Ones()}, h), 0.0);  // one sample: no motion
}
