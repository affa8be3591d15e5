#pragma once
// Grasp sets (thesis definitions 4.1-4.5): the grasp assignments a 3D planner may use, each with
// its working manipulators (grasp location and IK branch each; the rest are free, at home) and
// its kind: a motion grasp assignment can carry the object, a static one can only hold it still.
// Written explicitly, or generated from grasp classes: which manipulators may work, how many at
// once, at which locations and branches. Kinds are given or classified by the payload rule
// (docs/plan3d.md): the working manipulators' rated payloads must hold the object's weight
// (static) and its weight times (1 + a/g) for a design acceleration a (motion).

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <map>

#include "planner/grasp/grasp_assignment.hpp"

namespace planner {

enum class GraspKind { Motion, Static };
const char* toString(GraspKind kind);

struct GraspClass {
  std::string name;
  std::vector<int> manipulators;  ///< those that may work, in order
  int working = 1;                ///< how many work at once
  std::vector<int> locations;     ///< grasp locations they may take (two never share one)
  /// Per manipulator, the locations it may take instead (a hand's own side of an object, a
  /// gripper's top grasps); the others take `locations`.
  std::map<int, std::vector<int>> locations_of;
  const std::vector<int>& locationsFor(int manipulator) const {
    const auto it = locations_of.find(manipulator);
    return it == locations_of.end() ? locations : it->second;
  }
  std::vector<int> branches;      ///< IK branches; empty: every branch of each manipulator
  std::optional<GraspKind> kind;  ///< given; else classified by payload
};

struct GraspSet {
  std::vector<GraspAssignment> assignments;
  std::vector<GraspKind> kinds;
  std::vector<int> classes;  ///< the class each came from (-1: written explicitly)
  std::size_t size() const { return assignments.size(); }
  void add(GraspAssignment g, GraspKind kind, int klass);
};

/// How strong each manipulator is, for classifying assignments by payload.
/// How the hand at a grasp location holds: by closing on the object, or by pressing a flat palm
/// against it (along `press`, the palm's normal in the object frame).
struct Grip {
  bool closes = true;
  Eigen::Vector3d press = Eigen::Vector3d::UnitZ();
};

struct PayloadRule {
  std::vector<double> payload;       ///< rated payload of every manipulator (kg)
  double mass = 0.0;                 ///< the object's (kg)
  double acceleration_ratio = 0.25;  ///< a/g: motion needs payload >= mass (1 + a/g)
  /// Per grasp location (empty: every hand closes). Flat palms alone hold the object only when
  /// two of them press from opposite sides (palm normals more than 120 deg apart).
  std::vector<Grip> grips;
  /// Motion, Static, or nothing when the working manipulators cannot even hold the object (too
  /// weak, or flat palms that do not squeeze it).
  std::optional<GraspKind> classify(const GraspAssignment& g) const;
  /// Whether g's hands grip the object: one of them closes on it, or two flat palms squeeze it.
  bool holdsInAir(const GraspAssignment& g) const;
};

/// Expands `klass` into `set`: every choice of `working` of its manipulators (in order), every
/// assignment of distinct locations to them and every branch tuple. `branch_counts[m]` is
/// manipulator m's number of IK branches. Assignments that cannot hold the object are left out
/// (counted in `too_weak`). Throws planner::Error when the set would exceed `limit`.
void expandGraspClass(const GraspClass& klass, int class_index, const std::vector<int>& branch_counts,
                      const PayloadRule& rule, std::size_t limit, GraspSet& set, std::size_t& too_weak);

/// The locations an assignment's working manipulators hold.
std::vector<int> locationsOf(const GraspAssignment& g);

}  // namespace planner
