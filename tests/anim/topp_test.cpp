// taskanim topp end to end: the thesis's four examples (section 5.5) through the command line,
// every written row checked against torques that Simbody recomputes from the row's q, qd, qdd,
// the friction bounds recomputed from the written grasp wrench, and the error texts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/dynamics/dynamics.hpp"
#include "planner/model/kinematics.hpp"
#include "test_util.hpp"

using namespace planner;
namespace fs = std::filesystem;

namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const { return rows[row][static_cast<std::size_t>(col(name))]; }
};

Csv readCsv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  std::string cell;
  while (std::getline(h, cell, ',')) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::vector<double> v;
    while (std::getline(r, cell, ',')) v.push_back(std::stod(cell));
    c.rows.push_back(v);
  }
  return c;
}

std::string tmp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "taskanim_topp_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

double traversalTime(const std::string& out) {
  const auto p = out.find("time-optimal traversal: ");
  return p == std::string::npos ? -1.0 : std::stod(out.substr(p + 24));
}

Eigen::VectorXd vec(const Csv& c, std::size_t row, const std::string& prefix, const std::vector<std::string>& joints) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) v[static_cast<Eigen::Index>(j)] = c.at(row, prefix + joints[j]);
  return v;
}

const std::vector<std::string> kJoints = {"joint_1", "joint_2", "joint_3"};

// The payload of assets/timing/payload_*.yaml, as the test's own description.
AttachedBody thesisPayload(const KinematicModel& m) {
  AttachedBody b;
  b.link = m.linkIndex("tool");
  b.X_LB = Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  b.mass = 1.0;
  b.I_C = Eigen::Vector3d(0.01335, 0.01335, 0.0267).asDiagonal();
  return b;
}

}  // namespace

TEST(Topp, ThesisOpenChainExampleWritesTrajectoryAndPlotsWithinTheTorqueBounds) {
  const std::string out = tmp("fig5_6.csv"), plots = tmp("fig5_6_plots");
  fs::remove_all(plots);
  const auto r =
      testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " +
                    testutil::sourcePath("assets/timing/fig5_6_path.csv") + " -o " + out + " --plot " + plots);
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"phase.png", "torques.png"}) EXPECT_GT(fs::file_size(fs::path(plots) / f), 10000u) << f;
  const double T = traversalTime(r.out);
  EXPECT_NEAR(T, 0.447, 0.002) << r.out;  // the path's swing is scaled to the thesis's time
  const Csv c = readCsv(out);
  ASSERT_EQ(c.rows.size(), 1001u);
  EXPECT_EQ(c.header.size(), 4u + 4u * 3u);
  auto model = testutil::robot("planar3");
  Dynamics simbody(model);
  const Eigen::VectorXd effort = model->effortLimits();
  int saturated = 0;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const Eigen::VectorXd tau =
        simbody.inverseDynamics(vec(c, i, "q_", kJoints), vec(c, i, "qd_", kJoints), vec(c, i, "qdd_", kJoints));
    EXPECT_LT((tau - vec(c, i, "tau_", kJoints)).norm(), 1e-9 * (1.0 + tau.norm())) << i;
    bool sat = false;
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(tau[j]), effort[j] * (1.0 + 1e-9)) << "row " << i << " joint " << j;
      sat = sat || std::abs(tau[j]) >= effort[j] * (1.0 - 1e-6);
    }
    saturated += sat;
  }
  // Thesis: "at all points along the path at least one actuator is saturated".
  EXPECT_GE(saturated, static_cast<int>(c.rows.size()) - 2);
  EXPECT_NEAR(c.at(c.rows.size() - 1, "t"), T, 1e-6);
  // The default grid is accurate: a 20x finer one changes T by less than 0.1%.
  const auto fine =
      testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " +
                    testutil::sourcePath("assets/timing/fig5_6_path.csv") + " --grid 20000 -o " + tmp("fine.csv"));
  ASSERT_EQ(fine.status, 0) << fine.out;
  EXPECT_LT(std::abs(traversalTime(fine.out) - T) / T, 1e-3);
}

