#include "planner/dynamics/dynamics.hpp"

#include <Simbody.h>

#include <Eigen/SVD>

#include "planner/core/error.hpp"

namespace planner {
namespace {

SimTK::Transform toSimTK(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(q.w(), q.x(), q.y(), q.z())),
                          SimTK::Vec3(X.translation().x(), X.translation().y(), X.translation().z()));
}

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) {
  return SimTK::Vec3(v.x(), v.y(), v.z());
}

// Simbody keeps inertia per unit mass; a link that has rotational inertia but no mass (the
// PUMA's link 1 in Armstrong et al.) gets this much mass at its stated centre of mass.
constexpr double kMinimumMass = 1e-6;

struct MergedBody {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    ///< in the group's root link frame
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();  ///< about com, root link axes
};

// Merges the inertia of every link welded to `root` (through fixed joints) into its frame.
MergedBody mergeGroup(const KinematicModel& model, int root) {
  struct Part {
    double m;
    Eigen::Vector3d c;
    Eigen::Matrix3d I;
  };
  std::vector<Part> parts;
  std::vector<std::pair<int, Eigen::Isometry3d>> stack{{root, Eigen::Isometry3d::Identity()}};
  while (!stack.empty()) {
    auto [l, X_RL] = stack.back();
    stack.pop_back();
    const Inertial& in = model.link(l).inertial;
    if (in.mass > 0 || !in.I_C.isZero())
      parts.push_back({in.mass, X_RL * in.p_LC, X_RL.linear() * in.I_C * X_RL.linear().transpose()});
    for (int j : model.link(l).child_joints) {
      const Joint& joint = model.joint(j);
      if (joint.type == JointType::Fixed) stack.emplace_back(joint.child_link, X_RL * joint.X_PJ);
    }
  }
  MergedBody body;
  for (const auto& p : parts) body.mass += p.m;
  if (body.mass > 0)
    for (const auto& p : parts) body.com += p.m * p.c / body.mass;
  for (const auto& p : parts) {
    const Eigen::Vector3d d = p.c - body.com;
    body.I_com += p.I + p.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  if (body.mass < kMinimumMass) {
    if (!parts.empty() && body.mass == 0.0) body.com = parts.front().c;
    body.mass = kMinimumMass;
  }
  return body;
}

}  // namespace

struct Dynamics::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody> mobilizers;  ///< one per movable joint, in joint order
  std::vector<const Joint*> mobilizer_joint;     ///< the joint of each
  /// Mimic joints are mobilizers of their own whose coordinate is merged into the leader's q:
  /// q_full = G q + offsets, so forces map back as G^T tau_full (virtual work). Without mimic
  /// joints G is the identity and the reduction is skipped.
  Eigen::MatrixXd G;
  bool merged = false;
  std::vector<SimTK::MobilizedBodyIndex> link_body;  ///< Simbody body of every link
  std::vector<Eigen::Isometry3d> X_BL;               ///< every link in its Simbody body frame
  SimTK::State state;

  void set(const KinematicModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd* qd) {
    if (q.size() != model.nq())
      fail("dynamics of '", model.name(), "': q has ", q.size(), " entries, expected ", model.nq());
    if (qd && qd->size() != model.nq())
      fail("dynamics of '", model.name(), "': qd has ", qd->size(), " entries, expected ", model.nq());
    for (std::size_t k = 0; k < mobilizers.size(); ++k) {
      const Joint& joint = *mobilizer_joint[k];
      mobilizers[k].setOneQ(state, SimTK::MobilizerQIndex(0), joint.position(q));
      const double u = qd ? (*qd)[joint.q_index] : 0.0;
      mobilizers[k].setOneU(state, SimTK::MobilizerUIndex(0), joint.isMimic() ? joint.rate() * u : u);
    }
  }
  /// Per-mobility values of a per-q vector (accelerations): G v.
  SimTK::Vector toMobilities(const Eigen::VectorXd& v) const {
    SimTK::Vector out(static_cast<int>(mobilizers.size()));
    for (std::size_t k = 0; k < mobilizers.size(); ++k) {
      const Joint& joint = *mobilizer_joint[k];
      out[static_cast<int>(k)] = joint.isMimic() ? joint.rate() * v[joint.q_index] : v[joint.q_index];
    }
    return out;
  }
  /// Per-q forces of per-mobility ones: G^T f.
  Eigen::VectorXd toCoordinates(const SimTK::Vector& f) const {
    const Eigen::VectorXd full = toEigen(f);
    return merged ? Eigen::VectorXd(G.transpose() * full) : full;
  }
  // Simbody orders mobilities by body index, which is our q order (bodies are added in q order).
  Eigen::VectorXd toEigen(const SimTK::Vector& v) const {
    Eigen::VectorXd out(v.size());
    for (int i = 0; i < v.size(); ++i) out[i] = v[i];
    return out;
  }
};

