#include "planner/plan3d/hand_fingers.hpp"

#include <algorithm>
#include <map>

#include "planner/plan3d/reach_motion.hpp"

namespace planner::plan3d {

namespace {

// Per finger joint (an entry of `joints`, q indices), the entry of its finger's base: the joint
// of the chain that no other of them moves.
std::vector<int> fingerBases(const KinematicModel& model, const std::vector<int>& joints) {
  auto child = [&](std::size_t k) { return model.jointOfQ(joints[k]).child_link; };
  std::vector<int> base(joints.size());
  for (std::size_t k = 0; k < joints.size(); ++k) {
    base[k] = static_cast<int>(k);
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (model.isAncestorOrSelf(child(i), child(static_cast<std::size_t>(base[k])))) base[k] = static_cast<int>(i);
  }
  return base;
}

}  // namespace

HandFingers::HandFingers(const Workcell& cell, const Manipulator& man) : arm(man.arm), joints(fingerJoints(cell, man)) {
  std::shared_ptr<CollisionWorld> w = cell.buildCollisionWorld();
  object_ = w->objectBody();
  const KinematicModel& model = *cell.arms[static_cast<std::size_t>(man.arm)].model;
  const std::vector<int> base = fingerBases(model, joints);
  markFingers(model, *w, base);
  for (int i = 0; i < w->numBodies(); ++i)
    for (int j = i + 1; j < w->numBodies(); ++j)
      if (body_finger_[static_cast<std::size_t>(i)] < 0 && body_finger_[static_cast<std::size_t>(j)] < 0) w->allow(i, j);
  const int hand = model.link(model.jointOfQ(joints[static_cast<std::size_t>(base.front())]).child_link).parent_link;
  allowWhileHolding(model, *w, hand);
  std::shared_ptr<CollisionWorld> held = cell.buildCollisionWorld();
  for (int i = 0; i < w->numBodies(); ++i)
    for (int j = i + 1; j < w->numBodies(); ++j)
      if (w->allowed(i, j)) held->allow(i, j);
  for (const auto& [a, b] : holding_) held->allow(a, b);
  checker_ = std::make_unique<BodyChecker>(w);
  held_checker_ = std::make_unique<BodyChecker>(held);
  context_ = std::make_unique<CollisionContext>(w);
}

void HandFingers::markFingers(const KinematicModel& model, const CollisionWorld& world, const std::vector<int>& base) {
  std::map<int, int> number;  // base -> finger
  for (int b : base) number.emplace(b, static_cast<int>(number.size()));
  for (int b : base) finger_of.push_back(number.at(b));
  fingers = static_cast<int>(number.size());
  body_finger_.assign(static_cast<std::size_t>(world.numBodies()), -1);
  for (const auto& [b, f] : number)
    for (int l = 0; l < model.numLinks(); ++l)
      if (const int body = world.arm(arm).link_body[static_cast<std::size_t>(l)];
          body >= 0 && model.isAncestorOrSelf(model.jointOfQ(joints[static_cast<std::size_t>(b)]).child_link, l))
        body_finger_[static_cast<std::size_t>(body)] = f;
}

void HandFingers::allowWhileHolding(const KinematicModel& model, const CollisionWorld& world, int hand) {
  holding_ = onObject(std::vector<bool>(static_cast<std::size_t>(fingers), true));
  std::vector<int> in_hand;  // the bodies of the hand's links
  for (int l = 0; l < model.numLinks(); ++l)
    if (const int body = world.arm(arm).link_body[static_cast<std::size_t>(l)]; body >= 0 && model.isAncestorOrSelf(hand, l))
      in_hand.push_back(body);
  for (int a : in_hand)
    for (int b : in_hand)
      if (a < b && (body_finger_[static_cast<std::size_t>(a)] >= 0 || body_finger_[static_cast<std::size_t>(b)] >= 0) &&
          !world.allowed(a, b))
        holding_.emplace_back(a, b);
}

ContactAllowance HandFingers::onObject(const std::vector<bool>& marked) const {
  ContactAllowance out;
  if (object_ < 0) return out;
  for (int b = 0; b < static_cast<int>(body_finger_.size()); ++b)
    if (const int f = body_finger_[static_cast<std::size_t>(b)]; f >= 0 && marked[static_cast<std::size_t>(f)])
      out.emplace_back(std::min(b, object_), std::max(b, object_));
  return out;
}

bool HandFingers::freeIn(BodyChecker& checker, const SystemConfig& q, const ContactAllowance& allowed) {
  checker.armPoses(arm, q.arms[static_cast<std::size_t>(arm)], poses_);
  if (!checker.armFree(arm, poses_, &q.object, allowed)) return false;
  for (int b = 0; b < static_cast<int>(q.arms.size()); ++b) {
    if (b == arm) continue;
    checker.armPoses(b, q.arms[static_cast<std::size_t>(b)], other_);
    if (!checker.armsFree(arm, poses_, b, other_)) return false;
  }
  return true;
}

HandFingers::Hit HandFingers::hitAt(const SystemConfig& q, const ContactAllowance& allowed) {
  const CollisionReport r = context_->check(q, allowed);
  if (!r.collision) return {};
  const auto [a, b] = r.pairs.front();
  const int f = body_finger_[static_cast<std::size_t>(a)];
  return {f >= 0 ? f : body_finger_[static_cast<std::size_t>(b)], a == object_ || b == object_};
}

}  // namespace planner::plan3d
