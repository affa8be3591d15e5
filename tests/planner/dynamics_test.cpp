#include "planner/dynamics/dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

// Closed-form equations of motion of the thesis's planar arm (table 5.1), derived by Lagrange in
// absolute angles th_k = q_1 + ... + q_k (each body's angle from +x, positive upwards):
// every mass point sits at p = sum_k c_k e(th_k) with e(t) = (cos t, sin t) in the x-z plane, so
//   M_ij = H_ij cos(th_i - th_j) + I_i delta_ij,   H_ij = sum_bodies m c_i c_j,
//   M th'' + [H_ij sin(th_i - th_j)] th'^2 + g G_i cos(th_i) = Q,   G_i = sum_bodies m c_i,
// and the joint torques are tau_i = sum_{k >= i} Q_k.
Eigen::Vector3d planar3Torques(const Eigen::Vector3d& q, const Eigen::Vector3d& qd, const Eigen::Vector3d& qdd) {
  const double lA = 1.0, lB = 1.0, a = 0.5, b = 0.5, c = 0.2, g = 9.81;
  struct Point {
    double m, c1, c2, c3;
  };
  const Point points[] = {{3.0, a, 0, 0}, {5.0, lA, 0, 0}, {3.0, lA, b, 0}, {5.0, lA, lB, 0}, {2.0, lA, lB, c}};
  const double I[3] = {0.2548, 0.2548, 0.0299};
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d G = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d cv(p.c1, p.c2, p.c3);
    H += p.m * cv * cv.transpose();
    G += p.m * cv;
  }
  const Eigen::Vector3d th(q[0], q[0] + q[1], q[0] + q[1] + q[2]);
  const Eigen::Vector3d thd(qd[0], qd[0] + qd[1], qd[0] + qd[1] + qd[2]);
  const Eigen::Vector3d thdd(qdd[0], qdd[0] + qdd[1], qdd[0] + qdd[1] + qdd[2]);
  Eigen::Vector3d Q;
  for (int i = 0; i < 3; ++i) {
    Q[i] = g * G[i] * std::cos(th[i]);
    for (int j = 0; j < 3; ++j)
      Q[i] += (H(i, j) * std::cos(th[i] - th[j]) + (i == j ? I[i] : 0.0)) * thdd[j] +
              H(i, j) * std::sin(th[i] - th[j]) * thd[j] * thd[j];
  }
  return Eigen::Vector3d(Q[0] + Q[1] + Q[2], Q[1] + Q[2], Q[2]);
}

Eigen::VectorXd randomVector(int n, Rng& rng, double scale) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = rng.uniform(-scale, scale);
  return v;
}

// Mass matrix and gravity from our own kinematics (no Simbody): M = sum Jv' m Jv + Jw' I_W Jw.
void kinematicMassAndGravity(const KinematicModel& model, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity,
                             Eigen::MatrixXd& M, Eigen::VectorXd& g) {
  KinematicData data(model);
  forwardKinematics(model, data, q);
  M = Eigen::MatrixXd::Zero(model.nq(), model.nq());
  g = Eigen::VectorXd::Zero(model.nq());
  for (int l = 0; l < model.numLinks(); ++l) {
    const Inertial& in = model.link(l).inertial;
    const Matrix6Xd J = frameJacobian(model, data, l, in.p_LC);
    const Eigen::Matrix3d R = data.X_WL[static_cast<std::size_t>(l)].linear();
    M += in.mass * J.topRows<3>().transpose() * J.topRows<3>() +
         J.bottomRows<3>().transpose() * (R * in.I_C * R.transpose()) * J.bottomRows<3>();
    g -= in.mass * J.topRows<3>().transpose() * gravity;
  }
}

// Kinetic plus potential energy from our kinematics.
double energy(const KinematicModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
              const Eigen::Vector3d& gravity) {
  Eigen::MatrixXd M;
  Eigen::VectorXd g;
  kinematicMassAndGravity(model, q, gravity, M, g);
  KinematicData data(model);
  forwardKinematics(model, data, q);
  double V = 0;
  for (int l = 0; l < model.numLinks(); ++l) {
    const Inertial& in = model.link(l).inertial;
    V -= in.mass * gravity.dot(data.X_WL[static_cast<std::size_t>(l)] * in.p_LC);
  }
  return 0.5 * qd.dot(M * qd) + V;
}

}  // namespace

