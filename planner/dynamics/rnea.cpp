#include "planner/dynamics/rnea.hpp"

#include "planner/core/error.hpp"

namespace planner {

Rnea::Rnea(KinematicModelPtr model, const Eigen::Vector3d& gravity, const Eigen::Isometry3d& X_WB,
           std::vector<AttachedBody> bodies)
    : model_(std::move(model)), gravity_(gravity), X_WB_(X_WB), bodies_(std::move(bodies)) {
  if (!model_) fail("Rnea: no model");
  const std::size_t L = static_cast<std::size_t>(model_->numLinks());
  const std::size_t J = static_cast<std::size_t>(model_->numJoints());
  bodies_of_link_.resize(L);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const int link = bodies_[i].link;
    if (link < 0 || link >= model_->numLinks())
      fail("Rnea: attached body ", i, " names link index ", link, " but model '", model_->name(), "' has ",
           model_->numLinks(), " links");
    if (!(bodies_[i].mass >= 0.0)) fail("Rnea: attached body ", i, " has mass ", bodies_[i].mass);
    bodies_of_link_[static_cast<std::size_t>(link)].push_back(static_cast<int>(i));
  }
  X_.assign(L, Eigen::Isometry3d::Identity());
  massive_.assign(L, false);
  for (std::size_t l = 0; l < L; ++l) {
    const Inertial& in = model_->link(static_cast<int>(l)).inertial;
    massive_[l] = in.mass > 0.0 || !in.I_C.isZero(0.0);
  }
  I_.assign(L, Eigen::Matrix3d::Zero());
  w_.assign(L, Eigen::Vector3d::Zero());
  c_ = dw_ = a_ = f_ = n_ = w_;
  axis_.assign(J, Eigen::Vector3d::Zero());
  r_ = d_ = axis_;
  joint_tau_.assign(J, 0.0);
  body_R_.assign(bodies_.size(), Eigen::Matrix3d::Identity());
  body_I_.assign(bodies_.size(), Eigen::Matrix3d::Zero());
  body_o_.assign(bodies_.size(), Eigen::Vector3d::Zero());
  body_c_ = body_o_;
  channel_.resize(bodies_.size());
  zero_ = Eigen::VectorXd::Zero(model_->nq());
}

void Rnea::kinematics(const Eigen::VectorXd& q) {
  const KinematicModel& m = *model_;
  X_[0] = X_WB_;
  for (int j = 0; j < m.numJoints(); ++j) {
    const Joint& joint = m.joint(j);
    const auto p = static_cast<std::size_t>(joint.parent_link);
    const auto c = static_cast<std::size_t>(joint.child_link);
    const auto J = static_cast<std::size_t>(j);
    Eigen::Isometry3d X_WJ;
    X_WJ.linear().noalias() = X_[p].linear() * joint.X_PJ.linear();
    X_WJ.translation().noalias() = X_[p].linear() * joint.X_PJ.translation();
    X_WJ.translation() += X_[p].translation();
    r_[J] = X_WJ.translation() - X_[p].translation();
    axis_[J].noalias() = X_WJ.linear() * joint.axis;
    X_[c] = X_WJ;
    d_[J].setZero();
    switch (joint.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        X_[c].linear() = X_WJ.linear() * Eigen::AngleAxisd(joint.position(q), joint.axis).toRotationMatrix();
        break;
      case JointType::Prismatic:
        d_[J] = joint.position(q) * axis_[J];
        X_[c].translation() += d_[J];
        break;
      case JointType::Fixed:
        break;
    }
  }
  for (int l = 0; l < m.numLinks(); ++l) {
    const auto L = static_cast<std::size_t>(l);
    const Inertial& in = m.link(l).inertial;
    const Eigen::Matrix3d& R = X_[L].linear();
    if (massive_[L]) {
      c_[L].noalias() = R * in.p_LC;
      I_[L].noalias() = R * in.I_C * R.transpose();
    }
    for (int b : bodies_of_link_[L]) {
      const auto B = static_cast<std::size_t>(b);
      const AttachedBody& body = bodies_[B];
      body_R_[B].noalias() = R * body.X_LB.linear();
      body_o_[B].noalias() = R * body.X_LB.translation();
      body_c_[B].noalias() = body_R_[B] * body.p_BC;
      body_I_[B].noalias() = body_R_[B] * body.I_C * body_R_[B].transpose();
    }
  }
}

