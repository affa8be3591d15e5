// The planner on scenes nobody tuned it for: a fixed sample of the generated variants of
// scripts/make_variants.py (tests/data/variants: `scripts/make_variants.py tests/data/variants -n
// 10 --seed 1`), ten moved with one hand (mug, parcel, standing book) and ten boxes carried with
// two, among 0 to 3 obstacles. docs/benchmarks.md, "Generated variants", has the full study.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "humanik/figure.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/object_sequence.hpp"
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

}  // namespace

// Every variant the scene check finds reachable (some hand holds the object without collision
// at its start and at its goal) plans and validates, but at most one of them; the unreachable
// share stays what was measured.
TEST(GeneratedVariantsEndToEnd, FixedSampleOfTwenty) {
  const std::vector<std::string> names = variantNames();
  ASSERT_EQ(names.size(), 20u);
  int unreachable = 0, solvable = 0, valid = 0, strokes = 0, steady = 0;
  std::string failures;
  for (const std::string& name : names) {
    const planner::SceneDocument doc = variant(name);
    if (!planner::checkSceneDocument(doc, humanik::makeIkSolver, false).problems.empty()) {
      ++unreachable;
      continue;
    }
    ++solvable;
    const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
    const planner::PlanResult r = planner::plan3d::scenePlanner(doc, cell, {})->solve(planner::Termination::after(60));
    const bool ok = r.ok() && planner::validatePath(*cell, r.path).ok();
    if (!ok) {
      failures += name + ": " + (r.ok() ? "not valid" : r.reason) + "\n";
      continue;
    }
    ++valid;
    const planner::plan3d::HumanMotionSummary m = planner::plan3d::summarizeHumanMotion(*cell, r.path);
    strokes += m.motions;
    steady += m.steady;
  }
  EXPECT_LE(unreachable, 3) << "measured: 2 of 20";
  EXPECT_GE(valid, solvable - 1) << failures;  // measured: every solvable one
  EXPECT_GT(steady, 0);
  RecordProperty("strokes", strokes);
}
