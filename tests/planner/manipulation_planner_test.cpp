// The ManipulationPlanner interface over the 2D planner: the same path as plan(), statuses in
// the common terms, a time limit and a cancel that stop the search.
#include "planner/core/manipulation_planner.hpp"

#include <gtest/gtest.h>

#include "planner/plan2d/plan2d.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

const plan2d::PlanarScene& scene(const char* name) {
  static std::map<std::string, plan2d::PlanarScene> scenes;
  auto it = scenes.find(name);
  if (it == scenes.end())
    it =
        scenes.emplace(name, plan2d::loadPlanarScene(testutil::sourcePath(std::string("assets/scenes/") + name))).first;
  return it->second;
}

}  // namespace

TEST(ManipulationPlanner, Plan2dSolvesAsPlanDoes) {
  plan2d::Plan2dPlanner planner(scene("scara_2d.yaml"));
  EXPECT_EQ(planner.name(), "plan2d");
  const PlanResult r = planner.solve();
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.status, PlanStatus::Solved);
  EXPECT_TRUE(r.reason.empty());
  EXPECT_EQ(toJson(r.path), toJson(plan2d::plan(scene("scara_2d.yaml")).path));
  EXPECT_EQ(r.stats.at("transfer_paths"), planner.details().transfers);
  EXPECT_GT(r.stats.at("search_seconds"), 0.0);
  // A second solve reuses the arm grid and gives the same path.
  EXPECT_EQ(toJson(planner.solve().path), toJson(r.path));
}

TEST(ManipulationPlanner, NoPathAndInvalidProblemsSayWhy) {
  plan2d::Plan2dPlanner blocked(scene("scara_2d_blocked.yaml"));
  const PlanResult r = blocked.solve();
  EXPECT_EQ(r.status, PlanStatus::NoPath);
  EXPECT_NE(r.reason.find("BFP* explored all 159896 object configurations"), std::string::npos) << r.reason;
  EXPECT_EQ(plan2d::planStatusOf(plan2d::Plan2dStatus::StartArmsBlocked), PlanStatus::InvalidProblem);
  EXPECT_EQ(plan2d::planStatusOf(plan2d::Plan2dStatus::DifferentComponents), PlanStatus::NoPath);
  EXPECT_STREQ(toString(PlanStatus::TimedOut), "timed out");
}

TEST(ManipulationPlanner, ATimeLimitAndACancelStopTheSearch) {
  plan2d::Plan2dPlanner planner(scene("scara_2d_blocked.yaml"));
  const PlanResult late = planner.solve(Termination::after(0.0));
  EXPECT_EQ(late.status, PlanStatus::TimedOut);
  EXPECT_FALSE(late.ok());
  // Cancelled at the search's first check (8192 expansions): the blocked scene needs 159896.
  int checks = 0;
  Termination cancel;
  cancel.orWhen([&] { return ++checks > 1; });
  const PlanResult r = planner.solve(cancel);
  EXPECT_EQ(r.status, PlanStatus::Cancelled);
  EXPECT_EQ(planner.details().status, plan2d::Plan2dStatus::Stopped);
  EXPECT_EQ(planner.details().expanded, 8192u);
  EXPECT_NE(r.reason.find("stopped before an answer, after 8192 object configurations"), std::string::npos) << r.reason;
  EXPECT_FALSE(Termination().stop());
  EXPECT_FALSE(Termination::after(3600).stop());
}
