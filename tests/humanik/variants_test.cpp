// The planner on scenes nobody tuned it for: a fixed sample of the generated variants of
// scripts/make_variants.py (tests/data/variants: `scripts/make_variants.py tests/data/variants -n
// 10 --seed 1`), ten moved with one hand (mug, parcel, standing book) and ten boxes carried with
// two, among 0 to 3 obstacles. docs/benchmarks.md, "Generated variants", has the full study.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "humanik/figure.hpp"
#include "planner/core/manipulation_path.hpp"
#include "planner/plan3d/end_holds.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/validate/validator.hpp"
#include "test_util.hpp"

namespace {

const char* kDir = "tests/data/variants";

std::vector<std::string> variantNames() {
  std::ifstream f(testutil::sourcePath(std::string(kDir) + "/variants.tsv"));
  std::vector<std::string> out;
  std::string line;
  std::getline(f, line);  // the header
  while (std::getline(f, line))
    if (!line.empty()) out.push_back(line.substr(0, line.find('\t')));
  return out;
}

planner::SceneDocument variant(const std::string& name) {
  const std::string path = std::string(kDir) + "/" + name + ".yaml";
  return planner::parseSceneDocument(testutil::slurp(testutil::sourcePath(path)), name + ".yaml",
                                     testutil::sourcePath(kDir));
}

// Plans the scene (60 s at most) and validates the path: "" when both succeed, else why not.
std::string planFails(const planner::SceneDocument& doc, planner::plan3d::HumanMotionSummary* motion = nullptr,
                      planner::ManipulationPath* path = nullptr) {
  const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
  const planner::PlanResult r = planner::plan3d::scenePlanner(doc, cell, {})->solve(planner::Termination::after(60));
  if (!r.ok()) return r.reason;
  if (!planner::validatePath(*cell, r.path).ok()) return "not valid";
  if (motion) *motion = planner::plan3d::summarizeHumanMotion(*cell, r.path);
  if (path) *path = r.path;
  return "";
}

// The ends where no assignment of the scene's grasp classes holds its object (end_holds.hpp).
std::vector<planner::plan3d::UnheldEnd> unheldEnds(const planner::SceneDocument& doc) {
  const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
  return planner::plan3d::unheldEnds(planner::plan3d::loadPlan3dProblem(doc, cell));
}

}  // namespace

// A box each hand reaches alone where it starts, close in front of the person and turned, but
// that no two-hand hold fits: the check says so (and the variants' sweep counts it unreachable),
// where the same box further out passes.
TEST(GeneratedVariants, TheCheckRefusesABoxNoTwoHandHoldFits) {
  const std::string close = testutil::sourcePath(std::string(kDir) + "/two_hands_box_too_close.yaml");
  const testutil::CliRun refused = testutil::run("check " + close);
  EXPECT_EQ(refused.status, 1) << refused.out;
  EXPECT_NE(refused.out.find("two_hands_box_too_close.yaml: error: initial: no motion grasp assignment holds 'box' "
                             "without collision here (classes: 1 arm, 2 arms)"),
            std::string::npos)
      << refused.out;
  EXPECT_EQ(refused.out.find("no arm reaches any grasp location"), std::string::npos) << refused.out;  // each hand does
  const auto ends = unheldEnds(planner::readSceneDocument(close));
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(ends[0].end, "initial");
  const testutil::CliRun passed = testutil::run("check " + testutil::sourcePath(std::string(kDir) + "/two_hands_s1_000.yaml"));
  EXPECT_EQ(passed.status, 0) << passed.out;
}

