#include "planner/collision/body_checker.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

// Balls strung along the longest axis of a box (centre c, half sizes h) that cover it: n balls
// of length L / n each along that axis, each the sphere around its slab.
std::vector<std::pair<Eigen::Vector3d, double>> coveringBalls(const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (h[k] > h[axis]) axis = k;
  double rest = 0, widest = 0;
  for (int k = 0; k < 3; ++k)
    if (k != axis) rest += h[k] * h[k], widest = std::max(widest, h[k]);
  const int n = std::max(1, static_cast<int>(std::ceil(h[axis] / std::max(widest, 1e-6))));
  const double slab = h[axis] / n;  // half length of each slab
  std::vector<std::pair<Eigen::Vector3d, double>> balls;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p = c;
    p[axis] += -h[axis] + (2 * i + 1) * slab;
    balls.emplace_back(p, std::sqrt(slab * slab + rest));
  }
  return balls;
}

}  // namespace

// Whether two bodies' world boxes overlap (the cheapest test, made before any other).
bool BodyChecker::boxesMeet(const WorldBoxes& A, const WorldBoxes& B) {
  return !A.shapes.empty() && !B.shapes.empty() && (A.lo.array() <= B.hi.array()).all() &&
         (B.lo.array() <= A.hi.array()).all();
}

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
      ShapeRef ref{b, s, 0.5 * (lo + hi), 0.5 * (hi - lo), {}, world_->body(b).shapes[s].shape.localBounds()};
      for (const auto& [p, r] : coveringBalls(ref.centre, ref.half)) ref.balls.push_back({p, r});
      shapes_[static_cast<std::size_t>(b)].push_back(std::move(ref));
    }
    if (world_->body(b).kind == BodyKind::Obstacle) obstacles_.push_back(b);
  }
  for (int a = 0; a < world_->numArms(); ++a) {
    kin_.emplace_back(*world_->arm(a).model);
    const auto& links = world_->arm(a).link_body;
    auto& pairs = self_pairs_.emplace_back();
    for (std::size_t l = 0; l < links.size(); ++l)
      for (std::size_t k = l + 1; k < links.size(); ++k)
        if (links[l] >= 0 && links[k] >= 0 && !skip(links[l], links[k], {}))
          pairs.emplace_back(static_cast<int>(l), static_cast<int>(k));
  }
  fixed_boxes_.resize(shapes_.size());
  for (int o : obstacles_) {
    WorldBoxes scratch;
    fixed_boxes_[static_cast<std::size_t>(o)] = boxesOf(o, world_->body(o).X_WB, scratch);
  }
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

// Every ball of a's shape (the one with fewer balls tests) farther from b's shape than its radius.
bool BodyChecker::ballsApart(const ShapeRef& a, const Eigen::Isometry3d& X_WA, const ShapeRef& b,
                             const Eigen::Isometry3d& X_WB) const {
  return ballsGap(a, X_WA, b, X_WB, 0.0) > 0;
}

// Shapes of body a at X_WA against those of body b at X_WB: box test, ball test, then FCL.
// The world boxes of body b's shapes and of the whole body at X_WB, into `scratch`.
const BodyChecker::WorldBoxes& BodyChecker::boxesOf(int b, const Eigen::Isometry3d& X_WB, WorldBoxes& scratch) const {
  scratch.shapes.clear();
  scratch.lo.setConstant(std::numeric_limits<double>::infinity());
  scratch.hi.setConstant(-std::numeric_limits<double>::infinity());
  for (const ShapeRef& sh : shapes_[static_cast<std::size_t>(b)]) {
    Eigen::Vector3d lo, hi;
    worldBox(X_WB, sh.centre, sh.half, lo, hi);
    scratch.shapes.emplace_back(lo, hi);
    scratch.lo = scratch.lo.cwiseMin(lo);
    scratch.hi = scratch.hi.cwiseMax(hi);
  }
  return scratch;
}

// Shapes of body a at X_WA against those of body b at X_WB: box tests (whole bodies, then
// shapes), the ball test, then FCL.
bool BodyChecker::bodiesCollide(int a, const Eigen::Isometry3d& X_WA, const WorldBoxes& A, int b,
                                const Eigen::Isometry3d& X_WB, const WorldBoxes& B) {
  ++pairs_;
  if (!boxesMeet(A, B)) return false;
  const auto& geometry = world_->geometry();
  const auto& sha = shapes_[static_cast<std::size_t>(a)];
  const auto& shb = shapes_[static_cast<std::size_t>(b)];
  for (std::size_t i = 0; i < sha.size(); ++i) {
    const auto& [alo, ahi] = A.shapes[i];
    for (std::size_t j = 0; j < shb.size(); ++j) {
      const auto& [blo, bhi] = B.shapes[j];
      if ((alo.array() > bhi.array()).any() || (blo.array() > ahi.array()).any()) continue;
      if (ballsApart(sha[i], X_WA, shb[j], X_WB)) {
        ++ball_;
        continue;
      }
      const auto& ga = geometry.bodies[static_cast<std::size_t>(a)][sha[i].shape];
      const auto& gb = geometry.bodies[static_cast<std::size_t>(b)][shb[j].shape];
      const Eigen::Isometry3d Ta = X_WA * ga.X_BS, Tb = X_WB * gb.X_BS;
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      ++narrow_;
      fcl::collide(ga.narrow.get(), fcl::Transform3d(Ta.matrix()), gb.narrow.get(), fcl::Transform3d(Tb.matrix()),
                   request, result);
      if (result.isCollision()) return true;
    }
  }
  return false;
}

