// Grasps generated from shapes (planner/grasp/grasp_generation.hpp) and the nearer hand
// (planner/plan3d/nearer_hand.hpp): the props library's mug, no grasps written, gets power grasps
// of each hand round its body, over its top and round its handle, each its own hand's, the
// thumb where a person puts it; a robot's gripper gets none; the default classes give each hand
// its own; the mug is reached at most of ten seeded table places, and moved to the middle of
// the table by the hand nearer to it, on either side (planning tests: EndToEnd, Release only).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "humanik/figure.hpp"
#include "planner/grasp/grasp_generation.hpp"
#include "planner/plan3d/grasp_evaluator.hpp"
#include "planner/plan3d/nearer_hand.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/validate/validator.hpp"
#include "test_util.hpp"

namespace {

const char* kMugScene = "tests/data/scenes/human_mug.yaml";
const char* kStart = "object: {xyz: [0.50, -0.25, 0.72], rpy: [0, 0, 90]}";

// The mug scene's text with the mug starting at (x, y) on the table turned by yaw (deg).
std::string mugAt(double x, double y, double yaw) {
  std::string text = testutil::slurp(testutil::sourcePath(kMugScene));
  const auto at = text.find(kStart);
  EXPECT_NE(at, std::string::npos);
  char pose[128];
  std::snprintf(pose, sizeof pose, "object: {xyz: [%.3f, %.3f, 0.72], rpy: [0, 0, %.1f]}", x, y, yaw);
  return text.replace(at, std::string(kStart).size(), pose);
}

planner::SceneDocument document(const std::string& text) {
  return planner::parseSceneDocument(text, "human_mug.yaml", testutil::sourcePath("tests/data/scenes"));
}

std::shared_ptr<planner::Workcell> mugCell(const std::string& text) {
  return planner::loadSceneDocument(document(text), humanik::makeIkSolver);
}

// human_glasses.yaml with the props library's glasses (no grasps) and no grasp classes.
std::string generatedGlasses() {
  std::string text = testutil::slurp(testutil::sourcePath("assets/scenes/human_glasses.yaml"));
  const auto object = text.find("object:\n"), obstacles = text.find("obstacles:\n");
  text.replace(object, obstacles - object, "object:\n  prop: glasses\n\n");
  const auto classes = text.find("  grasp_classes:"), view = text.find("view:");
  text.replace(classes, view - classes, "\n");
  return text;
}

planner::SceneDocument glassesDocument(const std::string& text) {
  return planner::parseSceneDocument(text, "glasses.yaml", testutil::sourcePath("assets/scenes"));
}

}  // namespace