// Every variant the scene check finds reachable (some hand holds the object without collision
// at its start and at its goal, and some assignment of its grasp classes: both hands at once for
// the box) plans and validates, but at most one of them; the unreachable
// share stays what was measured.
TEST(GeneratedVariantsEndToEnd, FixedSampleOfTwenty) {
  const std::vector<std::string> names = variantNames();
  ASSERT_EQ(names.size(), 20u);
  int unreachable = 0, solvable = 0, valid = 0, strokes = 0, steady = 0;
  std::string failures;
  for (const std::string& name : names) {
    const planner::SceneDocument doc = variant(name);
    if (!planner::checkSceneDocument(doc, humanik::makeIkSolver, false).problems.empty() || !unheldEnds(doc).empty()) {
      ++unreachable;
      continue;
    }
    ++solvable;
    planner::plan3d::HumanMotionSummary m;
    if (const std::string why = planFails(doc, &m); !why.empty()) {
      failures += name + ": " + why + "\n";
      continue;
    }
    ++valid;
    strokes += m.motions;
    steady += m.steady;
  }
  EXPECT_LE(unreachable, 3) << "measured: 2 of 20";
  EXPECT_GE(valid, solvable - 1) << failures;  // measured: 17 of 18 (the issue asks 95 %)
  EXPECT_GT(steady, 0);
  RecordProperty("strokes", strokes);
}

namespace {

// Test scene `name` (tests/data/scenes) with its object's start line `start` moved to (x, y,
// yaw) on the table top and the obstacle pose text `obstacle` replaced by `moved`.
std::string movedScene(const std::string& name, const std::string& start, double x, double y, double yaw,
                       const std::string& obstacle, const std::string& moved) {
  std::string text = testutil::slurp(testutil::sourcePath("tests/data/scenes/" + name));
  char at[128];
  std::snprintf(at, sizeof at, "object: {xyz: [%.4f, %.4f, 0.72], rpy: [0, 0, %.2f]}", x, y, yaw);
  EXPECT_NE(text.find(start), std::string::npos) << name;
  EXPECT_NE(text.find(obstacle), std::string::npos) << name;
  text.replace(text.find(start), start.size(), at);
  text.replace(text.find(obstacle), obstacle.size(), moved);
  return text;
}

// human_parcel_over_book.yaml with the parcel's start moved and turned and the book standing
// across the line from there to the goal, halfway.
std::string parcelPastBook(double x, double y, double yaw) {
  const double gx = 0.55, gy = 0.05;
  char stood[128];
  std::snprintf(stood, sizeof stood, "{box: [0.03, 0.17, 0.24], xyz: [%.4f, %.4f, 0.84], rpy: [0, 0, %.2f]",
                0.5 * (x + gx), 0.5 * (y + gy), std::atan2(gy - y, gx - x) * 180 / M_PI);
  return movedScene("human_parcel_over_book.yaml", "object: {xyz: [0.50, -0.28, 0.72], rpy: [0, 0, 20]}", x, y, yaw,
                    "{box: [0.03, 0.17, 0.24], xyz: [0.525, -0.115, 0.84], rpy: [0, 0, 81.4]", stood);
}

// human_box_over_cup.yaml with the box's start moved and turned and the cup halfway from there
// to the goal.
std::string boxOverCup(double x, double y, double yaw) {
  char stood[64];
  std::snprintf(stood, sizeof stood, "xyz: [%.4f, %.4f, 0.77]", 0.5 * (x + 0.56), 0.5 * (y + 0.24));
  return movedScene("human_box_over_cup.yaml", "object: {xyz: [0.56, -0.24, 0.72], rpy: [0, 0, 0]}", x, y, yaw,
                    "xyz: [0.56, 0.0, 0.77]", stood);
}

// Where the seeded start poses are drawn: uniformly in x, y (m) and yaw (deg).
struct StartPoses {
  unsigned seed;
  double x[2], y[2], yaw[2];
};

// Plans and validates `scene` at ten start poses drawn from `poses`: how many do; why the
// others do not goes to `failures`, and each valid path to `valid_path`.
int validAtSeededStarts(const StartPoses& poses, const std::function<std::string(double, double, double)>& scene,
                        std::string& failures,
                        const std::function<void(const planner::ManipulationPath&)>& valid_path = nullptr) {
  std::mt19937 rng(poses.seed);
  std::uniform_real_distribution<double> x(poses.x[0], poses.x[1]), y(poses.y[0], poses.y[1]),
      yaw(poses.yaw[0], poses.yaw[1]);
  int valid = 0;
  for (int i = 0; i < 10; ++i) {
    const double px = x(rng), py = y(rng), turn = yaw(rng);
    const planner::SceneDocument doc =
        planner::parseSceneDocument(scene(px, py, turn), "seeded.yaml", testutil::sourcePath("tests/data/scenes"));
    planner::ManipulationPath path;
    if (const std::string why = planFails(doc, nullptr, &path); !why.empty()) {
      failures += std::to_string(px) + ", " + std::to_string(py) + ", " + std::to_string(turn) + ": " + why + "\n";
      continue;
    }
    ++valid;
    if (valid_path) valid_path(path);
  }
  return valid;
}

// The highest the object's origin rises along the path (m above the table top).
double highestLift(const planner::ManipulationPath& path) {
  double top = 0;
  for (const auto& s : path.segments)
    for (const auto& c : s.configs) top = std::max(top, c.object.translation().z() - 0.72);
  return top;
}

}  // namespace

