#include "planner/collision/motion_certifier.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "planner/core/error.hpp"
#include "planner/core/system_config.hpp"

namespace planner {

namespace {

// How far a prismatic joint's child frame can sit from the joint's frame.
double travel(const Joint& j) {
  const double t = std::max(std::abs(j.limits.lower), std::abs(j.limits.upper));
  if (!std::isfinite(t)) fail("joint '" + j.name + "': a prismatic joint without finite limits has no speed bound");
  return t;
}

// Per link of an arm, the largest distance of its collision geometry from the link's origin
// (-1: no geometry).
// The largest distance of a body's geometry from its frame's origin (-1: no geometry).
double bodyExtent(const BodyChecker& checker, int body) {
  const Eigen::AlignedBox3d box = checker.bodyBounds(body);
  if (box.isEmpty()) return -1.0;
  double r = 0;
  for (int c = 0; c < 8; ++c) r = std::max(r, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).norm());
  return r;
}

std::vector<double> linkExtents(const BodyChecker& checker, const CollisionArm& arm) {
  std::vector<double> out(arm.link_body.size(), -1.0);
  for (std::size_t l = 0; l < arm.link_body.size(); ++l)
    if (arm.link_body[l] >= 0) out[l] = bodyExtent(checker, arm.link_body[l]);
  return out;
}

}  // namespace

std::vector<Eigen::VectorXd> pointSpeedBounds(const KinematicModel& model, const std::vector<double>& extent) {
  std::vector<Eigen::VectorXd> out(static_cast<std::size_t>(model.numLinks()), Eigen::VectorXd::Zero(model.nq()));
  for (int l = 0; l < model.numLinks(); ++l) {
    if (extent.at(static_cast<std::size_t>(l)) < 0) continue;
    // `reach` bounds the distance from link `cur`'s origin (its parent joint's origin) to any
    // point of link l, in every configuration; it grows by each joint's offset on the way up.
    double reach = extent[static_cast<std::size_t>(l)];
    for (int cur = l; model.link(cur).parent_joint >= 0;) {
      const Joint& j = model.joint(model.link(cur).parent_joint);
      const bool slides = j.type == JointType::Prismatic;
      if (j.q_index >= 0) out[static_cast<std::size_t>(l)][j.q_index] += std::abs(j.rate()) * (slides ? 1.0 : reach);
      reach += j.X_PJ.translation().norm() + (slides ? travel(j) : 0.0);
      cur = j.parent_link;
    }
  }
  return out;
}

MotionCertifier::MotionCertifier(BodyChecker& checker, double give_up) : checker_(checker), give_up_(give_up) {
  for (int a = 0; a < checker_.world().numArms(); ++a) armChains(a);
}

void MotionCertifier::armChains(int a) {
  const CollisionArm& arm = checker_.world().arm(a);
  const KinematicModel& model = *arm.model;
  const std::vector<Eigen::VectorXd> bounds = pointSpeedBounds(model, linkExtents(checker_, arm));
  auto& chains = chains_.emplace_back(static_cast<std::size_t>(model.numLinks()));
  for (int l = 0; l < model.numLinks(); ++l) {
    LinkChain& c = chains[static_cast<std::size_t>(l)];
    if (arm.link_body[static_cast<std::size_t>(l)] < 0) continue;
    const Eigen::AlignedBox3d box = checker_.bodyBounds(arm.link_body[static_cast<std::size_t>(l)]);
    if (box.isEmpty()) continue;
    c.centre = box.center();
    c.radius = 0.5 * box.diagonal().norm();
    for (int cur = l; model.link(cur).parent_joint >= 0;) {
      const Joint& j = model.joint(model.link(cur).parent_joint);
      if (j.q_index >= 0)
        c.joints.push_back({j.child_link, j.q_index, std::abs(j.rate()),
                            std::abs(j.rate()) * (j.type == JointType::Prismatic ? 1.0 : 0.0), j.type == JointType::Prismatic,
                            j.axis});
      cur = j.parent_link;
    }
    // Each turning joint takes its q index's static bound (for mimic joints that share an index,
    // the sum of theirs: more than each one's, so still a bound).
    for (auto& cj : c.joints)
      if (!cj.slides) cj.bound = bounds[static_cast<std::size_t>(l)][cj.q];
  }
}

void MotionCertifier::bind(std::vector<MovingArm> arms, const std::vector<LinkPoses>& fixed,
                           const Eigen::Isometry3d* X_WO) {
  object_moves_ = false;
  bindArms(std::move(arms), fixed, X_WO);
}

