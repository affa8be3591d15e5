// Several movable objects (`objects:`): the scene format and its errors, the workcell of one task
// (the others as obstacles where they rest), the two boxes swapping tables planned as three
// tasks (one box put aside first) and checked by the validator, which also catches a box left
// short of its goal, a box that jumps between tasks and a segment naming no object of the scene.
#include <gtest/gtest.h>

#include "planner/core/manipulation_path.hpp"
#include "planner/plan3d/path_timing.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/scene/object_tasks.hpp"
#include "planner/validate/validator.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;
using testutil::hasProblem;
using testutil::replaced;

namespace {

std::string swapText() {
  return testutil::shippedScene("puma_box_swap");
}

std::shared_ptr<const Workcell> swapCell(const std::string& text) {
  return loadSceneDocument(testutil::sceneDocument(text));
}

PlanResult planSwap(const std::string& text, std::uint64_t seed) {
  const SceneDocument doc = testutil::sceneDocument(text);
  plan3d::Plan3dOptions options;
  options.seed = seed;
  return plan3d::ObjectSequencePlanner(doc, loadSceneDocument(doc), options).solve(Termination::after(60));
}

bool hasProblemOf(const ValidationReport& r, ValidationProblem::Kind kind) {
  for (const auto& p : r.problems)
    if (p.kind == kind) return true;
  return false;
}

}  // namespace

TEST(Objects, AListOfObjectsWithWhereEachRestsInTheStates) {
  const auto cell = swapCell(swapText());
  ASSERT_EQ(cell->objectCount(), 2);
  EXPECT_EQ(cell->object.name, "red_box");
  EXPECT_EQ(cell->movable(1).name, "blue_box");
  EXPECT_EQ(cell->findObject("blue_box"), 1);
  EXPECT_EQ(cell->findObject("green_box"), -1);
  EXPECT_EQ(cell->movable(1).grasps.size(), 4u);
  EXPECT_EQ(cell->initial.resting_on, "left_table");
  EXPECT_EQ(cell->others[0].initial.on, "right_table");
  EXPECT_EQ(cell->others[0].goal.on, "left_table");
  EXPECT_NEAR(cell->others[0].goal.X_WO.translation().y(), -0.65, 1e-12);
  EXPECT_NEAR(cell->goal.config.object.translation().y(), 0.65, 1e-12);
}

TEST(Objects, AGoalThatLeavesAnObjectOutKeepsItWhereItStarts) {
  // (Read, not checked: the red box's goal is then taken.)
  const std::string text = replaced(swapText(), "    blue_box: {xyz: [0.35, -0.65, 0.46], resting_on: left_table}\n", "");
  const auto cell = readWorkcell(testutil::sceneDocument(text)).workcell;
  EXPECT_EQ(cell->others[0].goal.on, "right_table");
  EXPECT_NEAR(cell->others[0].goal.X_WO.translation().y(), 0.65, 1e-12);
}

TEST(Objects, BadObjectListsAndStatesSayWhereAndWhat) {
  const std::string text = swapText();
  EXPECT_TRUE(hasProblem(replaced(text, "  - name: blue_box", "  - name: red_box"), "objects: the name 'red_box' is used twice"));
  EXPECT_TRUE(hasProblem(replaced(text, "objects:\n", "object: {name: x, mass: 1, shapes: [{sphere: 0.1}]}\nobjects:\n"),
                         "expected one of 'object' (one movable object) or 'objects' (a list of them)"));
  EXPECT_TRUE(hasProblem(replaced(text, "    blue_box: {xyz: [0.35, 0.65, 0.46], resting_on: right_table}\n", ""),
                         "initial objects: missing key 'blue_box'"));
  EXPECT_TRUE(hasProblem(replaced(text, "    red_box: {xyz: [0.35, 0.65, 0.46], resting_on: right_table}",
                                  "    green_box: {xyz: [0.35, 0.65, 0.46], resting_on: right_table}"),
                         "green_box"));
  EXPECT_TRUE(hasProblem(replaced(text, "resting_on: right_table}\n  arms", "resting_on: shelf}\n  arms"),
                         "initial object 'blue_box': no obstacle 'shelf' to rest on"));
  EXPECT_TRUE(hasProblem(replaced(text, "    blue_box: {xyz: [0.35, 0.65, 0.46], resting_on: right_table}",
                                  "    blue_box: {xyz: [0.35, 0.65, 0.46]}"),
                         "initial object 'blue_box'"));
  EXPECT_TRUE(hasProblem(replaced(text, "    placements: *box_placements\n", "    placements: *box_placements\n    mounted: {on: floor, axis: [0, 0, 1]}\n"),
                         "object 'blue_box': a mounted object must be the scene's only movable object"));
  EXPECT_TRUE(hasProblem(replaced(text, "  - name: floor", "  - name: blue_box"), "obstacle 'blue_box': the name is used twice"));
  // The line and column of the entry at fault.
  EXPECT_TRUE(hasProblem(replaced(text, "resting_on: right_table}\n  arms", "resting_on: shelf}\n  arms"), "test.yaml:69:53: error"));
}

TEST(Objects, OverlappingBoxesAreFoundByTheSceneCheck) {
  const std::string text = replaced(swapText(), "    blue_box: {xyz: [0.35, 0.65, 0.46], resting_on: right_table}",
                                    "    blue_box: {xyz: [0.35, -0.60, 0.46], resting_on: left_table}");
  const SceneCheck check = checkSceneDocument(testutil::sceneDocument(text));
  std::string all;
  for (const auto& p : check.problems) all += p.toString() + "\n";
  EXPECT_NE(all.find("initial (red_box) configuration collides"), std::string::npos) << all;
  EXPECT_NE(all.find("blue_box"), std::string::npos) << all;
}

