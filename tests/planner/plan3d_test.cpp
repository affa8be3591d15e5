// The 3D planner (thesis chapter 4): grasp sets from classes, the plan3d section's errors, the
// pairwise collision checker against the world's own check, the potential, and whole plans
// checked by the independent validator.
#include "planner/plan3d/plan3d.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "planner/collision/body_checker.hpp"
#include "planner/core/random.hpp"
#include "planner/plan3d/path_timing.hpp"
#include "planner/plan3d/potential.hpp"
#include "planner/validate/validator.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;
using namespace planner::plan3d;

namespace {

using testutil::plan3dError;
using testutil::plan3dProblem;
using testutil::scenePath;
using testutil::shippedScene;

// The shipped scene with its plan3d section replaced.
std::string withPlan3d(const std::string& name, const std::string& section) {
  std::string text = shippedScene(name);
  const auto at = text.find("\nplan3d:");
  const auto end = text.find("\nview:", at);
  return text.substr(0, at) + "\n" + section + (end == std::string::npos ? "" : text.substr(end));
}

PlanResult planScene(const std::string& name, std::uint64_t seed) {
  auto problem = std::make_shared<Plan3dProblem>(loadPlan3dProblem(scenePath(name)));
  Plan3dOptions options;
  options.seed = seed;
  return Plan3dPlanner(problem, options).solve(Termination::after(60));
}

}  // namespace

TEST(GraspSet, ClassesExpandToEveryChoiceOfArmsLocationsAndBranches) {
  const Plan3dProblem p = loadPlan3dProblem(scenePath("three_puma_box"));
  // 3 pairs of arms x 12 x 11 ordered pairs of distinct locations x 4 x 4 branches.
  EXPECT_EQ(p.grasps.size(), 3u * 12 * 11 * 16);
  for (const auto& g : p.grasps.assignments) {
    ASSERT_EQ(g.working.size(), 2u);
    EXPECT_LT(g.working[0].manipulator, g.working[1].manipulator);
    EXPECT_NE(g.working[0].location, g.working[1].location);
  }
  // 4 kg on two 2.5 kg arms: 5 >= 4 x 1.25, every assignment carries it.
  for (GraspKind k : p.grasps.kinds) EXPECT_EQ(k, GraspKind::Motion);
}

TEST(GraspSet, PayloadRuleSaysStaticMotionOrTooWeak) {
  PayloadRule rule;
  rule.payload = {2.5, 2.5, 1.0};
  rule.mass = 3.0;
  rule.acceleration_ratio = 0.25;
  GraspAssignment one{{{0, 0, 0}}}, two{{{0, 0, 0}, {1, 1, 0}}}, weak_pair{{{0, 0, 0}, {2, 1, 0}}};
  EXPECT_FALSE(rule.classify(one).has_value());            // 2.5 < 3
  EXPECT_EQ(rule.classify(weak_pair), GraspKind::Static);  // 3.5 >= 3 but < 3.75
  EXPECT_EQ(rule.classify(two), GraspKind::Motion);        // 5 >= 3.75
}

// Flat palms hold nothing in the air alone: two of them must press from opposite sides; a hand
// that closes holds with any other.
TEST(GraspSet, FlatPalmsHoldOnlyWhenTheySqueeze) {
  PayloadRule rule;
  rule.payload = {2.5, 2.5};
  rule.mass = 1.0;
  rule.grips = {{false, Eigen::Vector3d::UnitX()}, {false, -Eigen::Vector3d::UnitX()}, {false, Eigen::Vector3d::UnitY()},
                {true, Eigen::Vector3d::UnitZ()}};
  const GraspAssignment alone{{{0, 0, 0}}}, squeeze{{{0, 0, 0}, {1, 1, 0}}}, adjacent{{{0, 0, 0}, {1, 2, 0}}},
      closing{{{0, 3, 0}}}, with_closing{{{0, 2, 0}, {1, 3, 0}}};
  EXPECT_FALSE(rule.classify(alone).has_value());
  EXPECT_EQ(rule.classify(squeeze), GraspKind::Motion);
  EXPECT_FALSE(rule.classify(adjacent).has_value());
  EXPECT_EQ(rule.classify(closing), GraspKind::Motion);
  EXPECT_EQ(rule.classify(with_closing), GraspKind::Motion);
}

