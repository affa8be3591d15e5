// A person's fingers along a planned path (planner/plan3d/hand_closing.hpp): they close onto the
// object in a stroke of their own after the approach, keep their shape while the hand holds,
// open before the retreat, close less where closed they would hit something while the hand
// holds, and keep the planner's shape where the open hand already touches something else.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "humanik/figure.hpp"
#include "planner/collision/collision_world.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan3d/hand_closing.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/plan3d/reach_motion.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/validate/validator.hpp"
#include "test_util.hpp"

using planner::PathSegment;
using planner::SystemConfig;

namespace {

// The chess box planned once (seed 1) with the fingers as the planner leaves them, and again
// as taskanim plan plans it (fingers closed).
struct ChessPlans {
  std::shared_ptr<const planner::Workcell> cell;
  planner::PlanResult open, closed;
};

const ChessPlans& chessPlans() {
  static const ChessPlans plans = [] {
    const planner::SceneDocument doc =
        planner::readSceneDocument(testutil::sourcePath("assets/scenes/human_chess_box.yaml"));
    ChessPlans p;
    p.cell = planner::loadSceneDocument(doc, humanik::makeIkSolver);
    planner::plan3d::Plan3dOptions options;
    options.seed = 1;
    options.close_fingers = false;
    p.open = planner::plan3d::scenePlanner(doc, p.cell, options)->solve();
    options.close_fingers = true;
    p.closed = planner::plan3d::scenePlanner(doc, p.cell, options)->solve();
    return p;
  }();
  return plans;
}

// The person's hands (manipulators with fingers).
std::vector<int> personHands(const planner::Workcell& cell) {
  std::vector<int> out;
  for (int m = 0; m < static_cast<int>(cell.manipulators.size()); ++m)
    if (cell.arms[static_cast<std::size_t>(cell.manipulators[m].arm)].posture) out.push_back(m);
  return out;
}

// Every finger joint of the person's hands, per arm (q indices).
std::vector<std::vector<int>> fingersPerArm(const planner::Workcell& cell) {
  std::vector<std::vector<int>> out(cell.arms.size());
  for (int m : personHands(cell))
    for (int j : planner::plan3d::fingerJoints(cell, cell.manipulators[static_cast<std::size_t>(m)]))
      out[static_cast<std::size_t>(cell.manipulators[static_cast<std::size_t>(m)].arm)].push_back(j);
  return out;
}

// q with every finger joint of the person zeroed: what else moves.
SystemConfig withoutFingers(SystemConfig q, const std::vector<std::vector<int>>& fingers) {
  for (std::size_t a = 0; a < q.arms.size(); ++a)
    for (int j : fingers[a]) q.arms[a][j] = 0.0;
  return q;
}

bool same(const SystemConfig& a, const SystemConfig& b) {
  for (std::size_t k = 0; k < a.arms.size(); ++k)
    if (a.arms[k] != b.arms[k]) return false;
  return a.object.isApprox(b.object, 0.0);
}

// A segment's configurations without the fingers, each repetition dropped.
std::vector<SystemConfig> motionOf(const PathSegment& seg, const std::vector<std::vector<int>>& fingers) {
  std::vector<SystemConfig> out;
  for (const SystemConfig& q : seg.configs) {
    SystemConfig m = withoutFingers(q, fingers);
    if (out.empty() || !same(out.back(), m)) out.push_back(std::move(m));
  }
  return out;
}

Eigen::VectorXd fingerValues(const SystemConfig& q, const planner::Workcell& cell, int m) {
  const auto& man = cell.manipulators[static_cast<std::size_t>(m)];
  const std::vector<int> joints = planner::plan3d::fingerJoints(cell, man);
  Eigen::VectorXd f(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t k = 0; k < joints.size(); ++k) f[static_cast<Eigen::Index>(k)] = q.arms[static_cast<std::size_t>(man.arm)][joints[k]];
  return f;
}

// The first transfer hand m takes part in, and the transit before it.
std::size_t firstTransferOf(const std::vector<PathSegment>& segments, const std::string& name) {
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (const auto& g : segments[s].grasps)
      if (g.arm == name) return s;
  return segments.size();
}

// The world position of link `link` of hand m's arm at q: its origin, or with `middle` the
// middle of its collision shapes.
Eigen::Vector3d linkPosition(const planner::Workcell& cell, int m, const SystemConfig& q, int link, bool middle = false) {
  const auto& arm = cell.arms[static_cast<std::size_t>(cell.manipulators[static_cast<std::size_t>(m)].arm)];
  planner::KinematicData data(*arm.model);
  planner::forwardKinematics(*arm.model, data, q.arms[static_cast<std::size_t>(cell.manipulators[static_cast<std::size_t>(m)].arm)], arm.X_WB);
  const auto& shapes = arm.model->link(link).collisions;
  const Eigen::Vector3d p = middle && !shapes.empty() ? Eigen::Vector3d(planner::shapesBounds(shapes).center()) : Eigen::Vector3d::Zero();
  return data.X_WL[static_cast<std::size_t>(link)] * p;
}

// The chess box's cell with the person's grasps made power grasps (fingers that wrap).
planner::Workcell powerGrasps(planner::Workcell cell) {
  for (auto& g : cell.object.grasps)
    if (g.hand == "flat-palm") g.hand = "power";
  return cell;
}

// The cell with a small ball of `radius` m at p.
planner::Workcell withBall(planner::Workcell cell, const Eigen::Vector3d& p, double radius) {
  planner::Obstacle ball;
  ball.name = "ball";
  ball.X_WO.translation() = p;
  planner::PlacedShape s;
  s.shape = planner::Shape::sphere(radius);
  ball.shapes.push_back(s);
  cell.obstacles.push_back(ball);
  return cell;
}

}  // namespace

