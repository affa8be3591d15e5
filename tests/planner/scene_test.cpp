#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/core/format.hpp"
#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/workcell.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

std::string scene(const std::string& name) {
  return testutil::sourcePath("tests/data/scenes/" + name + ".yaml");
}

// The one problem a broken scene file has, as "file:line:col: error: message".
std::string onlyProblemOf(const std::string& path) {
  const SceneCheck check = checkScene(path);
  EXPECT_FALSE(check.ok());
  EXPECT_EQ(check.problems.size(), 1u) << path;
  if (check.problems.empty()) return "";
  for (const auto& p : check.problems) std::cerr << p.toString() << "\n";
  return check.problems[0].toString();
}

std::string onlyProblem(const std::string& name) {
  return onlyProblemOf(scene(name));
}

}  // namespace

TEST(Scene, ShippedSceneIsSound) {
  const SceneCheck check = checkScene(testutil::sourcePath("assets/scenes/three_puma_box.yaml"));
  for (const auto& p : check.problems) ADD_FAILURE() << p.toString();
  ASSERT_TRUE(check.ok());
  const Workcell& cell = *check.workcell;
  EXPECT_EQ(cell.name, "three_puma_box");
  ASSERT_EQ(cell.arms.size(), 3u);
  EXPECT_EQ(cell.dof(), 24);
  EXPECT_EQ(cell.object.grasps.size(), 12u);
  EXPECT_EQ(cell.arms[0].ik->method(), "spherical-wrist");
  EXPECT_NEAR(cell.arms[0].home[1], -M_PI / 2, 1e-12);  // degrees in the file, radians inside
  EXPECT_NEAR(cell.initial.config.object.translation().x(), 0.22, 1e-12);
  EXPECT_EQ(cell.initial.resting_on, "table");
  // Bounding-box inertia of a 4 kg 0.30 x 0.14 x 0.12 box.
  EXPECT_TRUE(cell.object.inertia_from_bounds);
  EXPECT_NEAR(cell.object.I_C(2, 2), 4.0 * (0.30 * 0.30 + 0.14 * 0.14) / 12, 1e-12);
  // The goal is the box turned half a turn.
  EXPECT_NEAR(cell.goal.config.object.linear()(0, 0), -1.0, 1e-12);
}

TEST(Scene, MisspelledUrdfNamesFileLineAndPath) {
  const std::string p = onlyProblem("misspelled_urdf");
  EXPECT_NE(
      p.find(
          "misspelled_urdf.yaml:14:11: error: arm 'right': URDF file '../../../assets/robots/pum560.urdf' not found"),
      std::string::npos)
      << p;
}

TEST(Scene, UnknownFrameListsTheFrames) {
  const std::string p = onlyProblem("unknown_frame");
  EXPECT_NE(p.find("unknown_frame.yaml:22:19: error: arm 'far': no frame 'gripper'"), std::string::npos) << p;
  EXPECT_NE(p.find("(it has: base_link, link_1"), std::string::npos) << p;
}

TEST(Scene, MissingMeshNamesTheMesh) {
  const std::string p = onlyProblem("missing_mesh");
  EXPECT_NE(p.find("missing_mesh.yaml:67:16: error: obstacle 'column' shape 1: mesh '"), std::string::npos) << p;
  EXPECT_NE(p.find("meshes/column.stl': file not found"), std::string::npos) << p;
}

TEST(Scene, CollidingInitialConfigurationNamesThePair) {
  const std::string p = onlyProblem("colliding_initial");
  EXPECT_NE(p.find("colliding_initial.yaml:73:3: error: initial configuration collides: box hits divider"),
            std::string::npos)
      << p;
}

TEST(Scene, UnreachableGoalGraspIsReported) {
  const std::string p = onlyProblem("unreachable_goal_grasp");
  // Every branch's verdict, and the target in scene-file syntax (pastes into a scene or a test).
  EXPECT_NE(p.find("unreachable_goal_grasp.yaml:80:17: error: goal: arm 'far' cannot reach grasp 'top_middle' "
                   "(spherical-wrist IK, 8 branches: 8 out of reach; target in the arm's base frame "
                   "{xyz: [1.45, 0, 0.57], rpy: [180, 0, 180]})"),
            std::string::npos)
      << p;
}

TEST(Scene, BadValuesAreAllReported) {
  const SceneCheck check = checkScene(scene("bad_values"));
  ASSERT_EQ(check.problems.size(), 3u);
  EXPECT_NE(check.problems[0].toString().find(":15:5: error: arm 2: unknown key 'bse'"), std::string::npos);
  EXPECT_NE(check.problems[1].toString().find(
                ":18:20: error: arm 'right' home: joint 3 (joint_3) 300 deg is outside its limits -45 .. 225 deg"),
            std::string::npos)
      << check.problems[1].toString();
  EXPECT_NE(check.problems[2].toString().find(":28:9: error: object mass (kg): must be positive, got -4"),
            std::string::npos);
}

TEST(Scene, SyntaxErrorsCarryTheirPlace) {
  const std::string p = onlyProblem("syntax_error");
  EXPECT_NE(p.find("syntax_error.yaml:31:5: error: YAML syntax:"), std::string::npos) << p;
  EXPECT_ERROR_CONTAINS(loadScene(scene("syntax_error")), "syntax_error.yaml:31:5");
  EXPECT_ERROR_CONTAINS(loadScene(scene("no_such_scene")), "cannot open the scene file");
}

