// The elbow's swivel chosen along a whole path (humanik/swivel_path.hpp, ArmIk::smoothRedundancy).

#include <gtest/gtest.h>

#include <cmath>

#include "arm_paths.hpp"
#include "humanik/arm_ik.hpp"
#include "humanik/swivel_path.hpp"
#include "planner/core/random.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "test_util.hpp"

namespace {

using humanik::ArmAngles;
using armpaths::largestStep;
using armpaths::randomArm;
using armpaths::reversals;
using armpaths::seatedFigure;
using armpaths::trackedLine;

}  // namespace

// Straight hand motions between random postures, tracked point by point, lurch where a limit
// starts or stops binding. Chosen along the whole path the swivel keeps the hands' poses exact,
// the ends and the joint limits, and the joints step less and turn back no more often.
TEST(SwivelPath, KeepsTheHandsAndTheEndsAndStepsLessThanTracking) {
  const auto model = seatedFigure();
  planner::Rng rng(testutil::seed(17));
  int smoothed = 0, lurches = 0, lurches_left = 0, turned = 0, turned_after = 0;
  for (const char* frame : {"right_palm", "left_palm"}) {
    const humanik::ArmIk ik(model, frame);
    for (int t = 0; t < testutil::cases(60); ++t) {
      const auto path = trackedLine(ik, randomArm(ik.chain(), rng), randomArm(ik.chain(), rng), 80);
      if (path.empty()) continue;
      std::vector<Eigen::Isometry3d> X_SH;
      for (const auto& q : path) X_SH.push_back(ik.chain().handPose(q));
      const auto s = humanik::smoothSwivelPath(ik, X_SH, path);
      if (!s) continue;
      ++smoothed;
      ASSERT_EQ(s->size(), path.size());
      EXPECT_EQ(s->front(), path.front());
      EXPECT_EQ(s->back(), path.back());
      for (std::size_t i = 0; i < path.size(); ++i) {
        const Eigen::Isometry3d X = ik.chain().handPose((*s)[i]);
        EXPECT_LT((X.translation() - X_SH[i].translation()).norm(), 1e-9) << frame << " trial " << t << " at " << i;
        EXPECT_LT(Eigen::AngleAxisd(X.linear().transpose() * X_SH[i].linear()).angle(), 1e-9);
        EXPECT_TRUE(ik.chain().withinLimits((*s)[i], 1e-9));
      }
      const bool lurch = largestStep(path) > 6.0 * M_PI / 180;
      lurches += lurch ? 1 : 0;
      lurches_left += lurch && largestStep(*s) > 6.0 * M_PI / 180 ? 1 : 0;
      turned += reversals(path);
      turned_after += reversals(*s);
    }
  }
  // Seed 17: 69 paths smoothed, 66 lurches of over 6 degrees in a step (22 left), 212 joint
  // reversals (169 left).
  EXPECT_GT(smoothed, 20);
  EXPECT_GT(lurches, 20);
  EXPECT_LT(lurches_left, lurches / 2);
  EXPECT_LT(turned_after, turned);
}

// Through the planner's interface: a figure's arm path changes only in that arm's seven joints,
// and a path it does not change is left exactly as it was.
TEST(SwivelPath, SmoothRedundancyChangesOnlyTheArmsJoints) {
  const humanik::ArmIk ik(seatedFigure(), "right_palm");
  planner::Rng rng(testutil::seed(5));
  EXPECT_GT(armpaths::resolvedInTheArmOnly(ik, rng, [&](std::vector<Eigen::VectorXd>& path) { return ik.smoothRedundancy(path); }), 3);
}

// Reversals are counted with hysteresis: a wiggle smaller than kReversal, or a small step back
// after a long run, is no reversal.
TEST(HumanMotion, JointReversalsIgnoreJitter) {
  const double d = planner::kReversal;
  EXPECT_EQ(planner::jointReversals({}), 0);
  EXPECT_EQ(planner::jointReversals({0, 1, 2, 3}), 0);
  EXPECT_EQ(planner::jointReversals({0, 1, 1 - 0.5 * d, 2}), 0);        // a small step back
  EXPECT_EQ(planner::jointReversals({0, 1, 1 - 2 * d, 2}), 2);          // a real one, and back
  EXPECT_EQ(planner::jointReversals({0, 0.6 * d, 0.1 * d, 0.7 * d}), 0);  // jitter about a point
  EXPECT_EQ(planner::jointReversals({0, 1, 0}), 1);
  EXPECT_EQ(planner::jointReversals({0, -1, 0.5, -0.5}), 2);
}
