// A free hand's arm joints turning back at most once along its path (humanik/steady_arm.hpp,
// ArmIk::steadyJoints).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arm_paths.hpp"
#include "humanik/arm_ik.hpp"
#include "humanik/steady_arm.hpp"
#include "planner/core/joint_reversals.hpp"
#include "planner/core/random.hpp"
#include "test_util.hpp"

namespace {

using humanik::ArmAngles;
using armpaths::jointValues;
using armpaths::randomArm;
using armpaths::reversals;
using armpaths::seatedFigure;
using armpaths::trackedLine;

// Turning points of a sequence, without hysteresis (flat stretches do not turn).
int turns(const std::vector<double>& v) {
  int n = 0, sign = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double d = v[i] - v[i - 1];
    if (std::abs(d) < 1e-12) continue;
    const int s = d > 0 ? 1 : -1;
    if (sign != 0 && s != sign) ++n;
    sign = s;
  }
  return n;
}

double squaredError(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e += (a[i] - b[i]) * (a[i] - b[i]);
  return e;
}

// The least squared error of a sequence that rises then falls, or falls then rises, with its
// ends at v's and its inner values on a grid of `levels` steps over [lo, hi] (dynamic programming
// over value and phase): an independent answer to nearestOneTurn's, within the grid's rounding.
double gridOneTurnError(const std::vector<double>& v, double lo, double hi, int levels) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values;  // the grid, then the two ends' exact values
  for (int k = 0; k <= levels; ++k) values.push_back(lo + (hi - lo) * k / levels);
  values.push_back(v.front());
  values.push_back(v.back());
  const std::size_t n = values.size(), first = n - 2, last = n - 1;
  double best = inf;
  for (int shape : {1, -1}) {  // 1: rise then fall; -1: fall then rise
    // cost[phase][k]: the least error of the values so far ending at values[k], still in the
    // first phase (0) or past the turn (1).
    std::vector<std::vector<double>> cost(2, std::vector<double>(n, inf));
    cost[0][first] = 0.0;
    for (std::size_t i = 1; i < v.size(); ++i) {
      std::vector<std::vector<double>> next(2, std::vector<double>(n, inf));
      for (std::size_t k = 0; k < n; ++k) {
        if (i + 1 == v.size() ? k != last : k >= first) continue;  // inner values on the grid, the last exact
        const double here = (values[k] - v[i]) * (values[k] - v[i]);
        for (std::size_t j = 0; j < n; ++j) {
          const double step = shape * (values[k] - values[j]);
          if (step >= 0) next[0][k] = std::min(next[0][k], cost[0][j] + here);
          if (step <= 0) next[1][k] = std::min(next[1][k], std::min(cost[0][j], cost[1][j]) + here);
        }
      }
      cost = std::move(next);
    }
    best = std::min({best, cost[0][last], cost[1][last]});
  }
  return best;
}

}  // namespace

TEST(SteadyArm, NearestOneTurnKeepsWhatTurnsOnceAndFitsTheRest) {
  const std::vector<double> rising{0, 1, 2, 3}, out_and_back{0, 2, 3, 1}, flat{1, 1, 1};
  EXPECT_EQ(humanik::nearestOneTurn(rising), rising);
  EXPECT_EQ(humanik::nearestOneTurn(out_and_back), out_and_back);
  EXPECT_EQ(humanik::nearestOneTurn(flat), flat);
  // Up, down, up: the small dip is pooled away (rise, pause, rise), the ends stay.
  const std::vector<double> fit = humanik::nearestOneTurn({0, 2, 1.8, 3, 2});
  EXPECT_LE(turns(fit), 1);
  EXPECT_NEAR(fit.front(), 0, 1e-5);
  EXPECT_NEAR(fit.back(), 2, 1e-5);
  EXPECT_NEAR(fit[1], 1.9, 1e-5);
  EXPECT_NEAR(fit[2], 1.9, 1e-5);
}