TEST(HandClosing, FingersCloseOverEachHoldAndNothingElseMoves) {
  const ChessPlans& p = chessPlans();
  ASSERT_TRUE(p.open.ok()) << p.open.reason;
  ASSERT_TRUE(p.closed.ok()) << p.closed.reason;
  const planner::Workcell& cell = *p.cell;
  std::vector<PathSegment> segments = p.open.path.segments;
  const planner::plan3d::HandClosingStats stats =
      planner::plan3d::closeHands(cell, segments, planner::plan3d::kFingerStep);
  // The person's two hands each take the box once and let it go (the robot's gripper is not a hand).
  EXPECT_EQ(stats.holds, 2);
  EXPECT_EQ(stats.closed + stats.partly, 2);
  EXPECT_EQ(stats.left_open, 0);
  EXPECT_GT(stats.checks, 0);
  // The planner does the same.
  ASSERT_EQ(segments.size(), p.closed.path.segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    ASSERT_EQ(segments[s].configs.size(), p.closed.path.segments[s].configs.size()) << s;
    for (std::size_t i = 0; i < segments[s].configs.size(); ++i)
      EXPECT_TRUE(same(segments[s].configs[i], p.closed.path.segments[s].configs[i])) << s << "/" << i;
    EXPECT_EQ(segments[s].rests, p.closed.path.segments[s].rests) << s;
  }
  // Apart from the fingers, the same motions; each inserted stroke adds a configuration and a rest.
  const auto fingers = fingersPerArm(cell);
  std::size_t added = 0;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const auto before = motionOf(p.open.path.segments[s], fingers), after = motionOf(segments[s], fingers);
    ASSERT_EQ(before.size(), after.size()) << s;
    for (std::size_t i = 0; i < before.size(); ++i) EXPECT_TRUE(same(before[i], after[i])) << s << "/" << i;
    const std::size_t more = segments[s].configs.size() - p.open.path.segments[s].configs.size();
    EXPECT_EQ(segments[s].rests.size() - p.open.path.segments[s].rests.size(), more) << s;
    added += more;
  }
  EXPECT_EQ(added, 2u);  // both hands close together after their approach, open together before their retreat
  // Each hand: open over its approach's last stroke, closed (moved) in the stroke after it, the
  // same shape all through the transfer.
  for (int m : personHands(cell)) {
    const std::string& name = cell.manipulators[static_cast<std::size_t>(m)].name;
    const std::size_t t = firstTransferOf(segments, name);
    ASSERT_LT(t, segments.size()) << name;
    ASSERT_GT(t, 0u);
    const auto strokes = planner::plan3d::strokesOf(segments[t - 1]);
    ASSERT_GE(strokes.size(), 2u);
    const auto& closing = strokes.back();
    ASSERT_EQ(closing.size(), 2u);
    EXPECT_TRUE(same(withoutFingers(closing[0], fingers), withoutFingers(closing[1], fingers)));
    const Eigen::VectorXd open = fingerValues(closing[0], cell, m), held = fingerValues(closing[1], cell, m);
    EXPECT_GT((held - open).cwiseAbs().maxCoeff(), 1e-3) << name;
    for (const auto& q : strokes[strokes.size() - 2]) EXPECT_EQ(fingerValues(q, cell, m), open) << name;
    for (const auto& q : segments[t].configs) EXPECT_EQ(fingerValues(q, cell, m), held) << name;
  }
  planner::ManipulationPath path = p.open.path;
  path.segments = segments;
  const planner::ValidationReport v = planner::validatePath(cell, path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
}

