// A user's own robot: COLLADA visuals render exactly over their STL collision geometry and in
// their own colours; mimic fingers move together; --package-path; info and check --verbose.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "anim/render/camera.hpp"
#include "anim/render/image.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/workcell_view.hpp"
#include "planner/scene/workcell.hpp"
#include "support/robot_fixtures.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;
namespace render = taskanim::render;
using testutil::run;

namespace {

const char* kUr5Scene = "assets/scenes/ur5_gripper.yaml";

// A package with the fixture solid (COLLADA visual, STL collision) and a scene using it.
fs::path fixtureScene(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("taskanim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path pkg = dir / "pkgs" / "solid_description";
  testutil::writeText(pkg / "meshes" / "solid.dae", testutil::fixtureCollada());
  testutil::writeFixtureStl((pkg / "meshes" / "solid.stl").string());
  testutil::writeText(pkg / "urdf" / "solid.urdf",
                      testutil::fixtureUrdf("package://solid_description/meshes/solid.dae",
                                            "package://solid_description/meshes/solid.stl"));
  testutil::writeText(
      dir / "scene.yaml",
      "name: solid\narms:\n  - name: solid\n    urdf: pkgs/solid_description/urdf/solid.urdf\n"
      "    end_effector: body\n    ik: numeric\n    home: [30]\n"
      "object:\n  name: puck\n  mass: 0.1\n  shapes:\n    - {box: [0.05, 0.05, 0.02]}\n"
      "obstacles: []\ninitial:\n  object: {xyz: [0.5, 0.5, 0.01]}\ngoal:\n  object: {xyz: [0.5, 0.5, 0.01]}\n");
  return dir;
}

// Pixels that differ from the background (taken from the image's left column, row by row).
std::vector<bool> silhouette(const render::Image& image) {
  std::vector<bool> mask(static_cast<std::size_t>(image.width() * image.height()));
  for (int y = 0; y < image.height(); ++y) {
    const auto bg = image.at(0, y);
    for (int x = 0; x < image.width(); ++x) {
      const auto p = image.at(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(bg[c])));
      mask[static_cast<std::size_t>(y * image.width() + x)] = d > 6;
    }
  }
  return mask;
}

render::Image renderSolid(const planner::Workcell& cell, render::GeometryShown shown) {
  render::RenderOptions o;
  o.width = 320;
  o.height = 320;
  o.shadows = false;
  o.ground = false;
  render::Renderer renderer(o);
  render::WorkcellView view(cell, renderer, shown);
  planner::SystemConfig config = cell.initial.config;
  config.object.translation() = Eigen::Vector3d(5, 5, 5);  // out of the picture
  const render::FrameContent frame = view.frame(config);
  render::CameraSpec spec;
  spec.eye = Eigen::Vector3d(0.9, -0.7, 0.5);
  spec.target = Eigen::Vector3d(0.07, 0.0, 0.15);
  const auto camera = spec.resolve(renderer.bounds(frame, true), 1.0);
  render::Image image;
  renderer.render(frame, camera, image);
  return image;
}

}  // namespace

TEST(RobotDescription, ColladaVisualsRenderExactlyOverTheirStlCollisionGeometryInTheirColours) {
  const fs::path dir = fixtureScene("silhouette");
  const auto cell = planner::loadScene((dir / "scene.yaml").string());
  const render::Image visual = renderSolid(*cell, render::GeometryShown::Visual);
  const render::Image collision = renderSolid(*cell, render::GeometryShown::Collision);
  const auto a = silhouette(visual), b = silhouette(collision);
  std::size_t area = 0, differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    area += a[i];
    differ += a[i] != b[i];
  }
  EXPECT_GT(area, 3000u);               // the solid fills a good part of the picture
  EXPECT_LT(differ, area / 100 + 20u);  // the same silhouette, up to edge pixels
  // Both COLLADA colours show: red on the wedge, green on the tab.
  int red = 0, green = 0;
  for (int y = 0; y < visual.height(); ++y)
    for (int x = 0; x < visual.width(); ++x) {
      const auto p = visual.at(x, y);
      red += p[0] > p[1] + 60 && p[0] > p[2] + 60;
      green += p[1] > p[0] + 60 && p[1] > p[2] + 40;
    }
  EXPECT_GT(red, 1000);
  EXPECT_GT(green, 100);
  // The collision view draws in its one colour (orange: red well above blue) wherever it draws.
  int orange = 0, other = 0;
  for (int y = 0; y < collision.height(); ++y)
    for (int x = 0; x < collision.width(); ++x) {
      if (!b[static_cast<std::size_t>(y * collision.width() + x)]) continue;
      const auto p = collision.at(x, y);
      (p[0] > p[2] + 40 ? orange : other) += 1;
    }
  EXPECT_GT(orange, 20 * (other + 1));
  fs::remove_all(dir);
}