void MotionCertifier::bindMovingObject(std::vector<MovingArm> arms, const std::vector<LinkPoses>& fixed) {
  const int object = checker_.world().objectBody();
  object_moves_ = object >= 0;
  bindArms(std::move(arms), fixed, nullptr);
  if (!object_moves_) return;
  addObjectPairs(fixed);
  object_extent_ = std::max(0.0, bodyExtent(checker_, object));
}

void MotionCertifier::bindArms(std::vector<MovingArm> arms, const std::vector<LinkPoses>& fixed,
                               const Eigen::Isometry3d* X_WO) {
  arms_ = std::move(arms);
  pairs_.clear();
  moved_.clear();
  for (const MovingArm& m : arms_) moved_.push_back(linksMovedBy(*checker_.world().arm(m.arm).model, m.joints));
  for (std::size_t k = 0; k < arms_.size(); ++k) addPairs(k, fixed, X_WO);
  const CollisionWorld& world = checker_.world();
  if (X_WO && world.objectBody() >= 0) checker_.place(world.objectBody(), *X_WO);
  for (std::size_t f = 0; f < fixed.size(); ++f)
    for (std::size_t l = 0; l < fixed[f].size(); ++l)
      if (const int b = world.arm(static_cast<int>(f)).link_body[l]; b >= 0) checker_.place(b, fixed[f][l]);
  poses_.assign(arms_.size(), {});
  speeds_.assign(arms_.size(), {});
  dq_.assign(arms_.size(), {});
}

// The moving object's pairs with the obstacles and the links of the arms that stay.
void MotionCertifier::addObjectPairs(const std::vector<LinkPoses>& fixed) {
  const CollisionWorld& world = checker_.world();
  const int object = world.objectBody();
  auto add = [&](int other) { pairs_.push_back({kObject, -1, object, -1, -1, other}); };
  for (int o : checker_.obstacles())
    if (checker_.checks(object, o)) add(o);
  for (std::size_t f = 0; f < fixed.size(); ++f) {
    if (fixed[f].empty()) continue;
    for (const int b : world.arm(static_cast<int>(f)).link_body)
      if (b >= 0 && checker_.checks(object, b)) add(b);
  }
}

// Moving arm k's pairs: its moving links against the obstacles, the object and the arms that
// stay; its pairs of links in which one moves; its links against the moving arms before it.
void MotionCertifier::addPairs(std::size_t k, const std::vector<LinkPoses>& fixed, const Eigen::Isometry3d* X_WO) {
  const CollisionWorld& world = checker_.world();
  const MovingArm& m = arms_[k];
  const auto& links = world.arm(m.arm).link_body;
  const auto& moved = moved_[k];
  const int kk = static_cast<int>(k), object = world.objectBody();
  auto add = [&](int l, int ok, int ol, int ob) { pairs_.push_back({kk, l, links[static_cast<std::size_t>(l)], ok, ol, ob}); };
  for (int l = 0; l < static_cast<int>(links.size()); ++l) {
    const int b = links[static_cast<std::size_t>(l)];
    if (b < 0 || !moved[static_cast<std::size_t>(l)]) continue;
    for (int o : checker_.obstacles())
      if (checker_.checks(b, o, m.allowed)) add(l, -1, -1, o);
    if (X_WO && object >= 0 && checker_.checks(b, object, m.allowed)) add(l, -1, -1, object);
    if (object_moves_ && checker_.checks(b, object, m.allowed)) add(l, kObject, -1, object);
    for (std::size_t f = 0; f < fixed.size(); ++f) {
      const auto& other = world.arm(static_cast<int>(f)).link_body;
      for (std::size_t lf = 0; lf < other.size() && !fixed[f].empty(); ++lf)
        if (other[lf] >= 0 && checker_.checks(b, other[lf])) add(l, -1, -1, other[lf]);
    }
  }
  const auto& chains = chains_[static_cast<std::size_t>(m.arm)];
  for (const auto& [l, l2] : checker_.selfPairs(m.arm))
    if ((moved[static_cast<std::size_t>(l)] || moved[static_cast<std::size_t>(l2)]) &&
        checker_.checks(links[static_cast<std::size_t>(l)], links[static_cast<std::size_t>(l2)], m.allowed)) {
      add(l, kk, l2, links[static_cast<std::size_t>(l2)]);
      const auto& x = chains[static_cast<std::size_t>(l)].joints;
      const auto& y = chains[static_cast<std::size_t>(l2)].joints;
      std::size_t common = 0;  // the chains end alike (at the root)
      while (common < x.size() && common < y.size() && x[x.size() - 1 - common].child == y[y.size() - 1 - common].child) ++common;
      pairs_.back().own = static_cast<int>(x.size() - common);
      pairs_.back().other_own = static_cast<int>(y.size() - common);
    }
  for (std::size_t j = 0; j < k; ++j) {
    const auto& other = world.arm(arms_[j].arm).link_body;
    for (int l = 0; l < static_cast<int>(links.size()); ++l)
      for (int l2 = 0; l2 < static_cast<int>(other.size()); ++l2)
        if (links[static_cast<std::size_t>(l)] >= 0 && other[static_cast<std::size_t>(l2)] >= 0 &&
            (moved[static_cast<std::size_t>(l)] || moved_[j][static_cast<std::size_t>(l2)]) &&
            checker_.checks(links[static_cast<std::size_t>(l)], other[static_cast<std::size_t>(l2)]))
          add(l, static_cast<int>(j), l2, other[static_cast<std::size_t>(l2)]);
  }
}

