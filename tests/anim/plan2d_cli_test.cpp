// taskanim plan2d and taskanim validate, run as a user would.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test_util.hpp"

using testutil::CliRun;
using testutil::run;

namespace {
std::string temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_plan2d_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
}  // namespace

TEST(Plan2dCli, PlansTheExampleAndItsPathValidates) {
  const std::string out = temp("a.json"), sheet = temp("a.png");
  const CliRun r = run("plan2d " + testutil::sourcePath("assets/scenes/scara_2d.yaml") + " -o " + out + " --sheet " +
                       sheet + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("8 transfer paths, 7 regrasps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("times: arm grid"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(sheet));
  const CliRun v = run("validate " + out + " --quiet");
  EXPECT_EQ(v.status, 0) << v.out;
  EXPECT_NE(v.out.find(": valid: 17 segments (8 transfer paths)"), std::string::npos) << v.out;

  // The renderer plays a saved path (the scene from the path file).
  const std::string replay = temp("replay.png");
  const CliRun rr = run("render --path " + out + " -o " + replay + " --quiet");
  EXPECT_EQ(rr.status, 0) << rr.out;
  EXPECT_TRUE(std::filesystem::exists(replay));
  // ... from the camera asked for (it was the scene's view whatever the command line said).
  const std::string above = temp("above.png");
  const CliRun ra = run("render --path " + out + " -o " + above + " --camera 30,60 --quiet");
  EXPECT_EQ(ra.status, 0) << ra.out;
  auto bytes = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_NE(bytes(above), bytes(replay));

  // A path that no longer holds: validate lists the problem and fails.
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"kind\": \"transfer\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "\"kind\": \"transit\"");
  const std::string broken = temp("broken.json");
  std::ofstream(broken) << text;
  const CliRun b = run("validate " + broken + " --quiet");
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.out.find("INVALID"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("are both transit paths"), std::string::npos) << b.out;
}

TEST(Plan2dCli, SamePathBytesWithOneThreadOrTwo) {
  const std::string scene = testutil::sourcePath("assets/scenes/scara_2d.yaml");
  const std::string one = temp("one.json"), two = temp("two.json");
  ASSERT_EQ(run("plan2d " + scene + " --min-regrasps --threads 1 --quiet -o " + one).status, 0);
  ASSERT_EQ(run("plan2d " + scene + " --min-regrasps --threads 2 --quiet -o " + two).status, 0);
  auto read = [](const std::string& f) {
    std::ifstream in(f);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(read(one), read(two));
  EXPECT_GT(read(one).size(), 10000u);
}

TEST(Plan2dCli, NoSolutionGivesTheReasonAndWritesNothing) {
  const std::string out = temp("blocked.json");
  const CliRun r = run("plan2d " + testutil::sourcePath("assets/scenes/scara_2d_blocked.yaml") + " -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no manipulation path (goal unreachable): the object cannot reach its goal on the grid"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("arm grid: 268435456 cells"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Plan2dCli, UsageErrors) {
  const std::string scene = testutil::sourcePath("assets/scenes/scara_2d.yaml");
  EXPECT_EQ(run("plan2d " + scene).status, 2);
  const CliRun video = run("plan2d " + scene + " -o x.json --video x.avi");
  EXPECT_EQ(video.status, 2);
  EXPECT_NE(video.out.find("--video 'x.avi': the file name must end in .mp4"), std::string::npos);
  EXPECT_EQ(run("plan2d --help").status, 0);
  EXPECT_EQ(run("validate").status, 2);
  const CliRun missing = run("validate /nonexistent.json");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("/nonexistent.json: cannot read the manipulation path file"), std::string::npos);
  const CliRun bad = run("plan2d " + testutil::sourcePath("assets/scenes/three_puma_box.yaml") + " -o x.json");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("no plan2d: section"), std::string::npos) << bad.out;
}