Dynamics::Dynamics(KinematicModelPtr model, const Eigen::Vector3d& gravity, const Eigen::Isometry3d& X_WB)
    : model_(std::move(model)), gravity_(gravity), impl_(std::make_unique<Impl>()) {
  if (!model_) fail("Dynamics: no model");
  const KinematicModel& m = *model_;
  impl_->link_body.assign(static_cast<std::size_t>(m.numLinks()), SimTK::MobilizedBodyIndex(0));
  impl_->X_BL.assign(static_cast<std::size_t>(m.numLinks()), Eigen::Isometry3d::Identity());
  SimTK::Force::UniformGravity(impl_->forces, impl_->matter, toSimTK(gravity));
  // Root group: welded to Ground at X_WB.
  std::vector<int> group_root(static_cast<std::size_t>(m.numLinks()), 0);
  std::vector<SimTK::MobilizedBody> body_of_group(static_cast<std::size_t>(m.numLinks()));
  impl_->X_BL[0] = X_WB;
  impl_->link_body[0] = SimTK::GroundIndex;
  body_of_group[0] = impl_->matter.Ground();
  for (int j = 0; j < m.numJoints(); ++j) {
    const Joint& joint = m.joint(j);
    const int parent = joint.parent_link;
    const int child = joint.child_link;
    const int proot = group_root[static_cast<std::size_t>(parent)];
    const Eigen::Isometry3d X_PbJ = impl_->X_BL[static_cast<std::size_t>(parent)] * joint.X_PJ;  // joint in parent body
    if (joint.type == JointType::Fixed) {
      group_root[static_cast<std::size_t>(child)] = proot;
      impl_->X_BL[static_cast<std::size_t>(child)] = X_PbJ;
      impl_->link_body[static_cast<std::size_t>(child)] = impl_->link_body[static_cast<std::size_t>(parent)];
      continue;
    }
    group_root[static_cast<std::size_t>(child)] = child;
    const MergedBody merged = mergeGroup(m, child);
    const Eigen::Vector3d d = merged.I_com.diagonal();
    if (d.x() + d.y() < d.z() - 1e-12 || d.x() + d.z() < d.y() - 1e-12 || d.y() + d.z() < d.x() - 1e-12 ||
        (d.array() < 0).any())
      fail("dynamics of '", m.name(), "': link '", m.link(child).name,
           "' has an inertia that no body can have (diagonal ", d.transpose(), " breaks the triangle inequality)");
    const SimTK::Inertia I_C(SimTK::Mat33(merged.I_com(0, 0), merged.I_com(0, 1), merged.I_com(0, 2),  //
                                          merged.I_com(1, 0), merged.I_com(1, 1), merged.I_com(1, 2),  //
                                          merged.I_com(2, 0), merged.I_com(2, 1), merged.I_com(2, 2)));
    const SimTK::Vec3 com = toSimTK(merged.com);
    SimTK::Body::Rigid body;
    try {
      body = SimTK::Body::Rigid(SimTK::MassProperties(merged.mass, com, I_C.shiftFromMassCenter(com, merged.mass)));
    } catch (const std::exception& e) {
      fail("dynamics of '", m.name(), "': link '", m.link(child).name, "' has invalid mass properties (mass ",
           merged.mass, ", inertia diagonal ", merged.I_com.diagonal().transpose(), "): ", e.what());
    }
    // Pin turns about z of its frames, Slider moves along x: align those with the joint axis.
    const Eigen::Vector3d mobilizer_axis =
        joint.type == JointType::Prismatic ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
    R.linear() = Eigen::Quaterniond::FromTwoVectors(mobilizer_axis, joint.axis).toRotationMatrix();
    const SimTK::Transform X_PF = toSimTK(X_PbJ * R);
    const SimTK::Transform X_BM = toSimTK(R);
    SimTK::MobilizedBody& parent_body = body_of_group[static_cast<std::size_t>(proot)];
    SimTK::MobilizedBody mobod =
        joint.type == JointType::Prismatic
            ? static_cast<SimTK::MobilizedBody>(SimTK::MobilizedBody::Slider(parent_body, X_PF, body, X_BM))
            : static_cast<SimTK::MobilizedBody>(SimTK::MobilizedBody::Pin(parent_body, X_PF, body, X_BM));
    body_of_group[static_cast<std::size_t>(child)] = mobod;
    impl_->link_body[static_cast<std::size_t>(child)] = mobod.getMobilizedBodyIndex();
    impl_->X_BL[static_cast<std::size_t>(child)] = Eigen::Isometry3d::Identity();
    impl_->mobilizers.push_back(mobod);
    impl_->mobilizer_joint.push_back(&joint);
  }
  impl_->merged = m.numMimics() > 0;
  impl_->G = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(impl_->mobilizers.size()), m.nq());
  for (std::size_t k = 0; k < impl_->mobilizers.size(); ++k)
    impl_->G(static_cast<Eigen::Index>(k), impl_->mobilizer_joint[k]->q_index) = impl_->mobilizer_joint[k]->rate();
  impl_->state = impl_->system.realizeTopology();
}

