// Goals anywhere within an area (docs/formats.md "initial and goal", `place:`): the goal test
// (Workcell::nearestGoal), the potential and the validator share one definition; a goal area
// read from a scene; its errors; the mug set down anywhere in a part of the table (planning:
// EndToEnd, Release only).
#include <gtest/gtest.h>

#include "humanik/figure.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/plan3d/potential.hpp"
#include "planner/scene/places.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/validate/validator.hpp"
#include "test_util.hpp"

namespace {

const char* kScene = "tests/data/scenes/human_mug.yaml";
const char* kGoal =
    "goal:\n  object: {xyz: [0.55, 0.0, 0.72], rpy: [0, 0, 90]}\n  resting_on: table\n"
    "  yaw: free       # \"to the middle of the table\": set down turned any way\n";

// The mug scene with place table.middle (16 x 20 cm about (0.58, 0.05)) and `goal` for its goal.
std::string withGoal(const std::string& goal) {
  std::string text = testutil::slurp(testutil::sourcePath(kScene));
  const auto at = text.find(kGoal);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, std::string(kGoal).size(), goal);
  const auto initial = text.find("initial:\n");
  return text.substr(0, initial) + "places:\n  - {name: table.middle, on: table, xyz: [0.58, 0.05], size: [0.16, 0.20]}\n\n" +
         text.substr(initial);
}

planner::SceneDocument document(const std::string& text) {
  return planner::parseSceneDocument(text, "mug.yaml", testutil::sourcePath("tests/data/scenes"));
}

planner::SceneRead read(const std::string& text) { return planner::readWorkcell(document(text), humanik::makeIkSolver); }

std::string problems(const std::string& text) {
  std::string out;
  for (const auto& p : read(text).problems) out += p.toString() + "\n";
  return out;
}

Eigen::Isometry3d at(double x, double y, double yaw_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, 0.72);
  return X;
}

}  // namespace

TEST(GoalArea, AGoalAnywhereInAPlace) {
  const auto r = read(withGoal("goal:\n  place: table.middle\n"));
  ASSERT_TRUE(r.ok()) << problems(withGoal("goal:\n  place: table.middle\n"));
  const planner::Workcell& cell = *r.workcell;
  ASSERT_TRUE(cell.goal.area);
  EXPECT_EQ(cell.goal.area->place, "table.middle");
  EXPECT_EQ(cell.goal.resting_on, "table");
  EXPECT_TRUE(cell.goal.free_yaw);  // the place leaves the yaw free
  // Its pose stands at the area's centre, on the table.
  EXPECT_TRUE(cell.goal.config.object.translation().isApprox(Eigen::Vector3d(0.58, 0.05, 0.72), 1e-9));
  // Anywhere inside, turned any way: at the goal; outside, the nearest goal is on the edge.
  EXPECT_TRUE(cell.atGoalPose(at(0.52, -0.04, 33), 1e-9));
  EXPECT_TRUE(cell.atGoalPose(at(0.66, 0.15, -120), 1e-9));
  EXPECT_FALSE(cell.atGoalPose(at(0.70, 0.05, 0), 1e-3));
  const Eigen::Isometry3d edge = cell.nearestGoal(at(0.70, 0.30, 10));
  EXPECT_TRUE(edge.translation().isApprox(Eigen::Vector3d(0.66, 0.15, 0.72), 1e-9)) << edge.translation().transpose();
  // Lifted above it: not at the goal (the area is on the face).
  Eigen::Isometry3d lifted = at(0.58, 0.05, 0);
  lifted.translation().z() += 0.05;
  EXPECT_FALSE(cell.atGoalPose(lifted, 1e-3));
  // `yaw: fixed` keeps the placement's yaw.
  const auto fixed = read(withGoal("goal:\n  place: table.middle\n  yaw: fixed\n"));
  ASSERT_TRUE(fixed.ok());
  EXPECT_FALSE(fixed.workcell->goal.free_yaw);
  EXPECT_TRUE(fixed.workcell->atGoalPose(at(0.52, 0.0, 0), 1e-9));
  EXPECT_FALSE(fixed.workcell->atGoalPose(at(0.52, 0.0, 30), 1e-3));
}

TEST(GoalArea, AnExactSpotInAPlace) {
  const auto r = read(withGoal("goal:\n  place: table.middle\n  at: [0.05, -0.08]\n"));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.workcell->goal.area);
  EXPECT_TRUE(r.workcell->goal.config.object.translation().isApprox(Eigen::Vector3d(0.63, -0.03, 0.72), 1e-9));
  EXPECT_FALSE(r.workcell->atGoalPose(at(0.58, 0.05, 0), 1e-3));
  // From code: the same place, anywhere in it.
  planner::TaskState goal;
  const auto place = planner::findPlace(*r.workcell, "table.middle");
  ASSERT_TRUE(place);
  EXPECT_EQ(planner::restOn(*r.workcell, *place, std::nullopt, goal), "");
  EXPECT_TRUE(goal.area);
  EXPECT_NE(planner::restOn(*r.workcell, *planner::findPlace(*r.workcell, "person.eyes"), std::nullopt, goal)
                .find("is a frame, not an area"),
            std::string::npos);
}

