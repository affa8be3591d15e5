#pragma once
// The three-PUMA cell of the collision tests: three arms round a table, a box that may be
// anywhere above it; and random states of it.

#include <memory>

#include "planner/collision/collision_world.hpp"
#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"
#include "test_util.hpp"

namespace testutil {

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << x, y, z;
  return X;
}

inline planner::PlacedShape boxShape(const Eigen::Vector3d& size) {
  planner::PlacedShape s;
  s.shape = planner::Shape::box(size);
  return s;
}

inline std::shared_ptr<planner::CollisionWorld> threePumaCell() {
  auto world = std::make_shared<planner::CollisionWorld>();
  const auto puma = robot("puma560");
  world->addArm("a", puma, translation(0, -0.78, 0));
  world->addArm("b", puma, translation(0, 0.78, 0));
  world->addArm("c", puma, translation(-1.0, 0, 0));
  world->addObject("box", {boxShape(Eigen::Vector3d(0.3, 0.14, 0.12))});
  world->addObstacle("table", {boxShape(Eigen::Vector3d(1.1, 0.62, 0.05))}, translation(0, 0, 0.425));
  world->allowAlwaysColliding();
  return world;
}

/// Every arm anywhere within its limits, the box somewhere above the table.
inline planner::SystemConfig randomPumaCellState(const planner::KinematicModel& puma, planner::Rng& rng) {
  planner::SystemConfig q;
  for (int a = 0; a < 3; ++a) q.arms.push_back(planner::sampleConfiguration(puma, rng));
  q.object = translation(rng.uniform(-0.4, 0.4), rng.uniform(-0.3, 0.3), rng.uniform(0.5, 1.0));
  return q;
}

}  // namespace testutil
