#pragma once
// Arm paths for the tests of humanik's path methods (swivel_path, wrist_path): the seated
// figure, random postures, straight hand motions tracked by the IK, and what the tests count.

#include <algorithm>
#include <vector>

#include "humanik/arm_ik.hpp"
#include "planner/core/random.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "test_util.hpp"

namespace armpaths {

using humanik::ArmAngles;

inline planner::KinematicModelPtr seatedFigure() {
  static const auto model =
      planner::KinematicModel::fromUrdfFile(testutil::sourcePath("assets/figures/seated_human.urdf"));
  return model;
}

inline ArmAngles randomArm(const humanik::ArmChain& arm, planner::Rng& rng) {
  ArmAngles q;
  for (int k = 0; k < 7; ++k) q[k] = rng.uniform(arm.lower[k] + 0.1, arm.upper[k] - 0.1);
  return q;
}

// The hand from posture a's pose to b's in a straight line (its turn by slerp), every joint
// solved by tracking IK from a; empty when the IK loses the way.
inline std::vector<ArmAngles> trackedLine(const humanik::ArmIk& ik, const ArmAngles& a, const ArmAngles& b, int steps) {
  const Eigen::Isometry3d A = ik.chain().handPose(a), B = ik.chain().handPose(b);
  const Eigen::Quaterniond qa(A.linear()), qb(B.linear());
  std::vector<ArmAngles> out{a};
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = (1 - s) * A.translation() + s * B.translation();
    X.linear() = qa.slerp(s, qb).toRotationMatrix();
    const humanik::ArmSolution r = ik.solveArm(X, &out.back());
    if (!r.ok()) return {};
    out.push_back(r.q);
  }
  return out;
}

inline double largestStep(const std::vector<ArmAngles>& path) {
  double most = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) most = std::max(most, (path[i] - path[i - 1]).cwiseAbs().maxCoeff());
  return most;
}

inline int reversals(const std::vector<ArmAngles>& path) {
  int most = 0;
  for (int k = 0; k < 7; ++k) {
    std::vector<double> v;
    for (const auto& q : path) v.push_back(q[k]);
    most = std::max(most, planner::plan3d::jointReversals(v));
  }
  return most;
}


}  // namespace armpaths
