// The closed-form IK of arms with three parallel middle axes (UR family): every branch
// reproduces its target, the eight branches are distinct, `auto` picks it, and it agrees with
// the numeric solver.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "planner/core/random.hpp"
#include "planner/ik/closed_form.hpp"
#include "planner/ik/numeric_ik.hpp"
#include "planner/model/kinematics.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

const char* kUr5 = "assets/robots/ur5_description/urdf/ur5.urdf";

using testutil::poseDistance;

// A UR10 written in Denavit-Hartenberg frames (alpha = 90, 0, 0, 90, -90, 0 degrees), with a
// tool offset and a turned base: another frame convention than the ur5 asset's.
std::string exact(double x) {
  std::ostringstream out;
  out << std::setprecision(17) << x;
  return out.str();
}

std::string ur10DhUrdf() {
  const double d[6] = {0.1273, 0, 0, 0.163941, 0.1157, 0.0922};
  const double a[6] = {0, -0.612, -0.5723, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  std::string s = R"(<robot name="ur10_dh"><link name="base"/>)";
  std::string parent = "base";
  for (int i = 0; i < 6; ++i) {
    const std::string link = "l" + std::to_string(i + 1);
    // Joint i turns about z of frame i-1; frame i = Rz(theta) Tz(d) Tx(a) Rx(alpha). The URDF
    // joint sits at frame i-1 (origin of the previous fixed offset), the fixed part follows.
    s += "<link name=\"" + link + "\"/>";
    s += "<joint name=\"j" + std::to_string(i + 1) + "\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"" + link + "\"/><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 1\"/>" +
         "<limit lower=\"-6.2832\" upper=\"6.2832\" effort=\"100\" velocity=\"2\"/></joint>";
    const std::string fixed = link + "_dh";
    s += "<link name=\"" + fixed + "\"/>";
    s += "<joint name=\"f" + std::to_string(i + 1) + "\" type=\"fixed\"><parent link=\"" + link + "\"/><child link=\"" +
         fixed + "\"/><origin xyz=\"" + exact(a[i]) + " 0 " + exact(d[i]) + "\" rpy=\"" + exact(alpha[i]) +
         " 0 0\"/></joint>";
    parent = fixed;
  }
  s += R"(<link name="tool"/><joint name="tool_mount" type="fixed"><parent link=")" + parent +
       R"("/><child link="tool"/><origin xyz="0.01 0.02 0.15" rpy="0.3 -0.2 0.5"/></joint></robot>)";
  return s;
}

void roundTrip(const KinematicModelPtr& model, const std::string& frame, int trials) {
  const auto solver = makeIkSolver("ur", model, frame);
  KinematicData data(*model);
  Rng rng(testutil::seed(11));
  int all_eight = 0;
  for (int t = 0; t < trials; ++t) {
    const Eigen::VectorXd q_true = sampleConfiguration(*model, rng, 0.05);
    const Eigen::Isometry3d target = linkPose(*model, data, q_true, solver->frame());
    bool found_original = false;
    int answered = 0;
    std::vector<Eigen::VectorXd> solutions;
    for (int b = 0; b < 8; ++b) {
      const IkResult r = solver->solve(target, b);
      if (r.status != IkStatus::Success) continue;  // out of reach on this branch (rare)
      ++answered;
      EXPECT_LT(poseDistance(linkPose(*model, data, r.q, solver->frame()), target), 1e-9)
          << model->name() << " trial " << t << " branch " << b;
      Eigen::VectorXd diff = r.q - q_true;
      for (int i = 0; i < diff.size(); ++i) diff[i] = wrapAngle(diff[i]);
      if (diff.norm() < 1e-6) found_original = true;
      for (const auto& other : solutions) {
        Eigen::VectorXd d = r.q - other;
        for (int i = 0; i < d.size(); ++i) d[i] = wrapAngle(d[i]);
        EXPECT_GT(d.norm(), 1e-6) << "branch " << b << " repeats another";
      }
      solutions.push_back(r.q);
    }
    if (answered == 8) ++all_eight;
    EXPECT_TRUE(found_original) << model->name() << " trial " << t << ": q " << q_true.transpose();
  }
  // Most targets of a UR arm have eight solutions (some lie beyond reach for the other
  // shoulder or elbow).
  EXPECT_GT(all_eight, trials * 6 / 10);
}

}  // namespace

