// Sliding grasps (thesis 4.4): neighbouring grasp assignments, a plan in which one hand slides
// along the bar while the other holds it, the slide in the path file, and the validator's check
// that a sliding hand stays on the object.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "planner/model/kinematics.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/validate/validator.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;
using namespace planner::plan3d;

namespace {

std::string scene(const std::string& name) {
  return testutil::scenePath(name);
}

// The slide scene with its `sliding:` setting replaced, and the error reading it gives.
std::string slidingError(const std::string& setting) {
  return testutil::plan3dError(
      testutil::replaced(testutil::shippedScene("general6r_slide"), "sliding: {distance: 0.05, angle: 1}", setting));
}

}  // namespace

TEST(Sliding, NeighboursDifferInOneHandsNearbyLocationAndTheOtherHoldsStill) {
  const Plan3dProblem p = loadPlan3dProblem(scene("general6r_slide"));
  ASSERT_TRUE(p.settings.sliding.enabled);
  std::size_t pairs = 0;
  for (int a = 0; a < static_cast<int>(p.grasps.size()); ++a)
    for (int b : p.slides[static_cast<std::size_t>(a)]) {
      ++pairs;
      const int m = p.slider(a, b);
      ASSERT_GE(m, 0);
      const auto& A = p.grasps.assignments[static_cast<std::size_t>(a)];
      const auto& B = p.grasps.assignments[static_cast<std::size_t>(b)];
      const auto& ga = p.cell->object.grasps[static_cast<std::size_t>(A.of(m)->location)].X_OG;
      const auto& gb = p.cell->object.grasps[static_cast<std::size_t>(B.of(m)->location)].X_OG;
      EXPECT_NEAR((ga.translation() - gb.translation()).norm(), 0.045, 1e-9);  // the next location along
      EXPECT_TRUE(std::binary_search(p.slides[static_cast<std::size_t>(b)].begin(),
                                     p.slides[static_cast<std::size_t>(b)].end(), a));  // and back
    }
  EXPECT_GT(pairs, 100u);
  // Without `sliding:` there are none.
  const Plan3dProblem bar = loadPlan3dProblem(scene("general6r_bar"));
  for (const auto& list : bar.slides) EXPECT_TRUE(list.empty());
  // Its settings are checked.
  EXPECT_NE(slidingError("sliding: {distance: -1}").find("plan3d sliding distance (m)"), std::string::npos);
  EXPECT_NE(slidingError("sliding: {far: 1}").find("plan3d sliding: unknown key 'far'"), std::string::npos);
}

TEST(Sliding, OneHandSlidesAlongTheBarWhileTheOtherHoldsItAndTheValidatorAgrees) {
  auto problem = std::make_shared<Plan3dProblem>(loadPlan3dProblem(scene("general6r_slide")));
  Plan3dOptions options;
  options.seed = 1;
  const PlanResult r = Plan3dPlanner(problem, options).solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  const Workcell& cell = *problem->cell;
  EXPECT_TRUE(validatePath(cell, r.path).ok());
  EXPECT_EQ(r.path.stats.at("slides"), 1);
  const PathSegment* slide = nullptr;
  std::size_t at = 0;
  for (std::size_t i = 0; i < r.path.segments.size(); ++i)
    if (!r.path.segments[i].slide.arm.empty()) slide = &r.path.segments[i], at = i;
  ASSERT_NE(slide, nullptr);
  ASSERT_EQ(slide->holding.size(), 1u);
  EXPECT_NE(slide->holding[0].arm, slide->slide.arm);
  // Only the sliding arm moves; its hand starts at one location and ends at the other.
  const int m = cell.findManipulator(slide->slide.arm);
  const auto a = static_cast<std::size_t>(cell.manipulator(m).arm);
  KinematicData data(*cell.arms[a].model);
  for (const auto& q : slide->configs)
    for (std::size_t other = 0; other < q.arms.size(); ++other)
      if (other != a) {
        EXPECT_EQ(q.arms[other], slide->configs.front().arms[other]);
      }
  for (const auto& [config, grasp] : {std::pair{&slide->configs.front(), slide->slide.from},
                                      std::pair{&slide->configs.back(), slide->slide.to}}) {
    const Eigen::Isometry3d X_WE =
        cell.arms[a].X_WB * linkPose(*cell.arms[a].model, data, config->arms[a], cell.manipulator(m).link);
    const Eigen::Isometry3d X_WG = config->object * cell.object.grasps[static_cast<std::size_t>(cell.object.findGrasp(grasp))].X_OG;
    EXPECT_LT((X_WE.translation() - X_WG.translation()).norm(), 1e-6) << grasp;
  }
  // The slide survives the path file.
  const std::string file = (std::filesystem::temp_directory_path() / "taskanim_slide_test.json").string();
  std::ofstream(file) << toJson(r.path);
  const ManipulationPath back = readManipulationPath(file);
  std::filesystem::remove(file);
  EXPECT_EQ(back.segments[at].slide.arm, slide->slide.arm);
  EXPECT_EQ(back.segments[at].slide.from, slide->slide.from);
  EXPECT_EQ(back.segments[at].slide.to, slide->slide.to);
  // A hand that leaves the bar halfway through its slide is caught.
  ManipulationPath off = r.path;
  auto& mid = off.segments[at].configs[off.segments[at].configs.size() / 2];
  mid.arms[a][1] += 0.05;
  const ValidationReport v = validatePath(cell, off);
  ASSERT_FALSE(v.ok());
  bool left = false;
  for (const auto& p : v.problems) left = left || p.message.find("leaves the object while sliding") != std::string::npos;
  EXPECT_TRUE(left) << v.problems.front().message;
}