TEST(Dynamics, Planar3MatchesClosedFormLagrange) {
  Dynamics dyn(testutil::robot("planar3"));
  Rng rng(testutil::seed(11));
  for (int trial = 0; trial < testutil::cases(200); ++trial) {
    const Eigen::Vector3d q = randomVector(3, rng, M_PI), qd = randomVector(3, rng, 3.0),
                          qdd = randomVector(3, rng, 10.0);
    const Eigen::VectorXd tau = dyn.inverseDynamics(q, qd, qdd);
    const Eigen::Vector3d expected = planar3Torques(q, qd, qdd);
    EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-9) << "q " << q.transpose() << "\n"
                                                            << tau.transpose() << "\n"
                                                            << expected.transpose();
  }
  // Held straight out along +x: the shoulder carries every mass's moment about it.
  const Eigen::VectorXd g = dyn.gravityTorques(Eigen::Vector3d::Zero());
  EXPECT_NEAR(g[0], 9.81 * (3 * 0.5 + 5 * 1.0 + 3 * 1.5 + 5 * 2.0 + 2 * 2.2), 1e-9);
  EXPECT_NEAR(g[2], 9.81 * 2 * 0.2, 1e-9);
}

TEST(Dynamics, MassMatrixAndGravityMatchOurKinematicsOnEveryRobot) {
  Rng rng(testutil::seed(5));
  for (const char* name : testutil::kRobots) {
    const auto model = testutil::robot(name);
    Dynamics dyn(model);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = randomVector(model->nq(), rng, 1.5);
      Eigen::MatrixXd M_ref;
      Eigen::VectorXd g_ref;
      kinematicMassAndGravity(*model, q, defaultGravity(), M_ref, g_ref);
      const Eigen::MatrixXd M = dyn.massMatrix(q);
      // The 1e-6 kg Simbody needs on a massless link (PUMA link 1) sits on the joint-1 axis.
      EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-9) << name;
      EXPECT_LT((dyn.gravityTorques(q) - g_ref).cwiseAbs().maxCoeff(), 1e-9) << name;
      EXPECT_LT((M - M.transpose()).norm(), 1e-12);
      // M qdd is the part of inverse dynamics linear in qdd.
      const Eigen::VectorXd qd = randomVector(model->nq(), rng, 2.0), qdd = randomVector(model->nq(), rng, 5.0);
      const Eigen::VectorXd lhs =
          dyn.inverseDynamics(q, qd, qdd) - dyn.inverseDynamics(q, qd, Eigen::VectorXd::Zero(model->nq()));
      EXPECT_LT((lhs - M * qdd).cwiseAbs().maxCoeff(), 1e-9) << name;
      // Forward dynamics inverts inverse dynamics.
      const Eigen::VectorXd tau = dyn.inverseDynamics(q, qd, qdd);
      EXPECT_LT((dyn.forwardDynamics(q, qd, tau) - qdd).cwiseAbs().maxCoeff(), 1e-8) << name;
    }
  }
}

TEST(Dynamics, EnergyIsConservedInFreeMotionAndBalancesTorquePower) {
  for (const char* name : testutil::kRobots) {
    const auto model = testutil::robot(name);
    Dynamics dyn(model);
    const int n = model->nq();
    Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.3), qd = Eigen::VectorXd::Constant(n, 0.5);
    if (model->jointOfQ(n - 1).type == JointType::Prismatic) q[n - 1] = 0.05;  // scara quill
    auto rk4 = [&](Eigen::VectorXd& x, Eigen::VectorXd& v, const Eigen::VectorXd& tau, double h) {
      auto f = [&](const Eigen::VectorXd& xx, const Eigen::VectorXd& vv) { return dyn.forwardDynamics(xx, vv, tau); };
      const Eigen::VectorXd k1v = f(x, v), k1x = v;
      const Eigen::VectorXd k2v = f(x + 0.5 * h * k1x, v + 0.5 * h * k1v), k2x = v + 0.5 * h * k1v;
      const Eigen::VectorXd k3v = f(x + 0.5 * h * k2x, v + 0.5 * h * k2v), k3x = v + 0.5 * h * k2v;
      const Eigen::VectorXd k4v = f(x + h * k3x, v + h * k3v), k4x = v + h * k3v;
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    };
    // Free motion under gravity: the total energy stays put.
    const double E0 = energy(*model, q, qd, defaultGravity());
    for (int k = 0; k < 500; ++k) rk4(q, qd, Eigen::VectorXd::Zero(n), 1e-3);
    const double E1 = energy(*model, q, qd, defaultGravity());
    EXPECT_NEAR(E1, E0, 1e-6 * std::max(1.0, std::abs(E0))) << name;
    // A constant torque (about 0.5 rad/s² on every joint's own inertia): the energy gained
    // equals the work tau . (q1 - q0).
    const Eigen::VectorXd tau = 0.5 * dyn.massMatrix(q).diagonal();
    const Eigen::VectorXd q_start = q;
    const double E2 = energy(*model, q, qd, defaultGravity());
    for (int k = 0; k < 500; ++k) rk4(q, qd, tau, 1e-3);
    const double E3 = energy(*model, q, qd, defaultGravity());
    EXPECT_NEAR(E3 - E2, tau.dot(q - q_start), 1e-6 * std::max(1.0, std::abs(E2))) << name;
  }
}

