// The seated figure through the command line: check, render, reach and hands, run as a user would.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_util.hpp"

using testutil::CliRun;
using testutil::run;

namespace {

std::string temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_humanik_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The held-glasses test scene with one piece of text replaced, written beside the temp files
// with the asset paths made absolute.
std::string variant(const std::string& name, const std::string& from, const std::string& to,
                    const std::string& scene = "tests/data/scenes/human_glasses_held.yaml") {
  std::string text = readFile(testutil::sourcePath(scene));
  const std::string up = scene.rfind("assets/", 0) == 0 ? "../" : "../../../assets/";
  for (const std::string& dir : {up + "figures/", up + "props/"}) {
    for (std::size_t at = text.find(dir); at != std::string::npos; at = text.find(dir, at + 1))
      text.replace(at, dir.size(), testutil::sourcePath("assets/" + dir.substr(up.size())));
  }
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = temp(name);
  std::ofstream(path) << text;
  return path;
}

int lineOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

}  // namespace

TEST(HumanikCli, TheGlassesSceneIsSoundAndRenders) {
  const CliRun c = run("check " + testutil::sourcePath("assets/scenes/human_glasses.yaml"));
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("seated_human 57 dof, IK humanik"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("goal configuration: collision-free"), std::string::npos) << c.out;
  const CliRun held = run("check " + testutil::sourcePath("tests/data/scenes/human_glasses_held.yaml"));
  ASSERT_EQ(held.status, 0) << held.out;
  EXPECT_NE(held.out.find("goal: arm 'person' reaches grasp 'right_temple_up'"), std::string::npos) << held.out;
  const std::string png = temp("h.png");
  const CliRun r = run("render " + testutil::sourcePath("assets/scenes/human_glasses.yaml") + " -o " + png +
                       " --size 320x180 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  const CliRun info = run("info " + testutil::sourcePath("assets/figures/seated_human.urdf"));
  EXPECT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("57 dof, 87.000 kg"), std::string::npos) << info.out;  // 73 kg person, 14 kg chair
  EXPECT_NE(info.out.find("IK for 'left_palm': humanik (upper arm 0.2832 m, forearm 0.2703 m, on the chair's swivel)"),
            std::string::npos)
      << info.out;
  const CliRun chess = run("check " + testutil::sourcePath("assets/scenes/human_robot_chess.yaml"));
  EXPECT_EQ(chess.status, 0) << chess.out;
  EXPECT_NE(chess.out.find("goal: arm 'robot' reaches grasp 'robot_top'"), std::string::npos) << chess.out;
}

TEST(HumanikCli, SceneErrorsNameThePlace) {
  // A joint name that the figure does not have.
  std::string path = variant("bad_joint.yaml", "      right_elbow: 20\n", "      right_elbo: 20\n");
  CliRun r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(path + ":" + std::to_string(lineOf(path, "right_elbo:")) +
                       ":7: error: arm 'person' home: "
                       "no movable joint 'right_elbo'"),
            std::string::npos)
      << r.out;
  // A named joint outside its limits: the message points at the value.
  path = variant("bad_limit.yaml", "      right_elbow: 20\n", "      right_elbow: 170\n");
  r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.out.find(":" + std::to_string(lineOf(path, "right_elbow: 170")) + ":20: error: arm 'person' home: joint "),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(right_elbow) 170 deg is outside its limits 0 .. 150 deg"), std::string::npos) << r.out;
  // humanik needs a frame on a hand.
  path = variant("bad_frame.yaml", "end_effector: right_palm", "end_effector: nose_bridge");
  r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("frame 'nose_bridge'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("is not on a hand"), std::string::npos) << r.out;
  // A hand shape that does not exist.
  path = variant("bad_hand.yaml", "hand: pinch}", "hand: fist}");
  r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(":" + std::to_string(lineOf(path, "hand: fist")) + ":"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("grasp 'right_temple': unknown hand shape 'fist' (expected power, pinch, two-finger, flat-palm)"),
      std::string::npos)
      << r.out;
  // An unknown solver lists humanik among the known ones.
  path = variant("bad_ik.yaml", "ik: humanik", "ik: kondo");
  r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.out.find("unknown IK solver 'kondo' (expected auto, planar3, scara, spherical-wrist, puma560, ur, numeric "
                 "or humanik)"),
      std::string::npos)
      << r.out;
}

