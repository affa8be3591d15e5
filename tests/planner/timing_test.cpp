// Time-optimal parameterization: splines, our Newton-Euler dynamics against Simbody, the exact
// two-variable LP against brute force, the reachability solver against GLPK on the whole
// discretised problem, and trajectories whose torques Simbody recomputes.
#include "planner/timing/timing.hpp"

#include <glpk.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <thread>

#include "benchmarks/timing_paths.hpp"
#include "planner/core/error.hpp"
#include "planner/dynamics/dynamics.hpp"
#include "planner/dynamics/rnea.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/timing/problem_file.hpp"
#include "planner/timing/switching.hpp"
#include "test_util.hpp"

using namespace planner;
using namespace planner::timing;

namespace {

double relErr(double a, double b) {
  return std::abs(a - b) / std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

// A planar3 path: a cubic spline through joint waypoints, s in [0, 1].
CubicSpline planarPath(double scale = 1.0) {
  Eigen::VectorXd s(5);
  s << 0, 0.25, 0.5, 0.75, 1.0;
  Eigen::MatrixXd q(5, 3);
  q << -1.2, 1.4, 0.6,  //
      -0.8, 1.1, 0.3,   //
      -0.2, 0.7, -0.1,  //
      0.4, 0.4, -0.4,   //
      0.9, 0.2, -0.6;
  return CubicSpline(s, q * scale);
}

}  // namespace

TEST(Spline, ReproducesCubicsAndIsC2) {
  // Not-a-knot is exact for a cubic polynomial, on uneven knots.
  Eigen::VectorXd s(7);
  s << 0, 0.1, 0.35, 0.4, 0.7, 0.85, 1.3;
  Eigen::MatrixXd q(7, 2);
  auto f = [](double t) { return Eigen::Vector2d(2 * t * t * t - t * t + 0.5 * t - 1, -t * t * t + 3 * t); };
  for (int k = 0; k < 7; ++k) q.row(k) = f(s[k]).transpose();
  CubicSpline sp(s, q);
  for (double t = 0; t <= 1.3; t += 0.013) {
    EXPECT_NEAR((sp.value(t) - f(t)).norm(), 0.0, 1e-12) << t;
    const Eigen::Vector2d d(6 * t * t - 2 * t + 0.5, -3 * t * t + 3);
    EXPECT_NEAR((sp.derivative(t) - d).norm(), 0.0, 1e-11) << t;
    const Eigen::Vector2d dd(12 * t - 2, -6 * t);
    EXPECT_NEAR((sp.secondDerivative(t) - dd).norm(), 0.0, 1e-10) << t;
  }
  // C2 at the knots of a spline through arbitrary data.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::MatrixXd r(7, 2);
  for (int k = 0; k < 7; ++k) r.row(k) << U(rng), U(rng);
  for (SplineEnds ends : {SplineEnds::NotAKnot, SplineEnds::Natural, SplineEnds::Clamped}) {
    CubicSpline g(s, r, ends);
    for (int k = 0; k < 7; ++k) EXPECT_NEAR((g.value(s[k]) - r.row(k).transpose()).norm(), 0.0, 1e-14);
    for (int k = 1; k < 6; ++k) {
      const double e = 1e-9;
      EXPECT_NEAR((g.derivative(s[k] - e) - g.derivative(s[k] + e)).norm(), 0.0, 1e-6) << toString(ends);
      EXPECT_NEAR((g.secondDerivative(s[k] - e) - g.secondDerivative(s[k] + e)).norm(), 0.0, 1e-4) << toString(ends);
    }
    if (ends == SplineEnds::Natural) {
      EXPECT_NEAR(g.secondDerivative(1.3).norm(), 0.0, 1e-12);
    }
    if (ends == SplineEnds::Clamped) {
      EXPECT_NEAR(g.derivative(0.0).norm(), 0.0, 1e-12);
    }
  }
}

TEST(Spline, RejectsBadKnots) {
  Eigen::VectorXd s(3);
  s << 0, 0.5, 0.5;
  try {
    CubicSpline sp(s, Eigen::MatrixXd::Zero(3, 1));
    FAIL() << "accepted repeated knots";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s[2] = 0.5 follows s[1] = 0.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CubicSpline(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 1)), Error);
}

