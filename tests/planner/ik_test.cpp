#include <gtest/gtest.h>

#include <cmath>

#include "planner/core/random.hpp"
#include "planner/ik/closed_form.hpp"
#include "planner/ik/numeric_ik.hpp"
#include "planner/model/kinematics.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

using testutil::poseDistance;

// For random reachable targets: every branch that answers reproduces the target through FK to
// 1e-9, and some branch finds the configuration that made the target.
void roundTrip(const char* robot, const std::string& kind, int trials, bool expect_all_branches) {
  const auto model = testutil::robot(robot);
  const auto solver = makeIkSolver(kind, model, "tool");
  ASSERT_EQ(solver->method(), kind == "puma560" ? "spherical-wrist" : kind);
  KinematicData data(*model);
  Rng rng(testutil::seed(7));
  for (int t = 0; t < trials; ++t) {
    const Eigen::VectorXd q_true = sampleConfiguration(*model, rng, 0.05);
    const Eigen::Isometry3d target = linkPose(*model, data, q_true, solver->frame());
    int answered = 0;
    bool found_original = false;
    for (int b = 0; b < solver->numBranches(); ++b) {
      const IkResult r = solver->solve(target, b);
      if (r.status != IkStatus::Success && r.status != IkStatus::JointLimit) {
        EXPECT_FALSE(expect_all_branches) << robot << " branch " << b << ": " << toString(r.status) << " " << r.reason;
        continue;
      }
      ++answered;
      const Eigen::Isometry3d X = linkPose(*model, data, r.q, solver->frame());
      EXPECT_LT(poseDistance(X, target), 1e-9) << robot << " trial " << t << " branch " << b;
      if (r.ok()) {
        EXPECT_TRUE(model->withinLimits(r.q, 1e-12));
      }
      // Revolute joints whose range exceeds a turn have twins 2 pi apart: compare modulo 2 pi.
      Eigen::VectorXd d = r.q - q_true;
      for (int i = 0; i < model->nq(); ++i)
        if (model->jointOfQ(i).type != JointType::Prismatic) d[i] = wrapAngle(d[i]);
      if (r.ok() && d.norm() < 1e-6) found_original = true;
    }
    EXPECT_GT(answered, 0);
    if (kind != "numeric") {
      EXPECT_TRUE(found_original) << robot << " trial " << t << " q " << q_true.transpose();
    }
  }
}

}  // namespace

TEST(Ik, Planar3ClosedFormRoundTrips) {
  roundTrip("planar3", "planar3", testutil::cases(200), true);
}
TEST(Ik, ScaraClosedFormRoundTrips) {
  roundTrip("scara", "scara", testutil::cases(200), true);
}
TEST(Ik, Puma560AllEightBranchesRoundTrip) {
  roundTrip("puma560", "puma560", testutil::cases(200), true);
}
TEST(Ik, General6rNumericRoundTrips) {
  roundTrip("general6r", "numeric", testutil::cases(25), false);
}

TEST(Ik, Puma560BranchesAreDistinct) {
  const auto model = testutil::robot("puma560");
  SphericalWristIk ik(model, "tool");
  KinematicData data(*model);
  Eigen::VectorXd q(6);
  q << 0.3, -0.8, 1.2, 0.4, 0.7, -0.5;
  const auto target = linkPose(*model, data, q, ik.frame());
  std::vector<Eigen::VectorXd> solutions;
  for (int b = 0; b < 8; ++b) {
    const IkResult r = ik.solve(target, b);
    ASSERT_TRUE(r.status == IkStatus::Success || r.status == IkStatus::JointLimit) << b << ": " << r.reason;
    for (const auto& s : solutions) {
      Eigen::VectorXd d = r.q - s;
      for (int i = 0; i < 6; ++i) d[i] = wrapAngle(d[i]);
      EXPECT_GT(d.norm(), 1e-3) << "branch " << b << " repeats an earlier one";
    }
    solutions.push_back(r.q);
  }
}

TEST(Ik, UnreachableTargetsFailClearly) {
  for (const auto& [robot, kind] : {std::pair{"planar3", "planar3"}, std::pair{"scara", "scara"},
                                    std::pair{"puma560", "puma560"}, std::pair{"general6r", "numeric"}}) {
    const auto model = testutil::robot(robot);
    const auto solver = makeIkSolver(kind, model, "tool");
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() << 6.0, 0.0, 0.5;
    for (int b = 0; b < solver->numBranches(); ++b) {
      const IkResult r = solver->solve(far, b);
      EXPECT_FALSE(r.ok()) << robot;
      EXPECT_FALSE(r.reason.empty()) << robot;
      EXPECT_TRUE(r.status == IkStatus::OutOfReach || r.status == IkStatus::NoConvergence) << robot;
    }
  }
  // Off the plane of the planar arm.
  const auto planar = testutil::robot("planar3");
  Planar3Ik ik(planar, "tool");
  Eigen::Isometry3d off = Eigen::Isometry3d::Identity();
  off.translation() << 1.0, 0.3, 0.5;
  const auto r = ik.solve(off, 0);
  EXPECT_EQ(r.status, IkStatus::OutOfReach);
  EXPECT_NE(r.reason.find("plane"), std::string::npos) << r.reason;
}

