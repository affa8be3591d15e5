#pragma once
// Grasp assignments (thesis definitions 3.2 and 4.1): for every manipulator either working (a
// grasp location on the object and an IK branch) or free (waiting, an obstacle). The 2D
// planner's assignments have its two arms working; the 3D planner's any subset of N
// manipulators. A set of assignments is indexed, and subsets of it are bit masks.

#include <cstdint>
#include <string>
#include <vector>

namespace planner {

/// One manipulator's part in a grasp assignment.
struct ManipulatorGrasp {
  int manipulator = -1;  ///< index among the planner's manipulators (arms, or a figure's hands)
  int location = -1;     ///< index among the grasp locations the planner uses
  int branch = 0;        ///< IK branch (the 2D arms: 0 elbow +, 1 elbow -)
  bool operator==(const ManipulatorGrasp& o) const {
    return manipulator == o.manipulator && location == o.location && branch == o.branch;
  }
};

struct GraspAssignment {
  std::vector<ManipulatorGrasp> working;  ///< in manipulator order; the others are free
  /// The working manipulator `manipulator`'s grasp, or null when it is free.
  const ManipulatorGrasp* of(int manipulator) const {
    for (const auto& w : working)
      if (w.manipulator == manipulator) return &w;
    return nullptr;
  }
  bool operator==(const GraspAssignment& o) const { return working == o.working; }
};

/// A subset of a grasp set of at most 64 assignments: bit i is assignment i.
using GraspMask = std::uint64_t;

/// Calls f(i) for every set bit i of `mask`, lowest first.
template <typename F>
void forEachGrasp(GraspMask mask, F&& f) {
  for (; mask; mask &= mask - 1) f(__builtin_ctzll(mask));
}

inline int graspCount(GraspMask mask) {
  return __builtin_popcountll(mask);
}

}  // namespace planner
