// The validator's dynamics of timed paths: the planner's timing stores every configuration's
// joint velocities and accelerations, and the validator recomputes the torques with Simbody and
// a one-arm carry's grip against the timing's friction; it catches accelerations the arms
// cannot make, velocities that disagree with the motion, and a grip too weak to hold.
#include <gtest/gtest.h>

#include "planner/core/manipulation_path.hpp"
#include "planner/plan3d/path_timing.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/validate/validator.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

struct Timed {
  std::shared_ptr<const Workcell> cell;
  ManipulationPath path;
};

// The hand-over planned and timed once for every test here.
const Timed& handOver() {
  static const Timed timed = [] {
    auto problem = std::make_shared<plan3d::Plan3dProblem>(
        plan3d::loadPlan3dProblem(testutil::sourcePath("assets/scenes/puma_handover.yaml")));
    PlanResult r = plan3d::Plan3dPlanner(problem).solve(Termination::after(60));
    EXPECT_TRUE(r.ok()) << r.reason;
    EXPECT_TRUE(plan3d::timePath(*problem->cell, r.path).ok());
    return Timed{problem->cell, r.path};
  }();
  return timed;
}

bool has(const ValidationReport& r, ValidationProblem::Kind kind) {
  for (const auto& p : r.problems)
    if (p.kind == kind) return true;
  return false;
}

// The first segment whose kind is `kind` and in which some arm moves.
std::size_t movingSegment(const ManipulationPath& path, PathSegment::Kind kind) {
  for (std::size_t s = 0; s < path.segments.size(); ++s)
    if (path.segments[s].kind == kind && path.segments[s].times.back() > path.segments[s].times.front()) return s;
  ADD_FAILURE() << "no moving segment";
  return 0;
}

}  // namespace

TEST(TimedValidation, ThePlannersTimingStoresDerivativesAndMeetsItsBoundsBySimbody) {
  const Timed& t = handOver();
  for (const auto& s : t.path.segments) {
    ASSERT_EQ(s.velocities.size(), s.configs.size());
    ASSERT_EQ(s.accelerations.size(), s.configs.size());
  }
  EXPECT_TRUE(t.path.friction.given);
  const ValidationReport v = validatePath(*t.cell, t.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  EXPECT_EQ(v.dynamics_checked, t.path.configCount());
  // Time-optimal: some joint works at its limit, none beyond it (the solver's tolerance aside).
  EXPECT_GT(v.worst_torque, 0.95);
  EXPECT_LT(v.worst_torque, 1.0 + 1e-3);
  EXPECT_GT(v.worst_friction, 0.0);  // the one-arm carries use some of their grip
  EXPECT_LT(v.worst_friction, 1.0 + 1e-3);
}

TEST(TimedValidation, AccelerationsTheArmsCannotMakeAreTorqueProblems) {
  ManipulationPath p = handOver().path;
  const std::size_t s = movingSegment(p, PathSegment::Kind::Transit);
  for (auto& qdd : p.segments[s].accelerations)
    for (auto& a : qdd) a *= 3.0;
  const ValidationReport v = validatePath(*handOver().cell, p);
  ASSERT_TRUE(has(v, ValidationProblem::Kind::Torque));
  for (const auto& pr : v.problems)
    if (pr.kind == ValidationProblem::Kind::Torque) {
      EXPECT_EQ(pr.segment, static_cast<int>(s));
      EXPECT_NE(pr.message.find("N m (Simbody), over its limit of"), std::string::npos) << pr.message;
      break;
    }
}

TEST(TimedValidation, VelocitiesThatDisagreeWithTheMotionAreTimingProblems) {
  ManipulationPath p = handOver().path;
  const std::size_t s = movingSegment(p, PathSegment::Kind::Transfer);
  for (auto& qd : p.segments[s].velocities)
    for (auto& a : qd) a.setZero();
  const ValidationReport v = validatePath(*handOver().cell, p);
  ASSERT_TRUE(has(v, ValidationProblem::Kind::Timing));
  EXPECT_NE(v.problems.front().message.find("but its stored velocities integrate to"), std::string::npos)
      << v.problems.front().message;
}

// A stroke of one short chord between two rests (a hand's last few centimetres): the timing
// writes it at four knots at least, so its stored velocities carry the motion between its
// resting ends. With its two ends alone, both at rest, they integrated to nothing however far
// it moved (the swap of the boxes, seed 4, once had such a stroke).
TEST(TimedValidation, AStrokeOfOneShortChordIsTimedWithItsVelocities) {
  ManipulationPath p = handOver().path;
  PathSegment seg = p.segments[movingSegment(p, PathSegment::Kind::Transit)];
  std::size_t i = 1;
  while (i < seg.configs.size() && seg.configs[i].arms == seg.configs[0].arms) ++i;
  ASSERT_LT(i, seg.configs.size());
  seg.configs = {seg.configs[0], seg.configs[i]};
  seg.rests.clear();
  seg.times.clear();
  seg.velocities.clear();
  seg.accelerations.clear();
  p.segments = {std::move(seg)};
  ASSERT_TRUE(plan3d::timePath(*handOver().cell, p).ok());
  const PathSegment& timed = p.segments[0];
  ASSERT_GE(timed.configs.size(), 5u);
  double fastest = 0;
  for (const auto& qd : timed.velocities)
    for (const auto& a : qd) fastest = std::max(fastest, a.cwiseAbs().maxCoeff());
  EXPECT_GT(fastest, 0.0);
  EXPECT_FALSE(has(validatePath(*handOver().cell, p), ValidationProblem::Kind::Timing));
}

TEST(TimedValidation, AGripTooWeakForTheCarrySlips) {
  ManipulationPath p = handOver().path;
  p.friction.grip_force = 1.0;  // N: the 1 kg box would slip out
  const ValidationReport v = validatePath(*handOver().cell, p);
  ASSERT_TRUE(has(v, ValidationProblem::Kind::Friction));
  EXPECT_NE(v.problems.front().message.find("'s grip slips"), std::string::npos) << v.problems.front().message;
  p.friction.no_slip = false;  // a rigid grasp: no friction to check
  EXPECT_FALSE(has(validatePath(*handOver().cell, p), ValidationProblem::Kind::Friction));
}

TEST(TimedValidation, DerivativesAndFrictionGoToTheFileAndBack) {
  const ManipulationPath& p = handOver().path;
  const std::string file = testutil::tempDir("timed_validation") + "/h.json";
  testutil::writeFile(file, toJson(p));
  const ManipulationPath back = readManipulationPath(file);
  ASSERT_EQ(back.segments.size(), p.segments.size());
  EXPECT_EQ(back.segments[1].velocities[2][1][3], p.segments[1].velocities[2][1][3]);
  EXPECT_EQ(back.segments[1].accelerations[2][0][1], p.segments[1].accelerations[2][0][1]);
  EXPECT_EQ(back.friction.grip_force, p.friction.grip_force);
  EXPECT_TRUE(validatePath(*handOver().cell, back).ok());
  // Velocities on some configurations only: refused, with the place.
  std::string text = toJson(p);
  const auto at = text.find(", \"qd\": ");
  const auto end = text.find('}', at);
  text.erase(at, end - at);
  testutil::writeFile(file, text);
  try {
    readManipulationPath(file);
    ADD_FAILURE() << "read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("segments[0].configurations: some configurations have velocities"),
              std::string::npos)
        << e.what();
  }
}