namespace {
// Newton-Euler of one rigid body (mass m, centre at c relative to the frame origin o, inertia
// I about c, world axes) moving with (w, dw, a_o): force and moment about o producing the motion.
inline void bodyWrench(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I, const Eigen::Vector3d& w,
                       const Eigen::Vector3d& dw, const Eigen::Vector3d& a_o, bool at_rest, Eigen::Vector3d& f,
                       Eigen::Vector3d& n) {
  if (at_rest) {
    f = m * (a_o + dw.cross(c));
    n.noalias() = I * dw;
  } else {
    f = m * (a_o + dw.cross(c) + w.cross(w.cross(c)));
    const Eigen::Vector3d Iw = I * w;
    n.noalias() = I * dw;
    n += w.cross(Iw);
  }
  n += c.cross(f);
}
}  // namespace

void Rnea::dynamics(const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool with_gravity, bool at_rest,
                    Eigen::Ref<Eigen::VectorXd> tau, std::vector<Wrench>* wrenches) {
  const KinematicModel& m = *model_;
  if (wrenches) wrenches->resize(bodies_.size());
  w_[0].setZero();
  dw_[0].setZero();
  a_[0] = with_gravity ? Eigen::Vector3d(-gravity_) : Eigen::Vector3d::Zero();  // gravity: the base accelerates up
  for (int j = 0; j < m.numJoints(); ++j) {
    const Joint& joint = m.joint(j);
    const auto p = static_cast<std::size_t>(joint.parent_link);
    const auto c = static_cast<std::size_t>(joint.child_link);
    const auto J = static_cast<std::size_t>(j);
    const int qi = joint.q_index;
    const double v = qi >= 0 && !at_rest ? joint.rate() * qd[qi] : 0.0;
    const double dv = qi >= 0 ? joint.rate() * qdd[qi] : 0.0;
    const Eigen::Vector3d& axis = axis_[J];
    // Acceleration of the joint frame's origin as a point of the parent.
    a_[c] = a_[p] + dw_[p].cross(r_[J]);
    if (!at_rest) a_[c] += w_[p].cross(w_[p].cross(r_[J]));
    switch (joint.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        w_[c] = w_[p] + v * axis;
        dw_[c] = dw_[p] + dv * axis;
        if (!at_rest) dw_[c] += w_[p].cross(v * axis);
        break;
      case JointType::Prismatic:
        w_[c] = w_[p];
        dw_[c] = dw_[p];
        a_[c] += dw_[p].cross(d_[J]) + dv * axis;
        if (!at_rest) a_[c] += w_[p].cross(w_[p].cross(d_[J])) + 2.0 * w_[p].cross(v * axis);
        break;
      case JointType::Fixed:
        w_[c] = w_[p];
        dw_[c] = dw_[p];
        break;
    }
  }
  for (int l = 0; l < m.numLinks(); ++l) {
    const auto L = static_cast<std::size_t>(l);
    if (massive_[L]) {
      bodyWrench(m.link(l).inertial.mass, c_[L], I_[L], w_[L], dw_[L], a_[L], at_rest, f_[L], n_[L]);
    } else {
      f_[L].setZero();
      n_[L].setZero();
    }
    for (int b : bodies_of_link_[L]) {
      const auto B = static_cast<std::size_t>(b);
      const Eigen::Vector3d& ob = body_o_[B];
      // The body's origin moves as a point of the link.
      Eigen::Vector3d a_b = a_[L] + dw_[L].cross(ob);
      if (!at_rest) a_b += w_[L].cross(w_[L].cross(ob));
      Eigen::Vector3d fb, nb;
      bodyWrench(bodies_[B].mass, body_c_[B], body_I_[B], w_[L], dw_[L], a_b, at_rest, fb, nb);
      if (wrenches) {
        Wrench& out = (*wrenches)[B];
        out.head<3>().noalias() = body_R_[B].transpose() * fb;
        out.tail<3>().noalias() = body_R_[B].transpose() * nb;
      }
      f_[L] += fb;
      n_[L] += nb + ob.cross(fb);
    }
  }
  // Backward: accumulate children into parents, project onto the joint axes.
  for (int j = m.numJoints() - 1; j >= 0; --j) {
    const Joint& joint = m.joint(j);
    const auto p = static_cast<std::size_t>(joint.parent_link);
    const auto c = static_cast<std::size_t>(joint.child_link);
    const auto J = static_cast<std::size_t>(j);
    if (joint.q_index >= 0)
      joint_tau_[J] = joint.type == JointType::Prismatic ? axis_[J].dot(f_[c]) : axis_[J].dot(n_[c]);
    const Eigen::Vector3d r = r_[J] + d_[J];  // child origin relative to the parent's
    f_[p] += f_[c];
    n_[p] += n_[c] + r.cross(f_[c]);
  }
  // Each q's force: its joint's, plus (virtual work) every mimic joint's times its multiplier.
  for (int j = 0; j < m.numJoints(); ++j) {
    const Joint& joint = m.joint(j);
    if (joint.q_index >= 0 && !joint.isMimic()) tau[joint.q_index] = joint_tau_[static_cast<std::size_t>(j)];
  }
  for (int j = 0; j < m.numJoints(); ++j) {
    const Joint& joint = m.joint(j);
    if (joint.isMimic()) tau[joint.q_index] += joint.rate() * joint_tau_[static_cast<std::size_t>(j)];
  }
}