TEST(Rnea, MatchesSimbodyOnEveryRobot) {
  Rng rng(testutil::seed(11));
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translate(Eigen::Vector3d(0.3, -0.2, 0.5));
  X_WB.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  for (const char* name : testutil::kRobots) {
    auto model = testutil::robot(name);
    Dynamics simbody(model, defaultGravity(), X_WB);
    Rnea ours(model, defaultGravity(), X_WB);
    for (int k = 0; k < testutil::cases(50); ++k) {
      const Eigen::VectorXd q = sampleConfiguration(*model, rng);
      Eigen::VectorXd qd(model->nq()), qdd(model->nq());
      for (int i = 0; i < model->nq(); ++i) {
        qd[i] = rng.uniform(-3.0, 3.0);
        qdd[i] = rng.uniform(-8.0, 8.0);
      }
      const Eigen::VectorXd expected = simbody.inverseDynamics(q, qd, qdd);
      const Eigen::VectorXd got = ours.inverseDynamics(q, qd, qdd);
      EXPECT_LT((got - expected).norm(), 1e-9 * (1.0 + expected.norm())) << name << "\n"
                                                                         << got.transpose() << "\n"
                                                                         << expected.transpose();
    }
  }
}

TEST(Rnea, PayloadWrenchAndTorquesMatchSimbodyWithThePayloadMerged) {
  Rng rng(testutil::seed(12));
  for (const char* name : {"planar3", "puma560"}) {
    auto model = testutil::robot(name);
    AttachedBody b;
    b.link = model->linkIndex("tool");
    b.X_LB.translate(Eigen::Vector3d(0.02, 0.01, 0.03));
    b.X_LB.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
    b.mass = 1.7;
    b.p_BC = Eigen::Vector3d(0.05, -0.02, 0.11);
    b.I_C << 0.02, 0.001, 0.0, 0.001, 0.03, 0.002, 0.0, 0.002, 0.025;
    Rnea ours(model, defaultGravity(), Eigen::Isometry3d::Identity(), {b});
    Rnea bare(model);
    Dynamics merged(testutil::withMergedPayload(*model, b));
    KinematicData kin(*model);
    for (int k = 0; k < testutil::cases(30); ++k) {
      const Eigen::VectorXd q = sampleConfiguration(*model, rng);
      const Eigen::VectorXd qd = Eigen::VectorXd::Random(model->nq()), qdd = 3.0 * Eigen::VectorXd::Random(model->nq());
      Eigen::VectorXd tau(model->nq()), tau_bare(model->nq());
      std::vector<Wrench> w;
      ours.compute(q, qd, qdd, true, tau, &w);
      bare.compute(q, qd, qdd, true, tau_bare);
      const Eigen::VectorXd expected = merged.inverseDynamics(q, qd, qdd);
      EXPECT_LT((tau - expected).norm(), 1e-9 * (1.0 + expected.norm())) << name;
      // The reported wrench on the payload accounts for exactly the extra torque: J^T w.
      forwardKinematics(*model, kin, q);
      const Eigen::Isometry3d X_WG = kin.X_WL[static_cast<std::size_t>(b.link)] * b.X_LB;
      const Matrix6Xd J = frameJacobian(*model, kin, b.link, b.X_LB.translation());
      Eigen::Matrix<double, 6, 1> wW;
      wW << X_WG.linear() * w[0].head<3>(), X_WG.linear() * w[0].tail<3>();
      EXPECT_LT((J.transpose() * wW - (tau - tau_bare)).norm(), 1e-9 * (1.0 + tau.norm())) << name;
    }
  }
}