TEST(Plan3dScene, ErrorsNameTheFileLineAndValue) {
  EXPECT_NE(plan3dError(withPlan3d("puma_handover", "plan3d:\n  payload: {lefty: 2}\n")).find("test.yaml:"),
            std::string::npos);
  const std::string unknown_arm = plan3dError(withPlan3d("puma_handover", "plan3d:\n  payload: {lefty: 2}\n"));
  EXPECT_NE(unknown_arm.find("no arm or end effector 'lefty' (the scene has left, right, far)"), std::string::npos) << unknown_arm;
  const std::string bad_location =
      plan3dError(withPlan3d("puma_handover", "plan3d:\n  grasp_classes:\n    - {working: 1, locations: [top, plus_y]}\n"));
  EXPECT_NE(bad_location.find("no grasp location 'top' on the object"), std::string::npos) << bad_location;
  const std::string bad_working =
      plan3dError(withPlan3d("puma_handover", "plan3d:\n  grasp_classes:\n    - {working: 4}\n"));
  EXPECT_NE(bad_working.find("working: expected 1 .. 3, got 4"), std::string::npos) << bad_working;
  const std::string bad_key = plan3dError(withPlan3d("puma_handover", "plan3d:\n  arm_stepp: 3\n"));
  EXPECT_NE(bad_key.find("arm_stepp"), std::string::npos) << bad_key;
}

TEST(GraspSet, EachManipulatorMayHaveItsOwnLocations) {
  const Plan3dProblem p = plan3dProblem(withPlan3d(
      "puma_handover",
      "plan3d:\n  grasp_classes:\n    - {manipulators: [left, right], working: 2, branches: [0],\n"
      "       locations: {left: [top_back, top_front]}}\n"));
  const Workcell& cell = *p.cell;
  const int left = cell.findManipulator("left");
  const int end = cell.object.findGrasp("top_back"), middle = cell.object.findGrasp("top_front");
  const std::size_t n = cell.object.grasps.size();
  // left at one of its two, right at any other location: 2 x (n - 1).
  EXPECT_EQ(p.grasps.size(), 2 * (n - 1));
  for (const auto& g : p.grasps.assignments)
    for (const auto& w : g.working)
      if (w.manipulator == left) EXPECT_TRUE(w.location == end || w.location == middle);
  const std::string outsider = plan3dError(withPlan3d(
      "puma_handover", "plan3d:\n  grasp_classes:\n    - {manipulators: [left], working: 1, locations: {far: all}}\n"));
  EXPECT_NE(outsider.find("locations: 'far' is not among the class's manipulators"), std::string::npos) << outsider;
}

// A transit that moves some of an arm's joints checks the pairs in which a link moves at every
// configuration and the rest once: the two parts together give the full answer.
TEST(BodyChecker, MovingAndStillPartsMakeTheWholeCheck) {
  const auto cell = loadScene(scenePath("three_puma_box"));
  const CollisionWorldPtr world = cell->buildCollisionWorld();
  BodyChecker checker(world);
  Rng rng(testutil::seed(12));
  const KinematicModel& model = *cell->arms[0].model;
  const std::vector<int> wrist = {3, 4, 5};
  const std::vector<char> moved = linksMovedBy(model, wrist);
  EXPECT_FALSE(moved[0]);
  EXPECT_TRUE(moved.back());
  int colliding = 0;
  for (int s = 0; s < testutil::cases(300); ++s) {
    SystemConfig q = cell->initial.config;
    for (auto& arm_q : q.arms)
      for (int i = 0; i < arm_q.size(); ++i) arm_q[i] = rng.uniform(-2.5, 2.5);
    std::vector<LinkPoses> poses(q.arms.size());
    for (std::size_t a = 0; a < q.arms.size(); ++a) checker.armPoses(static_cast<int>(a), q.arms[a], poses[a]);
    const bool whole = checker.armFree(0, poses[0], &q.object) && checker.armsFree(0, poses[0], 1, poses[1]);
    const PairPart moving{&moved, nullptr, false}, still{&moved, nullptr, true};
    const bool parts = checker.armFree(0, poses[0], &q.object, {}, moving) &&
                       checker.armFree(0, poses[0], &q.object, {}, still) &&
                       checker.armsFree(0, poses[0], 1, poses[1], moving) &&
                       checker.armsFree(0, poses[0], 1, poses[1], still);
    EXPECT_EQ(whole, parts) << "sample " << s;
    colliding += whole ? 0 : 1;
  }
  EXPECT_GT(colliding, 0);
}

