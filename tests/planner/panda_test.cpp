// A Franka Emika Panda (assets/robots/panda.urdf, scripts/make_panda.py): seven joints, no closed
// form, a mimic finger. Its forward kinematics against Franka's published modified
// Denavit-Hartenberg table (an independent answer to the URDF's joint origins), its numeric IK,
// and whole plans of the redundant arm: a small box turned a quarter turn on an open table, and
// lifted over a low wall, on every seed.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/core/random.hpp"
#include "planner/ik/ik_solver.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/validate/validator.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;
using namespace planner::plan3d;

namespace {

constexpr char kTcp[] = "panda_hand_tcp";

// One row of Craig's convention: Rx(alpha) Tx(a) Rz(theta) Tz(d).
Eigen::Isometry3d craig(double a, double d, double alpha, double theta) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  X.translate(Eigen::Vector3d(a, 0, 0));
  X.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(0, 0, d));
  return X;
}

// The hand's tool centre point from Franka's table (a, d, alpha per joint; the flange 0.107 m
// beyond joint 7, the hand turned -45 deg on it, the TCP 0.1034 m out).
Eigen::Isometry3d frankaTcp(const Eigen::VectorXd& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) X = X * craig(a[i], d[i], alpha[i], q[i]);
  X = X * craig(0, 0.107, 0, 0);
  X.rotate(Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(0, 0, 0.1034));
  return X;
}

using testutil::poseDistance;

PlanResult plan(const std::shared_ptr<Plan3dProblem>& problem, std::uint64_t seed) {
  Plan3dOptions options;
  options.seed = seed;
  return Plan3dPlanner(problem, options).solve(Termination::after(60));
}

// The panda_box scene with a wall 12 cm tall standing across the way, halfway.
std::string withWall() {
  return testutil::replaced(testutil::shippedScene("panda_box"), "\ninitial:",
                            "  - name: wall\n    shapes:\n"
                            "      - {box: [0.40, 0.03, 0.12], xyz: [0.50, 0, 0.06], color: [0.45, 0.47, 0.52]}\n"
                            "\ninitial:");
}

// Plans `text` on seeds 1-5; each must plan and validate. The object's highest centre over all.
double plansOnEverySeed(const std::string& text) {
  auto problem = std::make_shared<Plan3dProblem>(testutil::plan3dProblem(text));
  double highest = -1e9;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlanResult r = plan(problem, seed);
    EXPECT_TRUE(r.ok()) << "seed " << seed << ": " << r.reason;
    if (!r.ok()) continue;
    const ValidationReport v = validatePath(*problem->cell, r.path);
    EXPECT_TRUE(v.ok()) << "seed " << seed << ": " << (v.problems.empty() ? "" : v.problems.front().message);
    for (const auto& s : r.path.segments)
      for (const auto& c : s.configs) highest = std::max(highest, c.object.translation().z());
  }
  return highest;
}

}  // namespace

TEST(Panda, ForwardKinematicsMatchesFrankasDenavitHartenbergTable) {
  const auto model = testutil::robot("panda");
  ASSERT_EQ(model->nq(), 8);  // seven arm joints and the finger pair (one degree of freedom)
  KinematicData data(*model);
  const int tcp = model->linkIndex(kTcp);
  Eigen::VectorXd ready(8);
  ready << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4, 0.04;
  EXPECT_TRUE(model->withinLimits(ready));
  EXPECT_LT(poseDistance(linkPose(*model, data, ready, tcp), frankaTcp(ready)), 1e-12);
  // In the ready pose the hand points straight down in front of the base.
  const Eigen::Isometry3d X = linkPose(*model, data, ready, tcp);
  EXPECT_NEAR(X.translation().y(), 0.0, 1e-12);
  EXPECT_GT(X.translation().x(), 0.25);
  EXPECT_NEAR(X.linear().col(2).z(), -1.0, 1e-12);
  Rng rng(testutil::seed(5));
  for (int t = 0; t < testutil::cases(50); ++t) {
    const Eigen::VectorXd q = sampleConfiguration(*model, rng, 0.0);
    EXPECT_LT(poseDistance(linkPose(*model, data, q, tcp), frankaTcp(q)), 1e-12) << q.transpose();
  }
}

