#include "planner/timing/path_dynamics.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "planner/core/error.hpp"

namespace planner::timing {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

void appendArm(const ArmPath& arm, bool prefix, std::vector<std::string>& names, std::vector<double>& lo,
               std::vector<double>& hi, std::vector<double>& vel) {
  if (!arm.model) fail("time-optimal parameterization: arm '", arm.name, "' has no model");
  const KinematicModel& m = *arm.model;
  if (arm.path.dim() != m.nq())
    fail("time-optimal parameterization: arm '", arm.name.empty() ? m.name() : arm.name, "' has ", m.nq(),
         " joints but its path has ", arm.path.dim(), " columns");
  for (int i = 0; i < m.nq(); ++i) {
    const Joint& j = m.jointOfQ(i);
    names.push_back(prefix ? arm.name + "." + j.name : j.name);
    const double e = j.limits.effort > 0.0 ? j.limits.effort : kInf;
    lo.push_back(-e);
    hi.push_back(e);
    vel.push_back(j.limits.velocity);
  }
}

Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
}  // namespace

// ---------------------------------------------------------------------------------------------
namespace {

struct OpenChainScratch final : PathScratch {
  Rnea rnea;
  std::vector<Eigen::Matrix<double, 6, 3>> w;
  OpenChainScratch(const ArmPath& arm, const Eigen::Vector3d& gravity, const std::vector<AttachedBody>& bodies)
      : rnea(arm.model, gravity, arm.X_WB, bodies) {}
};

struct ClosedChainScratch final : PathScratch {
  std::vector<Rnea> rnea;          ///< per arm, no bodies
  std::unique_ptr<Rnea> probe;     ///< arm 0 with the object attached at O
  std::vector<KinematicData> kin;  ///< per arm
};

template <typename Scratch>
Scratch& scratchOf(PathScratch& s) {
  auto* mine = dynamic_cast<Scratch*>(&s);
  if (!mine) fail("path dynamics: the scratch was made by another kind of path dynamics");
  return *mine;
}

}  // namespace

OpenChainPath::OpenChainPath(ArmPath arm, std::optional<HeldPayload> payload, const Eigen::Vector3d& gravity)
    : arm_(std::move(arm)),
      gravity_(gravity),
      bodies_(payload ? std::vector<AttachedBody>{AttachedBody{payload->link, payload->X_LG, payload->mass,
                                                               payload->p_GC, payload->I_C}}
                      : std::vector<AttachedBody>{}) {
  OpenChainScratch check(arm_, gravity_, bodies_);  // validates the model and the payload now
  std::vector<std::string> names;
  std::vector<double> lo, hi, vel;
  appendArm(arm_, false, names, lo, hi, vel);
  joint_names_ = names;
  tau_lo_ = toVector(lo);
  tau_hi_ = toVector(hi);
  vel_ = toVector(vel);
  if (payload) contacts_.push_back(payload->contact);
  begin_ = arm_.path.begin();
  end_ = arm_.path.end();
}

std::unique_ptr<PathScratch> OpenChainPath::makeScratch() const {
  return std::make_unique<OpenChainScratch>(arm_, gravity_, bodies_);
}

void OpenChainPath::evaluate(double s, PathPoint& out, PathScratch& scratch) const {
  OpenChainScratch& k = scratchOf<OpenChainScratch>(scratch);
  const int n = arm_.model->nq();
  out.s = s;
  out.q.resize(n);
  out.dq.resize(n);
  out.ddq.resize(n);
  arm_.path.evaluate(s, out.q, out.dq, out.ddq);
  const bool held = !contacts_.empty();
  out.tau.resize(n, 3);
  k.rnea.pathCoefficients(out.q, out.dq, out.ddq, out.tau, held ? &k.w : nullptr);
  out.wrench.resize(6 * numContacts(), 3);
  if (held) out.wrench = k.w[0];
}

