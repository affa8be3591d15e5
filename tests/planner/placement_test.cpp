// Putting the object down to change its grasp (`supports:` and stable placements): the lowest
// point of placed shapes against sampled surfaces, when an object rests on a support, the scene's
// errors, and a plan that passes the box through the middle table because no hand-over in the air
// exists, checked by the validator.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/core/random.hpp"
#include "planner/model/geometry.hpp"
#include "planner/plan3d/placement.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/validate/validator.hpp"
#include "scene_text.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

const std::string kTable = "assets/scenes/puma_table_handover.yaml";

std::string tableText() {
  return testutil::shippedScene("puma_table_handover");
}

using testutil::sceneProblems;

// The lowest z of a shape found by sampling its surface densely (boxes: corners; cylinders:
// rim points; spheres: the sphere).
double sampledLowest(const Shape& s, const Eigen::Isometry3d& X) {
  double low = 1e9;
  const int n = 720;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    if (s.type == ShapeType::Cylinder)
      for (double z : {-0.5 * s.length, 0.5 * s.length})
        low = std::min(low, (X * Eigen::Vector3d(s.radius * std::cos(a), s.radius * std::sin(a), z)).z());
    if (s.type == ShapeType::Sphere)
      for (int j = 0; j <= n / 2; ++j) {
        const double b = M_PI * j / (n / 2);
        low = std::min(low, (X * Eigen::Vector3d(s.radius * std::sin(b) * std::cos(a), s.radius * std::sin(b) * std::sin(a),
                                                 s.radius * std::cos(b)))
                                .z());
      }
  }
  if (s.type == ShapeType::Box)
    for (int c = 0; c < 8; ++c)
      low = std::min(low, (X * Eigen::Vector3d((c & 1 ? 0.5 : -0.5) * s.size.x(), (c & 2 ? 0.5 : -0.5) * s.size.y(),
                                               (c & 4 ? 0.5 : -0.5) * s.size.z()))
                              .z());
  return low;
}

}  // namespace

TEST(Placement, LowestPointsOfTurnedShapesAgreeWithTheirSampledSurfaces) {
  Rng rng(testutil::seed(11));
  for (int k = 0; k < testutil::cases(60); ++k) {
    const Eigen::Quaterniond q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q.normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    for (const Shape& s : {Shape::box(Eigen::Vector3d(0.3, 0.1, 0.2)), Shape::cylinder(0.1, 0.4), Shape::sphere(0.15)}) {
      PlacedShape p;
      p.shape = s;
      const double exact = lowestPoint({p}, X);
      // Sampling never goes below the exact lowest point, and comes within its spacing of it.
      const double sampled = sampledLowest(s, X);
      EXPECT_LE(exact, sampled + 1e-12) << toString(s.type);
      EXPECT_NEAR(exact, sampled, s.type == ShapeType::Box ? 1e-12 : 2e-5) << toString(s.type);
    }
  }
}

TEST(Placement, AnObjectRestsOnASupportInAPlacementWithItsWeightOverTheFace) {
  const auto cell = loadScene(testutil::sourcePath(kTable));
  // The middle table's boxes: its top, and its leg's top face (under the top; nothing fits there).
  ASSERT_EQ(cell->supports.size(), 2u);
  EXPECT_NEAR(cell->supports[0].X_WF.translation().z(), 0.4, 1e-12);
  EXPECT_NEAR(cell->supports[0].half.x(), 0.15, 1e-12);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.35, 0.0, 0.46);
  EXPECT_EQ(cell->restingSurface(X), 0);
  EXPECT_EQ(cell->restingSurface(X * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())), 0);  // turned: still flat
  EXPECT_EQ(cell->restingSurface(Eigen::Translation3d(0, 0, 0.005) * X), -1);                    // in the air
  EXPECT_EQ(cell->restingSurface(X * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX())), -1);      // tilted
  EXPECT_EQ(cell->restingSurface(Eigen::Translation3d(0.16, 0, 0) * X), -1);                     // weight off the edge
  EXPECT_EQ(cell->restingSurface(cell->initial.config.object), -1);  // the left table is no support
}