// Values marked kept are passed through like the ends: up, down, up, down with the second peak
// kept, the first is pooled away instead (and without it kept, the second would be).
TEST(SteadyArm, NearestOneTurnPassesThroughTheKeptValues) {
  const std::vector<double> v{0, 3, 1, 2.5, 0};
  const std::vector<double> free = humanik::nearestOneTurn(v);
  EXPECT_LE(turns(free), 1);
  EXPECT_NEAR(free[1], 3, 1e-5);  // the higher peak stays, the dip and the lower peak pool
  std::vector<bool> kept(v.size(), false);
  kept[3] = true;
  const std::vector<double> fit = humanik::nearestOneTurn(v, kept);
  EXPECT_LE(turns(fit), 1);
  EXPECT_NEAR(fit[3], 2.5, 1e-5);
  EXPECT_NEAR(fit.front(), 0, 1e-5);
  EXPECT_NEAR(fit.back(), 0, 1e-5);
  EXPECT_LT(fit[1], 3 - 0.1);  // pooled down towards the kept peak
}

// Random sequences that turn often: the fit turns at most once, keeps the ends, and is as near
// as the best one-turn sequence a grid search finds (within the grid's rounding).
TEST(SteadyArm, NearestOneTurnIsTheLeastSquaresOneTurnSequence) {
  planner::Rng rng(testutil::seed(5));
  for (int t = 0; t < testutil::cases(40); ++t) {
    std::vector<double> v;
    for (int i = 0; i < 9; ++i) v.push_back(rng.uniform(-1.0, 1.0));
    const std::vector<double> fit = humanik::nearestOneTurn(v);
    ASSERT_EQ(fit.size(), v.size());
    EXPECT_LE(turns(fit), 1) << "trial " << t;
    EXPECT_NEAR(fit.front(), v.front(), 1e-5);
    EXPECT_NEAR(fit.back(), v.back(), 1e-5);
    constexpr int kLevels = 400;
    constexpr double kRounding = 1.0 / kLevels;  // half the grid step over [-1, 1]
    const double grid = gridOneTurnError(v, -1.0, 1.0, kLevels);
    const double e = squaredError(fit, v);
    EXPECT_LE(e, grid + 1e-6) << "trial " << t;
    // The fit rounded to the grid (rounding keeps its turns) is one of the grid's sequences.
    double slack = 0.0;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) slack += 2 * std::abs(fit[i] - v[i]) * kRounding + kRounding * kRounding;
    EXPECT_LE(grid, e + slack + 1e-9) << "trial " << t;
  }
}

// The nearest posture with the palm at a point: the palm is there, the joints within their
// limits, and no move along the constraint brings the joints nearer to the wanted ones (its
// gradient is normal to the constraint where no joint sits on a limit).
TEST(SteadyArm, NearestWithPalmIsNearestOnTheConstraint) {
  const auto model = seatedFigure();
  const humanik::ArmIk ik(model, "right_palm");
  const auto& chain = ik.chain();
  planner::Rng rng(testutil::seed(3));
  auto palmOf = [&](const ArmAngles& q) { return armpaths::palmOf(ik, q); };
  int inner = 0;
  for (int t = 0; t < testutil::cases(40); ++t) {
    const ArmAngles start = randomArm(chain, rng);
    const ArmAngles wanted = start + 0.3 * (randomArm(chain, rng) - start);
    const Eigen::Vector3d palm = palmOf(start);
    const auto q = humanik::nearestWithPalm(ik, palm, wanted, ArmAngles::Ones(), start);
    ASSERT_TRUE(q) << "trial " << t;
    EXPECT_LT((palmOf(*q) - palm).norm(), 1e-6);
    EXPECT_TRUE(chain.withinLimits(*q, 1e-12));
    EXPECT_LE((*q - wanted).norm(), (start - wanted).norm() + 1e-9);
    if (((*q - chain.lower).minCoeff() < 1e-6) || ((chain.upper - *q).minCoeff() < 1e-6)) continue;
    ++inner;
    Eigen::Matrix<double, 3, 7> J;
    for (int k = 0; k < 7; ++k) {
      ArmAngles a = *q, b = *q;
      a[k] += 1e-6, b[k] -= 1e-6;
      J.col(k) = (palmOf(a) - palmOf(b)) / 2e-6;
    }
    const ArmAngles g = *q - wanted;  // the gradient of half the squared distance
    const ArmAngles along = g - J.transpose() * (J * J.transpose()).ldlt().solve(J * g);
    EXPECT_LT(along.norm(), 1e-4 * std::max(1.0, g.norm())) << "trial " << t;
  }
  EXPECT_GT(inner, 5);
}

