// Several end effectors on one arm (`end_effectors:`): the scene reader makes them manipulators
// with disjoint joints and says clearly when they are not; numeric IK moves only the joints it is
// given; the 3D planner hands an object between two hands of one robot model and the validator
// agrees.
#include <gtest/gtest.h>


#include "planner/core/random.hpp"
#include "planner/ik/numeric_ik.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/plan3d/path_timing.hpp"
#include "planner/timing/path_dynamics.hpp"
#include "planner/validate/validator.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

const std::string kDual = "assets/scenes/dual_puma_handover.yaml";

std::string dualText() {
  return testutil::shippedScene("dual_puma_handover");
}

// The dual scene with its arm entry's end effector block replaced by `block`.
std::string withEndEffectors(const std::string& block) {
  std::string text = dualText();
  const auto at = text.find("    end_effectors:");
  const auto end = text.find("    home:", at);
  return text.substr(0, at) + block + text.substr(end);
}

using testutil::hasProblem;
using testutil::sceneProblems;

}  // namespace

TEST(Manipulators, OneArmOffersTwoEndEffectorsWithTheirOwnJoints) {
  const auto cell = loadScene(testutil::sourcePath(kDual));
  ASSERT_EQ(cell->arms.size(), 1u);
  ASSERT_EQ(cell->manipulators.size(), 2u);
  EXPECT_EQ(cell->manipulators[0].name, "dual.left");
  EXPECT_EQ(cell->manipulators[1].name, "dual.right");
  EXPECT_EQ(cell->manipulators[0].joints, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(cell->manipulators[1].joints, (std::vector<int>{6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(cell->arms[0].manipulators, (std::vector<int>{0, 1}));
  EXPECT_EQ(cell->findManipulator("dual.right"), 1);
  EXPECT_EQ(cell->describeManipulator("dual.right"), "end effector 'dual.right'");
  // A one-end-effector scene keeps one manipulator per arm, named after it.
  const auto three = loadScene(testutil::sourcePath("assets/scenes/three_puma_box.yaml"));
  ASSERT_EQ(three->manipulators.size(), three->arms.size());
  for (std::size_t a = 0; a < three->arms.size(); ++a) EXPECT_EQ(three->manipulators[a].name, three->arms[a].name);
  EXPECT_EQ(three->describeManipulator("left"), "arm 'left'");
}

TEST(Manipulators, ClashingOrMislistedEndEffectorsNameTheFileLineAndJoint) {
  // Both sides solved numerically over every joint from the root: each moves only its own arm's
  // chain, so they do not clash...
  EXPECT_EQ(sceneProblems(withEndEffectors("    end_effectors:\n"
                                        "      - {name: left, frame: left_tool, ik: numeric}\n"
                                        "      - {name: right, frame: right_tool, ik: numeric}\n")),
            "");
  // ...but the same frame twice does.
  EXPECT_TRUE(hasProblem(withEndEffectors("    end_effectors:\n"
                                          "      - {name: a, frame: left_tool, ik: numeric}\n"
                                          "      - {name: b, frame: left_tool, ik: numeric}\n"),
                         "test.yaml:15:7: error: arm 'dual': end effectors 'dual.a' and 'dual.b' both move joint "
                         "'left_joint_1'"));
  // A closed form moves its whole chain: listing fewer joints is an error, with both lists.
  const std::string fewer = sceneProblems(withEndEffectors("    end_effectors:\n"
                                                        "      - name: left\n"
                                                        "        frame: left_tool\n"
                                                        "        joints: [left_joint_1, left_joint_2]\n"));
  EXPECT_NE(fewer.find("test.yaml:17:17: error: arm 'dual' end effector 'left': its spherical-wrist IK moves "
                       "left_joint_1, left_joint_2, left_joint_3, left_joint_4, left_joint_5, left_joint_6, not the "
                       "joints listed (left_joint_1, left_joint_2)"),
            std::string::npos)
      << fewer;
  // Unknown joints and frames, both keys at once, a missing one.
  EXPECT_TRUE(hasProblem(withEndEffectors("    end_effectors:\n"
                                          "      - {name: left, frame: left_tool, joints: [elbow]}\n"),
                         "test.yaml:15:49: error: arm 'dual' end effector 'left' joints: no movable joint 'elbow' in dual_puma"));
  EXPECT_NE(sceneProblems(withEndEffectors("    end_effectors:\n"
                                        "      - {name: left, frame: claw}\n"))
                .find("test.yaml:15:29: error: arm 'dual' end effector 'left': no frame 'claw' in "
                      "../robots/dual_puma.urdf (it has: pedestal, left_base_link"),
            std::string::npos);
  EXPECT_NE(sceneProblems(withEndEffectors("    end_effector: left_tool\n"
                                        "    end_effectors:\n"
                                        "      - {name: left, frame: left_tool}\n"))
                .find("error: arm 'dual': give either end_effector or end_effectors, not both"),
            std::string::npos);
  EXPECT_NE(sceneProblems(withEndEffectors("")).find("error: arm 'dual': missing key 'end_effector' (or a list "
                                                  "'end_effectors')"),
            std::string::npos);
  // States name the manipulators, not the arm.
  std::string text = dualText();
  const std::string resting = "  resting_on: left_table\n  arms: {dual: home}";
  text.replace(text.find(resting), resting.size(),
               "  resting_on: left_table\n  grasps: {dual.lefty: top_middle}\n  arms: {dual: grasp}");
  EXPECT_TRUE(hasProblem(text, "initial grasps: unknown key 'dual.lefty' (expected one of: dual.left, dual.right)"));
}

TEST(Manipulators, NumericIkMovesOnlyTheJointsItIsGiven) {
  const auto model = testutil::robot("dual_puma");
  NumericIkOptions options;
  options.joints = {0, 1, 2, 3, 4, 5};
  const NumericIk left(model, "left_tool", options);
  EXPECT_EQ(left.movedJoints(), options.joints);
  KinematicData data(*model);
  Rng rng(testutil::seed(5));
  int solved = 0;
  for (int k = 0; k < testutil::cases(40); ++k) {
    Eigen::VectorXd q(model->nq());
    for (int i = 0; i < model->nq(); ++i) q[i] = rng.uniform(-1.2, 1.2);
    const Eigen::Isometry3d target = linkPose(*model, data, q, model->linkIndex("left_tool"));
    Eigen::VectorXd rest = q;
    rest.head<6>().setZero();  // the left arm starts elsewhere; the right one must stay put
    const IkResult r = left.track(target, rest);
    if (!r.ok()) continue;
    ++solved;
    EXPECT_EQ(r.q.tail<6>(), q.tail<6>());
    const Eigen::Isometry3d X = linkPose(*model, data, r.q, model->linkIndex("left_tool"));
    EXPECT_LT((X.translation() - target.translation()).norm(), 1e-9);
  }
  EXPECT_GT(solved, testutil::cases(40) / 2);
  options.joints = {6};  // a right-arm joint does not move the left tool
  EXPECT_THROW(NumericIk(model, "left_tool", options), Error);
}

TEST(Manipulators, ARobotHandsTheBoxFromOneOfItsHandsToTheOtherAndTheValidatorAgrees) {
  auto problem = std::make_shared<plan3d::Plan3dProblem>(plan3d::loadPlan3dProblem(testutil::sourcePath(kDual)));
  plan3d::Plan3dOptions options;
  options.seed = 1;
  PlanResult r = plan3d::Plan3dPlanner(problem, options).solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  const Workcell& cell = *problem->cell;
  const ValidationReport v = validatePath(cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  // The left hand carries first, the right hand last; in between one hand holds the box still
  // while the other comes or goes, and the holding hand's six joints do not move.
  ASSERT_EQ(r.path.transferCount(), 2);
  std::vector<std::string> carriers;
  for (const auto& s : r.path.segments)
    if (s.kind == PathSegment::Kind::Transfer) carriers.push_back(s.grasps.at(0).arm);
  EXPECT_EQ(carriers, (std::vector<std::string>{"dual.left", "dual.right"}));
  bool held = false;
  for (const auto& s : r.path.segments) {
    if (s.kind != PathSegment::Kind::Transit || s.holding.size() != 1) continue;
    held = true;
    const int m = cell.findManipulator(s.holding[0].arm);
    ASSERT_GE(m, 0);
    for (const auto& q : s.configs)
      for (int j : cell.manipulator(m).joints) EXPECT_EQ(q.arms[0][j], s.configs.front().arms[0][j]);
  }
  EXPECT_TRUE(held);
  // Timed: the one-hand transfers carry the box as a payload of the robot's one model.
  const plan3d::PathTimingResult t = plan3d::timePath(cell, r.path);
  EXPECT_TRUE(t.ok()) << t.reason;
  EXPECT_GT(t.duration, 0.5);
  EXPECT_TRUE(validatePath(cell, r.path).ok());
}

TEST(Manipulators, TwoHandsOfOneModelInAClosedChainHaveTheTorquesOfTwoSeparateArms) {
  // The dual robot's closed chain (one model, two grasps) against the same two PUMA 560 arms as
  // two models on the pedestal's mounts (the landed two-arm closed chain): same joint paths, same
  // object, same grasps; every joint torque coefficient must agree.
  const auto dual = testutil::robot("dual_puma");
  const auto puma = testutil::robot("puma560");
  Rng rng(testutil::seed(3));
  const int K = 6;
  Eigen::VectorXd knots(K);
  Eigen::MatrixXd values(K, 12);
  for (int k = 0; k < K; ++k) {
    knots[k] = k;
    for (int j = 0; j < 12; ++j) values(k, j) = rng.uniform(-1.0, 1.0);
  }
  const Eigen::Isometry3d X_WL(Eigen::Translation3d(0, -0.5, 0)), X_WR(Eigen::Translation3d(0, 0.5, 0));
  timing::ObjectGrasp gl{dual->linkIndex("left_tool"), Eigen::Isometry3d::Identity(),
                         Eigen::Isometry3d(Eigen::Translation3d(0, -0.06, 0)), timing::Contact{"l", timing::FrictionModel{0.6, 0.0, 120.0}, false}};
  timing::ObjectGrasp gr{dual->linkIndex("right_tool"), Eigen::Isometry3d::Identity(),
                         Eigen::Isometry3d(Eigen::Translation3d(0, 0.06, 0)), timing::Contact{"r", timing::FrictionModel{0.6, 0.0, 120.0}, false}};
  const timing::HeldObject box{1.0, Eigen::Vector3d(0.003, 0.004, 0.005).asDiagonal()};
  const Eigen::MatrixXd partition =
      timing::virtualLinkagePartition({gl.X_OG.translation(), gr.X_OG.translation()});
  const timing::ClosedChainPath one({timing::ArmPath{"dual", dual, Eigen::Isometry3d::Identity(),
                                                      timing::CubicSpline(knots, values)}},
                                    box, {gl, gr}, {0, 0}, partition);
  timing::ObjectGrasp pl = gl, pr = gr;
  pl.link = pr.link = puma->linkIndex("tool");
  const timing::ClosedChainPath two(
      {timing::ArmPath{"left", puma, X_WL, timing::CubicSpline(knots, values.leftCols(6))},
       timing::ArmPath{"right", puma, X_WR, timing::CubicSpline(knots, values.rightCols(6))}},
      box, {pl, pr}, partition);
  auto a = one.makeScratch(), b = two.makeScratch();
  for (double s : {0.0, 0.7, 2.5, 4.9}) {
    timing::PathPoint p, q;
    one.evaluate(s, p, *a);
    two.evaluate(s, q, *b);
    EXPECT_LT((p.tau - q.tau).cwiseAbs().maxCoeff(), 1e-9) << "s = " << s;
    EXPECT_LT((p.wrench - q.wrench).cwiseAbs().maxCoeff(), 1e-9) << "s = " << s;
  }
  EXPECT_THROW(timing::ClosedChainPath({timing::ArmPath{"dual", dual, Eigen::Isometry3d::Identity(),
                                                        timing::CubicSpline(knots, values)}},
                                       box, {gl, gr}, {0, 1}, partition),
               Error);  // a grasp on an arm that is not there
}

TEST(Manipulators, TwoHandsOfOneRobotCarryTogetherAndAreTimedAsOneClosedChain) {
  const std::string path = testutil::sourcePath("tests/data/scenes/dual_two_hands.yaml");
  auto problem = std::make_shared<plan3d::Plan3dProblem>(plan3d::loadPlan3dProblem(path));
  plan3d::Plan3dOptions options;
  options.seed = 1;
  PlanResult r = plan3d::Plan3dPlanner(problem, options).solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  const Workcell& cell = *problem->cell;
  bool together = false;
  for (const auto& s : r.path.segments)
    together = together || (s.kind == PathSegment::Kind::Transfer && s.grasps.size() == 2 &&
                            cell.armOf(cell.findManipulator(s.grasps[0].arm)).name ==
                                cell.armOf(cell.findManipulator(s.grasps[1].arm)).name);
  EXPECT_TRUE(together);
  const plan3d::PathTimingResult t = plan3d::timePath(cell, r.path);
  ASSERT_TRUE(t.ok()) << t.reason;
  bool chain = false;
  for (const auto& s : t.segments) chain = chain || s.dynamics == "closed chain of 2 arms";
  EXPECT_TRUE(chain);
  EXPECT_TRUE(validatePath(cell, r.path).ok());
}
