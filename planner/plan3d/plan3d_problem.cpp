#include "planner/plan3d/plan3d_problem.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/random.hpp"
#include "planner/model/geometry.hpp"
#include "planner/model/kinematics.hpp"

namespace planner::plan3d {

double Plan3dSettings::positionStep() const {
  return workspace.sizes().maxCoeff() / position_steps;
}

double Plan3dSettings::rotationStep() const {
  return 2.0 * M_PI / rotation_steps;
}

ArmReach armReach(const WorkcellArm& arm, int link) {
  const KinematicModel& m = *arm.model;
  KinematicData data(m);
  forwardKinematics(m, data, arm.home, arm.X_WB);
  ArmReach reach;
  reach.centre = arm.X_WB.translation();
  const std::vector<int> chain = m.chainTo(link);
  if (chain.size() >= 2) reach.centre = data.origin_W[static_cast<std::size_t>(*m.findJoint(m.jointOfQ(chain[1]).name))];
  Rng rng(7);
  Eigen::VectorXd q(m.nq());
  for (int s = 0; s < 2000; ++s) {
    for (int i = 0; i < m.nq(); ++i) {
      const Joint& j = m.jointOfQ(i);
      const double lo = std::max(j.limits.lower, -M_PI), hi = std::min(j.limits.upper, M_PI);
      q[i] = rng.uniform(lo, hi);
    }
    forwardKinematics(m, data, q, arm.X_WB);
    reach.radius = std::max(
        reach.radius, (data.X_WL[static_cast<std::size_t>(link)].translation() - reach.centre).norm());
  }
  return reach;
}

Eigen::AlignedBox3d reachBox(const std::vector<ArmReach>& reaches) {
  Eigen::AlignedBox3d box;
  for (const ArmReach& r : reaches) {
    box.extend(r.centre - Eigen::Vector3d::Constant(r.radius));
    box.extend(r.centre + Eigen::Vector3d::Constant(r.radius));
  }
  Eigen::Vector3d lo = box.min();
  lo.z() = std::max(lo.z(), 0.0);
  return {lo, box.max()};
}

std::vector<Eigen::Vector3d> defaultControlPoints(const MovableObject& object) {
  const Eigen::AlignedBox3d b = shapesBounds(object.shapes);
  const Eigen::Vector3d c = b.center(), h = 0.5 * b.sizes();
  int axes[3] = {0, 1, 2};
  std::sort(axes, axes + 3, [&](int a, int b2) { return h[a] > h[b2]; });
  std::vector<Eigen::Vector3d> points{c};
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d p = c;
    p[axes[k]] += h[axes[k]];
    points.push_back(p);
  }
  return points;
}

}  // namespace planner::plan3d