TEST(GraspGeneration, TheMugGetsEachHandsOwnPowerGraspsFromItsShapes) {
  const auto cell = mugCell(testutil::slurp(testutil::sourcePath(kMugScene)));
  const auto& grasps = cell->object.grasps;
  ASSERT_FALSE(grasps.empty());
  const int right = cell->findManipulator("person.right"), left = cell->findManipulator("person.left");
  const auto mine = planner::grasp::generateGrasps(*cell, 0, right);
  ASSERT_GE(mine.size(), 12u);
  EXPECT_LE(mine.size(), 32u);
  int sides = 0, tops = 0, handle = 0;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const planner::GraspLocation& g = mine[k].location;
    EXPECT_EQ(g.manipulator, "person.right");
    EXPECT_EQ(g.name.rfind("right.power.", 0), 0u) << g.name;
    EXPECT_GE(mine[k].touching, 3) << g.name;
    // Ranked by where the scene needs the hand (its start, its goal, halfway): none held at none
    // of them before one held at some.
    if (k > 0) {
      EXPECT_TRUE(mine[k - 1].reached > 0 || mine[k].reached == 0) << g.name;
    }
    // The palm (z) faces the mug; a side grasp's thumb (-y of the right palm) points up.
    const Eigen::Vector3d palm = g.X_OG.linear().col(2), thumb = -g.X_OG.linear().col(1);
    if (g.name.find("cylinder0_h") != std::string::npos) {
      ++sides;
      const Eigen::Vector3d radial(g.X_OG.translation().x(), g.X_OG.translation().y(), 0);
      EXPECT_NEAR(radial.norm(), 0.06, 1e-9) << g.name;  // 2 cm off the 4 cm body
      EXPECT_LT(palm.dot(radial.normalized()), -0.99) << g.name;
      if (g.name.find("_up") != std::string::npos) {
        EXPECT_GT(thumb.z(), 0.99) << g.name;
      }
    } else if (g.name.find("_top_") != std::string::npos) {
      ++tops;
      EXPECT_LT(palm.z(), -0.99) << g.name;  // from above
    } else {
      ++handle;
    }
  }
  EXPECT_EQ(mine.front().reached, 3);  // held where the mug starts, where it ends and halfway
  EXPECT_GE(sides, 6);
  EXPECT_GE(tops, 1);
  EXPECT_GE(handle, 1);
  // None at the handle's side of the body: the palm would be in the handle.
  for (const auto& g : mine) EXPECT_EQ(g.location.name.find("cylinder0_h0_a00"), std::string::npos) << g.location.name;
  // The left hand's are its own, mirrored: its thumb is +y of its palm.
  const auto theirs = planner::grasp::generateGrasps(*cell, 0, left);
  ASSERT_FALSE(theirs.empty());
  for (const auto& g : theirs) {
    EXPECT_EQ(g.location.manipulator, "person.left");
    if (g.location.name.find("_up") != std::string::npos && g.location.name.find("cylinder0_h") != std::string::npos) {
      EXPECT_GT(g.location.X_OG.linear().col(1).z(), 0.99) << g.location.name;
    }
  }
  EXPECT_EQ(grasps.size(), mine.size() + theirs.size());  // what loading the scene gave the mug
  // The same again, byte for byte.
  const auto again = planner::grasp::generateGrasps(*cell, 0, right);
  ASSERT_EQ(again.size(), mine.size());
  for (std::size_t k = 0; k < mine.size(); ++k) {
    EXPECT_EQ(again[k].location.name, mine[k].location.name);
    EXPECT_TRUE(again[k].location.X_OG.isApprox(mine[k].location.X_OG, 0.0));
  }
}

TEST(GraspGeneration, TheGlassesGetPinchesOfTheirTemplesAndRims) {
  const auto cell = planner::loadSceneDocument(glassesDocument(generatedGlasses()), humanik::makeIkSolver);
  const int right = cell->findManipulator("person.right");
  const auto grasps = planner::grasp::generateGrasps(*cell, 0, right);
  ASSERT_GE(grasps.size(), 8u);
  const planner::HandLayout layout = *cell->manipulator(right).ik->handLayout();
  int temples = 0;
  for (const auto& g : grasps) {
    const std::string& hand = g.location.hand;
    EXPECT_TRUE(hand == "pinch" || hand == "two-finger") << g.location.name;
    EXPECT_GE(g.touching, 2) << g.location.name;
    // The fingertips meet on the frame: within the glasses' bounds.
    const Eigen::Vector3d tip = g.location.X_OG * (hand == "pinch" ? layout.pinch : layout.two_finger);
    EXPECT_TRUE(planner::shapesBounds(cell->object.shapes).exteriorDistance(tip) < 1e-3) << g.location.name;
    temples += tip.x() < -0.04 ? 1 : 0;  // back along a temple, behind the lenses
  }
  EXPECT_GE(temples, 2);
}

// The open box of the props library: no hand from beneath it as it stands, and none on a face
// another of its parts covers (a wall's foot on the bottom).
TEST(GraspGeneration, NoHandFromBeneathOrOnACoveredFace) {
  std::string text = testutil::slurp(testutil::sourcePath(kMugScene));
  text.replace(text.find("prop: mug"), 9, "prop: open_box");
  const auto cell = planner::readWorkcell(document(text), humanik::makeIkSolver).workcell;
  ASSERT_TRUE(cell);
  const int right = cell->findManipulator("person.right");
  const auto grasps = planner::grasp::generateGrasps(*cell, 0, right);
  ASSERT_FALSE(grasps.empty());
  for (const auto& g : grasps) {
    EXPECT_GE(g.location.X_OG.translation().z(), -1e-9) << g.location.name;  // its base is at z = 0
    const Eigen::Vector3d between = g.location.X_OG.translation() + 0.01 * g.location.X_OG.linear().col(2);
    for (const auto& s : cell->object.shapes)
      EXPECT_GT(planner::distanceToShape(s.shape, s.X_BS.inverse() * between), 0.0) << g.location.name;
  }
}