TEST(Placement, SupportsThatAreNotThereOrHaveNoTopSayWhich) {
  std::string text = tableText();
  const std::string line = "supports: [middle_table]";
  text.replace(text.find(line), line.size(), "supports: [middle_table, shelf]");
  EXPECT_NE(sceneProblems(text).find("error: supports: no obstacle 'shelf' (obstacles: left_table, middle_table, "
                                  "right_table, floor)"),
            std::string::npos)
      << sceneProblems(text);
  text = tableText();
  text.replace(text.find(line), line.size(), "supports: [ball]");
  text.replace(text.find("obstacles:\n"), 11, "obstacles:\n  - name: ball\n    shapes:\n      - {sphere: 0.1, xyz: [1, 1, 0.1]}\n");
  EXPECT_NE(sceneProblems(text).find("error: supports: obstacle 'ball' has no box with a horizontal top face"),
            std::string::npos)
      << sceneProblems(text);
}

TEST(Placement, NoHandOverInTheAirSoTheBoxGoesThroughTheMiddleTable) {
  auto problem = std::make_shared<plan3d::Plan3dProblem>(plan3d::loadPlan3dProblem(testutil::sourcePath(kTable)));
  plan3d::Plan3dOptions options;
  options.seed = 1;
  options.placements = false;
  const PlanResult direct = plan3d::Plan3dPlanner(problem, options).solve(Termination::after(60));
  EXPECT_EQ(direct.status, PlanStatus::NoPath) << direct.reason;
  options.placements = true;
  const PlanResult r = plan3d::Plan3dPlanner(problem, options).solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  const Workcell& cell = *problem->cell;
  const ValidationReport v = validatePath(cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  // Left carries it to the middle table, right from there; in between it rests there, let go.
  ASSERT_EQ(r.path.transferCount(), 2);
  EXPECT_EQ(r.path.segments[1].grasps.at(0).arm, "left");
  EXPECT_EQ(r.path.segments[3].grasps.at(0).arm, "right");
  const PathSegment& between = r.path.segments[2];
  EXPECT_TRUE(between.holding.empty());
  EXPECT_GE(cell.restingSurface(between.configs.front().object), 0);
  EXPECT_EQ(r.path.stats.at("placements"), 1);
  EXPECT_EQ(r.path.stats.at("transfers"), 2);
  // The same put-down pose left hanging 2 cm above the table is caught.
  ManipulationPath lifted = r.path;
  for (auto& q : lifted.segments[2].configs) q.object.translation().z() += 0.02;
  const ValidationReport bad = validatePath(cell, lifted);
  ASSERT_FALSE(bad.ok());
  bool unsupported = false;
  for (const auto& p : bad.problems) unsupported = unsupported || p.kind == ValidationProblem::Kind::Unsupported;
  EXPECT_TRUE(unsupported);
}

// The same with the box symmetric (a half turn about the vertical, upside down): the put-down's
// legs still meet and the whole validates (the second leg starts wherever the first set the box
// down, a look-alike of the put-down pose or, on seeds 1-8 here, the pose itself).
TEST(Placement, ASymmetricBoxIsTakenUpWhereItWasSetDown) {
  std::string text = tableText();
  const std::string placements = "  placements:\n    - {name: flat, rpy: [0, 0, 0]}\n";
  const auto at = text.find(placements);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + placements.size(), "  symmetry:\n    - {axis: z, turns: 2}\n    - {axis: x, turns: 2}\n");
  const SceneDocument doc = testutil::sceneDocument(text);
  const auto cell = loadSceneDocument(doc);
  ASSERT_EQ(cell->object.symmetry.elements().size(), 4u);
  plan3d::Plan3dOptions options;
  options.seed = 1;
  const PlanResult r = plan3d::scenePlanner(doc, cell, options)->solve(Termination::after(60));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.path.stats.at("placements"), 1);
  const ValidationReport v = validatePath(*cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
}