TEST(Rnea, PathCoefficientsAreThreeInverseDynamicsCalls) {
  Rng rng(testutil::seed(14));
  for (const char* name : testutil::kRobots) {
    auto model = testutil::robot(name);
    AttachedBody b;
    b.link = model->numLinks() - 1;
    b.mass = 0.8;
    b.p_BC = Eigen::Vector3d(0.01, 0.02, 0.05);
    b.I_C = Eigen::Vector3d(0.01, 0.012, 0.008).asDiagonal();
    Rnea rnea(model, defaultGravity(), Eigen::Isometry3d::Identity(), {b});
    for (int k = 0; k < testutil::cases(20); ++k) {
      const int n = model->nq();
      const Eigen::VectorXd q = sampleConfiguration(*model, rng), dq = Eigen::VectorXd::Random(n),
                            ddq = Eigen::VectorXd::Random(n), z = Eigen::VectorXd::Zero(n);
      Eigen::MatrixXd abc(n, 3);
      std::vector<Eigen::Matrix<double, 6, 3>> w;
      rnea.pathCoefficients(q, dq, ddq, abc, &w);
      Eigen::VectorXd t(n);
      std::vector<Wrench> wr;
      rnea.compute(q, z, dq, false, t, &wr);
      EXPECT_LT((abc.col(0) - t).norm(), 1e-12 * (1 + t.norm())) << name;
      EXPECT_LT((w[0].col(0) - wr[0]).norm(), 1e-12 * (1 + wr[0].norm())) << name;
      rnea.compute(q, dq, ddq, false, t, &wr);
      EXPECT_LT((abc.col(1) - t).norm(), 1e-12 * (1 + t.norm())) << name;
      EXPECT_LT((w[0].col(1) - wr[0]).norm(), 1e-12 * (1 + wr[0].norm())) << name;
      rnea.compute(q, z, z, true, t, &wr);
      EXPECT_LT((abc.col(2) - t).norm(), 1e-12 * (1 + t.norm())) << name;
      EXPECT_LT((w[0].col(2) - wr[0]).norm(), 1e-12 * (1 + wr[0].norm())) << name;
    }
  }
}

TEST(Lp2, MatchesVertexEnumeration) {
  std::mt19937 rng(testutil::seed(13));
  std::uniform_real_distribution<double> U(-1, 1);
  int feasible = 0;
  for (int k = 0; k < testutil::cases(2000); ++k) {
    HalfPlanes h;
    const int m = 1 + k % 9;
    for (int i = 0; i < m; ++i) h.add(U(rng), U(rng), U(rng) + 0.3, i);
    const double cu = k % 5 == 0 ? 0.0 : U(rng), cx = U(rng);
    const double cap = 10.0;
    const Lp2Result r = maximize2(h, cu, cx, cap, cap);
    // Brute force: every pairwise intersection of the lines (box sides included).
    std::vector<Eigen::Vector3d> lines;
    for (std::size_t i = 0; i < h.size(); ++i) lines.emplace_back(h.alpha[i], h.beta[i], h.gamma[i]);
    lines.emplace_back(1, 0, cap);
    lines.emplace_back(-1, 0, cap);
    lines.emplace_back(0, 1, cap);
    lines.emplace_back(0, -1, 0);
    double best = -1e300;
    bool any = false;
    for (std::size_t i = 0; i < lines.size(); ++i)
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        Eigen::Matrix2d A;
        A << lines[i][0], lines[i][1], lines[j][0], lines[j][1];
        if (std::abs(A.determinant()) < 1e-12) continue;
        const Eigen::Vector2d p = A.inverse() * Eigen::Vector2d(lines[i][2], lines[j][2]);
        bool ok = true;
        for (const auto& l : lines)
          if (l[0] * p[0] + l[1] * p[1] > l[2] + 1e-9) ok = false;
        if (!ok) continue;
        any = true;
        best = std::max(best, cu * p[0] + cx * p[1]);
      }
    ASSERT_EQ(r.feasible, any) << k;
    if (any) {
      ++feasible;
      EXPECT_NEAR(cu * r.u + cx * r.x, best, 1e-9) << k;
      for (const auto& l : lines) EXPECT_LE(l[0] * r.u + l[1] * r.x, l[2] + 1e-9) << k;
    }
  }
  EXPECT_GT(feasible, 100);
}