TEST(BodyChecker, AgreesWithTheWorldsOwnCheckOnRandomConfigurations) {
  const auto cell = loadScene(scenePath("three_puma_box"));
  const CollisionWorldPtr world = cell->buildCollisionWorld();
  BodyChecker checker(world);
  CollisionContext context(world);
  Rng rng(testutil::seed(11));
  int colliding = 0;
  const int n = testutil::cases(300);
  for (int s = 0; s < n; ++s) {
    SystemConfig q = cell->initial.config;
    for (auto& arm_q : q.arms)
      for (int i = 0; i < arm_q.size(); ++i) arm_q[i] = rng.uniform(-2.5, 2.5);
    const bool full = context.check(q).collision;
    std::vector<LinkPoses> poses(q.arms.size());
    bool free = checker.objectFree(q.object, cell->allowedContacts(*world, cell->initial));
    for (std::size_t a = 0; a < q.arms.size(); ++a) {
      checker.armPoses(static_cast<int>(a), q.arms[a], poses[a]);
      free = free && checker.armFree(static_cast<int>(a), poses[a], &q.object);
    }
    for (std::size_t a = 0; a < q.arms.size(); ++a)
      for (std::size_t b = a + 1; b < q.arms.size(); ++b)
        free = free && checker.armsFree(static_cast<int>(a), poses[a], static_cast<int>(b), poses[b]);
    // The world's check allows the object on its support as the initial state does.
    const bool full_allowed = context.check(q, cell->allowedContacts(*world, cell->initial)).collision;
    EXPECT_EQ(!free, full_allowed) << "sample " << s;
    colliding += full ? 1 : 0;
  }
  EXPECT_GT(colliding, n / 10);  // the samples exercise both answers
  EXPECT_LT(colliding, n);
  EXPECT_GT(checker.narrowChecks(), 0u);
}

TEST(ObjectPotential, FallsToZeroAtTheGoalAndWallsStandHigh) {
  const Plan3dProblem p = loadPlan3dProblem(scenePath("general6r_window"));
  const Eigen::Isometry3d goal = p.cell->goal.config.object;
  const ObjectPotential u(p, goal);
  EXPECT_LT(u(goal), 3 * p.settings.cell * u.points());
  // Rising away from the goal (straight up, in free space), and higher at the start than near it.
  double last = u(goal);
  for (double dz = 0.05; dz <= 0.2; dz += 0.05) {
    Eigen::Isometry3d up = goal;
    up.translation().z() += dz;
    EXPECT_GT(u(up), last) << dz;
    last = u(up);
  }
  const Eigen::Isometry3d start = p.cell->initial.config.object;
  EXPECT_GT(u(start), last);
  // Inside the wall the potential is above anything reachable around it.
  Eigen::Isometry3d in_wall = goal;
  in_wall.translation() = Eigen::Vector3d(0.0, 0.1, 0.2);
  EXPECT_GT(u.point(0, in_wall), u.point(0, start));
  EXPECT_GT(u.bitmap().count(WorkspaceBitmap::Occupied), 0u);
  EXPECT_GT(u.bitmap().count(WorkspaceBitmap::Grown), 0u);
}

