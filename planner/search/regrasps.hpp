#pragma once
// Counting regrasps along a search (thesis section 3.7): FS*, the grasp assignments that have
// held the object since the last regrasp, narrows with every step to those that carried it on;
// when it would empty, a regrasp happened at the parent and FS* restarts with the step's. A
// search node that has no fewer regrasps than another of the same configuration and whose FS*
// is a subset of the other's cannot do better than it: it is dominated and need not be kept.

#include "planner/grasp/grasp_assignment.hpp"

namespace planner {

struct RegraspCount {
  GraspMask held = 0;  ///< FS*
  int regrasps = 0;
};

/// The count after a step that `carried` the object on.
inline RegraspCount afterStep(const RegraspCount& parent, GraspMask carried) {
  RegraspCount child{carried & parent.held, parent.regrasps};
  if (child.held == 0) {
    ++child.regrasps;
    child.held = carried;
  }
  return child;
}

/// Whether `other` makes `node` pointless (same configuration).
inline bool dominates(const RegraspCount& other, const RegraspCount& node) {
  return other.regrasps <= node.regrasps && (other.held & node.held) == node.held;
}

}  // namespace planner
