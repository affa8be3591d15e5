// taskanim plan (the 3D planner) run as a user would: plan, validate, replay; clear failures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_util.hpp"

using testutil::CliRun;
using testutil::run;

namespace {

std::string temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_plan_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

using testutil::slurp;

}  // namespace

TEST(PlanCli, PlansTheHandOverValidatesAndReplaysIt) {
  const std::string out = temp("h.json"), again = temp("h2.json"), sheet = temp("h.png");
  const std::string scene = testutil::sourcePath("assets/scenes/puma_handover.yaml");
  const CliRun r = run("plan " + scene + " -o " + out + " --seed 4 --sheet " + sheet);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 transfer paths, 1 regrasps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("potential: done"), std::string::npos) << r.out;  // progress per stage
  EXPECT_NE(r.out.find("IK calls"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("human motion:"), std::string::npos) << r.out;  // robots only
  EXPECT_TRUE(std::filesystem::exists(sheet));
  const CliRun v = run("validate " + out + " --quiet");
  EXPECT_EQ(v.status, 0) << v.out;
  EXPECT_NE(v.out.find(": valid: "), std::string::npos) << v.out;
  // Same scene, same seed: the same bytes.
  ASSERT_EQ(run("plan " + scene + " -o " + again + " --seed 4 --quiet").status, 0);
  EXPECT_EQ(slurp(out), slurp(again));
  const std::string text = slurp(out);
  EXPECT_NE(text.find("\"version\": 4"), std::string::npos);  // transits rest after retreats and before approaches
  EXPECT_NE(text.find("\"rests\": ["), std::string::npos);
  EXPECT_NE(text.find("\"holding\": [{\"arm\": \"left\""), std::string::npos);
}

TEST(PlanCli, FailuresSayWhyExitOneAndWriteNothing) {
  const std::string out = temp("never.json");
  std::string scene = slurp(testutil::sourcePath("assets/scenes/puma_handover.yaml"));
  scene.replace(scene.find("mass: 1.0"), 9, "mass: 90");
  for (std::size_t at; (at = scene.find("../robots/")) != std::string::npos;)
    scene.replace(at, 10, testutil::sourcePath("assets/robots/"));
  const std::string heavy = temp("heavy.yaml");
  std::ofstream(heavy) << scene;
  const CliRun r = run("plan " + heavy + " -o " + out + " --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("taskanim plan: no manipulation path (invalid problem): the grasp set is empty"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));

  const CliRun usage = run("plan " + testutil::sourcePath("assets/scenes/puma_handover.yaml") + " --seed x");
  EXPECT_EQ(usage.status, 2);
  EXPECT_NE(usage.out.find("--seed 'x': expected a whole number >= 0"), std::string::npos) << usage.out;
  const CliRun threads = run("plan " + testutil::sourcePath("assets/scenes/puma_handover.yaml") + " -o " + out +
                             " --threads 0");
  EXPECT_EQ(threads.status, 2);
  EXPECT_NE(threads.out.find("--threads '0': expected a whole number in 1..64"), std::string::npos) << threads.out;
  const CliRun missing = run("plan /nonexistent/scene.yaml -o " + out);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("/nonexistent/scene.yaml"), std::string::npos) << missing.out;
}

TEST(PlanCli, TheSummarySaysWhenAHandSlidesOrTheObjectIsPutDown) {
  const std::string out = temp("summary.json");
  const CliRun slide = run("plan " + testutil::sourcePath("assets/scenes/general6r_slide.yaml") + " -o " + out + " --quiet");
  ASSERT_EQ(slide.status, 0) << slide.out;
  EXPECT_NE(slide.out.find("(0 intermediate grasp assignments, 1 slide)"), std::string::npos) << slide.out;
  const CliRun table =
      run("plan " + testutil::sourcePath("assets/scenes/puma_table_handover.yaml") + " -o " + out + " --quiet");
  ASSERT_EQ(table.status, 0) << table.out;
  EXPECT_NE(table.out.find("1 put-down)"), std::string::npos) << table.out;
  const CliRun plain = run("plan " + testutil::sourcePath("assets/scenes/puma_handover.yaml") + " -o " + out + " --quiet");
  EXPECT_EQ(plain.out.find("slide"), std::string::npos) << plain.out;
  std::filesystem::remove(out);
}

TEST(PlanCli, TwoBoxesSwapTablesTimedValidatedAndDrawnTaskByTask) {
  const std::string out = temp("swap.json"), sheet = temp("swap.png");
  const std::string scene = testutil::sourcePath("assets/scenes/puma_box_swap.yaml");
  const CliRun r = run("plan " + scene + " -o " + out + " --seed 3 --timing --sheet " + sheet);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 movable objects, one moved per task"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("task 1: 'red_box' out of the way, onto"), std::string::npos) << r.out;  // progress per task
  EXPECT_NE(r.out.find(": 3 object tasks (1 parked), "), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(sheet));
  const CliRun v = run("validate " + out);
  EXPECT_EQ(v.status, 0) << v.out;
  EXPECT_NE(slurp(out).find("\"object\": \"blue_box\""), std::string::npos);
  const CliRun check = run("check " + scene);
  EXPECT_NE(check.out.find("blue_box: 1 shape, 1 kg, 4 grasps"), std::string::npos) << check.out;
  std::filesystem::remove(out);
  std::filesystem::remove(sheet);
}

