#include "planner/collision/body_checker.hpp"

#include <fcl/fcl.h>

#include "planner/collision/detail/fcl_geometry.hpp"
#include "planner/core/error.hpp"

namespace planner {

namespace {

BodyPair orderedPair(int a, int b) {
  return a < b ? BodyPair{a, b} : BodyPair{b, a};
}

// The world box of a local box (centre c, half sizes h) placed at X.
void worldBox(const Eigen::Isometry3d& X, const Eigen::Vector3d& c, const Eigen::Vector3d& h, Eigen::Vector3d& lo,
              Eigen::Vector3d& hi) {
  const Eigen::Vector3d centre = X * c;
  const Eigen::Vector3d half = X.linear().cwiseAbs() * h;
  lo = centre - half;
  hi = centre + half;
}

}  // namespace

BodyChecker::BodyChecker(CollisionWorldPtr world) : world_(std::move(world)) {
  if (!world_) fail("BodyChecker: no world");
  const auto& geometry = world_->geometry();
  shapes_.resize(static_cast<std::size_t>(world_->numBodies()));
  for (int b = 0; b < world_->numBodies(); ++b) {
    const auto& list = geometry.bodies[static_cast<std::size_t>(b)];
    for (std::size_t s = 0; s < list.size(); ++s) {
      fcl::CollisionObjectd probe(list[s].geometry);
      probe.setTransform(list[s].X_BS.linear(), list[s].X_BS.translation());
      probe.computeAABB();
      const auto& box = probe.getAABB();
      const Eigen::Vector3d lo = box.min_, hi = box.max_;
      shapes_[static_cast<std::size_t>(b)].push_back({b, s, 0.5 * (lo + hi), 0.5 * (hi - lo)});
    }
    if (world_->body(b).kind == BodyKind::Obstacle) obstacles_.push_back(b);
  }
  for (int a = 0; a < world_->numArms(); ++a) kin_.emplace_back(*world_->arm(a).model);
}

void BodyChecker::armPoses(int arm, const Eigen::VectorXd& q, LinkPoses& out) {
  const CollisionArm& A = world_->arm(arm);
  KinematicData& data = kin_.at(static_cast<std::size_t>(arm));
  forwardKinematics(*A.model, data, q, A.X_WB);
  out = data.X_WL;
}

bool BodyChecker::skip(int a, int b, const ContactAllowance& allowed) const {
  if (a == b) return true;
  if (world_->body(a).fixed && world_->body(b).fixed) return true;
  if (world_->allowed(a, b)) return true;
  const BodyPair p = orderedPair(a, b);
  for (const auto& e : allowed)
    if (orderedPair(e.first, e.second) == p) return true;
  return false;
}

// Shapes of body a at X_WA against those of body b at X_WB: box test, then FCL.
bool BodyChecker::bodiesCollide(int a, const Eigen::Isometry3d& X_WA, int b, const Eigen::Isometry3d& X_WB) {
  ++pairs_;
  const auto& geometry = world_->geometry();
  for (const ShapeRef& sa : shapes_[static_cast<std::size_t>(a)]) {
    Eigen::Vector3d alo, ahi;
    worldBox(X_WA, sa.centre, sa.half, alo, ahi);
    for (const ShapeRef& sb : shapes_[static_cast<std::size_t>(b)]) {
      Eigen::Vector3d blo, bhi;
      worldBox(X_WB, sb.centre, sb.half, blo, bhi);
      if ((alo.array() > bhi.array()).any() || (blo.array() > ahi.array()).any()) continue;
      const auto& ga = geometry.bodies[static_cast<std::size_t>(a)][sa.shape];
      const auto& gb = geometry.bodies[static_cast<std::size_t>(b)][sb.shape];
      const Eigen::Isometry3d Ta = X_WA * ga.X_BS, Tb = X_WB * gb.X_BS;
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      ++narrow_;
      fcl::collide(ga.geometry.get(), fcl::Transform3d(Ta.matrix()), gb.geometry.get(), fcl::Transform3d(Tb.matrix()),
                   request, result);
      if (result.isCollision()) return true;
    }
  }
  return false;
}

bool BodyChecker::armFree(int arm, const LinkPoses& X_WL, const Eigen::Isometry3d* X_WO,
                          const ContactAllowance& allowed) {
  const CollisionArm& A = world_->arm(arm);
  const int object = world_->objectBody();
  for (std::size_t l = 0; l < A.link_body.size(); ++l) {
    const int b = A.link_body[l];
    if (b < 0) continue;
    for (int o : obstacles_)
      if (!skip(b, o, allowed) && bodiesCollide(b, X_WL[l], o, world_->body(o).X_WB)) return false;
    if (X_WO && object >= 0 && !skip(b, object, allowed) && bodiesCollide(b, X_WL[l], object, *X_WO)) return false;
    for (std::size_t k = l + 1; k < A.link_body.size(); ++k) {
      const int c = A.link_body[k];
      if (c >= 0 && !skip(b, c, allowed) && bodiesCollide(b, X_WL[l], c, X_WL[k])) return false;
    }
  }
  return true;
}

bool BodyChecker::armsFree(int a, const LinkPoses& A, int b, const LinkPoses& B) {
  const CollisionArm& arm_a = world_->arm(a);
  const CollisionArm& arm_b = world_->arm(b);
  for (std::size_t i = 0; i < arm_a.link_body.size(); ++i) {
    const int x = arm_a.link_body[i];
    if (x < 0) continue;
    for (std::size_t j = 0; j < arm_b.link_body.size(); ++j) {
      const int y = arm_b.link_body[j];
      if (y >= 0 && !skip(x, y, {}) && bodiesCollide(x, A[i], y, B[j])) return false;
    }
  }
  return true;
}

bool BodyChecker::objectFree(const Eigen::Isometry3d& X_WO, const ContactAllowance& allowed) {
  const int object = world_->objectBody();
  if (object < 0) return true;
  for (int o : obstacles_)
    if (!skip(object, o, allowed) && bodiesCollide(object, X_WO, o, world_->body(o).X_WB)) return false;
  return true;
}

}  // namespace planner