TEST(Topp, PayloadRigidIsSlowerAndSlipsNoSlipIsSlowerStillAndHolds) {
  auto model = testutil::robot("planar3");
  const AttachedBody payload = thesisPayload(*model);
  Dynamics merged(testutil::withMergedPayload(*model, payload));
  Dynamics bare(model);
  KinematicData kin(*model);
  const Eigen::VectorXd effort = model->effortLimits();
  double times[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::string name = k == 0 ? "payload_rigid" : "payload_noslip";
    const std::string out = tmp(name + ".csv"), plots = tmp(name + "_plots");
    const auto r = testutil::run("topp " + testutil::sourcePath("assets/timing/" + name + ".yaml") + " -o " + out +
                                 " --plot " + plots);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_GT(fs::file_size(fs::path(plots) / "friction.png"), 10000u);
    times[k] = traversalTime(r.out);
    const Csv c = readCsv(out);
    double worst = 0.0;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      const Eigen::VectorXd q = vec(c, i, "q_", kJoints), qd = vec(c, i, "qd_", kJoints),
                            qdd = vec(c, i, "qdd_", kJoints);
      // Torques: Simbody with the payload merged into the hand.
      const Eigen::VectorXd tau = merged.inverseDynamics(q, qd, qdd);
      EXPECT_LT((tau - vec(c, i, "tau_", kJoints)).norm(), 1e-9 * (1.0 + tau.norm())) << name << " row " << i;
      for (int j = 0; j < 3; ++j) EXPECT_LE(std::abs(tau[j]), effort[j] * (1.0 + 1e-9)) << name << " row " << i;
      // The written grasp wrench accounts for the payload's share of the torques.
      Eigen::Matrix<double, 6, 1> w;
      for (int a = 0; a < 6; ++a) w[a] = c.at(i, std::string(a < 3 ? "f_" : "m_") + "xyz"[a % 3] + "_grasp");
      forwardKinematics(*model, kin, q);
      const Eigen::Matrix3d R = (kin.X_WL[static_cast<std::size_t>(payload.link)] * payload.X_LB).linear();
      Eigen::Matrix<double, 6, 1> wW;
      wW << R * w.head<3>(), R * w.tail<3>();
      const Matrix6Xd J = frameJacobian(*model, kin, payload.link, Eigen::Vector3d::Zero());
      EXPECT_LT((J.transpose() * wW - (tau - bare.inverseDynamics(q, qd, qdd))).norm(), 1e-8 * (1.0 + tau.norm()));
      // Friction bounds of eq. 5.9 recomputed from the wrench: 20 N per finger, mu 0.9, alpha 4.2.
      const double normal = 40.0 + std::abs(w[2]);
      const double shear = std::sqrt(0.5) * (0.9 * normal - 4.2 * std::abs(w[5]));
      const double torsion = 0.9 * normal / 4.2;
      worst = std::max({worst, std::abs(w[0]) - shear, std::abs(w[1]) - shear, std::abs(w[5]) - torsion});
    }
    if (k == 0)
      EXPECT_GT(worst, 1.0) << "the rigid solution should violate the friction bounds";
    else
      EXPECT_LE(worst, 1e-9 * 40.0) << "the no-slip solution must hold them";
    EXPECT_NE(r.out.find(k == 0 ? "friction bounds VIOLATED" : "friction bounds held"), std::string::npos) << r.out;
  }
  const auto bareRun = testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " +
                                     testutil::sourcePath("assets/timing/fig5_6_path.csv") + " -o " + tmp("bare.csv"));
  const double T0 = traversalTime(bareRun.out);
  EXPECT_GT(times[0], T0);        // a payload makes the arm slower
  EXPECT_GT(times[1], times[0]);  // not slipping makes it slower still
}