// A mug no hand can take says why for each hand: how many of its grasps are out of its reach,
// how many collide and with what.
TEST(GraspGeneration, AnUnreachableMugSaysWhyForEachHand) {
  const planner::SceneCheck check = planner::checkSceneDocument(document(mugAt(0.444, 0.357, 95.0)), humanik::makeIkSolver);
  ASSERT_FALSE(check.problems.empty());
  const std::string& m = check.problems.front().message;
  EXPECT_NE(m.find("initial: no arm reaches any grasp location of 'mug' without collision here (person.right 0/32: "), std::string::npos) << m;
  EXPECT_NE(m.find(" out of reach"), std::string::npos) << m;
}

// The nearer hand's problem keeps only its one-hand assignments that hold the mug both where it
// starts and at its goal turned some way (its yaw is free there): one hand cannot change its
// grasp in the air.
TEST(GraspGeneration, TheNearerHandTakesTheMugAsItWillSetItDown) {
  const planner::SceneDocument doc = document(mugAt(0.567, -0.171, 29.4));
  const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
  const planner::plan3d::Plan3dProblem problem = planner::plan3d::loadPlan3dProblem(doc, cell);
  const auto nearer = planner::plan3d::nearerHandProblem(problem);
  ASSERT_TRUE(nearer);
  ASSERT_GT(nearer->grasps.size(), 0u);
  planner::plan3d::GraspEvaluator eval(*nearer, cell->buildCollisionWorld());
  planner::plan3d::ObjectCheck start(cell->initial.config.object);
  ASSERT_TRUE(cell->goal.free_yaw.has_value());
  std::vector<planner::plan3d::ObjectCheck> goals;
  for (const auto& X : cell->goalSymmetry().lookAlikes(cell->goal.config.object)) goals.emplace_back(X);
  ASSERT_EQ(goals.size(), 12u);
  for (int g = 0; g < static_cast<int>(nearer->grasps.size()); ++g) {
    const auto& working = nearer->grasps.assignments[static_cast<std::size_t>(g)].working;
    ASSERT_EQ(working.size(), 1u);
    EXPECT_EQ(cell->manipulator(working.front().manipulator).name, "person.right");
    bool somewhere = false;
    for (auto& at : goals) somewhere = somewhere || eval.holds(at, g);
    EXPECT_TRUE(eval.holds(start, g) && somewhere) << g;
  }
}

TEST(GraspGeneration, GraspsWrittenStayAndAGripperGetsNone) {
  const auto cell = planner::loadScene(testutil::sourcePath("assets/scenes/human_hand_over.yaml"), humanik::makeIkSolver);
  planner::Workcell copy = *cell;
  EXPECT_EQ(planner::grasp::addGeneratedGrasps(copy), 0);  // the parcel lists its own
  EXPECT_EQ(copy.object.grasps.size(), cell->object.grasps.size());
  EXPECT_TRUE(planner::grasp::generateGrasps(*cell, 0, cell->findManipulator("robot")).empty());
}

TEST(GraspGeneration, TheDefaultClassesGiveEachHandItsOwn) {
  const auto cell = mugCell(testutil::slurp(testutil::sourcePath(kMugScene)));
  const auto classes = planner::plan3d::defaultGraspClasses(*cell);
  ASSERT_EQ(classes.size(), 2u);
  for (const auto& c : classes)
    for (int m : c.manipulators)
      for (int g : c.locationsFor(m))
        EXPECT_EQ(cell->object.grasps[static_cast<std::size_t>(g)].manipulator, cell->manipulator(m).name);
}