TEST(Plan3d, HandsTheLightBoxOverAndTheValidatorAgrees) {
  const PlanResult r = planScene("puma_handover", 1);
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto cell = loadScene(scenePath("puma_handover"));
  const ValidationReport v = validatePath(*cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  // Two transfers, and between them the box is never let go: a transit held by the left arm
  // while the right one takes hold, then held by the right while the left lets go.
  EXPECT_EQ(r.path.transferCount(), 2);
  bool left_held = false, right_held = false;
  for (const auto& s : r.path.segments)
    if (s.kind == PathSegment::Kind::Transit && s.holding.size() == 1) {
      left_held = left_held || s.holding[0].arm == "left";
      right_held = right_held || s.holding[0].arm == "right";
    }
  EXPECT_TRUE(left_held && right_held);
  EXPECT_GT(r.stats.at("ik_calls"), 0);
  EXPECT_GT(r.stats.at("collision_checks"), 0);
}

TEST(Plan3d, SameSceneAndSeedGiveTheSameBytes) {
  const PlanResult a = planScene("three_puma_box", 3), b = planScene("three_puma_box", 3);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(toJson(a.path), toJson(b.path));
  EXPECT_EQ(a.path.stats.count("seconds_object_path"), 0u);  // times stay out of the file
}

TEST(Plan3d, OneOrTwoThreadsGiveTheSameBytesWhenSeveralAttemptsAreNeeded) {
  // Seed 1 of the table hand-over needs two attempts: on two threads attempts run side by side
  // and the lowest that succeeds wins, counts included.
  auto problem = std::make_shared<Plan3dProblem>(loadPlan3dProblem(scenePath("puma_table_handover")));
  std::string json[2];
  for (int threads : {1, 2}) {
    Plan3dOptions options;
    options.seed = 1;
    options.threads = threads;
    std::vector<std::string> stages;
    options.progress = [&](const std::string& stage, const std::string&) { stages.push_back(stage); };
    // No time limit: the planner ends after its attempts, and a limit would make the answer
    // depend on the machine's speed (the sanitizer build runs this about 25 times slower).
    const PlanResult r = Plan3dPlanner(problem, options).solve();
    ASSERT_TRUE(r.ok()) << r.reason;
    EXPECT_GT(r.stats.at("attempts"), 1);
    EXPECT_EQ(stages.back(), "manipulation path");
    json[threads - 1] = toJson(r.path);
  }
  EXPECT_EQ(json[0], json[1]);
}

TEST(Plan3d, TooHeavyAnObjectIsRefusedWithTheReason) {
  std::string text = shippedScene("puma_handover");
  text.replace(text.find("mass: 1.0"), 9, "mass: 90");
  auto problem = std::make_shared<Plan3dProblem>(plan3dProblem(text));
  const PlanResult r = Plan3dPlanner(problem).solve(Termination::after(10));
  EXPECT_EQ(r.status, PlanStatus::InvalidProblem);
  EXPECT_NE(
      r.reason.find("the grasp set is empty: every one of its 288 assignments is too weak for the object's 90 kg"),
      std::string::npos)
      << r.reason;
}

// A goal that holds the object where it rests (the UR5's fingers closing on the block on its
// stand): the path is the approach to the grasp, ending as the goal holds, and it validates.
// Before, the planner read past the end of its empty list of transfers (a crash). A goal that
// leaves the object where it is and holds it with nothing has nothing to carry: the reason.
TEST(Plan3d, AGoalThatHoldsTheObjectWhereItRestsIsTheHandsApproach) {
  auto problem = std::make_shared<Plan3dProblem>(plan3dProblem(shippedScene("ur5_gripper")));
  const PlanResult r = Plan3dPlanner(problem).solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_GE(r.path.segments.size(), 2u);
  EXPECT_EQ(r.path.segments.front().kind, PathSegment::Kind::Transit);
  EXPECT_EQ(r.path.segments.back().kind, PathSegment::Kind::Transfer);
  ASSERT_EQ(r.path.segments.back().grasps.size(), 1u);
  EXPECT_EQ(r.path.segments.back().grasps[0].grasp, "top");
  const ValidationReport v = validatePath(*problem->cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);

  std::string text = shippedScene("ur5_gripper");
  const std::string held = "  grasps: {ur5: top}\n";
  ASSERT_NE(text.find(held), std::string::npos);
  text.erase(text.find(held), held.size());
  auto unheld = std::make_shared<Plan3dProblem>(plan3dProblem(text));
  const PlanResult none = Plan3dPlanner(unheld).solve(Termination::after(60));
  EXPECT_EQ(none.status, PlanStatus::InvalidProblem);
  EXPECT_NE(none.reason.find("the object's goal is where it starts and no hand takes hold of it there: nothing to carry"),
            std::string::npos)
      << none.reason;
}

TEST(Plan3d, AnEmptyGraspSetAndAGoalNoArmReachesAreRefusedWithTheirReasons) {
  auto empty =
      std::make_shared<Plan3dProblem>(plan3dProblem(withPlan3d("puma_handover", "plan3d:\n  grasp_classes: []\n")));
  const PlanResult e = Plan3dPlanner(empty).solve(Termination::after(10));
  EXPECT_EQ(e.status, PlanStatus::InvalidProblem);
  EXPECT_NE(e.reason.find("the grasp set is empty"), std::string::npos) << e.reason;

  std::string text = shippedScene("puma_handover");
  const std::string goal_text = "goal:\n  object: {xyz: [0.35, 0.55, 0.46]}";
  const auto at = text.find(goal_text);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, goal_text.size(), "goal:\n  object: {xyz: [1.90, 1.90, 0.06]}");
  text.replace(text.find("resting_on: right_table"), 23, "resting_on: floor");
  // The scene's own check refuses a goal no arm can take hold of, naming its line.
  const std::string far = plan3dError(text);
  EXPECT_NE(far.find("test.yaml:"), std::string::npos) << far;
  EXPECT_NE(far.find("goal: no arm reaches any grasp location of 'box' without collision here"), std::string::npos)
      << far;
  // Loading stops at the first reachable grasp; the full check counts them all for its notes.
  const SceneDocument doc = testutil::sceneDocument(shippedScene("puma_handover"));
  const SceneCheck counted = checkSceneDocument(doc), quick = checkSceneDocument(doc, {}, false);
  ASSERT_TRUE(counted.ok());
  ASSERT_TRUE(quick.ok());
  auto reachNotes = [](const SceneCheck& c) {
    return std::count_if(c.notes.begin(), c.notes.end(),
                         [](const std::string& n) { return n.find("grasps reachable collision-free") != std::string::npos; });
  };
  EXPECT_EQ(reachNotes(counted), 2);
  EXPECT_EQ(reachNotes(quick), 0);
}