TEST(Topp, ClosedChainTorquesAreControlConsistentAndTheGraspsHold) {
  const std::string out = tmp("closed.csv");
  const auto r = testutil::run("topp " + testutil::sourcePath("assets/timing/closed_chain.yaml") + " -o " + out +
                               " --plot " + tmp("cc"));
  ASSERT_EQ(r.status, 0) << r.out;
  const Csv c = readCsv(out);
  auto model = testutil::robot("planar3");
  Eigen::Isometry3d X_right = Eigen::Isometry3d::Identity();
  X_right.translate(Eigen::Vector3d(1.8, 0, 0));
  X_right.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d bases[2] = {Eigen::Isometry3d::Identity(), X_right};
  const char* arms[2] = {"left", "right"};
  const int tool = model->linkIndex("tool");
  const Eigen::Isometry3d X_LG(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  // Arm 0 with the 3 kg bar merged into its hand: Simbody's account of the bar's wrench.
  AttachedBody bar;
  bar.link = tool;
  bar.X_LB = Eigen::Isometry3d::Identity();
  bar.X_LB.translate(Eigen::Vector3d(0.2, 0, 0));  // the bar's centre, 0.2 m beyond the left grasp
  bar.mass = 3.0;
  bar.I_C = Eigen::Vector3d(0.01495, 0.0299, 0.01495).asDiagonal();
  Dynamics left_with_bar(testutil::withMergedPayload(*model, bar));
  const Eigen::VectorXd effort = model->effortLimits();
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    Eigen::Matrix<double, 6, 1> total = Eigen::Matrix<double, 6, 1>::Zero();  // wrench on the bar, about its centre
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
    Eigen::VectorXd q0, qd0, qdd0;
    for (int a = 0; a < 2; ++a) {
      std::vector<std::string> names;
      for (const auto& j : kJoints) names.push_back(std::string(arms[a]) + "." + j);
      const Eigen::VectorXd q = vec(c, i, "q_", names), qd = vec(c, i, "qd_", names), qdd = vec(c, i, "qdd_", names);
      Dynamics arm(model, defaultGravity(), bases[a]);
      KinematicData kin(*model);
      forwardKinematics(*model, kin, q, bases[a]);
      const Eigen::Isometry3d X_WG = kin.X_WL[static_cast<std::size_t>(tool)] * X_LG;
      Eigen::Matrix<double, 6, 1> w;
      for (int k = 0; k < 6; ++k) w[k] = c.at(i, std::string(k < 3 ? "f_" : "m_") + "xyz"[k % 3] + "_" + arms[a]);
      Eigen::Matrix<double, 6, 1> wW;
      wW << X_WG.linear() * w.head<3>(), X_WG.linear() * w.tail<3>();
      // Control-consistent torques: the arm's own dynamics plus J^T times its share of the bar.
      const Matrix6Xd J = frameJacobian(*model, kin, tool, Eigen::Vector3d::Zero());
      const Eigen::VectorXd expected = arm.inverseDynamics(q, qd, qdd) + J.transpose() * wW;
      const Eigen::VectorXd tau = vec(c, i, "tau_", names);
      EXPECT_LT((tau - expected).norm(), 1e-9 * (1.0 + tau.norm())) << "row " << i << " arm " << arms[a];
      for (int j = 0; j < 3; ++j) EXPECT_LE(std::abs(tau[j]), effort[j] * (1.0 + 1e-9));
      // Coulomb bounds: 50 N normal force, mu 0.905 -> 32 N.
      const double shear = std::sqrt(0.5) * 0.905 * (50.0 + std::abs(w[2]));
      EXPECT_LE(std::abs(w[0]), shear * (1.0 + 1e-9)) << "row " << i;
      EXPECT_LE(std::abs(w[1]), shear * (1.0 + 1e-9)) << "row " << i;
      if (a == 0) {
        X_WO = kin.X_WL[static_cast<std::size_t>(tool)] * Eigen::Translation3d(0.2, 0, 0);
        q0 = q;
        qd0 = qd;
        qdd0 = qdd;
      }
      // Where the bar (carried by arm 0) holds grasp a; arm 1's own hand is within the path's
      // closure error of it.
      const Eigen::Vector3d p_G = X_WO * Eigen::Vector3d(a == 0 ? -0.2 : 0.2, 0, 0);
      EXPECT_LT((p_G - X_WG.translation()).norm(), 1e-4);
      total.head<3>() += wW.head<3>();
      total.tail<3>() += wW.tail<3>() + (p_G - X_WO.translation()).cross(wW.head<3>());
      // Zero internal moments: the grasps pass forces only.
      EXPECT_LT(wW.tail<3>().norm(), 1e-9 * (1.0 + wW.norm()));
    }
    // Together the two arms' wrenches move the bar exactly as Simbody says it moves with arm 0.
    KinematicData kin(*model);
    forwardKinematics(*model, kin, q0);
    const Matrix6Xd J_O = frameJacobian(*model, kin, tool, Eigen::Vector3d(0.2, 0, 0));
    Dynamics arm0(model);
    const Eigen::VectorXd bar_torque =
        left_with_bar.inverseDynamics(q0, qd0, qdd0) - arm0.inverseDynamics(q0, qd0, qdd0);
    EXPECT_LT((J_O.transpose() * total - bar_torque).norm(), 1e-9 * (1.0 + bar_torque.norm())) << "row " << i;
  }
}