// Whether hand m's fingers touch the ball of `cell` (its last obstacle), nothing else checked.
class BallCheck {
 public:
  BallCheck(const planner::Workcell& cell, int m) : world_(cell.buildCollisionWorld()) {
    const auto& man = cell.manipulators[static_cast<std::size_t>(m)];
    const auto& model = *cell.arms[static_cast<std::size_t>(man.arm)].model;
    const std::vector<int> joints = planner::plan3d::fingerJoints(cell, man);
    const int ball = *world_->findBody(cell.obstacles.back().name);
    for (int a = 0; a < world_->numBodies(); ++a)
      for (int b = a + 1; b < world_->numBodies(); ++b) {
        const auto& A = world_->body(a);
        const bool finger = A.kind == planner::BodyKind::ArmLink && A.arm == man.arm &&
                            std::any_of(joints.begin(), joints.end(), [&](int j) {
                              return model.isAncestorOrSelf(model.jointOfQ(j).child_link, A.link);
                            });
        if (!(finger && b == ball)) world_->allow(a, b);
      }
    context_ = std::make_unique<planner::CollisionContext>(world_);
  }
  bool meets(const SystemConfig& q) { return context_->check(q).collision; }
  // Along every motion of the path, checked every 5 mrad or mm.
  bool meetsAlong(const std::vector<PathSegment>& segments) {
    for (const auto& seg : segments)
      for (std::size_t i = 1; i < seg.configs.size(); ++i)
        if (context_->checkSegment(seg.configs[i - 1], seg.configs[i], 0.005).collision) return true;
    return false;
  }

 private:
  std::shared_ptr<planner::CollisionWorld> world_;
  std::unique_ptr<planner::CollisionContext> context_;
};

SystemConfig withFingersOf(SystemConfig q, const SystemConfig& from, const planner::Workcell& cell, int m) {
  const auto& man = cell.manipulators[static_cast<std::size_t>(m)];
  for (int j : planner::plan3d::fingerJoints(cell, man))
    q.arms[static_cast<std::size_t>(man.arm)][j] = from.arms[static_cast<std::size_t>(man.arm)][j];
  return q;
}