TEST(Objects, ATaskCellMovesOneObjectWithTheOthersAsObstaclesWhereTheyRest) {
  const auto scene = swapCell(swapText());
  std::vector<ObjectRest> rests = initialRests(*scene);
  rests[0].X_WO.translation().x() += 0.1;  // the red box moved somewhere before this task
  const Workcell task = taskCell(*scene, 1, rests, goalRests(*scene)[1], scene->initial.config.arms,
                                 scene->goal.config.arms);
  EXPECT_EQ(task.object.name, "blue_box");
  EXPECT_TRUE(task.others.empty());
  const int red = task.findObstacle("red_box");
  ASSERT_GE(red, 0);
  EXPECT_NEAR(task.obstacles[static_cast<std::size_t>(red)].X_WO.translation().x(), 0.45, 1e-12);
  EXPECT_EQ(task.initial.resting_on, "right_table");
  EXPECT_EQ(task.goal.resting_on, "left_table");
  EXPECT_THROW(taskCell(*scene, 2, rests, rests[0], scene->initial.config.arms, scene->goal.config.arms), Error);
  // A box put down on a support is found resting there; one in the air on nothing.
  Eigen::Isometry3d aside = rests[0].X_WO;
  aside.translation().y() = 0.0;
  EXPECT_EQ(restAt(*scene, 0, aside).on, "middle_table");
  aside.translation().z() += 0.1;
  EXPECT_EQ(restAt(*scene, 0, aside).on, "");
}

TEST(Objects, TwoBoxesSwapTablesOneSetAsideFirstAndTheValidatorAgrees) {
  const std::string text = swapText();
  const PlanResult r = planSwap(text, 1);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.stats.at("tasks"), 3);
  EXPECT_EQ(r.stats.at("parked"), 1);
  // Every segment names its box, and the tasks alternate boxes.
  std::vector<std::string> order;
  for (const auto& s : r.path.segments) {
    ASSERT_FALSE(s.object.empty());
    if (order.empty() || order.back() != s.object) order.push_back(s.object);
  }
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0], order[2]);
  EXPECT_NE(order[0], order[1]);
  const auto cell = swapCell(text);
  const ValidationReport v = validatePath(*cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  // Version 4 on file (segments' objects, and the rests of its transits), read back with its
  // objects, still valid.
  const std::string json = toJson(r.path);
  EXPECT_NE(json.find("\"version\": 4"), std::string::npos);
  EXPECT_NE(json.find("\"object\": "), std::string::npos);
  const std::string file = testutil::tempDir("objects") + "/swap.json";
  testutil::writeFile(file, json);
  const ManipulationPath back = readManipulationPath(file);
  ASSERT_EQ(back.segments.size(), r.path.segments.size());
  for (std::size_t s = 0; s < back.segments.size(); ++s) EXPECT_EQ(back.segments[s].object, r.path.segments[s].object);
  EXPECT_TRUE(validatePath(*cell, back).ok());
  // The same scene and seed, the same bytes.
  EXPECT_EQ(toJson(planSwap(text, 1).path), json);
}

TEST(Objects, TheValidatorCatchesABoxShortOfItsGoalAJumpAndAnUnknownObject) {
  const std::string text = swapText();
  const PlanResult r = planSwap(text, 2);
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto cell = swapCell(text);
  // The last task cut off: a box never reaches its goal.
  ManipulationPath shorter = r.path;
  const std::string last = shorter.segments.back().object;
  while (shorter.segments.back().object == last) shorter.segments.pop_back();
  EXPECT_TRUE(hasProblemOf(validatePath(*cell, shorter), ValidationProblem::Kind::Endpoints));
  // The second task's box starts a little off where it rests: it jumps.
  ManipulationPath jump = r.path;
  std::size_t second = 0;
  while (jump.segments[second].object == jump.segments.front().object) ++second;
  for (std::size_t s = second; s < jump.segments.size() && jump.segments[s].object == jump.segments[second].object; ++s)
    for (auto& q : jump.segments[s].configs) q.object.translation().x() += 0.01;
  EXPECT_FALSE(validatePath(*cell, jump).ok());
  ManipulationPath unknown = r.path;
  unknown.segments[1].object = "green_box";
  const ValidationReport u = validatePath(*cell, unknown);
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.problems.front().message.find("segment 1: the scene has no movable object 'green_box'"), std::string::npos)
      << u.problems.front().message;
}

TEST(Objects, WithoutRoomToSetABoxAsideTheSwapEndsWithAReason) {
  const std::string text = replaced(swapText(), "supports: [middle_table, left_table, right_table]", "supports: []");
  const PlanResult r = planSwap(text, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status, PlanStatus::NoPath);
  EXPECT_NE(r.reason.find("each goal is taken by another object and no support has room to put one aside"),
            std::string::npos)
      << r.reason;
  EXPECT_TRUE(r.path.segments.empty());
}

TEST(Objects, TheSwapTimedBoxByBoxHasItsTorquesAndGripsChecked) {
  const std::string text = swapText();
  PlanResult r = planSwap(text, 4);
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto cell = swapCell(text);
  const plan3d::PathTimingResult t = plan3d::timePath(*cell, r.path);
  ASSERT_TRUE(t.ok()) << t.reason;
  // Times run on across the tasks.
  for (std::size_t s = 1; s < r.path.segments.size(); ++s)
    EXPECT_GE(r.path.segments[s].times.front(), r.path.segments[s - 1].times.back());
  const ValidationReport v = validatePath(*cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  EXPECT_EQ(v.dynamics_checked, r.path.configCount());
  EXPECT_GT(v.worst_friction, 0.0);  // each box carried by one hand somewhere, its grip checked
  EXPECT_LT(v.worst_torque, 1.0 + 1e-3);
}