void MotionCertifier::place(const Eigen::VectorXd& x, double t) {
  if (object_) checker_.place(checker_.world().objectBody(), interpolatePose(object_->from, object_->to, t));
  for (std::size_t k = 0; k < arms_.size(); ++k) {
    MovingArm& m = arms_[k];
    for (std::size_t j = 0; j < m.joints.size(); ++j) m.q[m.joints[j]] = x[m.offset + static_cast<int>(j)];
    checker_.armPoses(m.arm, m.q, poses_[k]);
    const auto& links = checker_.world().arm(m.arm).link_body;
    for (std::size_t l = 0; l < links.size(); ++l)
      if (links[l] >= 0) checker_.place(links[l], poses_[k][l]);
  }
}

// A bound on the speed (per unit of the motion's parameter) of any point of moving arm k's link
// over a piece of half length `half`, at the piece's middle: per joint, the link's distance from
// the joint's axis there plus how far the joints below can move it within the piece (never more
// than the static bound).
double MotionCertifier::speed(std::size_t k, int link, double half, int joints) const {
  const LinkChain& c = chains_[static_cast<std::size_t>(arms_[k].arm)][static_cast<std::size_t>(link)];
  if (c.radius < 0) return 0.0;
  const LinkPoses& X = poses_[k];
  const Eigen::Vector3d centre = X[static_cast<std::size_t>(link)] * c.centre;
  double s = 0, below = 0;  // below: how far the joints between the axis and the link move it
  const std::size_t n = joints < 0 ? c.joints.size() : static_cast<std::size_t>(joints);
  for (std::size_t i = 0; i < n; ++i) {
    const ChainJoint& j = c.joints[i];
    const double dq = dq_[k][j.q];
    if (dq == 0) continue;
    double r = j.bound;
    if (!j.slides) {
      const Eigen::Isometry3d& J = X[static_cast<std::size_t>(j.child)];
      const double axis = (J.linear() * j.axis).cross(centre - J.translation()).norm();
      r = std::min(r, j.rate * (axis + c.radius + below));
    }
    s += dq * r;
    below += dq * half * j.bound;
  }
  return s;
}

// The rate (rad per unit of the motion's parameter) of the turning joints of moving arm k's link
// chain from the `from`-th joint up.
double MotionCertifier::sharedTurn(std::size_t k, int link, int from) const {
  const LinkChain& c = chains_[static_cast<std::size_t>(arms_[k].arm)][static_cast<std::size_t>(link)];
  double w = 0;
  for (std::size_t i = static_cast<std::size_t>(from); i < c.joints.size(); ++i)
    if (!c.joints[i].slides) w += c.joints[i].rate * dq_[k][c.joints[i].q];
  return w;
}

// How fast the pair's distance d can shrink within the piece: at most moves + shrink * d.
void MotionCertifier::pairMotion(const Pair& p, double half, double& moves, double& shrink) const {
  shrink = 0;
  if (p.k == kObject) {
    moves = object_speed_;
    return;
  }
  const auto k = static_cast<std::size_t>(p.k);
  if (p.own >= 0) {
    moves = speed(k, p.link, half, p.own) + speed(k, p.other_link, half, p.other_own);
    shrink = sharedTurn(k, p.link, p.own);
    return;
  }
  const double other = p.other_k >= 0        ? speeds_[static_cast<std::size_t>(p.other_k)][static_cast<std::size_t>(p.other_link)]
                       : p.other_k == kObject ? object_speed_
                                              : 0.0;
  moves = speeds_[k][static_cast<std::size_t>(p.link)] + other;
}