namespace {
// The whole discretised problem as one LP for GLPK: maximise sum x_i subject to every row at
// every grid point and x_{i+1} = x_i + 2 delta u_i. Its optimum is the pointwise-largest
// feasible profile, which reachability analysis must reproduce.
std::vector<double> glpkProfile(const std::vector<double>& s, const std::vector<GridConstraints>& g, double x0,
                                double xN) {
  const int N1 = static_cast<int>(s.size());
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  glp_add_cols(lp, 2 * N1);  // x_i: 1..N1, u_i: N1+1..2N1
  for (int i = 0; i < N1; ++i) {
    glp_set_col_bnds(lp, 1 + i, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp, 1 + i, 1.0);
    glp_set_col_bnds(lp, 1 + N1 + i, GLP_FR, 0.0, 0.0);
  }
  glp_set_col_bnds(lp, 1, GLP_FX, x0, x0);
  glp_set_col_bnds(lp, N1, GLP_FX, xN, xN);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  int row = 0;
  auto addRow = [&](std::vector<std::pair<int, double>> coefs, double lo, double hi) {
    ++row;
    glp_add_rows(lp, 1);
    const bool fl = std::isfinite(lo), fh = std::isfinite(hi);
    glp_set_row_bnds(lp, row, fl && fh ? (lo == hi ? GLP_FX : GLP_DB) : fl ? GLP_LO : GLP_UP, lo, hi);
    for (auto [c, v] : coefs) {
      ia.push_back(row);
      ja.push_back(c);
      ar.push_back(v);
    }
  };
  for (int i = 0; i + 1 < N1; ++i)
    addRow({{2 + i, 1.0},
            {1 + i, -1.0},
            {1 + N1 + i, -2.0 * (s[static_cast<std::size_t>(i) + 1] - s[static_cast<std::size_t>(i)])}},
           0.0, 0.0);
  for (int i = 0; i < N1; ++i) {
    const Rows& r = g[static_cast<std::size_t>(i)].common;
    for (std::size_t k = 0; k < r.size(); ++k)
      addRow({{1 + N1 + i, r.a[k]}, {1 + i, r.b[k]}}, r.lo[k] - r.c[k], r.hi[k] - r.c[k]);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;
  glp_scale_prob(lp, GLP_SF_AUTO);
  int rc = glp_simplex(lp, &parm);
  if (rc != 0 || glp_get_status(lp) != GLP_OPT) {
    // GLPK's floating-point simplex occasionally gives up on these badly scaled problems: fall
    // back to its exact (rational) simplex from a fresh basis.
    glp_std_basis(lp);
    parm.presolve = GLP_OFF;
    glp_simplex(lp, &parm);
    rc = glp_exact(lp, &parm);
  }
  std::vector<double> x;
  if (rc != 0 || glp_get_status(lp) != GLP_OPT) ADD_FAILURE() << "GLPK: rc " << rc << " status " << glp_get_status(lp);
  if (rc == 0 && glp_get_status(lp) == GLP_OPT)
    for (int i = 0; i < N1; ++i) x.push_back(glp_get_col_prim(lp, 1 + i));
  glp_delete_prob(lp);
  return x;
}
}  // namespace

TEST(Timing, ReachabilityMatchesGlpkOnTheWholeProblem) {
  ArmPath arm{"", testutil::robot("planar3"), Eigen::Isometry3d::Identity(), planarPath()};
  OpenChainPath dyn(arm);
  for (int N : {50, 200}) {
    for (bool limits : {false, true}) {
      TimingLimits lim;
      if (limits) {
        lim.velocity = Eigen::Vector3d(3.0, 4.0, 5.0);
        lim.acceleration = Eigen::Vector3d(40.0, 60.0, 80.0);
      }
      const auto grid = uniformGrid(0.0, 1.0, N);
      const TimingSolution sol = solveTiming(dyn, grid, lim, 0.0, 0.0);
      const std::vector<double> x = glpkProfile(grid, sol.constraints, 0.0, 0.0);
      ASSERT_EQ(x.size(), grid.size());
      double max_err = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) max_err = std::max(max_err, relErr(x[i], sol.profile.x[i]));
      EXPECT_LT(max_err, 1e-7) << "N " << N << " limits " << limits;
      Profile q = sol.profile;
      q.x = x;
      EXPECT_NEAR(gridTimes(q).back(), sol.profile.time, 1e-7 * sol.profile.time);
    }
  }
}

