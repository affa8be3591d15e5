// Goals up to symmetry (planner/scene/symmetry.hpp, docs/formats.md "Symmetry"): the group a
// scene's turns make, the look-alike of a goal nearest a pose (discrete and continuous), the
// potential's control points on a continuous axis and its fall to every look-alike, written
// symmetries checked against the shapes (the hand-over's plan ending at a look-alike is
// validated in humanik_test's FigurePlanning).
#include <gtest/gtest.h>

#include <cmath>

#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/plan3d/potential.hpp"
#include "planner/scene/prop.hpp"
#include "planner/scene/symmetry.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;
using testutil::hasProblem;

namespace {

Eigen::Isometry3d poseAt(double x, double y, double z, double yaw_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  X.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

double yawOf(const Eigen::Isometry3d& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)) * 180 / M_PI; }

Symmetry group(const std::vector<SymmetryTurn>& turns) {
  std::string why;
  auto s = Symmetry::fromTurns(turns, &why);
  EXPECT_TRUE(s) << why;
  return s ? *s : Symmetry();
}

// puma_handover with its object entry (up to its grasps) replaced by `entry`.
std::string withObject(const std::string& entry) {
  const std::string text = testutil::shippedScene("puma_handover");
  const auto from = text.find("object:\n"), to = text.find("  grasps:", from);
  return text.substr(0, from) + "object:\n" + entry + text.substr(to);
}

}  // namespace

TEST(Symmetry, TheTurnsMakeAGroup) {
  EXPECT_EQ(Symmetry().elements().size(), 1u);
  EXPECT_TRUE(Symmetry().none());
  // A square parcel: four quarter turns about z and the flip about x make the eight of D4.
  const Symmetry parcel = group({{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 4},
                                 {Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, 0, 0.08), 2}});
  EXPECT_EQ(parcel.elements().size(), 8u);
  // The flip about an axis 8 cm up keeps the parcel's middle where it is.
  for (const auto& D : parcel.elements()) EXPECT_NEAR((D * Eigen::Vector3d(0, 0, 0.08) - Eigen::Vector3d(0, 0, 0.08)).norm(), 0, 1e-12);
  EXPECT_EQ(group({{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 3}}).elements().size(), 3u);
  std::string why;
  EXPECT_FALSE(Symmetry::fromTurns({{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 7},
                                    {Eigen::Vector3d(1, 0.3, 0), Eigen::Vector3d::Zero(), 5}},
                                   &why));
  EXPECT_NE(why.find("more than 48"), std::string::npos) << why;
  EXPECT_FALSE(Symmetry::fromTurns({{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0},
                                    {Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, 0.1, 0), 2}},
                                   &why));
  EXPECT_NE(why.find("keep the continuous turn's axis"), std::string::npos) << why;
}

TEST(Symmetry, TheNearestLookAlikeOfTheGoal) {
  const Symmetry square = group({{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 4}});
  const Eigen::Isometry3d goal = poseAt(0.45, 0.35, 0.8, 0);
  std::size_t k = 99;
  // Arriving turned by 86 deg, the goal turned by 90 deg is the nearest; at 40 deg, the goal.
  EXPECT_NEAR(yawOf(square.nearest(goal, poseAt(0.5, 0.3, 0.8, 86), &k)), 90, 1e-9);
  EXPECT_NE(k, 0u);
  EXPECT_NEAR(yawOf(square.nearest(goal, poseAt(0.5, 0.3, 0.8, 40), &k)), 0, 1e-9);
  EXPECT_EQ(k, 0u);
  EXPECT_TRUE(square.same(goal, poseAt(0.45, 0.35, 0.8, -90), 1e-9));
  EXPECT_TRUE(square.same(goal, poseAt(0.45, 0.35, 0.8, 180), 1e-9));
  EXPECT_FALSE(square.same(goal, poseAt(0.45, 0.35, 0.8, 45), 1e-3));
  EXPECT_FALSE(square.same(goal, poseAt(0.46, 0.35, 0.8, 90), 1e-3));
  EXPECT_FALSE(Symmetry().same(goal, poseAt(0.45, 0.35, 0.8, 90), 1e-3));
  // Round about z: any yaw, but not tipped over, and the twist found exactly.
  const Symmetry round = group({{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0}});
  EXPECT_TRUE(round.same(goal, poseAt(0.45, 0.35, 0.8, 37.5), 1e-9));
  Eigen::Isometry3d tipped = poseAt(0.45, 0.35, 0.8, 20);
  tipped.linear() = tipped.linear() * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_FALSE(round.same(goal, tipped, 1e-3));
  EXPECT_NEAR(Eigen::AngleAxisd(round.nearest(goal, tipped).linear().transpose() * tipped.linear()).angle(), 0.2, 1e-9);
  // Points a potential follows on a round object: on its axis, two at least.
  const auto on = round.followedPoints({Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0.04, 0, 0.05)}, 0.1);
  ASSERT_EQ(on.size(), 2u);
  EXPECT_NEAR(on[0].head<2>().norm() + on[1].head<2>().norm(), 0, 1e-12);
  EXPECT_NEAR((on[1] - on[0]).norm(), 0.05, 1e-12);
}