// The world boxes of every link of `arm` at X_WL.
void BodyChecker::linkBoxes(int arm, const LinkPoses& X_WL, std::vector<WorldBoxes>& out) const {
  const CollisionArm& A = world_->arm(arm);
  out.resize(A.link_body.size());
  for (std::size_t l = 0; l < A.link_body.size(); ++l)
    if (A.link_body[l] >= 0) boxesOf(A.link_body[l], X_WL[l], out[l]);
}

bool BodyChecker::armFree(int arm, const LinkPoses& X_WL, const Eigen::Isometry3d* X_WO,
                          const ContactAllowance& allowed, const PairPart& part) {
  const CollisionArm& A = world_->arm(arm);
  const int object = world_->objectBody();
  auto moves = [&](int l) { return part.a && (*part.a)[static_cast<std::size_t>(l)]; };
  linkBoxes(arm, X_WL, boxes_a_);
  if (X_WO && object >= 0) boxesOf(object, *X_WO, object_boxes_);
  for (std::size_t l = 0; l < A.link_body.size(); ++l) {
    const int b = A.link_body[l];
    if (b < 0 || !part.takes(moves(static_cast<int>(l)), false)) continue;
    const WorldBoxes& L = boxes_a_[l];
    for (int o : obstacles_) {
      const WorldBoxes& O = fixed_boxes_[static_cast<std::size_t>(o)];
      if (!boxesMeet(L, O)) {
        ++pairs_;
        continue;
      }
      if (!skip(b, o, allowed) && bodiesCollide(b, X_WL[l], L, o, world_->body(o).X_WB, O)) return false;
    }
    if (X_WO && object >= 0 && !skip(b, object, allowed) && bodiesCollide(b, X_WL[l], L, object, *X_WO, object_boxes_))
      return false;
  }
  for (const auto& [l, k] : self_pairs_[static_cast<std::size_t>(arm)]) {
    const auto i = static_cast<std::size_t>(l), j = static_cast<std::size_t>(k);
    if (!part.takes(moves(l), moves(k))) continue;
    if (!boxesMeet(boxes_a_[i], boxes_a_[j])) {  // most pairs: apart, whatever is allowed
      ++pairs_;
      continue;
    }
    const int b = A.link_body[i], c = A.link_body[j];
    if (!skip(b, c, allowed) && bodiesCollide(b, X_WL[i], boxes_a_[i], c, X_WL[j], boxes_a_[j])) return false;
  }
  return true;
}

bool BodyChecker::armsFree(int a, const LinkPoses& A, int b, const LinkPoses& B, const PairPart& part) {
  const CollisionArm& arm_a = world_->arm(a);
  const CollisionArm& arm_b = world_->arm(b);
  auto moves = [](const std::vector<char>* mask, std::size_t l) { return mask && (*mask)[l]; };
  linkBoxes(a, A, boxes_a_);
  linkBoxes(b, B, boxes_b_);
  for (std::size_t i = 0; i < arm_a.link_body.size(); ++i) {
    const int x = arm_a.link_body[i];
    if (x < 0) continue;
    for (std::size_t j = 0; j < arm_b.link_body.size(); ++j) {
      const int y = arm_b.link_body[j];
      if (y >= 0 && part.takes(moves(part.a, i), moves(part.b, j)) && !skip(x, y, {}) &&
          bodiesCollide(x, A[i], boxes_a_[i], y, B[j], boxes_b_[j]))
        return false;
    }
  }
  return true;
}

std::vector<char> linksMovedBy(const KinematicModel& model, const std::vector<int>& joints) {
  std::vector<char> moved(static_cast<std::size_t>(model.numLinks()), 0);
  // Joints come parent before child, as forward kinematics visits them.
  for (int j = 0; j < model.numJoints(); ++j) {
    const Joint& joint = model.joint(j);
    moved[static_cast<std::size_t>(joint.child_link)] =
        moved[static_cast<std::size_t>(joint.parent_link)] ||
        (joint.q_index >= 0 && std::find(joints.begin(), joints.end(), joint.q_index) != joints.end());
  }
  return moved;
}

bool BodyChecker::objectFree(const Eigen::Isometry3d& X_WO, const ContactAllowance& allowed) {
  const int object = world_->objectBody();
  if (object < 0) return true;
  boxesOf(object, X_WO, object_boxes_);
  for (int o : obstacles_)
    if (!skip(object, o, allowed) &&
        bodiesCollide(object, X_WO, object_boxes_, o, world_->body(o).X_WB, fixed_boxes_[static_cast<std::size_t>(o)]))
      return false;
  return true;
}

}  // namespace planner