// No closed form fits seven joints: `auto` picks the numeric solver, which reaches random
// reachable targets within the joint limits and leaves the fingers as they are.
TEST(Panda, NumericIkReachesRandomTargetsOfTheRedundantArm) {
  const auto model = testutil::robot("panda");
  const auto solver = makeIkSolver("auto", model, kTcp);
  ASSERT_EQ(solver->method(), "numeric");
  KinematicData data(*model);
  Rng rng(testutil::seed(11));
  int solved = 0;
  const int trials = testutil::cases(40);
  for (int t = 0; t < trials; ++t) {
    const Eigen::VectorXd q_true = sampleConfiguration(*model, rng, 0.05);
    const Eigen::Isometry3d target = linkPose(*model, data, q_true, solver->frame());
    for (int b = 0; b < solver->numBranches(); ++b) {
      const IkResult r = solver->solve(target, b);
      if (!r.ok()) continue;
      EXPECT_LT(poseDistance(linkPose(*model, data, r.q, solver->frame()), target), 1e-9) << "trial " << t;
      EXPECT_TRUE(model->withinLimits(r.q, 1e-12)) << r.q.transpose();
      ++solved;
      break;
    }
  }
  EXPECT_GE(solved, trials * 9 / 10);
}

// The issue's case: the same box turned a quarter turn at its goal failed on every seed with "a
// transfer motion collides between its configurations" (on Franka's own model).
TEST(PandaEndToEnd, TurnsASmallBoxAQuarterTurnOnEverySeed) {
  plansOnEverySeed(testutil::shippedScene("panda_box"));
}

// Over a low wall. Before the object's shortcuts were swept (Transfers::carriedAlong), seed 2
// shortcut the box over the wall's edge between two free samples and failed the fine check of
// the motion on every attempt.
TEST(PandaEndToEnd, LiftsTheBoxOverALowWallOnEverySeed) {
  const double highest = plansOnEverySeed(withWall());
  EXPECT_GT(highest, 0.12 + 0.03);  // the box's centre above the wall's top by its half height
}

// Tracked along a long path (the hand 60 cm across the table, turning 4.5 rad, 258 deg, about
// the vertical as it goes), the redundant arm's answers follow one another: no joint steps more
// than 0.1 rad between targets 1 cm and 4.3 deg apart, each reaches its target, none leaves the
// limits. Joint 7 alone turns 332 deg, from 45 deg in the ready pose 121 deg this way: without the
// self-motion away from the limits (NumericIk::track), joint 7 ran into its limit and the answer
// jumped by 2.2 rad (at 4 rad of turn it still followed).
TEST(Panda, TrackingAlongALongTurnFollowsWithoutJumps) {
  constexpr double kTurn = 4.5;
  const auto model = testutil::robot("panda");
  const auto solver = makeIkSolver("auto", model, kTcp);
  KinematicData data(*model);
  Eigen::VectorXd q(8);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4, 0.04;
  const int steps = 60;
  double largest = 0;
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = Eigen::Vector3d(0.5, -0.3 + 0.6 * t, 0.15);
    target.linear() = (Eigen::AngleAxisd(kTurn * t, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    const IkResult r = solver->track(target, q);
    ASSERT_TRUE(r.ok()) << "step " << k << ": " << r.reason;
    EXPECT_LT(poseDistance(linkPose(*model, data, r.q, solver->frame()), target), 1e-9) << "step " << k;
    EXPECT_TRUE(model->withinLimits(r.q, 1e-12)) << "step " << k;
    if (k > 0) largest = std::max(largest, (r.q - q).cwiseAbs().maxCoeff());
    q = r.q;
  }
  EXPECT_LT(largest, 0.1);
}