TEST(Timing, GridTrajectoryHoldsTheBoundsWithTorquesRecomputedBySimbody) {
  auto model = testutil::robot("planar3");
  ArmPath arm{"", model, Eigen::Isometry3d::Identity(), planarPath()};
  OpenChainPath dyn(arm);
  const TimingSolution sol = solveTiming(dyn, uniformGrid(0.0, 1.0, 500), {}, 0.0, 0.0);
  Dynamics simbody(model);
  const Eigen::VectorXd effort = model->effortLimits();
  int saturated_points = 0;
  const auto traj = gridTrajectory(dyn, sol);
  for (const auto& r : traj) {
    const Eigen::VectorXd tau = simbody.inverseDynamics(r.q, r.qd, r.qdd);
    EXPECT_LT((tau - r.tau).norm(), 1e-9 * (1.0 + tau.norm()));
    bool sat = false;
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(tau[j]), effort[j] * (1.0 + 1e-9)) << "s " << r.s << " joint " << j;
      if (std::abs(tau[j]) >= effort[j] * (1.0 - 1e-6)) sat = true;
    }
    saturated_points += sat;
  }
  // Bang-bang: some actuator is at its bound almost everywhere (not at the rest points).
  EXPECT_GE(saturated_points, static_cast<int>(traj.size()) - 3);
  EXPECT_GT(sol.profile.time, 0.1);
  EXPECT_FALSE(sol.profile.switching.empty());
  // A finer grid changes the time only a little: the default discretisation is accurate.
  const TimingSolution fine = solveTiming(dyn, uniformGrid(0.0, 1.0, 4000), {}, 0.0, 0.0);
  EXPECT_LT(relErr(fine.profile.time, sol.profile.time), 2e-3);
}

TEST(Timing, ResampledTrajectoryIsContinuousAndEndsAtTheEnd) {
  ArmPath arm{"", testutil::robot("planar3"), Eigen::Isometry3d::Identity(), planarPath()};
  OpenChainPath dyn(arm);
  const TimingSolution sol = solveTiming(dyn, uniformGrid(0.0, 1.0, 300), {}, 0.0, 0.0);
  const auto r = resampleTrajectory(dyn, sol, 1000.0);
  ASSERT_GE(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r.front().t, 0.0);
  EXPECT_NEAR(r.back().t, sol.profile.time, 1e-12);
  EXPECT_NEAR(r.back().s, 1.0, 1e-12);
  for (std::size_t k = 1; k < r.size(); ++k) {
    EXPECT_GE(r[k].s, r[k - 1].s - 1e-15);
    // s advances by the speed over the step (to second order).
    const double dt = r[k].t - r[k - 1].t;
    EXPECT_NEAR(r[k].s - r[k - 1].s, 0.5 * (r[k].sd + r[k - 1].sd) * dt, 2e-5);
  }
}

