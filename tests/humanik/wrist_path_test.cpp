// A free hand's wrist turning steadily along its path (humanik/wrist_path.hpp, ArmIk::steadyTurns).

#include <gtest/gtest.h>

#include <cmath>

#include "arm_paths.hpp"
#include "humanik/arm_ik.hpp"
#include "humanik/wrist_path.hpp"
#include "planner/core/random.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "test_util.hpp"

namespace {

using humanik::ArmAngles;
using armpaths::jointValues;
using armpaths::randomArm;
using armpaths::seatedFigure;
using armpaths::trackedLine;

constexpr double kTolerance = 0.5 * M_PI / 180;

int wristReversals(const std::vector<ArmAngles>& path) {
  int n = 0;
  for (int k = humanik::kFirstWristJoint; k < 7; ++k) n += planner::jointReversals(jointValues(path, k));
  return n;
}

}  // namespace

TEST(WristPath, SteadyAllowsStepsBackWithinTheTolerance) {
  EXPECT_TRUE(humanik::steady({0.0, 1.0, 2.0, 3.0}, 0.1));
  EXPECT_TRUE(humanik::steady({3.0, 2.0, 2.05, 1.0}, 0.1));  // a step back of 0.05
  EXPECT_FALSE(humanik::steady({0.0, 2.0, 1.5, 3.0}, 0.1));
  EXPECT_TRUE(humanik::steady({0.0, 2.0, 1.5, 3.0}, 0.6));
  EXPECT_FALSE(humanik::steady({0.0, 1.0, 0.0}, 0.1));  // out and back
  EXPECT_TRUE(humanik::steady({0.0, 0.05, 0.0}, 0.1));
}

// Straight hand motions between random postures, tracked point by point: where a wrist joint
// turns back, the steady wrist keeps the ends, the palm's path, the elbow's swivel (within 10
// deg) and the limits, and every wrist joint goes one way.
TEST(WristPath, KeepsThePalmAndTheEndsAndTurnsTheWristOneWay) {
  const auto model = seatedFigure();
  planner::Rng rng(testutil::seed(11));
  int changed = 0, reversals = 0, reversals_after = 0;
  for (const char* frame : {"right_palm", "left_palm"}) {
    const humanik::ArmIk ik(model, frame);
    for (int t = 0; t < testutil::cases(60); ++t) {
      const auto path = trackedLine(ik, randomArm(ik.chain(), rng), randomArm(ik.chain(), rng), 60);
      if (path.empty()) continue;
      const auto s = humanik::steadyWrist(ik, path, kTolerance);
      if (!s) continue;
      ++changed;
      armpaths::expectPalmsKept(ik, path, *s, 1e-9, std::string(frame) + " trial " + std::to_string(t));
      for (std::size_t i = 0; i < path.size(); ++i)
        EXPECT_LE(std::abs(planner::wrapAngle(ik.swivelOf((*s)[i]) - ik.swivelOf(path[i]))), 10.0 * M_PI / 180 + 1e-9);
      for (int k = humanik::kFirstWristJoint; k < 7; ++k)
        EXPECT_TRUE(humanik::steady(jointValues(*s, k), kTolerance)) << frame << " trial " << t << " joint " << k;
      reversals += wristReversals(path);
      reversals_after += wristReversals(*s);
    }
  }
  // Seed 11: 35 paths changed, 201 wrist reversals before, none after.
  EXPECT_GT(changed, 10);
  EXPECT_EQ(reversals_after, 0);
  EXPECT_GT(reversals, changed);
}

// A hand that stays where it is relative to the shoulder (a hand at rest, its wrist jittering by
// a fraction of a degree) is left alone, and so is a path whose wrist already goes one way.
TEST(WristPath, LeavesAHandAtRestAndASteadyWristAlone) {
  const auto model = seatedFigure();
  const humanik::ArmIk ik(model, "right_palm");
  planner::Rng rng(testutil::seed(2));
  const ArmAngles q0 = randomArm(ik.chain(), rng);
  std::vector<ArmAngles> jitter;
  for (int i = 0; i < 10; ++i) {
    ArmAngles q = q0;
    q[5] += (i % 2 ? 1 : -1) * 0.01;
    jitter.push_back(q);
  }
  EXPECT_FALSE(humanik::steadyWrist(ik, jitter, 0.1 * kTolerance));
  std::vector<ArmAngles> line;
  const ArmAngles q1 = randomArm(ik.chain(), rng);
  for (int i = 0; i <= 10; ++i) line.push_back(q0 + (q1 - q0) * (i / 10.0));
  EXPECT_FALSE(humanik::steadyWrist(ik, line, kTolerance));
}

// Through the planner's interface: only the arm's seven joints change.
TEST(WristPath, SteadyTurnsChangesOnlyTheArmsJoints) {
  const humanik::ArmIk ik(seatedFigure(), "left_palm");
  planner::Rng rng(testutil::seed(8));
  EXPECT_GT(armpaths::resolvedInTheArmOnly(ik, rng, [&](std::vector<Eigen::VectorXd>& path) { return ik.steadyTurns(path); }), 3);
}