TEST(Scene, GraspTargetsRoundTripThroughIk) {
  const auto cell = loadScene(testutil::sourcePath("assets/scenes/three_puma_box.yaml"));
  const int left = cell->findArm("left");
  const int grasp = cell->object.findGrasp("top_middle");
  const Eigen::Isometry3d target = cell->graspTarget(left, grasp, cell->initial.config.object);
  const auto& arm = cell->arms[static_cast<std::size_t>(left)];
  const IkResult r = arm.ik->track(target, arm.home);
  ASSERT_TRUE(r.ok()) << r.reason;
  // The tool then sits on the box's top face, pointing down.
  KinematicData data(*arm.model);
  forwardKinematics(*arm.model, data, r.q, arm.X_WB);
  const Eigen::Isometry3d X_WT = data.X_WL[static_cast<std::size_t>(arm.end_effector_link)];
  EXPECT_NEAR((X_WT.translation() - Eigen::Vector3d(0.22, 0, 0.57)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(X_WT.linear().col(2).z(), -1.0, 1e-9);
}

TEST(Scene, PoseTextRoundTripsThroughTheSceneSyntax) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.25, -1.5, 0.125;
  X.linear() = (Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-20 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  EXPECT_EQ(formatPose(X), "{xyz: [0.25, -1.5, 0.125], rpy: [10, -20, 30]}");
}

namespace {

// A variant of the sound scene written to a temporary folder, URDF paths made absolute.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(testutil::sourcePath("tests/data/scenes/sound.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (std::size_t at; (at = s.find("../../../assets/")) != std::string::npos;)
    s.replace(at, 16, testutil::sourcePath("assets/"));
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_scene_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << s;
  return path;
}

}  // namespace

TEST(Scene, IkThatDoesNotFitTheArmSaysWhy) {
  const std::string p = onlyProblemOf(variant("wrong_ik", "ik: puma560", "ik: scara"));
  EXPECT_NE(
      p.find(":11:9: error: arm 'left': scara IK: the chain to 'tool' of model 'puma560' has 6 joints, expected 4"),
      std::string::npos)
      << p;
}

TEST(Scene, GraspedStatesSolveTheirArmsByIk) {
  const std::string path =
      variant("held", "  arms: {left: home, right: home, far: home}\n\ngoal:",
              "  grasps: {left: top_middle}\n  arms: {left: grasp, right: home, far: home}\n\ngoal:");
  const SceneCheck check = checkScene(path);
  for (const auto& p : check.problems) ADD_FAILURE() << p.toString();
  ASSERT_TRUE(check.ok());
  const Workcell& cell = *check.workcell;
  const auto& arm = cell.arms[0];
  KinematicData data(*arm.model);
  forwardKinematics(*arm.model, data, cell.initial.config.arms[0], arm.X_WB);
  const Eigen::Isometry3d expected = cell.initial.config.object * cell.object.grasps[1].X_OG;
  EXPECT_LT((data.X_WL[static_cast<std::size_t>(arm.end_effector_link)].translation() - expected.translation()).norm(),
            1e-9);
  // The gripper touches the box: allowed for the holding arm only.
  EXPECT_FALSE(cell.allowedContacts(*check.world, cell.initial).empty());
}

TEST(Scene, ArmAtWrongJointsForItsGraspIsReported) {
  const std::string p =
      onlyProblemOf(variant("wrong_hold", "  arms: {left: home, right: home, far: home}\n\ngoal:",
                            "  grasps: {left: top_middle}\n  arms: {left: [0, -90, 90, 0, 0, 0]}\n\ngoal:"));
  EXPECT_NE(p.find("initial: arm 'left' holds grasp 'top_middle' but its joints put the end effector"),
            std::string::npos)
      << p;
}

// Damaged scenes never crash the reader: every mutation of the sound scene (a line dropped, a
// character changed, a line duplicated) is either still sound or gets located problems.
TEST(Scene, DamagedScenesNeverCrashTheReader) {
  const std::string path = variant("damaged", "name: three_puma_box", "name: three_puma_box");
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  Rng rng(testutil::seed(41));
  const char junk[] = "{}[]:,-#'\" x9.";
  int sound = 0, broken = 0;
  for (int k = 0; k < testutil::cases(40); ++k) {
    std::vector<std::string> copy = lines;
    const std::size_t at = rng.below(copy.size());
    switch (rng.below(3)) {
      case 0:
        copy.erase(copy.begin() + static_cast<std::ptrdiff_t>(at));
        break;
      case 1:
        if (!copy[at].empty()) copy[at][rng.below(copy[at].size())] = junk[rng.below(sizeof(junk) - 1)];
        break;
      default:
        copy.insert(copy.begin() + static_cast<std::ptrdiff_t>(at), copy[at]);
        break;
    }
    {
      std::ofstream out(path);
      for (const auto& l : copy) out << l << "\n";
    }
    SceneCheck check;
    ASSERT_NO_THROW(check = checkScene(path)) << "mutation " << k << " at line " << at + 1;
    if (check.ok()) {
      ++sound;
    } else {
      ++broken;
      for (const auto& p : check.problems) EXPECT_FALSE(p.message.empty());
    }
  }
  EXPECT_GT(broken, 0);
  EXPECT_GT(sound, 0);
}