TEST(GraspGeneration, AHandReachesTheMugAtMostSeededTablePlaces) {
  // Ten places drawn from the table in front of the person (x 0.42-0.60 m, |y| <= 0.40 m, any
  // turn): the planner's own test of a one-hand assignment holding the mug there (IK, the body
  // posed to it, no collision). Measured: 10 of 10 (docs/plan3d.md; 7 when
  // first measured, on the previous landing).
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(-0.40, 0.40), yaw(-180, 180);
  int reached = 0;
  for (int i = 0; i < 10; ++i) {
    const double px = x(rng), py = y(rng), turn = yaw(rng);
    const planner::SceneDocument doc = document(mugAt(px, py, turn));
    const planner::SceneRead read = planner::readWorkcell(doc, humanik::makeIkSolver);
    ASSERT_TRUE(read.ok());
    const std::shared_ptr<planner::Workcell> cell = read.workcell;
    planner::grasp::addGeneratedGrasps(*cell);
    const planner::plan3d::Plan3dProblem problem = planner::plan3d::loadPlan3dProblem(doc, cell);
    planner::plan3d::GraspEvaluator eval(problem, cell->buildCollisionWorld());
    planner::plan3d::ObjectCheck at(cell->initial.config.object);
    reached += eval.holding(at, false).empty() ? 0 : 1;
  }
  EXPECT_GE(reached, 8);
}

TEST(NearerHandEndToEnd, TheHandNearerTheMugMovesIt) {
  // Five places on each side of the table in front of the person (x 0.42-0.60 m, |y| 0.12-0.40 m,
  // any turn; seeded), to the middle, its yaw free there. A place where no hand reaches the mug
  // at all (the scene check: no collision-free IK grasp) is unreachable, not the planner's
  // failure: counted, and another drawn. Every reachable one plans, validates and is done by
  // the hand nearer the mug.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(0.12, 0.40), yaw(-180, 180);
  int unreachable = 0;
  for (const double side : {1.0, -1.0}) {
    for (int planned = 0, draws = 0; planned < 5 && draws < 15; ++draws) {
      const double px = x(rng), py = side * y(rng), turn = yaw(rng);
      const planner::SceneDocument doc = document(mugAt(px, py, turn));
      if (!planner::checkSceneDocument(doc, humanik::makeIkSolver, false).problems.empty()) {
        ++unreachable;
        continue;
      }
      ++planned;
      const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
      const planner::PlanResult r = planner::plan3d::scenePlanner(doc, cell, {})->solve();
      ASSERT_TRUE(r.ok()) << px << ", " << py << ": " << r.reason;
      EXPECT_TRUE(planner::validatePath(*cell, r.path).ok()) << px << ", " << py;
      const planner::plan3d::FirstHand h = planner::plan3d::firstHand(*cell, r.path);
      ASSERT_GE(h.manipulator, 0) << px << ", " << py;
      EXPECT_EQ(cell->manipulator(h.manipulator).name, side < 0 ? "person.right" : "person.left") << px << ", " << py;
      EXPECT_LT(h.distance, h.other_distance) << px << ", " << py;
    }
  }
  EXPECT_LE(unreachable, 4);  // measured: none of these ten (docs/plan3d.md)
}

// Done-when of the generated grasps: human_glasses.yaml with its written grasps and classes taken
// out puts the glasses on from ten seeded places on the table, moved up to 5 cm from the scene's
// and turned up to 30 deg (scripts/glasses_poses.py does the same from the command line).
TEST(GeneratedGlassesEndToEnd, PutOnFromSeededTablePoses) {
  const std::string text = generatedGlasses(), start = "object: {xyz: [0.48, 0.0, 0.7475]}";
  ASSERT_NE(text.find(start), std::string::npos);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), yaw(-30.0, 30.0);
  int valid = 0;
  std::string failures;
  for (int i = 0; i < 10; ++i) {
    const double r = 0.05 * std::sqrt(unit(rng)), a = 2 * M_PI * unit(rng), x = 0.48 + r * std::cos(a),
                 y = r * std::sin(a), turn = yaw(rng);
    std::string posed = text;
    char pose[96];
    std::snprintf(pose, sizeof pose, "object: {xyz: [%.4f, %.4f, 0.7475], rpy: [0, 0, %.2f]}", x, y, turn);
    posed.replace(posed.find(start), start.size(), pose);
    const planner::SceneDocument doc = glassesDocument(posed);
    const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
    const planner::PlanResult p = planner::plan3d::scenePlanner(doc, cell, {})->solve(planner::Termination::after(60));
    const bool ok = p.ok() && planner::validatePath(*cell, p.path).ok();
    valid += ok ? 1 : 0;
    if (!ok) failures += std::string(pose) + ": " + (p.ok() ? "not valid" : p.reason) + "\n";
  }
  EXPECT_GE(valid, 9) << failures;  // measured: 10 of 10 (docs/plan3d.md)
}