TEST(UrIk, AllEightBranchesRoundTripOnTheUr5) {
  roundTrip(KinematicModel::fromUrdfFile(testutil::sourcePath(kUr5)), "tool0", testutil::cases(300));
}

TEST(UrIk, AllEightBranchesRoundTripOnADhFramedUr10WithAToolOffset) {
  roundTrip(KinematicModel::fromUrdfString(ur10DhUrdf(), ".", "ur10_dh.urdf"), "tool", testutil::cases(300));
}

TEST(UrIk, AutoChoosesItForUrArmsAndNotForOthers) {
  const auto ur5 = KinematicModel::fromUrdfFile(testutil::sourcePath(kUr5));
  EXPECT_EQ(makeIkSolver("auto", ur5, "tool0")->method(), "ur");
  EXPECT_EQ(makeIkSolver("auto", ur5, "ee_link")->method(), "ur");
  EXPECT_EQ(makeIkSolver("auto", testutil::robot("puma560"), "tool")->method(), "spherical-wrist");
  EXPECT_EQ(makeIkSolver("auto", testutil::robot("general6r"), "tool")->method(), "numeric");
  EXPECT_ERROR_CONTAINS(makeIkSolver("ur", testutil::robot("puma560"), "tool"),
                        "is not parallel to the joint before it");
  EXPECT_ERROR_CONTAINS(makeIkSolver("ur", testutil::robot("scara"), "tool"), "expected 6");
}

TEST(UrIk, UnreachableTargetsSayWhy) {
  const auto ur5 = KinematicModel::fromUrdfFile(testutil::sourcePath(kUr5));
  const auto solver = makeIkSolver("ur", ur5, "tool0");
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.3, 0.5);
  for (int b = 0; b < 8; ++b) {
    const IkResult r = solver->solve(far, b);
    EXPECT_EQ(r.status, IkStatus::OutOfReach);
    EXPECT_NE(r.reason.find("out of the arm's reach"), std::string::npos) << r.reason;
  }
  Eigen::Isometry3d axis = Eigen::Isometry3d::Identity();
  axis.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);  // the wrist on the base axis, inside the shoulder offset
  EXPECT_NE(solver->solve(axis, 0).status, IkStatus::Success);
}

TEST(UrIk, AgreesWithTheNumericSolver) {
  const auto ur5 = KinematicModel::fromUrdfFile(testutil::sourcePath(kUr5));
  const auto closed = makeIkSolver("ur", ur5, "tool0");
  const NumericIk numeric(ur5, "tool0");
  KinematicData data(*ur5);
  Rng rng(testutil::seed(5));
  int compared = 0;
  for (int t = 0; t < testutil::cases(40); ++t) {
    const Eigen::VectorXd q_true = sampleConfiguration(*ur5, rng, 0.1);
    const Eigen::Isometry3d target = linkPose(*ur5, data, q_true, closed->frame());
    // Seeded near the truth, the numeric solver lands on the branch that made the target; the
    // closed form's tracking answer from the same seed must be that configuration too.
    const IkResult n = numeric.track(target, q_true + Eigen::VectorXd::Constant(6, 0.02));
    const IkResult c = closed->track(target, q_true + Eigen::VectorXd::Constant(6, 0.02));
    if (!n.ok()) continue;
    ASSERT_TRUE(c.ok()) << c.reason;
    EXPECT_LT((c.q - n.q).cwiseAbs().maxCoeff(), 1e-5);
    ++compared;
  }
  EXPECT_GT(compared, testutil::cases(40) / 2);
}

TEST(UrIk, WristSingularityKeepsJointSixAndStillReachesTheTarget) {
  const auto ur5 = KinematicModel::fromUrdfFile(testutil::sourcePath(kUr5));
  const auto solver = makeIkSolver("ur", ur5, "tool0");
  KinematicData data(*ur5);
  Eigen::VectorXd q(6);
  q << 0.3, -1.2, 1.4, -0.5, 0.0, 0.7;  // wrist 2 at zero: axes 4 and 6 parallel
  const Eigen::Isometry3d target = linkPose(*ur5, data, q, solver->frame());
  const IkResult r = solver->solve(target, 0, q);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT(poseDistance(linkPose(*ur5, data, r.q, solver->frame()), target), 1e-9);
}