// ---------------------------------------------------------------------------------------------
Eigen::MatrixXd virtualLinkagePartition(const std::vector<Eigen::Vector3d>& p) {
  const int r = static_cast<int>(p.size());
  if (r < 1) fail("virtual linkage: no grasps");
  if (r > 4)
    fail("virtual linkage: ", r, " grasps; the built-in linkage covers up to 4 (give a grasp description matrix)");
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < r; ++i)
    for (int j = i + 1; j < r; ++j) pairs.emplace_back(i, j);
  const int rows = 6 + static_cast<int>(pairs.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, 6 * r);
  for (int i = 0; i < r; ++i) {
    A.block<3, 3>(0, 6 * i).setIdentity();
    A.block<3, 3>(3, 6 * i) = skew(p[static_cast<std::size_t>(i)]);
    A.block<3, 3>(3, 6 * i + 3).setIdentity();
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [i, j] = pairs[k];
    const Eigen::Vector3d d = p[static_cast<std::size_t>(j)] - p[static_cast<std::size_t>(i)];
    if (d.norm() < 1e-9) fail("virtual linkage: grasps ", i, " and ", j, " are at the same point");
    const Eigen::Vector3d e = d.normalized();
    A.block<1, 3>(6 + static_cast<int>(k), 6 * i) = e.transpose();
    A.block<1, 3>(6 + static_cast<int>(k), 6 * j) = -e.transpose();
  }
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(rows, 6);
  B.topRows<6>().setIdentity();
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  if (cod.rank() < rows)
    fail("virtual linkage: the grasps cannot balance every wrench on the object (rank ", cod.rank(), " < ", rows, ")");
  const Eigen::MatrixXd Z0 = cod.solve(B);  // a particular solution for each unit wrench
  Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  const Eigen::MatrixXd N = lu.kernel();
  // Among all solutions Z0 + N Y pick the one with the smallest grasp moments.
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(3 * r, 6 * r);
  for (int i = 0; i < r; ++i) S.block<3, 3>(3 * i, 6 * i + 3).setIdentity();
  if (N.cols() == 0 || (N.cols() == 1 && N.isZero(0.0))) return Z0;
  const Eigen::MatrixXd SN = S * N;
  const Eigen::MatrixXd Y = -SN.completeOrthogonalDecomposition().solve(S * Z0);
  return Z0 + N * Y;
}

Eigen::MatrixXd partitionFromGraspMatrix(const Eigen::MatrixXd& G) {
  if (G.rows() != G.cols() || G.rows() % 6 != 0 || G.rows() == 0)
    fail("grasp description matrix: must be 6r x 6r, got ", G.rows(), " x ", G.cols());
  Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
  if (!lu.isInvertible()) fail("grasp description matrix: singular (rank ", lu.rank(), " of ", G.rows(), ")");
  return lu.inverse().leftCols(6);
}

namespace {

std::vector<int> oneGraspEach(std::size_t n) {
  std::vector<int> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<int>(i);
  return out;
}

}  // namespace

ClosedChainPath::ClosedChainPath(std::vector<ArmPath> arms, HeldObject object, std::vector<ObjectGrasp> grasps,
                                 Eigen::MatrixXd partition, const Eigen::Vector3d& gravity)
    : ClosedChainPath(std::move(arms), object, grasps, oneGraspEach(grasps.size()), std::move(partition), gravity) {}