// Power grasps on the box's sides: the fingers wrap until they touch it. A ball put where a
// finger of the left hand, wrapped, would be during the carry (and where neither the open hand
// nor the planner's hand would meet it) makes that hand close less, and no finger meets it.
TEST(HandClosing, AFingerThatWouldHitSomethingWhileHoldingClosesLess) {
  const ChessPlans& p = chessPlans();
  ASSERT_TRUE(p.open.ok()) << p.open.reason;
  const planner::Workcell power = powerGrasps(*p.cell);
  std::vector<PathSegment> wrapped = p.open.path.segments;
  ASSERT_EQ(planner::plan3d::closeHands(power, wrapped, planner::plan3d::kFingerStep).holds, 2);
  // Wrapped, the path still holds: within the finger joints' limits too (the power posture's
  // thumb sits on its limit, which rounding put a hair past).
  planner::ManipulationPath path = p.open.path;
  path.segments = wrapped;
  const planner::ValidationReport v = planner::validatePath(power, path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  const int m = power.findManipulator("person.left");
  ASSERT_GE(m, 0);
  const auto& man = power.manipulators[static_cast<std::size_t>(m)];
  const auto& model = *power.arms[static_cast<std::size_t>(man.arm)].model;
  const std::size_t t = firstTransferOf(wrapped, man.name);
  ASSERT_LT(t, wrapped.size());
  const SystemConfig open = planner::plan3d::strokesOf(wrapped[t - 1]).back().front();  // the open hand, arrived
  // The carry with the open hand.
  std::vector<PathSegment> opened = wrapped;
  for (auto& q : opened[t].configs) q = withFingersOf(q, open, power, m);
  std::optional<planner::Workcell> blocked;
  const auto& carry = wrapped[t].configs;
  for (std::size_t k = carry.size() / 4; k < 3 * carry.size() / 4 && !blocked; k += 3)
    for (int l = 0; l < model.numLinks(); ++l) {
      const auto joints = planner::plan3d::fingerJoints(power, man);
      if (model.link(l).collisions.empty() || std::none_of(joints.begin(), joints.end(), [&](int j) {
            return model.isAncestorOrSelf(model.jointOfQ(j).child_link, l);
          }))
        continue;
      planner::Workcell candidate = withBall(power, linkPosition(power, m, carry[k], l, true), 0.004);
      BallCheck ball(candidate, m);
      if (!ball.meets(carry[k]) || ball.meetsAlong(opened) || ball.meetsAlong(p.open.path.segments)) continue;
      blocked = std::move(candidate);
      break;
    }
  ASSERT_TRUE(blocked) << "no place in the carry that only the wrapped fingers reach";
  std::vector<PathSegment> segments = p.open.path.segments;
  const auto stats = planner::plan3d::closeHands(*blocked, segments, planner::plan3d::kFingerStep);
  EXPECT_EQ(stats.holds, 2);
  EXPECT_EQ(stats.partly, 1);
  EXPECT_EQ(stats.left_open, 0);
  // The left hand closed less than without the ball, and no finger of it meets the ball.
  EXPECT_NE(fingerValues(segments[t].configs.front(), *blocked, m), fingerValues(carry.front(), power, m));
  EXPECT_FALSE(BallCheck(*blocked, m).meetsAlong(segments));
}

// A ball at a fingertip of the open hand where it arrives: that hand keeps the planner's fingers.
TEST(HandClosing, AnOpenHandThatTouchesSomethingElseKeepsThePlannersFingers) {
  const ChessPlans& p = chessPlans();
  ASSERT_TRUE(p.open.ok()) << p.open.reason;
  const planner::Workcell& cell = *p.cell;
  const int m = cell.findManipulator("person.right");
  ASSERT_GE(m, 0);
  const auto& man = cell.manipulators[static_cast<std::size_t>(m)];
  std::vector<PathSegment> closed = p.open.path.segments;
  planner::plan3d::closeHands(cell, closed, planner::plan3d::kFingerStep);
  const std::size_t t = firstTransferOf(closed, man.name);
  ASSERT_LT(t, closed.size());
  const SystemConfig arrived = planner::plan3d::strokesOf(closed[t - 1]).back().front();
  const int tip = cell.arms[static_cast<std::size_t>(man.arm)].model->linkIndex("right_index_distal");
  ASSERT_GE(tip, 0);
  const planner::Workcell blocked = withBall(cell, linkPosition(cell, m, arrived, tip), 0.003);
  std::vector<PathSegment> segments = p.open.path.segments;
  const auto stats = planner::plan3d::closeHands(blocked, segments, planner::plan3d::kFingerStep);
  EXPECT_EQ(stats.holds, 2);
  EXPECT_EQ(stats.left_open, 1);
  // The right hand's fingers are the planner's all along; the left hand's closed as before.
  const int left = cell.findManipulator("person.left");
  const std::size_t tp = firstTransferOf(p.open.path.segments, man.name);
  ASSERT_EQ(firstTransferOf(segments, man.name), t);
  for (std::size_t i = 0; i < segments[t].configs.size(); ++i) {
    EXPECT_EQ(fingerValues(segments[t].configs[i], cell, m), fingerValues(p.open.path.segments[tp].configs[i], cell, m));
    EXPECT_EQ(fingerValues(segments[t].configs[i], cell, left), fingerValues(closed[t].configs[i], cell, left));
  }
}