// Straight hand motions between random postures, tracked point by point: where a joint turns
// back more than once, the steadied path keeps the ends, the palm's path and the limits, takes
// small steps, and no joint turns back more than once.
TEST(SteadyArm, KeepsThePalmAndTheEndsAndTurnsEachJointBackAtMostOnce) {
  const auto model = seatedFigure();
  planner::Rng rng(testutil::seed(11));
  int unsteady = 0, steadied = 0;
  for (const char* frame : {"right_palm", "left_palm"}) {
    const humanik::ArmIk ik(model, frame);
    for (int t = 0; t < testutil::cases(60); ++t) {
      const auto path = trackedLine(ik, randomArm(ik.chain(), rng), randomArm(ik.chain(), rng), 60);
      if (path.empty()) continue;
      const auto s = humanik::steadyArm(ik, path);
      if (reversals(path) <= 1) {
        EXPECT_FALSE(s) << frame << " trial " << t;
        continue;
      }
      ++unsteady;
      if (!s) continue;
      ++steadied;
      armpaths::expectPalmsKept(ik, path, *s, 1e-6, std::string(frame) + " trial " + std::to_string(t));
      EXPECT_LE(reversals(*s), 1) << frame << " trial " << t;
      EXPECT_LE(armpaths::largestStep(*s), std::max(0.25, 2 * armpaths::largestStep(path))) << frame << " trial " << t;
    }
  }
  // Seed 11: 61 of the 120 paths turn a joint back more than once, and 44 of them are steadied
  // (the others: the IK's tracking itself jumps, up to 4 rad between postures, or no nearby way
  // settles).
  EXPECT_GT(unsteady, 10);
  EXPECT_GE(steadied, unsteady * 6 / 10);
}

// Postures marked kept stay exactly as they were (a carry kept as planned where the steadied one
// collides), and the rest still turn no joint back more than once.
TEST(SteadyArm, KeptPosturesStayAsTheyAre) {
  const auto model = seatedFigure();
  const humanik::ArmIk ik(model, "right_palm");
  planner::Rng rng(testutil::seed(11));
  int steadied = 0;
  for (int t = 0; t < testutil::cases(60) && steadied < 5; ++t) {
    const auto path = trackedLine(ik, randomArm(ik.chain(), rng), randomArm(ik.chain(), rng), 60);
    if (path.empty() || reversals(path) <= 1) continue;
    std::vector<bool> kept(path.size(), false);
    for (std::size_t i = path.size() - 20; i < path.size(); ++i) kept[i] = true;  // the last third, as near an end
    const auto s = humanik::steadyArm(ik, path, kept);
    if (!s) continue;
    ++steadied;
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (kept[i]) {
        EXPECT_EQ((*s)[i], path[i]) << "trial " << t << " posture " << i;
      }
    }
    armpaths::expectPalmsKept(ik, path, *s, 1e-6, "trial " + std::to_string(t));
    EXPECT_LE(reversals(*s), 1) << "trial " << t;
    // The path meets the kept postures without a jump: its step onto the first is no longer than
    // the planned path's longest.
    const std::size_t first = path.size() - 20;
    EXPECT_LE(((*s)[first] - (*s)[first - 1]).cwiseAbs().maxCoeff(), armpaths::largestStep(path)) << "trial " << t;
  }
  EXPECT_GE(steadied, 3);
}

// Through the solver, only the arm's seven joints change (the body's and the fingers' stay).
TEST(SteadyArm, TheSolverChangesTheArmsJointsOnly) {
  const auto model = seatedFigure();
  const humanik::ArmIk ik(model, "left_palm");
  planner::Rng rng(testutil::seed(13));
  const int changed =
      armpaths::resolvedInTheArmOnly(ik, rng, [&](std::vector<Eigen::VectorXd>& p) { return ik.steadyJoints(p, {}); });
  EXPECT_GT(changed, 3);
}