Dynamics::~Dynamics() = default;

Eigen::VectorXd Dynamics::inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Eigen::VectorXd& qdd) {
  if (qdd.size() != model_->nq()) fail("inverse dynamics: qdd has ", qdd.size(), " entries, expected ", model_->nq());
  impl_->set(*model_, q, &qd);
  impl_->system.realize(impl_->state, SimTK::Stage::Dynamics);
  const SimTK::Vector udot = impl_->toMobilities(qdd);
  SimTK::Vector residual;
  impl_->matter.calcResidualForceIgnoringConstraints(
      impl_->state, impl_->system.getMobilityForces(impl_->state, SimTK::Stage::Dynamics),
      impl_->system.getRigidBodyForces(impl_->state, SimTK::Stage::Dynamics), udot, residual);
  return impl_->toCoordinates(residual);
}

Eigen::VectorXd Dynamics::forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Eigen::VectorXd& tau) {
  if (tau.size() != model_->nq()) fail("forward dynamics: tau has ", tau.size(), " entries, expected ", model_->nq());
  if (impl_->merged) {
    // Reduced equations of motion: G^T M_full G qdd = tau - G^T h_full.
    const Eigen::VectorXd h = inverseDynamics(q, qd, Eigen::VectorXd::Zero(model_->nq()));
    return massMatrix(q).ldlt().solve(tau - h);
  }
  impl_->set(*model_, q, &qd);
  impl_->system.realize(impl_->state, SimTK::Stage::Dynamics);
  SimTK::Vector mobility = impl_->system.getMobilityForces(impl_->state, SimTK::Stage::Dynamics);
  for (int i = 0; i < model_->nq(); ++i) mobility[i] += tau[i];
  SimTK::Vector udot;
  SimTK::Vector_<SimTK::SpatialVec> A_GB;
  impl_->matter.calcAccelerationIgnoringConstraints(
      impl_->state, mobility, impl_->system.getRigidBodyForces(impl_->state, SimTK::Stage::Dynamics), udot, A_GB);
  return impl_->toEigen(udot);
}