TEST(GoalArea, BadPlacesInStatesSayWhereAndWhat) {
  const std::string unknown = problems(withGoal("goal:\n  place: table.midle\n"));
  EXPECT_NE(unknown.find("mug.yaml:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("goal: no place 'table.midle' (did you mean 'table.middle'?)"), std::string::npos) << unknown;
  const std::string outside = problems(withGoal("goal:\n  place: table.middle\n  at: [0.3, 0]\n"));
  EXPECT_NE(outside.find("goal: the offset [0.3, 0] lies outside place 'table.middle' (0.16 x 0.2 m)"), std::string::npos)
      << outside;
  const std::string frame = problems(withGoal("goal:\n  place: person.eyes\n"));
  EXPECT_NE(frame.find("goal: place 'person.eyes' is a frame, not an area of a top face"), std::string::npos) << frame;
  const std::string both = problems(withGoal("goal:\n  place: table.middle\n  object: {xyz: [0.55, 0, 0.72]}\n"));
  EXPECT_NE(both.find("goal: `place` says where the object rests; give no `object`"), std::string::npos) << both;
  const std::string stray = problems(withGoal("goal:\n  object: {xyz: [0.55, 0, 0.72]}\n  at: [0, 0]\n"));
  EXPECT_NE(stray.find("goal at: an offset in a place; give the `place` too"), std::string::npos) << stray;
  std::string text = withGoal(kGoal);
  text.replace(text.find("initial:\n  object: {xyz: [0.50, -0.25, 0.72], rpy: [0, 0, 90]}\n  resting_on: table\n"),
               std::string("initial:\n  object: {xyz: [0.50, -0.25, 0.72], rpy: [0, 0, 90]}\n  resting_on: table\n").size(),
               "initial:\n  place: table.middle\n");
  const std::string start = problems(text);
  EXPECT_NE(start.find("initial: only a goal may rest anywhere in a place; say where with `at: [x, y]`"), std::string::npos)
      << start;
}

// The potential is as low anywhere in the area as at its centre, and rises outside it.
TEST(GoalArea, ThePotentialIsLowAllOverTheArea) {
  const auto r = read(withGoal("goal:\n  place: table.middle\n  yaw: fixed\n"));
  ASSERT_TRUE(r.ok());
  const auto cell = r.workcell;
  const planner::plan3d::Plan3dProblem problem = planner::plan3d::loadPlan3dProblem(document(withGoal("goal:\n  place: table.middle\n  yaw: fixed\n")), cell);
  const planner::plan3d::ObjectPotential u(problem, cell->searchGoal(), cell->goalSymmetry(), &*cell->goal.area);
  const Eigen::Isometry3d& centre = cell->goal.config.object;
  Eigen::Isometry3d corner = centre, outside = centre;
  corner.translation() += Eigen::Vector3d(0.07, -0.09, 0);
  outside.translation() += Eigen::Vector3d(0.0, -0.25, 0);
  EXPECT_NEAR(u(corner), u(centre), 0.05);
  EXPECT_GT(u(outside), u(centre) + 0.2);
}

TEST(GoalAreaEndToEnd, TheMugIsSetDownAnywhereInAPartOfTheTable) {
  const std::string text = withGoal("goal:\n  place: table.middle\n");
  const planner::SceneDocument doc = document(text);
  const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
  const planner::PlanResult p = planner::plan3d::scenePlanner(doc, cell, {})->solve(planner::Termination::after(60));
  ASSERT_TRUE(p.ok()) << p.reason;
  EXPECT_TRUE(planner::validatePath(*cell, p.path).ok());
  const Eigen::Isometry3d end = p.path.segments.back().configs.back().object;
  const Eigen::Vector3d in = cell->goal.area->X_WA.inverse() * end.translation();
  EXPECT_LE(std::abs(in.x()), 0.08 + 1e-9);
  EXPECT_LE(std::abs(in.y()), 0.10 + 1e-9);
  EXPECT_NEAR(in.z(), 0.0, 1e-9);
  // Set down off the area, the same path is not valid: the validator asks the same question.
  planner::ManipulationPath moved = p.path;
  for (auto& s : moved.segments)
    for (auto& q : s.configs)
      if (planner::samePose(q.object, end, 1e-9)) q.object.translation().y() -= 0.3;
  bool endpoint = false;
  for (const auto& problem : planner::validatePath(*cell, moved).problems)
    endpoint = endpoint || problem.message.find("does not end at the scene's goal state") != std::string::npos;
  EXPECT_TRUE(endpoint);
}