// With a person in the plan, the summary measures the hands' motions (docs/humanik.md).
TEST(PlanCli, APersonsHandMotionsAreMeasured) {
  const std::string out = temp("chess.json");
  const CliRun r = run("plan " + testutil::sourcePath("assets/scenes/human_chess_box.yaml") + " -o " + out + " --seed 1");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto at = r.out.find("human motion: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  int motions = 0;
  double median = 0, worst = 0;
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "human motion: %d hand motions; hand path / straight distance median %lf, worst %lf",
                        &motions, &median, &worst),
            3)
      << r.out.substr(at);
  EXPECT_GE(motions, 4);  // two hands reach, carry and go back to rest
  // Both hands closed onto the box (flat palms) while they held it (hand_closing.hpp).
  EXPECT_NE(r.out.find("fingers: 2 holds: 2 closed onto the object, 0 partly"), std::string::npos) << r.out;
  EXPECT_GE(median, 1.0);
  EXPECT_GE(worst, median);
  // taskanim motion lists the same motions one by one, and as CSV.
  const std::string csv = temp("chess.csv");
  const CliRun m = run("motion " + out + " --csv " + csv);
  ASSERT_EQ(m.status, 0) << m.out;
  EXPECT_NE(m.out.find("segment stroke kind"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("person.left"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find(": " + std::to_string(motions) + " hand motions: "), std::string::npos) << m.out;
  const std::string table = slurp(csv);
  EXPECT_EQ(table.rfind("segment,stroke,kind,hand,length_m,distance_m,ratio,straight_way_blocked,reversals,"
                        "reversing_joint,jerk_over_path_profile,jerk_over_straight_reach,duration_s,peak_speed_m_s,"
                        "duration_over_mtm,leading\n", 0), 0u);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), motions + 1) << table;
  // Each stroke's duration and its hand's peak speed, printed and in the CSV: a person's pace.
  EXPECT_NE(m.out.find("time s   peak  /MTM"), std::string::npos) << m.out;
  std::istringstream rows(table);
  std::string row;
  std::getline(rows, row);
  while (std::getline(rows, row)) {
    std::vector<std::string> f;
    std::stringstream cells(row);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 16u) << row;
    const double length = std::stod(f[4]), duration = std::stod(f[12]), peak = std::stod(f[13]);
    EXPECT_GT(duration, 0.1) << row;
    EXPECT_LT(duration, 2.0) << row;
    EXPECT_LE(peak, 1.2) << row;
    if (f[15] == "1" && length >= 0.1) {
      EXPECT_GE(peak, 0.5) << row;
    }
  }
  std::filesystem::remove(csv);
  std::filesystem::remove(out);
}

// taskanim motion: a plan without a person has no human motion; a missing file is named.
TEST(PlanCli, MotionSaysWhenThereIsNoHumanMotionAndNamesAMissingFile) {
  const std::string out = temp("pumas.json");
  ASSERT_EQ(run("plan " + testutil::sourcePath("assets/scenes/puma_handover.yaml") + " -o " + out + " --seed 4 --quiet").status, 0);
  const std::string csv = temp("pumas_motion.csv");
  const CliRun m = run("motion " + out + " --csv " + csv);
  EXPECT_EQ(m.status, 0) << m.out;
  EXPECT_NE(m.out.find("no human motion"), std::string::npos) << m.out;
  std::ifstream table(csv);  // the header, and no rows
  std::string header, row;
  ASSERT_TRUE(std::getline(table, header)) << csv;
  EXPECT_EQ(header.rfind("segment,stroke,kind,hand,", 0), 0u) << header;
  EXPECT_FALSE(std::getline(table, row)) << row;
  std::filesystem::remove(csv);
  const CliRun missing = run("motion " + temp("nowhere.json"));
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("nowhere.json"), std::string::npos) << missing.out;
  const CliRun usage = run("motion");
  EXPECT_EQ(usage.status, 2);
  EXPECT_NE(usage.out.find("expected a manipulation path file"), std::string::npos) << usage.out;
  std::filesystem::remove(out);
}

// A scene without a movable object plans no manipulation: a clear error, nothing written.
TEST(PlanCli, ASceneWithoutAnObjectSaysSoAndWritesNothing) {
  const std::string out = temp("desk.json");
  const CliRun r = run("plan " + testutil::sourcePath("assets/scenes/human_desk.yaml") + " -o " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("the scene has no movable object to plan for"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
  const CliRun c = run("check " + testutil::sourcePath("assets/scenes/human_desk.yaml"));
  EXPECT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("(arms; no movable object)"), std::string::npos) << c.out;
}