void Rnea::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool with_gravity,
                   Eigen::Ref<Eigen::VectorXd> tau, std::vector<Wrench>* wrenches) {
  const int nq = model_->nq();
  if (q.size() != nq || qd.size() != nq || qdd.size() != nq || tau.size() != nq)
    fail("Rnea: model '", model_->name(), "' has ", nq, " joints but q, qd, qdd, tau have ", q.size(), ", ", qd.size(),
         ", ", qdd.size(), ", ", tau.size(), " entries");
  kinematics(q);
  dynamics(qd, qdd, with_gravity, false, tau, wrenches);
}

Eigen::VectorXd Rnea::inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  Eigen::VectorXd tau(model_->nq());
  compute(q, qd, qdd, true, tau);
  return tau;
}

void Rnea::pathCoefficients(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                            Eigen::Ref<Eigen::MatrixXd> tau_abc, std::vector<Eigen::Matrix<double, 6, 3>>* wrench_abc) {
  const int nq = model_->nq();
  if (q.size() != nq || dq.size() != nq || ddq.size() != nq || tau_abc.rows() != nq || tau_abc.cols() != 3)
    fail("Rnea: model '", model_->name(), "' has ", nq, " joints but q, q', q'' have ", q.size(), ", ", dq.size(), ", ",
         ddq.size(), " entries and the coefficients ", tau_abc.rows(), " x ", tau_abc.cols());
  kinematics(q);
  std::vector<Wrench>* w = wrench_abc ? &channel_ : nullptr;
  if (wrench_abc) wrench_abc->resize(bodies_.size());
  // a = M q' (at rest, qdd = q'); b = M q'' + C(q, q') q'; c = g(q) (at rest, qdd = 0).
  dynamics(zero_, dq, false, true, tau_abc.col(0), w);
  if (w)
    for (std::size_t b = 0; b < bodies_.size(); ++b) (*wrench_abc)[b].col(0) = channel_[b];
  dynamics(dq, ddq, false, false, tau_abc.col(1), w);
  if (w)
    for (std::size_t b = 0; b < bodies_.size(); ++b) (*wrench_abc)[b].col(1) = channel_[b];
  dynamics(zero_, zero_, true, true, tau_abc.col(2), w);
  if (w)
    for (std::size_t b = 0; b < bodies_.size(); ++b) (*wrench_abc)[b].col(2) = channel_[b];
}

}  // namespace planner
