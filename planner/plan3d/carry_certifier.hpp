#pragma once
// The motions of a carry (the object moving with the hands that hold it) checked as the
// validator checks them, mostly without its dense samples: the pairs that no motion of the path
// changes once, by the validator's own checker at the first configuration; every pair in which
// a link or the object moves certified free along each motion from the bodies' clearances
// (MotionCertifier, the object moving as SystemConfig's interpolation moves it). The pairs the
// certifier leaves out (within kGiveUp of touching: the object search slides a held object along
// a table microns above it) are checked by samples at the fine step: the object alone against
// the obstacles, or, where a link is in such a pair, the whole motion by the validator's checker,
// which also decides a motion the certifier refuses. Nothing collides anywhere along what is
// certified, so the validator's samples find nothing there either: the answers are the dense
// check's.

#include <functional>
#include <vector>

#include "planner/collision/body_checker.hpp"
#include "planner/collision/collision_world.hpp"
#include "planner/collision/motion_certifier.hpp"
#include "planner/core/system_config.hpp"

namespace planner::plan3d {

class CarryCertifier {
 public:
  /// The pairs that may touch on the motion a -> b (called with a == b for a configuration).
  using Allowance = std::function<ContactAllowance(const SystemConfig&, const SystemConfig&)>;

  /// Closer than this (m), a pair's motion is checked by samples rather than certified.
  static constexpr double kGiveUp = 1e-4;

  explicit CarryCertifier(const CollisionWorldPtr& world);
  /// Whether the path through `configs` (each motion straight in the joints, the object as
  /// interpolate() moves it) is free of collisions but those `allowed`: as
  /// CollisionContext::checkSegment at `step` finds each of its motions.
  bool free(CollisionContext& context, const std::vector<SystemConfig>& configs, const Allowance& allowed,
            double step);
  const CertifierStats& stats() const { return certifier_.stats(); }
  /// Motions with pairs checked by samples since construction.
  std::size_t sampled() const { return sampled_; }

 private:
  bool leftOutFree(CollisionContext& context, const SystemConfig& a, const SystemConfig& b,
                   const ContactAllowance& touching, double step);

  BodyChecker checker_;
  MotionCertifier certifier_;
  std::size_t sampled_ = 0;
};

}  // namespace planner::plan3d
