// The transit planner's fine check with the seated figure: certified where it can be, sampled
// where not, the same answer as the samples alone.

#include <gtest/gtest.h>

#include <algorithm>

#include "humanik/figure.hpp"
#include "planner/collision/body_checker.hpp"
#include "planner/core/random.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/plan3d/transit.hpp"
#include "planner/scene/scene_io.hpp"
#include "test_util.hpp"

using namespace planner;
using namespace planner::plan3d;

// fineFree answers as the samples at the fine step do (it certifies what it can and samples
// the rest): a figure's arm drawn at random within its limits and moved up to 0.4 rad a joint,
// some motions blocked by the table or the body, most certified.
TEST(TransitPlanner, FineFreeAnswersAsTheFineSamples) {
  const SceneDocument doc = readSceneDocument(testutil::sourcePath("assets/scenes/human_hand_over.yaml"));
  const Plan3dProblem p = loadPlan3dProblem(doc, loadSceneDocument(doc, humanik::makeIkSolver));
  const Workcell& cell = *p.cell;
  BodyChecker checker(cell.buildCollisionWorld());
  TransitPlanner transit(p, checker);
  Rng rng(testutil::seed(9));
  int free = 0, blocked = 0;
  for (int k = 0, tries = 0; k < testutil::cases(40) && tries < 5000; ++tries) {
    // A free configuration of a figure's arm drawn within its limits, and a motion from it.
    const Manipulator& m = cell.manipulators[static_cast<std::size_t>(tries) % cell.manipulators.size()];
    const auto arm = static_cast<std::size_t>(m.arm);
    if (!cell.arms[arm].posture) continue;
    const KinematicModel& model = *cell.arms[arm].model;
    SystemConfig a = cell.initial.config, b = a;
    for (int i : m.joints) {
      const JointLimits& l = model.jointOfQ(i).limits;
      a.arms[arm][i] = rng.uniform(l.lower, l.upper);
      b.arms[arm][i] = std::clamp(a.arms[arm][i] + rng.uniform(-0.4, 0.4), l.lower, l.upper);
    }
    const TransitTask task = transitTaskBetween(cell, a, b);
    if (task.moving.empty()) continue;
    transit.bind(task);
    const Eigen::VectorXd x = transit.stacked(a.arms), y = transit.stacked(b.arms);
    if (!transit.free(x)) continue;
    const bool sampled = transit.innerFree(x, y, TransitPlanner::kFineStep);
    EXPECT_EQ(transit.fineFree(x, y), sampled) << "motion " << k;
    free += sampled;
    blocked += !sampled;
    ++k;
  }
  EXPECT_GT(free, 5);
  EXPECT_GT(blocked, 0);
  // Each innerFree call counts one edge check: the test's own, and fineFree's where it samples.
  const auto own = static_cast<std::size_t>(free + blocked);
  EXPECT_LT(transit.stats().edge_checks - own, own / 2) << "most motions certified without samples";
}
