// The display timeline of a manipulation path: constant-speed steps, holds, and each segment's
// progress along the minimum-jerk profile (a bell-shaped speed, peak at the playback speed).
#include <gtest/gtest.h>

#include <cmath>

#include "anim/timeline/path_timeline.hpp"
#include "humanik/figure.hpp"
#include "planner/plan3d/reach_motion.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/timing/minimum_jerk.hpp"
#include "test_util.hpp"

using namespace taskanim;

namespace {

// One transit of a one-joint arm from 0 to `to` rad in n equal steps.
planner::ManipulationPath rampPath(double to, int n) {
  planner::ManipulationPath path;
  path.arms = {"arm"};
  planner::PathSegment seg;
  seg.kind = planner::PathSegment::Kind::Transit;
  for (int k = 0; k <= n; ++k) {
    planner::SystemConfig q;
    q.arms = {Eigen::VectorXd::Constant(1, to * k / n)};
    seg.configs.push_back(q);
  }
  path.segments = {seg};
  return path;
}

}  // namespace

TEST(PathTimeline, SegmentsStartAndStopSmoothlyWithTheirPeakAtThePlaybackSpeed) {
  const planner::ManipulationPath path = rampPath(1.2, 400);
  timeline::PlaybackSpeeds speeds;
  speeds.joint = 1.2;  // 1 s at constant speed
  const timeline::PathTimeline smooth(path, speeds);
  EXPECT_NEAR(smooth.duration(), planner::timing::kMinimumJerkStretch, 1e-9);
  const double T = smooth.duration();
  auto q = [&](double t) { return smooth.at(t).arms[0][0]; };
  auto speed = [&](double t) { return (q(t + 1e-3) - q(t - 1e-3)) / 2e-3; };
  EXPECT_NEAR(q(0.5 * T), 0.6, 1e-3);                  // halfway at half time
  EXPECT_NEAR(speed(0.5 * T), 1.2, 0.01);              // the peak: the playback speed
  EXPECT_LT(speed(0.05 * T), 0.1 * 1.2);               // slow at the start ...
  EXPECT_LT(speed(0.95 * T), 0.1 * 1.2);               // ... and at the end
  EXPECT_NEAR(q(0.25 * T), 1.2 * planner::timing::minimumJerkPosition(0.25), 1e-3);
  // Constant speed when asked.
  speeds.smooth = false;
  const timeline::PathTimeline steady(path, speeds);
  EXPECT_NEAR(steady.duration(), 1.0, 1e-9);
  EXPECT_NEAR(steady.at(0.25).arms[0][0], 0.3, 1e-9);
}

TEST(PathTimeline, AStrokeEndsAtEveryRest) {
  planner::ManipulationPath path = rampPath(1.2, 400);
  path.segments[0].rests = {100};  // at 0.3 rad
  timeline::PlaybackSpeeds speeds;
  speeds.joint = 1.2;
  const timeline::PathTimeline tl(path, speeds);
  // Two minimum-jerk strokes, of 0.25 s and 0.75 s at constant speed.
  EXPECT_NEAR(tl.duration(), planner::timing::kMinimumJerkStretch, 1e-9);
  const double t_rest = planner::timing::kMinimumJerkStretch * 0.25;
  auto q = [&](double t) { return tl.at(t).arms[0][0]; };
  EXPECT_NEAR(q(t_rest), 0.3, 1e-9);
  EXPECT_LT((q(t_rest + 1e-3) - q(t_rest - 1e-3)) / 2e-3, 0.05 * 1.2);  // at rest there (to the keys' spacing)
  EXPECT_NEAR(q(0.5 * t_rest), 0.15, 1e-3);                        // halfway through the first stroke
}

// A person's fingers play at their own speed: a hand that closes by 1 rad in place takes
// 1 / 5 s at constant speed (1.875 x that along the minimum-jerk profile), not 1 / 1.2 s.
TEST(PathTimeline, APersonsFingersCloseAtTheirOwnSpeed) {
  const auto cell =
      planner::loadScene(testutil::sourcePath("assets/scenes/human_chess_box.yaml"), humanik::makeIkSolver);
  const planner::Manipulator& right = cell->manipulators[static_cast<std::size_t>(cell->findManipulator("person.right"))];
  const std::vector<int> fingers = planner::plan3d::fingerJoints(*cell, right);
  ASSERT_FALSE(fingers.empty());
  planner::ManipulationPath path;
  for (const auto& arm : cell->arms) path.arms.push_back(arm.name);
  planner::PathSegment seg;
  seg.configs = {cell->initial.config, cell->initial.config};
  seg.configs[1].arms[static_cast<std::size_t>(right.arm)][fingers.front()] += 1.0;
  path.segments = {seg};
  const timeline::PlaybackSpeeds speeds;
  EXPECT_NEAR(timeline::PathTimeline(path, speeds, cell.get()).duration(),
              planner::timing::kMinimumJerkStretch / speeds.fingers, 1e-9);
  EXPECT_NEAR(timeline::PathTimeline(path, speeds).duration(), planner::timing::kMinimumJerkStretch / speeds.joint, 1e-9);
  // An arm joint still goes at the joint speed with the cell.
  seg.configs[1] = cell->initial.config;
  seg.configs[1].arms[static_cast<std::size_t>(right.arm)][right.joints.front()] += 1.0;
  path.segments = {seg};
  const double arm = timeline::PathTimeline(path, speeds, cell.get()).duration();
  EXPECT_GE(arm, planner::timing::kMinimumJerkStretch / speeds.joint - 1e-9);
}