// The piece's pairs at its middle: a pair farther apart than its points can move in half the
// piece is certified over the piece. Each other pair is certified around the middle as far as
// its distance over its speed reaches; what is left of the piece on either side goes on into
// `next` with those pairs. False: a pair touches, or a piece is below the floor and uncertified.
bool MotionCertifier::certify(Piece& piece, const Eigen::VectorXd& a, const Eigen::VectorXd& delta, double reach,
                              std::vector<Piece>& next) {
  const double mid = 0.5 * (piece.t0 + piece.t1), half = 0.5 * (piece.t1 - piece.t0);
  place(a + delta * mid, mid);
  ++stats_.configurations;
  for (std::size_t k = 0; k < arms_.size(); ++k)
    for (std::size_t l = 0; l < speeds_[k].size(); ++l)
      if (moved_[k][l]) speeds_[k][l] = speed(k, static_cast<int>(l), half);
  std::vector<int> open;
  double around = half;  // the least distance over speed of the pairs left open
  for (int i : piece.pairs) {
    if (left_out_[static_cast<std::size_t>(i)]) continue;
    const Pair& p = pairs_[static_cast<std::size_t>(i)];
    double moves = 0, shrink = 0;
    pairMotion(p, half, moves, shrink);
    // d (1 - shrink h) >= moves h keeps the distance above 0 for h (Gronwall, linearised).
    const double need = shrink * half < 1 ? half * moves / (1 - shrink * half) + 1e-9 : 1e9;
    ++stats_.pair_bounds;
    const double d = checker_.placedClearance(p.body, p.other_body, need);
    if (d >= need) continue;
    if (d <= give_up_) {
      if (give_up_ <= 0) return false;
      left_out_[static_cast<std::size_t>(i)] = 1;  // the caller checks this pair otherwise
      continue;
    }
    if (half * reach < kFloor) return false;
    around = std::min(around, d / (moves + shrink * d));
    open.push_back(i);
  }
  if (!open.empty()) {
    next.push_back({piece.t0, mid - around, open});
    next.push_back({mid + around, piece.t1, std::move(open)});
  }
  return true;
}

bool MotionCertifier::free(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (object_moves_) fail("MotionCertifier::free: the object moves here; say how (free(a, b, object))");
  std::vector<int> pairs(pairs_.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) pairs[i] = static_cast<int>(i);
  return certifyPairs(a, b, std::move(pairs));
}

bool MotionCertifier::free(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const ObjectMotion& object) {
  if (!object_moves_) fail("MotionCertifier::free: bound without a moving object (bindMovingObject)");
  std::vector<int> pairs;
  for (std::size_t i = 0; i < pairs_.size(); ++i)
    if (checker_.checks(pairs_[i].body, pairs_[i].other_body, object.allowed)) pairs.push_back(static_cast<int>(i));
  // Any point of the object moves at most by its origin's travel plus its turn times its extent.
  const double turn = Eigen::AngleAxisd(object.from.linear().transpose() * object.to.linear()).angle();
  object_speed_ = (object.to.translation() - object.from.translation()).norm() + turn * object_extent_;
  object_ = &object;
  const bool ok = certifyPairs(a, b, std::move(pairs));
  object_ = nullptr;
  return ok;
}

std::vector<BodyPair> MotionCertifier::leftOut() const {
  std::vector<BodyPair> out;
  for (std::size_t i = 0; i < left_out_.size(); ++i)
    if (left_out_[i]) out.emplace_back(pairs_[i].body, pairs_[i].other_body);
  return out;
}

bool MotionCertifier::certifyPairs(const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::vector<int> pairs) {
  ++stats_.motions;
  left_out_.assign(pairs_.size(), 0);
  const Eigen::VectorXd delta = b - a;
  double reach = delta.size() ? delta.cwiseAbs().maxCoeff() : 0.0;
  if (object_) reach = std::max(reach, object_speed_);
  for (std::size_t k = 0; k < arms_.size(); ++k) {
    const MovingArm& m = arms_[k];
    speeds_[k].assign(chains_[static_cast<std::size_t>(m.arm)].size(), 0.0);
    dq_[k] = Eigen::VectorXd::Zero(m.q.size());
    for (std::size_t j = 0; j < m.joints.size(); ++j) dq_[k][m.joints[j]] = std::abs(delta[m.offset + static_cast<int>(j)]);
  }
  std::vector<Piece> level{{0.0, 1.0, std::move(pairs)}}, next;
  // Level by level (coarse to fine), so that a collision anywhere shows early.
  while (!level.empty()) {
    next.clear();
    for (Piece& piece : level)
      if (!certify(piece, a, delta, reach, next)) return false;
    std::swap(level, next);
  }
  return true;
}

}  // namespace planner
