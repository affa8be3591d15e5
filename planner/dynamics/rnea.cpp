#include "planner/dynamics/rnea.hpp"

#include "planner/core/error.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

Rnea::Rnea(KinematicModelPtr model, const Eigen::Vector3d& gravity, const Eigen::Isometry3d& X_WB,
           std::vector<AttachedBody> bodies)
    : model_(std::move(model)), gravity_(gravity), X_WB_(X_WB), bodies_(std::move(bodies)) {
  if (!model_) fail("Rnea: no model");
  const std::size_t L = static_cast<std::size_t>(model_->numLinks());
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
  w_.assign(L, Eigen::Vector3d::Zero());
  dw_ = a_ = f_ = n_ = w_;
}

namespace {
// Newton-Euler of one rigid body (mass m, centre at c relative to the frame origin o, inertia
// I about c, all in world axes) moving with (w, dw, a_o): force and moment about o that produce
// the motion.
inline void bodyWrench(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I, const Eigen::Vector3d& w,
                       const Eigen::Vector3d& dw, const Eigen::Vector3d& a_o, Eigen::Vector3d& f, Eigen::Vector3d& n) {
  const Eigen::Vector3d a_c = a_o + dw.cross(c) + w.cross(w.cross(c));
  f = m * a_c;
  n = I * dw + w.cross(I * w) + c.cross(f);
}
}  // namespace

void Rnea::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool with_gravity,
                   Eigen::Ref<Eigen::VectorXd> tau, std::vector<Wrench>* wrenches) {
  const KinematicModel& m = *model_;
  const int nq = m.nq();
  if (q.size() != nq || qd.size() != nq || qdd.size() != nq || tau.size() != nq)
    fail("Rnea: model '", m.name(), "' has ", nq, " joints but q, qd, qdd, tau have ", q.size(), ", ", qd.size(), ", ",
         qdd.size(), ", ", tau.size(), " entries");
  if (wrenches) wrenches->resize(bodies_.size());
  // Forward: kinematics. Gravity enters as an upward acceleration of the base.
  X_[0] = X_WB_;
  w_[0].setZero();
  dw_[0].setZero();
  a_[0] = with_gravity ? Eigen::Vector3d(-gravity_) : Eigen::Vector3d::Zero();
  for (int j = 0; j < m.numJoints(); ++j) {
    const Joint& joint = m.joint(j);
    const auto p = static_cast<std::size_t>(joint.parent_link);
    const auto c = static_cast<std::size_t>(joint.child_link);
    const Eigen::Isometry3d X_WJ = X_[p] * joint.X_PJ;
    const Eigen::Vector3d r = X_WJ.translation() - X_[p].translation();
    // Acceleration of the joint frame's origin as a point of the parent.
    Eigen::Vector3d a_J = a_[p] + dw_[p].cross(r) + w_[p].cross(w_[p].cross(r));
    const Eigen::Vector3d axis = X_WJ.linear() * joint.axis;
    const int qi = joint.q_index;
    const double v = qi >= 0 ? qd[qi] : 0.0;
    const double dv = qi >= 0 ? qdd[qi] : 0.0;
    switch (joint.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        X_[c] = X_WJ * Eigen::AngleAxisd(q[qi], joint.axis);
        w_[c] = w_[p] + v * axis;
        dw_[c] = dw_[p] + dv * axis + w_[p].cross(v * axis);
        a_[c] = a_J;
        break;
      case JointType::Prismatic: {
        X_[c] = X_WJ;
        X_[c].translation() += q[qi] * axis;
        const Eigen::Vector3d d = q[qi] * axis;
        w_[c] = w_[p];
        dw_[c] = dw_[p];
        a_[c] = a_J + dw_[p].cross(d) + w_[p].cross(w_[p].cross(d)) + 2.0 * w_[p].cross(v * axis) + dv * axis;
        break;
      }
      case JointType::Fixed:
        X_[c] = X_WJ;
        w_[c] = w_[p];
        dw_[c] = dw_[p];
        a_[c] = a_J;
        break;
    }
  }
  // Every link's own inertial wrench about its origin, plus its attached bodies'.
  for (int l = 0; l < m.numLinks(); ++l) {
    const auto L = static_cast<std::size_t>(l);
    const Inertial& in = m.link(l).inertial;
    const Eigen::Matrix3d R = X_[L].linear();
    if (in.mass > 0.0 || !in.I_C.isZero(0.0)) {
      bodyWrench(in.mass, R * in.p_LC, R * in.I_C * R.transpose(), w_[L], dw_[L], a_[L], f_[L], n_[L]);
    } else {
      f_[L].setZero();
      n_[L].setZero();
    }
    for (int b : bodies_of_link_[L]) {
      const AttachedBody& body = bodies_[static_cast<std::size_t>(b)];
      const Eigen::Isometry3d X_WBody = X_[L] * body.X_LB;
      const Eigen::Matrix3d Rb = X_WBody.linear();
      const Eigen::Vector3d ob = X_WBody.translation() - X_[L].translation();
      // The body's origin moves as a point of the link.
      const Eigen::Vector3d a_b = a_[L] + dw_[L].cross(ob) + w_[L].cross(w_[L].cross(ob));
      Eigen::Vector3d fb, nb;
      bodyWrench(body.mass, Rb * body.p_BC, Rb * body.I_C * Rb.transpose(), w_[L], dw_[L], a_b, fb, nb);
      if (wrenches) {
        Wrench& out = (*wrenches)[static_cast<std::size_t>(b)];
        out.head<3>() = Rb.transpose() * fb;
        out.tail<3>() = Rb.transpose() * nb;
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
    if (joint.q_index >= 0) {
      const Eigen::Vector3d axis = X_[c].linear() * joint.axis;  // the joint axis is fixed in the child
      tau[joint.q_index] = joint.type == JointType::Prismatic ? axis.dot(f_[c]) : axis.dot(n_[c]);
    }
    const Eigen::Vector3d r = X_[c].translation() - X_[p].translation();
    f_[p] += f_[c];
    n_[p] += n_[c] + r.cross(f_[c]);
  }
}

Eigen::VectorXd Rnea::inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  Eigen::VectorXd tau(model_->nq());
  compute(q, qd, qdd, true, tau);
  return tau;
}

}  // namespace planner