TEST(Dynamics, OperationalSpaceQuantities) {
  const auto model = testutil::robot("puma560");
  Dynamics dyn(model);
  KinematicData data(*model);
  Eigen::VectorXd q(6), qd(6);
  q << 0.3, -0.8, 2.2, 0.4, 0.7, -0.5;
  qd << 0.2, -0.3, 0.4, 0.1, -0.2, 0.3;
  const int tool = model->linkIndex("tool");
  const OperationalSpace os = dyn.operationalSpace(q, qd, tool);
  forwardKinematics(*model, data, q);
  EXPECT_LT((os.J - frameJacobian(*model, data, tool)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::MatrixXd M = dyn.massMatrix(q);
  const Eigen::Matrix<double, 6, 6> inv_lambda = os.J * M.inverse() * os.J.transpose();
  EXPECT_LT((os.Lambda * inv_lambda - Eigen::Matrix<double, 6, 6>::Identity()).norm(), 1e-6);
  EXPECT_LT((os.Lambda - os.Lambda.transpose()).norm(), 1e-6 * os.Lambda.norm());
  // Jdot qdot by finite differences along the motion.
  const double h = 1e-6;
  forwardKinematics(*model, data, q + h * qd);
  const Matrix6Xd Jp = frameJacobian(*model, data, tool);
  forwardKinematics(*model, data, q - h * qd);
  const Matrix6Xd Jm = frameJacobian(*model, data, tool);
  const Eigen::Matrix<double, 6, 1> Jdot_qd = (Jp - Jm) / (2 * h) * qd;
  const Eigen::VectorXd hterm = dyn.inverseDynamics(q, qd, Eigen::VectorXd::Zero(6));
  const Eigen::Matrix<double, 6, 1> expected = os.Lambda * (os.J * M.inverse() * hterm - Jdot_qd);
  EXPECT_LT((os.mu_plus_p - expected).norm(), 1e-5 * std::max(1.0, expected.norm()));
  // A planar arm cannot move out of its plane: Lambda is a pseudo-inverse there.
  Dynamics planar(testutil::robot("planar3"));
  const auto pos = planar.operationalSpace(Eigen::Vector3d(0.3, 0.5, -0.4), Eigen::Vector3d::Zero(),
                                           planar.model().linkIndex("tool"));
  EXPECT_NEAR(pos.Lambda.row(1).norm(), 0.0, 1e-9);  // y: out of the plane
}

TEST(Dynamics, BasePoseTurnsGravityIntoTheArmFrame) {
  // An arm mounted on a wall (base turned 90 deg about x) under gravity g feels what the same
  // arm on the floor feels under gravity turned back into its base frame.
  const auto model = testutil::robot("puma560");
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WB.translation() << 0.4, -0.2, 1.0;
  Dynamics wall(model, defaultGravity(), X_WB);
  Dynamics floor(model, X_WB.linear().transpose() * defaultGravity());
  Rng rng(8);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomVector(6, rng, 1.5), qd = randomVector(6, rng, 1.0),
                          qdd = randomVector(6, rng, 2.0);
    EXPECT_LT((wall.inverseDynamics(q, qd, qdd) - floor.inverseDynamics(q, qd, qdd)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Dynamics, WrongSizesAreReported) {
  Dynamics dyn(testutil::robot("puma560"));
  EXPECT_ERROR_CONTAINS(dyn.massMatrix(Eigen::VectorXd::Zero(3)), "q has 3 entries, expected 6");
  EXPECT_ERROR_CONTAINS(
      dyn.inverseDynamics(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(2)),
      "qdd has 2 entries");
}
