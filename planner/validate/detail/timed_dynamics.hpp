#pragma once
// The validator's check of a timed path's dynamics (validator.hpp): from every configuration's
// stored joint velocities and accelerations, which must agree with its positions and times, the
// joint torques by Simbody's inverse dynamics plus what the hands apply to the object they carry
// (its Newton-Euler wrench from the carrying hand's motion, shared among the hands with no
// internal force: the virtual linkage), against the URDF effort limits, and a one-arm carry's
// grasp wrench against the soft-finger friction the path's timing assumed.

#include <string>
#include <vector>

#include "planner/validate/validator.hpp"

namespace planner::detail {

struct TimedFinding {
  ValidationProblem::Kind kind = ValidationProblem::Kind::Timing;
  std::size_t segment = 0, configuration = 0;
  std::string text;
  std::vector<std::string> bodies;
};

struct TimedDynamics {
  std::vector<TimedFinding> findings;  ///< at most options.max_problems
  double worst_torque = 0.0;    ///< largest |tau| / effort limit over the checked joints
  double worst_friction = 0.0;  ///< largest friction use (shear or torsion over its bound) in no-slip carries
  std::size_t configurations = 0;  ///< configurations whose dynamics were checked
};

/// The findings for `path` (one movable object: a task's workcell); none when it is not timed
/// or has no velocities.
TimedDynamics checkTimedDynamics(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options);

}  // namespace planner::detail