// Issue 31's parcel past a book: the parcel at the person's right front goes to the table's
// middle past a standing book in the way, from ten seeded start poses. Measured: 9 of 10 since
// the potential's vertical steps near the table cost half (7 before: the way round the book's
// near end, hard to link with transits). Before the potential's easy-reach regions,
// the scene's own pose did not plan (RPP* led the parcel round the book's far end, beyond the
// hand's reach; the issue reports 0 of 5).
TEST(ObstacleCarryEndToEnd, ParcelPastAStandingBook) {
  std::string failures;
  EXPECT_GE(validAtSeededStarts({5, {0.45, 0.58}, {-0.36, -0.22}, {-180, 180}}, parcelPastBook, failures), 9)
      << failures;
}

// Issue 31's two-hand carry over an obstacle: the box at the person's right front goes to their
// left front over the cup halfway, from ten seeded start poses (moved up to 5 cm, turned up to
// 30 deg: a box a person sets down in front of themselves). Measured: 9 of 10 plan and
// validate, 8 of them lifting the box over the cup (its base 10 cm up or more). Without the
// potential's reach slack for control points off the object's centre and its cheaper vertical
// steps, the scene's own pose planned with 5 changes of grasp, round the cup's near side.
TEST(ObstacleCarryEndToEnd, BoxCarriedOverACupWithBothHands) {
  std::string failures;
  int over = 0;
  const int valid = validAtSeededStarts({3, {0.52, 0.62}, {-0.30, -0.22}, {-30, 30}}, boxOverCup, failures,
                                        [&](const planner::ManipulationPath& path) { over += highestLift(path) >= 0.10; });
  EXPECT_GE(valid, 9) << failures;
  EXPECT_GE(over, 7);
}

// Issue 31's elbows round obstacles: the person lifts the toy robot out of the open box (its head
// just below the rim, the hand over the box's near wall and down into it) and sets it on the
// table, and puts the mug onto the shelf's board between its uprights. Each plans and validates
// at the scene's own pose; on seeded box and shelf poses (scripts/make_elbow_variants.py,
// docs/benchmarks.md) the share is lower: see there.
TEST(ObstacleCarryEndToEnd, ToyRobotComesOutOfTheOpenBox) {
  const auto doc = planner::readSceneDocument(testutil::sourcePath("tests/data/scenes/human_toy_out_of_box.yaml"));
  EXPECT_EQ(planFails(doc), "");
}

TEST(ObstacleCarryEndToEnd, MugGoesOntoTheShelfBetweenItsUprights) {
  const auto doc = planner::readSceneDocument(testutil::sourcePath("tests/data/scenes/human_mug_shelf.yaml"));
  EXPECT_EQ(planFails(doc), "");
}