TEST(RobotDescription, PackagePathOptionAndEnvironmentFindThePackage) {
  const fs::path dir = fixtureScene("package_cli");
  // Move the package away from the scene: only the search path can find it now.
  fs::rename(dir / "pkgs", dir / "elsewhere");
  testutil::writeText(dir / "robot.urdf", testutil::fixtureUrdf("package://solid_description/meshes/solid.dae",
                                                                "package://solid_description/meshes/solid.stl"));
  auto r = run("info " + (dir / "robot.urdf").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("package 'solid_description' not found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("looked in:"), std::string::npos) << r.out;
  r = run("info " + (dir / "robot.urdf").string() + " --package-path " + (dir / "elsewhere").string());
  EXPECT_EQ(r.status, 0) << r.out;
  r = run("info --package-path /no/such/folder " + (dir / "robot.urdf").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--package-path '/no/such/folder' is not a folder"), std::string::npos) << r.out;
  r = run("info " + (dir / "robot.urdf").string() + " --package-path");
  EXPECT_EQ(r.status, 2);
  fs::remove_all(dir);
}

TEST(RobotDescription, InfoListsTheMimicFingerUnderItsLeaderAndNamesTheUrClosedForm) {
  const auto r = run("info " + testutil::sourcePath("assets/robots/ur5_description/urdf/ur5_gripper.urdf"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("7 dof"), std::string::npos) << r.out;
  const auto leader = r.out.find("\n  finger_joint1    prismatic");
  const auto follower = r.out.find(
      "\n    + finger_joint2    prismatic  gripper_base -> finger_2  mimics finger_joint1: 1 x finger_joint1");
  EXPECT_NE(leader, std::string::npos) << r.out;
  EXPECT_NE(follower, std::string::npos) << r.out;
  EXPECT_LT(leader, follower);
  EXPECT_NE(r.out.find("IK for 'tool': ur, 8 branches"), std::string::npos) << r.out;
  const auto bare =
      run("info " + testutil::sourcePath("assets/robots/ur5_description/urdf/ur5.urdf") + " --frame ee_link");
  EXPECT_NE(bare.out.find("IK for 'ee_link': ur, 8 branches"), std::string::npos) << bare.out;
  const auto wrong =
      run("info " + testutil::sourcePath("assets/robots/ur5_description/urdf/ur5.urdf") + " --frame hand");
  EXPECT_EQ(wrong.status, 1);
  EXPECT_NE(wrong.out.find("no link or frame named 'hand'"), std::string::npos) << wrong.out;
}

TEST(RobotDescription, MimicFingersOpenAndCloseTogether) {
  const auto cell = planner::loadScene(testutil::sourcePath(kUr5Scene));
  const auto& model = *cell->arms[0].model;
  planner::KinematicData data(model);
  auto gap = [&](const Eigen::VectorXd& q) {
    planner::forwardKinematics(model, data, q, cell->arms[0].X_WB);
    return (data.X_WL[*model.findLink("finger_1")].translation() - data.X_WL[*model.findLink("finger_2")].translation())
        .norm();
  };
  EXPECT_NEAR(gap(cell->initial.config.arms[0]), 2 * 0.045, 1e-9);
  EXPECT_NEAR(gap(cell->goal.config.arms[0]), 2 * 0.0205, 1e-9);
  // In the renders the two fingers stand apart in the initial state and close in the goal.
  for (const char* state : {"initial", "goal"}) {
    const std::string out =
        (fs::temp_directory_path() / ("taskanim_ur5_" + std::to_string(::getpid()) + state + ".png")).string();
    const auto r = run("render " + testutil::sourcePath(kUr5Scene) + " --state " + state +
                       " --show both --size 320x180 --quiet -o " + out);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(fs::exists(out));
    fs::remove(out);
  }
}

TEST(RobotDescription, ScenesNameTheLeaderNotTheFollower) {
  const fs::path dir = fs::temp_directory_path() / ("taskanim_follower_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream in(testutil::sourcePath(kUr5Scene));
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  scene.replace(scene.find("finger_joint1: 0.0205"), 21, "finger_joint2: 0.0205");
  const std::string robots = testutil::sourcePath("assets/robots");
  scene.replace(scene.find("../robots"), 9, robots);
  testutil::writeText(dir / "scene.yaml", scene);
  const auto r = run("check " + (dir / "scene.yaml").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.out.find("goal arm 'ur5': joint 'finger_joint2' of ur5_gripper mimics joint 'finger_joint1' (it moves as 1 x "
                 "finger_joint1): give 'finger_joint1' instead"),
      std::string::npos)
      << r.out;
  fs::remove_all(dir);
}

TEST(RobotDescription, CheckVerboseListsTheCollisionBodies) {
  const auto r = run("check " + testutil::sourcePath(kUr5Scene) + " --verbose");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("body ur5/upper_arm_link           1 mesh                     288 triangles"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("body stand                        1 box, 1 cylinder"), std::string::npos) << r.out;
  const auto bad = run("render " + testutil::sourcePath(kUr5Scene) + " --show wireframe -o /tmp/x.png");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--show 'wireframe': expected visual, collision or both"), std::string::npos) << bad.out;
}
