#pragma once
// Grasp poses of a person's hand laid out on an object's primitive shapes (docs/plan3d.md,
// "Generated grasps"), before any check: the power hand round a cylinder at several heights and
// angles and over its upper end, across a box's narrow faces, the flat palm on a box's upright
// faces. The hand's
// frame is the figure's palm frame (z out of the palm, into the object; the thumb as its
// HandLayout says), placed `standoff` off the surface as a person's palm rests against what the
// fingers wrap.

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "planner/ik/ik_solver.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::grasp {

struct CandidateOptions {
  double standoff = 0.02;     ///< the palm off the surface it lies against (m)
  double power_width = 0.09;  ///< the widest part the fingers wrap in a power grasp (m)
  double power_depth = 0.14;  ///< the deepest part behind the surface the palm lies on (m)
  double power_length = 0.05; ///< the shortest box a power grasp holds along the thumb (m): a hand's width
  double spacing = 0.04;      ///< between the heights or places on one face (m)
  int angles = 12;            ///< round a cylinder
  /// rad: the flat palm's thumb turned from straight up about the face's normal; at +-90 deg the
  /// fingers point down, as two hands hold a box's sides to lift it
  /// (those that point the fingers up are left out)
  std::vector<double> palm_rolls = {0.0, M_PI / 6, -M_PI / 6, M_PI / 3, -M_PI / 3, M_PI / 2, -M_PI / 2};
  double flat_reach = 0.11;  ///< the flat hand's fingertips from its palm frame (m)
};

struct GraspCandidate {
  std::string part;   ///< where on the object: "cylinder0_h1_a05_up" (deterministic)
  std::string shape;  ///< the hand shape: "power", "flat-palm", ...
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  double turn = 0.0;  ///< rad: how far the thumb points away from the object's up (0: straight up)
};

/// The palm frame in the object's frame whose z is `into` (unit) and whose thumb (layout.thumb,
/// perpendicular to the palm's z) points along `thumb` (unit, perpendicular to `into`), at `at`.
Eigen::Isometry3d palmPose(const HandLayout& layout, const Eigen::Vector3d& at, const Eigen::Vector3d& into,
                           const Eigen::Vector3d& thumb);

/// Every candidate of the object's box and cylinder shapes (meshes and spheres give none), `up`
/// the object's up in its own frame (its first placement's).
std::vector<GraspCandidate> primitiveCandidates(const MovableObject& o, const HandLayout& layout, const Eigen::Vector3d& up,
                                                const CandidateOptions& options = {});

}  // namespace planner::grasp
