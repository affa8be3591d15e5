#pragma once
// Arm paths for the tests of humanik's path methods (swivel_path, wrist_path, steady_arm): the seated
// figure, random postures, straight hand motions tracked by the IK, and what the tests count.

#include <algorithm>
#include <functional>
#include <string>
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

// The target frame's origin (the palm) in the shoulder frame.
inline Eigen::Vector3d palmOf(const humanik::ArmIk& ik, const ArmAngles& q) {
  return (ik.chain().handPose(q) * ik.X_HT()).translation();
}

// A path `s` re-solved from `path`: as long, the same ends, every palm within `tolerance` m of
// where it was, every posture within the joint limits.
inline void expectPalmsKept(const humanik::ArmIk& ik, const std::vector<ArmAngles>& path,
                            const std::vector<ArmAngles>& s, double tolerance, const std::string& label) {
  ASSERT_EQ(s.size(), path.size()) << label;
  EXPECT_EQ(s.front(), path.front()) << label;
  EXPECT_EQ(s.back(), path.back()) << label;
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_LT((palmOf(ik, s[i]) - palmOf(ik, path[i])).norm(), tolerance) << label << " at " << i;
    EXPECT_TRUE(ik.chain().withinLimits(s[i], 1e-9)) << label << " at " << i;
  }
}

inline double largestStep(const std::vector<ArmAngles>& path) {
  double most = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) most = std::max(most, (path[i] - path[i - 1]).cwiseAbs().maxCoeff());
  return most;
}

// Joint k's values along a path of postures.
inline std::vector<double> jointValues(const std::vector<ArmAngles>& path, int k) {
  std::vector<double> v;
  for (const auto& q : path) v.push_back(q[k]);
  return v;
}

inline int reversals(const std::vector<ArmAngles>& path) {
  int most = 0;
  for (int k = 0; k < 7; ++k) most = std::max(most, planner::jointReversals(jointValues(path, k)));
  return most;
}

// Paths of the whole figure model (every joint but the arm's at 0.05) along random straight hand
// motions, each re-solved by `resolve` (a solver's smoothRedundancy or steadyTurns): where it
// changes a path, only the arm's seven joints change; where it does not, the path is left
// exactly as it was. Returns how many paths it changed.
inline int resolvedInTheArmOnly(const humanik::ArmIk& ik, planner::Rng& rng,
                                const std::function<bool(std::vector<Eigen::VectorXd>&)>& resolve) {
  const auto& model = ik.model();
  int changed = 0;
  for (int t = 0; t < testutil::cases(30); ++t) {
    const auto arm = trackedLine(ik, randomArm(ik.chain(), rng), randomArm(ik.chain(), rng), 60);
    if (arm.empty()) continue;
    std::vector<Eigen::VectorXd> path;
    for (const auto& a : arm) {
      Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq(), 0.05);
      for (int k = 0; k < 7; ++k) q[ik.chain().q_index[static_cast<std::size_t>(k)]] = a[k];
      path.push_back(q);
    }
    const auto before = path;
    if (!resolve(path)) {
      EXPECT_EQ(path, before);
      continue;
    }
    ++changed;
    const std::vector<int> moved = ik.movedJoints();
    for (std::size_t i = 0; i < path.size(); ++i)
      for (int j = 0; j < model.nq(); ++j)
        if (std::find(moved.begin(), moved.end(), j) == moved.end()) {
          EXPECT_EQ(path[i][j], before[i][j]);
        }
  }
  return changed;
}

}  // namespace armpaths