TEST(Topp, BadInputIsReportedWithFileLineAndNothingIsWritten) {
  const std::string bad = tmp("bad_path.csv");
  {
    std::ofstream f(bad);
    f << "s,joint_1,joint_2,joint_3\n0,0,0,0\n0.5,0.1,zero,0\n1,0.2,0,0\n";
  }
  const std::string out = tmp("never.csv");
  fs::remove(out);
  auto r = testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " + bad +
                         " -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad_path.csv:3: column 3 ('joint_2'): 'zero' is not a finite number"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("nothing written"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  {
    std::ofstream f(bad);
    f << "s,joint_1,joint_3,joint_2\n0,0,0,0\n1,0.2,0,0\n";
  }
  r = testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " + bad + " -o " +
                    out);
  EXPECT_NE(
      r.out.find("bad_path.csv:1: column 3 is 'joint_3' but joint 2 of robot 'planar3' in URDF order is 'joint_2'"),
      std::string::npos)
      << r.out;
  {
    std::ofstream f(bad);
    f << "s,joint_1,joint_2,joint_3\n0,0,0,0\n0,0.2,0,0\n";
  }
  r = testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " + bad + " -o " +
                    out);
  EXPECT_NE(r.out.find("bad_path.csv:3: s = 0 does not increase"), std::string::npos) << r.out;
  // A problem file with a misspelt key and a bad friction coefficient.
  const std::string yaml = tmp("bad_problem.yaml");
  {
    std::ofstream f(yaml);
    f << "arms:\n  - name: arm\n    urdf: " << testutil::sourcePath("assets/robots/planar3.urdf")
      << "\n    path: " << testutil::sourcePath("assets/timing/fig5_6_path.csv")
      << "\npayload:\n  link: tool\n  mass: 1\n"
      << "  inertia: [0.01, 0.01, 0.02]\n  no_slip: true\n  friction: {mu: -0.9, finger_force: 20}\n  colour: red\n";
  }
  r = testutil::run("topp " + yaml + " -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad_problem.yaml:11:3: error: payload: unknown key 'colour'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad_problem.yaml:10:18: error: payload friction mu: must be positive, got -0.9"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out));
  // Usage errors.
  r = testutil::run("topp --robot x.urdf -o " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("give PROBLEM.yaml, or --robot ROBOT.urdf and --path PATH.csv"), std::string::npos) << r.out;
  r = testutil::run("topp --robot x.urdf --path y.csv -o " + out + " --grid -3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--grid expects a whole number of intervals >= 1, got '-3'"), std::string::npos) << r.out;
}

TEST(Topp, ProfileAndCrossCheck) {
  const std::string out = tmp("p.csv"), prof = tmp("profile.csv");
  const auto r = testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " +
                               testutil::sourcePath("assets/timing/fig5_6_path.csv") + " -o " + out + " --profile " +
                               prof + " --cross-check");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("cross-check: switching-point integration (20000 steps) 0.447"), std::string::npos) << r.out;
  const Csv c = readCsv(prof);
  ASSERT_EQ(c.rows.size(), 1001u);
  int switches = 0;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    EXPECT_LE(c.at(i, "sd"), c.at(i, "sd_limit") * (1 + 1e-12));
    switches += static_cast<int>(c.at(i, "switching"));
  }
  EXPECT_GE(switches, 1);
}

TEST(Topp, RateResamplesAndSpeedsAreHonoured) {
  const std::string out = tmp("rate.csv");
  const auto r = testutil::run("topp --robot " + testutil::sourcePath("assets/robots/planar3.urdf") + " --path " +
                               testutil::sourcePath("assets/timing/fig5_6_path.csv") +
                               " --rate 1000 --start-speed 0.5 --end-speed 0.25 -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const Csv c = readCsv(out);
  const double T = traversalTime(r.out);
  EXPECT_EQ(c.rows.size(), static_cast<std::size_t>(std::floor(T * 1000 + 1e-9)) + 2);
  EXPECT_NEAR(c.at(0, "sd"), 0.5, 1e-12);
  EXPECT_NEAR(c.at(c.rows.size() - 1, "sd"), 0.25, 1e-9);
  EXPECT_NEAR(c.at(1, "t"), 0.001, 1e-15);
}