TEST(Ik, ClosedFormsRejectTheWrongStructure) {
  EXPECT_ERROR_CONTAINS(SphericalWristIk(testutil::robot("general6r"), "tool"), "general6r");
  EXPECT_ERROR_CONTAINS(ScaraIk(testutil::robot("puma560"), "tool"), "expected 4");
  EXPECT_ERROR_CONTAINS(Planar3Ik(testutil::robot("scara"), "tool"), "expected 3");
  EXPECT_ERROR_CONTAINS(makeIkSolver("kondo", testutil::robot("puma560"), "tool"), "unknown IK solver 'kondo'");
  EXPECT_EQ(makeIkSolver("auto", testutil::robot("puma560"), "tool")->method(), "spherical-wrist");
  EXPECT_EQ(makeIkSolver("auto", testutil::robot("general6r"), "tool")->method(), "numeric");
  EXPECT_EQ(makeIkSolver("auto", testutil::robot("scara"), "tool")->method(), "scara");
  EXPECT_EQ(makeIkSolver("auto", testutil::robot("planar3"), "tool")->method(), "planar3");
}

// Along a smooth Cartesian path, track() changes the joints continuously (no branch jumps).
TEST(Ik, TrackingIsContinuousAlongAPath) {
  struct Case {
    const char* robot;
    const char* kind;
    std::vector<double> q0;  // away from singularities, so the joints move slowly
    double direction;        // along the path or back: keeps the arm away from its limits
  };
  const Case cases[] = {{"puma560", "puma560", {0.3, -0.8, 2.6, 0.4, 0.7, -0.5}, -1.0},
                        {"general6r", "numeric", {0.3, -0.5, 0.8, 0.2, -0.4, 0.6}, 1.0},
                        {"scara", "scara", {1.2, 1.0, 0.3, 0.1}, 1.0}};
  for (const auto& [robot, kind, q0_values, direction] : cases) {
    const auto model = testutil::robot(robot);
    const auto solver = makeIkSolver(kind, model, "tool");
    KinematicData data(*model);
    const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(q0_values.data(), static_cast<int>(q0_values.size()));
    const Eigen::Isometry3d start = linkPose(*model, data, q0, solver->frame());
    Eigen::VectorXd q_prev = q0;
    for (int k = 1; k <= 100; ++k) {
      Eigen::Isometry3d target = start;
      const double s = 0.0015 * k * direction;
      target.translation() += Eigen::Vector3d(s, -0.5 * s, 0.3 * s);
      if (kind != std::string("scara"))
        target.rotate(Eigen::AngleAxisd(2 * s, Eigen::Vector3d(0.3, 0.4, 0.5).normalized()));
      else
        target.rotate(Eigen::AngleAxisd(2 * s, Eigen::Vector3d::UnitZ()));
      const IkResult r = solver->track(target, q_prev);
      ASSERT_TRUE(r.ok()) << robot << " step " << k << ": " << r.reason;
      EXPECT_LT((r.q - q_prev).norm(), 0.1) << robot << " step " << k;
      EXPECT_LT(poseDistance(linkPose(*model, data, r.q, solver->frame()), target), 1e-9);
      q_prev = r.q;
    }
  }
}

// Two independent answers: whatever the numeric solver finds on the PUMA must be one of the
// eight closed-form branches.
TEST(Ik, NumericSolutionsOnThePumaAreClosedFormBranches) {
  const auto model = testutil::robot("puma560");
  SphericalWristIk closed(model, "tool");
  NumericIk numeric(model, "tool");
  KinematicData data(*model);
  Rng rng(testutil::seed(17));
  int compared = 0;
  for (int t = 0; t < testutil::cases(30); ++t) {
    const Eigen::Isometry3d target = linkPose(*model, data, sampleConfiguration(*model, rng, 0.1), closed.frame());
    for (int b = 0; b < numeric.numBranches(); ++b) {
      const IkResult n = numeric.solve(target, b);
      if (!n.ok()) continue;
      bool matched = false;
      for (int c = 0; c < closed.numBranches() && !matched; ++c) {
        const IkResult r = closed.solve(target, c);
        if (r.status != IkStatus::Success && r.status != IkStatus::JointLimit) continue;
        Eigen::VectorXd d = r.q - n.q;
        for (int i = 0; i < 6; ++i) d[i] = wrapAngle(d[i]);
        matched = d.norm() < 1e-6;
      }
      EXPECT_TRUE(matched) << "target " << t << " seed " << b << " q " << n.q.transpose();
      ++compared;
    }
  }
  EXPECT_GT(compared, testutil::cases(30));
}

// The thesis gives the planar arm's IK for its wrist frame; any frame along the chain works.
TEST(Ik, Planar3SolvesForTheWristFrameToo) {
  const auto model = testutil::robot("planar3");
  Planar3Ik ik(model, "link_C");
  KinematicData data(*model);
  Rng rng(testutil::seed(3));
  for (int t = 0; t < testutil::cases(50); ++t) {
    const Eigen::VectorXd q = sampleConfiguration(*model, rng, 0.05);
    const Eigen::Isometry3d target = linkPose(*model, data, q, ik.frame());
    for (int b = 0; b < 2; ++b) {
      const IkResult r = ik.solve(target, b);
      ASSERT_TRUE(r.status == IkStatus::Success || r.status == IkStatus::JointLimit) << r.reason;
      EXPECT_LT(poseDistance(linkPose(*model, data, r.q, ik.frame()), target), 1e-9);
    }
  }
}