TEST(Timing, OnePathDynamicsServesThreadsWithTheirOwnScratch) {
  const TimingProblem problem = loadTimingProblem(testutil::sourcePath("assets/timing/closed_chain.yaml"));
  const PathDynamics& d = *problem.dynamics;
  const std::vector<double> grid = uniformGrid(d.begin(), d.end(), 64);
  auto evaluateAll = [&](std::vector<PathPoint>& out) {
    const auto scratch = d.makeScratch();
    out.resize(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) d.evaluate(grid[i], out[i], *scratch);
  };
  std::vector<PathPoint> one, a, b;
  evaluateAll(one);
  std::thread ta([&] { evaluateAll(a); }), tb([&] { evaluateAll(b); });
  ta.join();
  tb.join();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_EQ(one[i].tau, a[i].tau);
    EXPECT_EQ(one[i].wrench, b[i].wrench);
  }
  // A scratch belongs to its kind of dynamics.
  OpenChainPath open(ArmPath{"", testutil::robot("planar3"), Eigen::Isometry3d::Identity(), planarPath()});
  const auto wrong = open.makeScratch();
  PathPoint p;
  EXPECT_ERROR_CONTAINS(d.evaluate(d.begin(), p, *wrong), "made by another kind of path dynamics");
}

TEST(Timing, BoundarySpeedsAreMetOrRefusedClearly) {
  ArmPath arm{"", testutil::robot("planar3"), Eigen::Isometry3d::Identity(), planarPath()};
  OpenChainPath dyn(arm);
  const auto grid = uniformGrid(0.0, 1.0, 200);
  const TimingSolution sol = solveTiming(dyn, grid, {}, 0.5, 0.8);
  EXPECT_NEAR(std::sqrt(sol.profile.x.front()), 0.5, 1e-12);
  EXPECT_NEAR(std::sqrt(sol.profile.x.back()), 0.8, 1e-9);
  const TimingSolution fast = solveTiming(dyn, grid, {}, 0.0, 1e3);
  EXPECT_EQ(fast.status, TimingStatus::Infeasible) << "accepted an end speed above the limit curve";
  EXPECT_NE(fast.reason.find("grid point 200 (s = 1)"), std::string::npos) << fast.reason;
  EXPECT_NE(fast.reason.find("end speed 1000 is not feasible"), std::string::npos) << fast.reason;
  ASSERT_TRUE(fast.place.has_value());
  EXPECT_EQ(fast.place->configuration, 200);
  EXPECT_ERROR_CONTAINS(gridTrajectory(dyn, fast), "the timing has no profile");
}

TEST(Timing, InfeasibleProblemNamesTheGridPointAndTheJoint) {
  // The wrist motor of a planar3 whose bound is below what gravity needs on part of the path.
  auto model = testutil::robot("planar3");
  std::vector<Link> links;
  std::vector<Joint> joints;
  for (int i = 0; i < model->numLinks(); ++i) links.push_back(model->link(i));
  for (int j = 0; j < model->numJoints(); ++j) joints.push_back(model->joint(j));
  for (Joint& j : joints)
    if (j.name == "joint_3") j.limits.effort = 3.0;
  auto weak = std::make_shared<KinematicModel>("weak", "weak.urdf", links, joints);
  ArmPath arm{"", weak, Eigen::Isometry3d::Identity(), planarPath()};
  OpenChainPath dyn(arm);
  const TimingSolution sol = solveTiming(dyn, uniformGrid(0.0, 1.0, 100), {}, 0.0, 0.0);
  EXPECT_EQ(sol.status, TimingStatus::Infeasible) << "a wrist that cannot hold the hand was accepted";
  EXPECT_FALSE(sol.ok());
  EXPECT_NE(sol.reason.find("no time parameterization exists: at grid point "), std::string::npos) << sol.reason;
  EXPECT_NE(sol.reason.find("joint 'joint_3' torque bound cannot be met"), std::string::npos) << sol.reason;
  EXPECT_STREQ(toString(TimingStatus::Unbounded), "unbounded");
}

