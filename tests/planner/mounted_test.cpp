// A mounted object (a wheel on its axle, thesis figure 4.5): the scene reader's `mounted:` and the
// goal's `turned:`, the 3D planner turning it one and a quarter turns with regrasps while the
// axle holds it, and the validator's checks that it only turns about its axis and as far as the
// goal says.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/plan3d/plan3d.hpp"
#include "planner/validate/validator.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

const std::string kWheel = "assets/scenes/general6r_wheel.yaml";

std::string wheelText() {
  return testutil::shippedScene("general6r_wheel");
}

using testutil::hasProblem;
using testutil::replaced;

}  // namespace

TEST(Mounted, TheWheelTurnsAboutItsAxleAndItsGoalFollowsFromTheTurn) {
  const auto cell = loadScene(testutil::sourcePath(kWheel));
  const Mount& mount = cell->object.mount;
  ASSERT_TRUE(mount.mounted());
  EXPECT_EQ(mount.on, "axle");
  EXPECT_EQ(mount.axis, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(cell->goal.turned, 450 * M_PI / 180, 1e-12);
  EXPECT_EQ(cell->initial.resting_on, "axle");
  EXPECT_EQ(cell->goal.resting_on, "axle");
  // The goal pose: a quarter turn on from the start (one and a quarter turns).
  const auto turn = mount.turnBetween(cell->initial.config.object, cell->goal.config.object);
  ASSERT_TRUE(turn.has_value());
  EXPECT_NEAR(*turn, M_PI / 2, 1e-9);
  EXPECT_FALSE(mount.turnBetween(cell->initial.config.object,
                                 cell->initial.config.object * Eigen::Translation3d(0.01, 0, 0)));
}

TEST(Mounted, BadMountsAndTurnsNameTheFileLineAndValue) {
  const std::string text = wheelText();
  EXPECT_TRUE(hasProblem(replaced(text, "mounted: {on: axle,", "mounted: {on: shaft,"),
                         "error: object mounted: no obstacle 'shaft' (obstacles: axle, floor)"));
  EXPECT_TRUE(hasProblem(replaced(text, "axis: [0, 0, 1]}", "axis: [0, 0, 0]}"),
                         "error: object mounted axis: must not be zero"));
  // A goal pose that is not the start turned about the axis, or not turned by `turned`.
  EXPECT_TRUE(hasProblem(replaced(text, "  turned: 450", "  object: {xyz: [0, -0.1, 0.8], rpy: [90, 0, 0]}"),
                         "error: goal: the mounted object only turns about its axis, and its goal pose"));
  EXPECT_TRUE(hasProblem(replaced(text, "  turned: 450", "  turned: 450\n  object: {xyz: [0, -0.15, 0.8], rpy: [90, 0, 0]}"),
                         "error: goal: the object turned by 450 deg is at"));
  // `turned` belongs to mounted objects only.
  std::string loose = replaced(text, "  mounted: {on: axle, axis: [0, 0, 1]}\n", "");
  loose = replaced(loose, "  turned: 450", "  object: {xyz: [0, -0.15, 0.8], rpy: [90, 0, 0]}\n  turned: 450");
  EXPECT_TRUE(hasProblem(loose, "error: goal turned: only a mounted object's goal says how far it turns"));
}

TEST(Mounted, ThreeArmsTurnTheWheelOneAndAQuarterTurnsRegraspingWhileTheAxleHoldsIt) {
  auto problem = std::make_shared<plan3d::Plan3dProblem>(plan3d::loadPlan3dProblem(testutil::sourcePath(kWheel)));
  plan3d::Plan3dOptions options;
  options.seed = 1;
  const PlanResult r = plan3d::Plan3dPlanner(problem, options).solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  const Workcell& cell = *problem->cell;
  const ValidationReport v = validatePath(cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  // All three arms turn it (every transfer has three working), so every change of grasp on the
  // way has fewer holding it: the axle holds it meanwhile.
  EXPECT_GE(r.path.transferCount(), 2);
  bool fewer = false;
  for (const auto& s : r.path.segments) {
    if (s.kind == PathSegment::Kind::Transfer) {
      EXPECT_EQ(s.grasps.size(), 3u);
    }
    if (s.kind == PathSegment::Kind::Transit && &s != &r.path.segments.front() && &s != &r.path.segments.back())
      fewer = fewer || s.holding.size() < 3;
  }
  EXPECT_TRUE(fewer);
  // The same path against a goal of a quarter turn only: the validator sees it turn 450 deg.
  Workcell quarter = cell;
  quarter.goal.turned = M_PI / 2;
  const ValidationReport q = validatePath(quarter, r.path);
  ASSERT_FALSE(q.ok());
  EXPECT_EQ(q.problems.front().kind, ValidationProblem::Kind::Endpoints);
  EXPECT_NE(q.problems.front().message.find("the object turns by 450 deg in all; the goal says 90 deg"),
            std::string::npos)
      << q.problems.front().message;
  // A wheel pushed off its axle in the middle of a transfer.
  ManipulationPath off = r.path;
  for (auto& s : off.segments)
    if (s.kind == PathSegment::Kind::Transfer) {
      s.configs[s.configs.size() / 2].object.translation().x() += 0.02;
      break;
    }
  const ValidationReport o = validatePath(cell, off);
  ASSERT_FALSE(o.ok());
  bool left = false;
  for (const auto& p : o.problems) left = left || p.message.find("the object leaves its mount 'axle'") != std::string::npos;
  EXPECT_TRUE(left);
}