TEST(Validator3d, AnObjectLeftInTheAirAndAnArmThatLetsGoAreCaught) {
  const PlanResult r = planScene("puma_handover", 1);
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto cell = loadScene(scenePath("puma_handover"));
  ManipulationPath unsupported = r.path;
  for (auto& s : unsupported.segments) s.holding.clear();
  const ValidationReport u = validatePath(*cell, unsupported);
  bool found = false;
  for (const auto& p : u.problems) found = found || p.kind == ValidationProblem::Kind::Unsupported;
  EXPECT_TRUE(found);

  ManipulationPath jump = r.path;
  for (auto& s : jump.segments)
    if (s.kind == PathSegment::Kind::Transfer) {
      // Halfway between two configurations an arm swings its shoulder a quarter turn away.
      const int a = cell->findArm(s.grasps[0].arm);
      auto& q = s.configs[s.configs.size() / 2].arms[static_cast<std::size_t>(a)];
      SystemConfig extra = s.configs[s.configs.size() / 2];
      extra.arms[static_cast<std::size_t>(a)][0] += 2 * M_PI;
      (void)q;
      s.configs.insert(s.configs.begin() + static_cast<long>(s.configs.size() / 2) + 1, extra);
      break;
    }
  const ValidationReport j = validatePath(*cell, jump);
  bool lost = false;
  for (const auto& p : j.problems) lost = lost || p.kind == ValidationProblem::Kind::GraspLost;
  EXPECT_TRUE(lost);
}