ClosedChainPath::ClosedChainPath(std::vector<ArmPath> arms, HeldObject object, std::vector<ObjectGrasp> grasps,
                                 std::vector<int> grasp_arm, Eigen::MatrixXd partition, const Eigen::Vector3d& gravity)
    : arms_(std::move(arms)),
      object_(object),
      grasps_(std::move(grasps)),
      grasp_arm_(std::move(grasp_arm)),
      partition_(std::move(partition)),
      gravity_(gravity) {
  const int r = static_cast<int>(grasps_.size());
  const int n_arms = static_cast<int>(arms_.size());
  if (r < 2) fail("closed chain: needs at least 2 grasps, got ", r);
  if (static_cast<int>(grasp_arm_.size()) != r) fail("closed chain: ", r, " grasps but ", grasp_arm_.size(), " grasp arms");
  if (partition_.rows() != 6 * r || partition_.cols() != 6)
    fail("closed chain: the partition must be ", 6 * r, " x 6, got ", partition_.rows(), " x ", partition_.cols());
  if (grasp_arm_[0] != 0) fail("closed chain: grasp 0 must be arm 0's (it carries the object's path)");
  std::vector<int> held(static_cast<std::size_t>(n_arms), 0);
  for (int i = 0; i < r; ++i) {
    const int a = grasp_arm_[static_cast<std::size_t>(i)];
    if (a < 0 || a >= n_arms) fail("closed chain: grasp ", i, " names arm ", a, " of ", n_arms);
    ++held[static_cast<std::size_t>(a)];
    const auto& g = grasps_[static_cast<std::size_t>(i)];
    if (g.link < 0 || g.link >= arms_[static_cast<std::size_t>(a)].model->numLinks())
      fail("closed chain: grasp ", i, " names link index ", g.link);
    contacts_.push_back(g.contact);
  }
  std::vector<std::string> names;
  std::vector<double> lo, hi, vel;
  for (int i = 0; i < n_arms; ++i) {
    if (held[static_cast<std::size_t>(i)] == 0) fail("closed chain: arm '", arms_[static_cast<std::size_t>(i)].name, "' holds no grasp");
    offset_.push_back(static_cast<int>(names.size()));
    appendArm(arms_[static_cast<std::size_t>(i)], true, names, lo, hi, vel);
  }
  offset_.push_back(static_cast<int>(names.size()));
  joint_names_ = names;
  tau_lo_ = toVector(lo);
  tau_hi_ = toVector(hi);
  vel_ = toVector(vel);
  begin_ = arms_[0].path.begin();
  end_ = arms_[0].path.end();
  for (int i = 1; i < n_arms; ++i)
    if (arms_[static_cast<std::size_t>(i)].path.begin() != begin_ ||
        arms_[static_cast<std::size_t>(i)].path.end() != end_)
      fail("closed chain: arm '", arms_[static_cast<std::size_t>(i)].name, "' path spans s in [",
           arms_[static_cast<std::size_t>(i)].path.begin(), ", ", arms_[static_cast<std::size_t>(i)].path.end(),
           "] but arm '", arms_[0].name, "' spans [", begin_, ", ", end_, "]");
  // Arm 0 carrying the object at O: its attached-body wrench is the object's Newton-Euler wrench.
  const ObjectGrasp& g0 = grasps_[0];
  probe_body_ = AttachedBody{g0.link, g0.X_LG * g0.X_OG.inverse(), object_.mass, Eigen::Vector3d::Zero(), object_.I_C};
  makeScratch();  // validates the models and the object now
}

std::unique_ptr<PathScratch> ClosedChainPath::makeScratch() const {
  auto k = std::make_unique<ClosedChainScratch>();
  for (const auto& arm : arms_) {
    k->rnea.emplace_back(arm.model, gravity_, arm.X_WB);
    k->kin.emplace_back(*arm.model);
  }
  k->probe = std::make_unique<Rnea>(arms_[0].model, gravity_, arms_[0].X_WB, std::vector<AttachedBody>{probe_body_});
  return k;
}