TEST(HumanikCli, ReachIsDeterministicAndWritesAPicture) {
  const std::string figure = testutil::sourcePath("assets/figures/seated_human.urdf");
  const std::string png = temp("reach.png"), csv_a = temp("a.csv"), csv_b = temp("b.csv");
  const std::string common = "reach --figure " + figure + " --arm left --samples 6000 --quiet -o " + png;
  const CliRun a = run(common + " --csv " + csv_a + " --threads 1");
  ASSERT_EQ(a.status, 0) << a.out;
  EXPECT_NE(a.out.find("left hand of seated_human:"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("envelope"), std::string::npos) << a.out;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  const CliRun b = run(common + " --csv " + csv_b + " --threads 2");
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_EQ(a.out, b.out);  // same seed, same envelope, whatever the threads
  EXPECT_EQ(readFile(csv_a), readFile(csv_b));
  EXPECT_EQ(readFile(csv_a).rfind("x,y,z\n", 0), 0u);
  const CliRun c = run("reach --figure " + figure + " --arm left --samples 6000 --quiet --seed 2 -o " + png);
  EXPECT_NE(a.out, c.out);  // another seed, other postures
}

TEST(HumanikCli, ReachUsageAndInputErrors) {
  const std::string figure = testutil::sourcePath("assets/figures/seated_human.urdf");
  const std::string out = temp("never.png");
  std::filesystem::remove(out);
  CliRun r = run("reach --figure " + figure + " --arm middle -o " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--arm 'middle': expected right or left"), std::string::npos) << r.out;
  r = run("reach --figure " + figure + " --arm right -o " + out + " --voxel 0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--voxel 0.5: expected 0.005 .. 0.2 m"), std::string::npos) << r.out;
  r = run("reach --figure /nonexistent/figure.urdf --arm right -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("/nonexistent/figure.urdf"), std::string::npos) << r.out;
  r = run("reach --figure " + testutil::sourcePath("assets/robots/puma560.urdf") + " --arm right -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("right_palm"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(HumanikCli, HandsCloseOntoTheTestObjects) {
  const std::string png = temp("hands.png");
  const CliRun r = run("hands --figure " + testutil::sourcePath("assets/figures/seated_human.urdf") + " -o " + png +
                       " --size 200x160");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("power grasp, 32 mm bar       5 fingers touch"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pinch, 24 mm ball            2 fingers touch: thumb, index"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("flat-palm support, tray      0 fingers touch"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(png));
}

TEST(HumanikCli, WornGoalErrorsNameThePlace) {
  const std::string scene = "assets/scenes/human_glasses.yaml";
  const std::string worn = "worn: {arm: person, frame: nose_bridge";
  std::string path = variant("worn_arm.yaml", worn, "worn: {arm: persona, frame: nose_bridge", scene);
  CliRun r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(":" + std::to_string(lineOf(path, "arm: persona")) + ":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("goal worn: no arm 'persona' (arms: person)"), std::string::npos) << r.out;
  path = variant("worn_frame.yaml", worn, "worn: {arm: person, frame: nose", scene);
  r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("goal worn: no frame 'nose' in arm 'person'"), std::string::npos) << r.out;
  path = variant("worn_object.yaml", "goal:\n  worn:", "goal:\n  object: {xyz: [0.3, 0, 1.3]}\n  worn:", scene);
  r = run("check " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("goal: a worn object's pose and support come from `worn`"), std::string::npos) << r.out;
}
