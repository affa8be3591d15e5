// A gaze target (WorkcellArm::gaze, docs/formats.md arms `look_at`): the person's head looks at
// a point, a place or a frame of the object instead of the object, within the neck's range,
// while the chair and trunk still follow the task; names that are none of these say so.
#include <gtest/gtest.h>

#include <cmath>

#include "humanik/figure.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/scene/places.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/validate/validator.hpp"
#include "test_util.hpp"

namespace {

// The mug scene with `look_at: LOOK` on the person.
std::string mugLooking(const std::string& look) {
  std::string text = testutil::slurp(testutil::sourcePath("tests/data/scenes/human_mug.yaml"));
  const std::string key = "    ik: humanik\n";
  const auto at = text.find(key);
  EXPECT_NE(at, std::string::npos);
  return text.insert(at + key.size(), "    look_at: " + look + "\n");
}

planner::SceneDocument document(const std::string& text) {
  return planner::parseSceneDocument(text, "human_mug.yaml", testutil::sourcePath("tests/data/scenes"));
}

std::string problems(const std::string& text) {
  const planner::SceneRead read = planner::readWorkcell(document(text), humanik::makeIkSolver);
  std::string out;
  for (const auto& p : read.problems) out += p.message + "\n";
  return out;
}

// The angle between the head's forward axis and the way from the eyes to `target` (world), and
// whether a neck joint is at a limit, for the person's configuration q.
std::pair<double, bool> gazeError(const planner::Workcell& cell, const Eigen::VectorXd& q, const Eigen::Vector3d& target) {
  const planner::WorkcellArm& arm = cell.arms[0];
  const planner::KinematicModel& m = *arm.model;
  planner::KinematicData data(m);
  planner::forwardKinematics(m, data, q);
  const int head = m.linkIndex("head"), eyes = m.linkIndex("eyes");
  const Eigen::Isometry3d X_WH = arm.X_WB * data.X_WL[static_cast<std::size_t>(head)];
  const Eigen::Vector3d from = (arm.X_WB * data.X_WL[static_cast<std::size_t>(eyes)]).translation();
  const double angle = std::acos(std::clamp(X_WH.linear().col(0).dot((target - from).normalized()), -1.0, 1.0));
  bool at_limit = false;
  for (const char* joint : {"neck_rotation", "neck_flexion"}) {
    const planner::Joint& jt = m.joint(*m.findJoint(joint));
    const auto& lim = jt.limits;
    const double v = q[jt.q_index];
    at_limit = at_limit || v <= lim.lower + 1e-9 || v >= lim.upper - 1e-9;
  }
  return {angle, at_limit};
}

}  // namespace

TEST(Gaze, NamesOfPointsPlacesAndTheObjectsFrames) {
  const auto cell = planner::loadSceneDocument(document(mugLooking("mug.handle")), humanik::makeIkSolver);
  EXPECT_EQ(cell->arms[0].gaze.kind, planner::Gaze::Kind::kOnObject);
  EXPECT_NEAR((cell->arms[0].gaze.point - cell->object.frames.at("handle").translation()).norm(), 0, 1e-12);
  std::string why;
  const auto top = planner::gazeAt(*cell, "table.top", &why);
  ASSERT_TRUE(top) << why;
  EXPECT_EQ(top->kind, planner::Gaze::Kind::kWorld);
  EXPECT_EQ(planner::gazeAt(*cell, "mug", &why)->kind, planner::Gaze::Kind::kObject);
  EXPECT_FALSE(planner::gazeAt(*cell, "person.right_palm", &why));
  EXPECT_NE(why.find("a frame of an arm, which moves with it"), std::string::npos) << why;
  EXPECT_NE(problems(mugLooking("tabel.top")).find("arm 'person' look_at: no object, object frame or place 'tabel.top' (did you mean 'table.top'?)"),
            std::string::npos)
      << problems(mugLooking("tabel.top"));
  EXPECT_NE(problems(mugLooking("[1, 2]")).find("arm 'person' look_at point (m)"), std::string::npos);
}

TEST(GazeEndToEnd, TheHeadLooksAtTheTargetWhileTheHandMovesTheMug) {
  const Eigen::Vector3d target(0.9, 0.45, 1.1);
  const planner::SceneDocument doc = document(mugLooking("[0.9, 0.45, 1.1]"));
  const auto cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
  const planner::PlanResult r = planner::plan3d::scenePlanner(doc, cell, {})->solve();
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_TRUE(planner::validatePath(*cell, r.path).ok());
  int looked = 0, limited = 0;
  for (const auto& s : r.path.segments) {
    if (s.kind != planner::PathSegment::Kind::Transfer) continue;
    for (const auto& c : s.configs) {
      const auto [angle, at_limit] = gazeError(*cell, c.arms[0], target);
      if (at_limit) {
        ++limited;
        continue;
      }
      EXPECT_LT(angle, 1e-3);
      ++looked;
    }
  }
  EXPECT_GT(looked, 10);
  // The object itself is looked at without look_at: there the head does not face the target.
  const planner::SceneDocument plain = document(testutil::slurp(testutil::sourcePath("tests/data/scenes/human_mug.yaml")));
  const auto plain_cell = planner::loadSceneDocument(plain, humanik::makeIkSolver);
  const planner::PlanResult p = planner::plan3d::scenePlanner(plain, plain_cell, {})->solve();
  ASSERT_TRUE(p.ok());
  for (const auto& s : p.path.segments)
    if (s.kind == planner::PathSegment::Kind::Transfer)
      EXPECT_GT(gazeError(*plain_cell, s.configs.front().arms[0], target).first, 0.3);
}