void ClosedChainPath::evaluate(double s, PathPoint& out, PathScratch& scratch) const {
  ClosedChainScratch& k = scratchOf<ClosedChainScratch>(scratch);
  const int r = static_cast<int>(grasps_.size());
  const int nj = numJoints();
  out.s = s;
  out.q.resize(nj);
  out.dq.resize(nj);
  out.ddq.resize(nj);
  out.tau.resize(nj, 3);
  out.wrench.resize(6 * r, 3);
  const int arms = static_cast<int>(arms_.size());
  for (int i = 0; i < arms; ++i) {
    const int o = offset_[static_cast<std::size_t>(i)], n = offset_[static_cast<std::size_t>(i) + 1] - o;
    Eigen::VectorXd q(n), dq(n), ddq(n);
    arms_[static_cast<std::size_t>(i)].path.evaluate(s, q, dq, ddq);
    out.q.segment(o, n) = q;
    out.dq.segment(o, n) = dq;
    out.ddq.segment(o, n) = ddq;
  }
  // The object's wrench eta (object axes, about O) in the three channels, from arm 0's motion.
  const int n0 = offset_[1];
  const Eigen::VectorXd q0 = out.q.head(n0), dq0 = out.dq.head(n0), ddq0 = out.ddq.head(n0);
  Eigen::MatrixXd coefficients(n0, 3);
  std::vector<Eigen::Matrix<double, 6, 3>> w;
  k.probe->pathCoefficients(q0, dq0, ddq0, coefficients, &w);
  const Eigen::Matrix<double, 6, 3>& eta = w[0];
  // Object pose from arm 0.
  forwardKinematics(*arms_[0].model, k.kin[0], q0, arms_[0].X_WB);
  const Eigen::Isometry3d X_WO =
      k.kin[0].X_WL[static_cast<std::size_t>(grasps_[0].link)] * grasps_[0].X_LG * grasps_[0].X_OG.inverse();
  const Eigen::Matrix3d R_WO = X_WO.linear();
  const Eigen::MatrixXd shares = partition_ * eta;  // 6r x 3: [f_i; m_i] in object axes, about grasp i
  // Every arm's own torques, then each grasp's wrench through its arm's Jacobian.
  for (int a = 0; a < arms; ++a) {
    const auto A = static_cast<std::size_t>(a);
    const int o = offset_[A], n = offset_[A + 1] - o;
    const Eigen::VectorXd q = out.q.segment(o, n), dq = out.dq.segment(o, n), ddq = out.ddq.segment(o, n);
    Eigen::MatrixXd own(n, 3);
    k.rnea[A].pathCoefficients(q, dq, ddq, own);
    forwardKinematics(*arms_[A].model, k.kin[A], q, arms_[A].X_WB);
    out.tau.block(o, 0, n, 3) = own;
  }
  for (int i = 0; i < r; ++i) {
    const auto I = static_cast<std::size_t>(i);
    const auto A = static_cast<std::size_t>(grasp_arm_[I]);
    const int o = offset_[A], n = offset_[A + 1] - o;
    const ObjectGrasp& g = grasps_[I];
    const Eigen::Isometry3d X_WG = k.kin[A].X_WL[static_cast<std::size_t>(g.link)] * g.X_LG;
    const Matrix6Xd J = frameJacobian(*arms_[A].model, k.kin[A], g.link, g.X_LG.translation());
    Eigen::Matrix<double, 6, 3> wW;  // grasp i's wrench on the object, world axes, about its grasp point
    wW.topRows<3>() = R_WO * shares.block(6 * i, 0, 3, 3);
    wW.bottomRows<3>() = R_WO * shares.block(6 * i + 3, 0, 3, 3);
    out.tau.block(o, 0, n, 3) += J.transpose() * wW;
    const Eigen::Matrix3d R_GW = X_WG.linear().transpose();
    out.wrench.block(6 * i, 0, 3, 3) = R_GW * wW.topRows<3>();
    out.wrench.block(6 * i + 3, 0, 3, 3) = R_GW * wW.bottomRows<3>();
  }
}

std::pair<double, double> ClosedChainPath::closureError(int samples) const {
  double dp = 0.0, dr = 0.0;
  const int r = static_cast<int>(grasps_.size());
  std::vector<KinematicData> kin;
  for (const auto& arm : arms_) kin.emplace_back(*arm.model);
  for (int k = 0; k <= samples; ++k) {
    const double s = begin_ + (end_ - begin_) * k / std::max(1, samples);
    for (std::size_t a = 0; a < arms_.size(); ++a)
      forwardKinematics(*arms_[a].model, kin[a], arms_[a].path.value(s), arms_[a].X_WB);
    std::vector<Eigen::Isometry3d> X_WO(static_cast<std::size_t>(r));
    for (int i = 0; i < r; ++i) {
      const auto I = static_cast<std::size_t>(i);
      const auto A = static_cast<std::size_t>(grasp_arm_[I]);
      X_WO[I] = kin[A].X_WL[static_cast<std::size_t>(grasps_[I].link)] * grasps_[I].X_LG * grasps_[I].X_OG.inverse();
    }
    for (int i = 1; i < r; ++i) {
      const auto I = static_cast<std::size_t>(i);
      dp = std::max(dp, (X_WO[I].translation() - X_WO[0].translation()).norm());
      dr = std::max(dr, Eigen::AngleAxisd(X_WO[0].linear().transpose() * X_WO[I].linear()).angle());
    }
  }
  return {dp, dr};
}

}  // namespace planner::timing