TEST(Timing, HardPathsMatchGlpk) {
  // Paths that stop (every joint's q' = 0: a zero-inertia point), barely move over a stretch, or
  // keep a joint still; the robustness study of docs/benchmarks.md runs hundreds of them.
  auto model = testutil::robot("planar3");
  for (auto family : {bench::PathFamily::Random, bench::PathFamily::StopsInTheMiddle, bench::PathFamily::BarelyMoves,
                      bench::PathFamily::OneJointStill}) {
    for (unsigned seed = 1; seed <= static_cast<unsigned>(testutil::cases(3)); ++seed) {
      OpenChainPath dyn(
          ArmPath{"", model, Eigen::Isometry3d::Identity(), bench::spline(bench::waypoints(family, seed))});
      const auto grid = uniformGrid(0.0, 1.0, 1000);
      const TimingSolution sol = solveTiming(dyn, grid, {}, 0.0, 0.0);
      const std::vector<double> x = glpkProfile(grid, sol.constraints, 0.0, 0.0);
      ASSERT_EQ(x.size(), grid.size()) << bench::familyName(family) << " " << seed;
      // Near zero-inertia points (a joint's u coefficient crossing zero) a row whose u
      // coefficient is below 2 delta times its x coefficient breaks the lattice property of the
      // discretised problem: there may be no pointwise-largest profile, and the greedy forward
      // pass (TaskAnim's and toppra's) and GLPK's largest-sum profile differ there. Measured on
      // 51 paths per family at N = 1000: up to 0.51% in time (GLPK faster; up to 0.09% the other
      // way), 0.025% at N = 5000 (docs/timing.md). Elsewhere they agree to rounding.
      Profile q = sol.profile;
      q.x = x;
      EXPECT_NEAR(gridTimes(q).back(), sol.profile.time, 1e-2 * sol.profile.time)
          << bench::familyName(family) << " " << seed;
      // Every row holds at the solution, to 1e-9 of its bound.
      for (std::size_t i = 0; i < grid.size(); ++i) {
        const Rows& r = sol.constraints[i].common;
        for (std::size_t k = 0; k < r.size(); ++k) {
          const double v = r.a[k] * sol.profile.u[i] + r.b[k] * sol.profile.x[i] + r.c[k];
          EXPECT_LE(v, r.hi[k] + 1e-9 * std::abs(r.hi[k]));
          EXPECT_GE(v, r.lo[k] - 1e-9 * std::abs(r.lo[k]));
        }
      }
    }
  }
}

TEST(Timing, SwitchingPointIntegrationAgreesWithReachability) {
  // The thesis's solver (section 5.1: integrate at the largest and smallest acceleration, join
  // at switching points on the limit curve) against reachability analysis, on the same rows,
  // for paths without singular arcs (the thesis's assumption): the test path, the fig. 5.6
  // path bare and with the no-slip payload, whose limit curve the profile touches.
  auto model = testutil::robot("planar3");
  struct Case {
    std::string name;
    std::unique_ptr<PathDynamics> dyn;
  };
  std::vector<Case> cases;
  cases.push_back(
      {"test path", std::make_unique<OpenChainPath>(ArmPath{"", model, Eigen::Isometry3d::Identity(), planarPath()})});
  cases.push_back({"fig. 5.6 path", std::make_unique<OpenChainPath>(ArmPath{
                                        "", model, Eigen::Isometry3d::Identity(),
                                        readPathCsv(testutil::sourcePath("assets/timing/fig5_6_path.csv"), *model)})});
  TimingProblem noslip = loadTimingProblem(testutil::sourcePath("assets/timing/payload_noslip.yaml"));
  cases.push_back({"no-slip payload", std::move(noslip.dynamics)});
  TimingProblem closed = loadTimingProblem(testutil::sourcePath("assets/timing/closed_chain.yaml"));
  cases.push_back({"closed chain", std::move(closed.dynamics)});
  for (Case& c : cases) {
    const double T_reach = solveTiming(*c.dyn, uniformGrid(c.dyn->begin(), c.dyn->end(), 20000), {}).profile.time;
    SwitchingOptions o;
    o.steps = 20000;
    const SwitchingProfile sp = solveSwitchingPoints(*c.dyn, {}, o);
    EXPECT_LT(relErr(sp.time, T_reach), 2e-4) << c.name << ": switching " << sp.time << " reachability " << T_reach;
    // The switching profile never leaves the limit curve.
    for (std::size_t k = 0; k < sp.x.size(); ++k) EXPECT_LE(sp.x[k], sp.mvc[k] * (1 + 1e-6)) << c.name;
  }
}