Eigen::MatrixXd Dynamics::massMatrix(const Eigen::VectorXd& q) {
  impl_->set(*model_, q, nullptr);
  impl_->system.realize(impl_->state, SimTK::Stage::Position);
  SimTK::Matrix M;
  impl_->matter.calcM(impl_->state, M);
  Eigen::MatrixXd out(M.nrow(), M.ncol());
  for (int r = 0; r < M.nrow(); ++r)
    for (int c = 0; c < M.ncol(); ++c) out(r, c) = M(r, c);
  if (impl_->merged) return impl_->G.transpose() * out * impl_->G;
  return out;
}

Eigen::VectorXd Dynamics::gravityTorques(const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_->nq());
  return inverseDynamics(q, zero, zero);
}

Eigen::VectorXd Dynamics::velocityTorques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_->nq());
  return inverseDynamics(q, qd, zero) - gravityTorques(q);
}

OperationalSpace Dynamics::operationalSpace(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int link,
                                            const Eigen::Vector3d& p_LF) {
  if (link < 0 || link >= model_->numLinks()) fail("operational space: link index ", link, " out of range");
  const int n = model_->nq();
  const Eigen::MatrixXd M = massMatrix(q);
  const Eigen::VectorXd h = inverseDynamics(q, qd, Eigen::VectorXd::Zero(n));  // C + g
  impl_->set(*model_, q, &qd);
  impl_->system.realize(impl_->state, SimTK::Stage::Velocity);
  const SimTK::MobilizedBodyIndex body = impl_->link_body[static_cast<std::size_t>(link)];
  const Eigen::Vector3d p_BF = impl_->X_BL[static_cast<std::size_t>(link)] * p_LF;
  SimTK::Matrix JS;
  impl_->matter.calcFrameJacobian(impl_->state, body, toSimTK(p_BF), JS);  // rows: w then v
  OperationalSpace os;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_full(6, JS.ncol());
  for (int c = 0; c < JS.ncol(); ++c)
    for (int r = 0; r < 3; ++r) {
      J_full(r, c) = JS(3 + r, c);
      J_full(3 + r, c) = JS(r, c);
    }
  os.J = impl_->merged ? Eigen::Matrix<double, 6, Eigen::Dynamic>(J_full * impl_->G) : J_full;
  const SimTK::SpatialVec bias = impl_->matter.calcBiasForFrameJacobian(impl_->state, body, toSimTK(p_BF));
  Eigen::Matrix<double, 6, 1> Jdot_qd;
  for (int r = 0; r < 3; ++r) {
    Jdot_qd[r] = bias[1][r];
    Jdot_qd[3 + r] = bias[0][r];
  }
  const Eigen::MatrixXd Minv_Jt = M.ldlt().solve(os.J.transpose());
  const Eigen::Matrix<double, 6, 6> inv_lambda = os.J * Minv_Jt;
  // Pseudo-inverse: directions the arm cannot move in (singular values ~ 0) get no inertia.
  Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(inv_lambda, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  Eigen::Matrix<double, 6, 1> s_inv;
  for (int i = 0; i < 6; ++i) s_inv[i] = s[i] > 1e-10 * s[0] ? 1.0 / s[i] : 0.0;
  os.Lambda = svd.matrixV() * s_inv.asDiagonal() * svd.matrixU().transpose();
  os.mu_plus_p = os.Lambda * (Minv_Jt.transpose() * h - Jdot_qd);
  return os;
}

}  // namespace planner