TEST(Validator3d, ATimedPathFasterThanTheJointsGoIsCaught) {
  PlanResult r = planScene("puma_handover", 1);
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto cell = loadScene(scenePath("puma_handover"));
  const PathTimingResult t = timePath(*cell, r.path);
  ASSERT_TRUE(t.ok()) << t.reason;
  EXPECT_TRUE(validatePath(*cell, r.path).ok());  // as timed: within the velocity limits
  // The same motion in half the time.
  ManipulationPath fast = r.path;
  for (auto& s : fast.segments)
    for (double& x : s.times) x *= 0.5;
  const ValidationReport f = validatePath(*cell, fast);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.problems.front().kind, ValidationProblem::Kind::Timing);
  EXPECT_NE(f.problems.front().message.find("/s limit) from the previous configuration"), std::string::npos)
      << f.problems.front().message;
  // A moving configuration at the same instant as the one before.
  ManipulationPath frozen = r.path;
  frozen.segments[1].times[1] = frozen.segments[1].times[0];
  const ValidationReport z = validatePath(*cell, frozen);
  ASSERT_FALSE(z.ok());
  EXPECT_NE(z.problems.front().message.find("in no time"), std::string::npos) << z.problems.front().message;
}

TEST(Plan3d, TheThesissRandomizedPotentialPlannerLinksTheHeavyBoxToo) {
  const std::string text = withPlan3d("three_puma_box",
                                      "plan3d:\n  workspace: {min: [-0.7, -0.7, 0.45], max: [0.7, 0.7, 1.3]}\n"
                                      "  payload: {left: 2.5, right: 2.5, far: 2.5}\n  transit_planner: rpp\n"
                                      "  grasp_classes:\n    - {manipulators: [left, right, far], working: 2, "
                                      "branches: [0, 1, 2, 3]}\n");
  auto problem = std::make_shared<Plan3dProblem>(plan3dProblem(text));
  EXPECT_EQ(problem->settings.transit_planner, "rpp");
  const PlanResult r = Plan3dPlanner(problem).solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_TRUE(validatePath(*problem->cell, r.path).ok());
}

TEST(Plan3d, AnObjectSunkIntoItsSupportIsRefusedWithTheReason) {
  std::string text = shippedScene("puma_handover");
  const std::string start = "object: {xyz: [0.35, -0.55, 0.46]}";
  text.replace(text.find(start), start.size(), "object: {xyz: [0.35, -0.55, 0.40]}");
  auto problem = std::make_shared<Plan3dProblem>(plan3dProblem(text));
  const PlanResult r = Plan3dPlanner(problem).solve(Termination::after(10));
  EXPECT_EQ(r.status, PlanStatus::InvalidProblem);
  EXPECT_NE(r.reason.find("the object cannot leave its initial configuration"), std::string::npos) << r.reason;
}

// A start or goal outside the object grid's workspace is named as such, not as a goal whose grid
// neighbours all collide (a generated scene drew one just past the workspace's edge).
TEST(Plan3d, AnObjectOutsideTheWorkspaceIsRefusedWithTheReason) {
  const std::string text = withPlan3d("puma_handover",
                                      "plan3d:\n  workspace: {min: [-0.6, -1.0, 0.3], max: [1.0, 0.5, 1.4]}\n"
                                      "  grasp_classes:\n    - {name: one arm, manipulators: [left, right, far], working: 1}\n");
  auto problem = std::make_shared<Plan3dProblem>(plan3dProblem(text));
  const PlanResult r = Plan3dPlanner(problem).solve(Termination::after(10));
  EXPECT_EQ(r.status, PlanStatus::InvalidProblem);
  EXPECT_NE(r.reason.find("the object's goal position [0.35, 0.55, 0.46] m lies outside the plan3d workspace "
                          "([-0.6, -1, 0.3] .. [1, 0.5, 1.4] m): widen plan3d: workspace"),
            std::string::npos)
      << r.reason;
}