TEST(Symmetry, TheLibrarysPropsSayHowTheyLookAlike) {
  const std::string base = testutil::sourcePath("assets/scenes");
  EXPECT_EQ(loadProp("parcel", base).object.symmetry.elements().size(), 8u);
  EXPECT_EQ(loadProp("box", base).object.symmetry.elements().size(), 4u);
  EXPECT_TRUE(loadProp("king", base).object.symmetry.continuous());
  EXPECT_TRUE(loadProp("mug", base).object.symmetry.none());
  EXPECT_TRUE(loadProp("glasses", base).object.symmetry.none());
  EXPECT_EQ(describeSymmetry(loadProp("pawn", base).object.symmetry), "any turn about [0, 0, 1]");
  EXPECT_EQ(describeSymmetry(loadProp("parcel", base).object.symmetry), "8 look-alike poses");
}

TEST(Symmetry, AWrittenSymmetryIsCheckedAndLocated) {
  const std::string box = "  name: crate\n  mass: 1\n  shapes: [{box: [0.3, 0.2, 0.1]}]\n";
  EXPECT_EQ(loadSceneDocument(testutil::sceneDocument(withObject(box + "  symmetry: [{axis: z, turns: 2}]\n")))
                ->object.symmetry.elements().size(),
            2u);
  EXPECT_TRUE(hasProblem(withObject(box + "  symmetry: [{axis: z, turns: 4}]\n"),
                         "test.yaml:30:13: error: object 'crate' symmetry: its turn by 90 deg about [0, 0, 1] does not map "
                         "the shapes' bounds onto themselves"));
  EXPECT_TRUE(hasProblem(withObject(box + "  symmetry: [{axis: z, turns: 2.5}]\n"),
                         "object 'crate' symmetry 1 turns: expected a whole number from 2 to 360, or continuous; got 2.5"));
  EXPECT_TRUE(hasProblem(withObject(box + "  symmetry: [{axis: w, turns: 2}]\n"), "object 'crate' symmetry 1 axis"));
  EXPECT_TRUE(hasProblem(withObject(box + "  symmetry: [{axis: z, turn: 2}]\n"), "unknown key 'turn'"));
  EXPECT_TRUE(hasProblem(withObject(box + "  symmetry: round\n"),
                         "object 'crate' symmetry: expected a list of {axis, turns} (or none)"));
  // A prop's symmetry is dropped with `none`.
  EXPECT_TRUE(loadSceneDocument(testutil::sceneDocument(withObject("  prop: parcel\n  symmetry: none\n")))
                  ->object.symmetry.none());
}

// The potential towards a symmetric goal is as low at the goal turned a quarter as at the goal,
// and the potential of the look-alike a control point is led to agrees with the whole.
TEST(Symmetry, ThePotentialFallsToEveryLookAlike) {
  auto cell = loadSceneDocument(testutil::sceneDocument(withObject(
      "  name: box\n  mass: 1\n  shapes: [{box: [0.12, 0.12, 0.12]}]\n  symmetry: [{axis: z, turns: 4}]\n")));
  ASSERT_EQ(cell->goalSymmetry().elements().size(), 4u);
  const plan3d::Plan3dProblem p = plan3d::plan3dProblemOver(cell);
  const Eigen::Isometry3d goal = cell->goal.config.object;
  const plan3d::ObjectPotential plain(p, goal), alike(p, goal, cell->goalSymmetry());
  const Eigen::Isometry3d quarter = goal * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(alike(quarter), alike(goal), 1e-6);
  EXPECT_NEAR(alike(goal), plain(goal), 1e-9);
  EXPECT_GT(plain(quarter), plain(goal) + 0.01);
  const Eigen::Isometry3d start = cell->initial.config.object;
  EXPECT_LE(alike(start), plain(start) + 1e-9);
}

// A goal whose yaw is free (goal yaw: free, Workcell::freeGoalYaw): any turn about the vertical
// through the centre of mass, with the object's own symmetry; only for a goal that rests.
TEST(Symmetry, AFreeYawTakesAnyTurnAboutTheVertical) {
  const std::string text = withObject("  name: crate\n  mass: 1\n  shapes: [{box: [0.3, 0.2, 0.1]}]\n  symmetry: [{axis: z, turns: 2}]\n");
  auto cell = loadSceneDocument(testutil::sceneDocument(text));
  const Eigen::Isometry3d goal = cell->goal.config.object;
  const Eigen::Isometry3d turned = Eigen::Translation3d(goal.translation()) *
                                   Eigen::AngleAxisd(0.65, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-goal.translation()) * goal;
  EXPECT_FALSE(cell->atGoalPose(turned, 1e-6));
  cell->freeGoalYaw();
  EXPECT_TRUE(cell->goal.free_yaw.has_value());
  EXPECT_TRUE(cell->atGoalPose(turned, 1e-6));
  Eigen::Isometry3d moved = turned;
  moved.translation().x() += 0.01;
  EXPECT_FALSE(cell->atGoalPose(moved, 1e-3));
  Eigen::Isometry3d tipped = turned;
  tipped.linear() = tipped.linear() * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_FALSE(cell->atGoalPose(tipped, 1e-3));
  // From a scene: `yaw: free` on the goal, and an error on the start.
  std::string free_text = text;
  const std::string goal_rest = "  resting_on: right_table\n  arms: {left: home, right: home, far: home}\n";
  const auto at = free_text.rfind(goal_rest);
  ASSERT_NE(at, std::string::npos);
  free_text.insert(at + goal_rest.size(), "  yaw: free\n");
  EXPECT_TRUE(loadSceneDocument(testutil::sceneDocument(free_text))->atGoalPose(turned, 1e-6));
  std::string bad = free_text;
  bad.replace(bad.find("  yaw: free\n"), 12, "  yaw: loose\n");
  EXPECT_TRUE(hasProblem(bad, "goal yaw: expected free or fixed, got 'loose'"));
}
