#pragma once
// An independent check of a manipulation path against its workcell, with none of the planner's
// code: the URDF kinematics and the 3D collision geometry of the scene (FCL), not the planner's
// planar footprints or grids.
//
// Checked: the path starts at the scene's initial state and ends at its goal; segments alternate
// transit / transfer and meet; every joint value is within its limits; the object moves only in
// transfer paths, and there every working arm's end effector is at its grasp on the object
// (forward kinematics against the object pose); every configuration, and every straight segment
// between consecutive ones sampled at a fine resolution, is collision-free (arms against the
// obstacles, each other and the object; the holding hands may touch the object, the object its
// support); and, for 3D plans, that the object is never unsupported (a transit path without
// holding arms only where it rests at the scene's start or goal), that holding arms stay on
// their grasps, and that no hand lets go between two configurations (midstep tolerance).

#include <functional>
#include <string>
#include <vector>

#include "planner/core/manipulation_path.hpp"
#include "planner/scene/workcell.hpp"

namespace planner {

struct ValidationOptions {
  double resolution = 0.005;     ///< largest joint (rad, m) or object step between checked samples
  double fk_tolerance = 1e-6;    ///< end effector against the grasp: metres and radians
  double meet_tolerance = 1e-9;  ///< consecutive segments, and start and goal states
  std::size_t max_problems = 20;
  /// In a transit path an arm's hand may touch the object while its end effector is this close
  /// to a grasp it takes or leaves next to that path (its approach or retreat): m and rad.
  double approach_distance = 0.05;
  /// Halfway between consecutive configurations of a transfer path (joints and object
  /// interpolated apart) the end effector may be this far off its grasp (m).
  double midstep_tolerance = 0.005;
  double approach_angle = 0.1;
  /// Timed paths: a joint's mean speed between consecutive configurations may exceed its URDF
  /// velocity limit by this fraction (the times in a file are the timing law's, interpolated on
  /// its grid: up to 0.34 % over on the shipped examples).
  double speed_tolerance = 0.01;
  /// Timed paths with velocities: a joint's torque (recomputed by Simbody) may exceed its URDF
  /// effort limit, and a no-slip grip's wrench its friction bound, by these fractions (the law
  /// keeps its bounds at the solver's grid points; configurations lie between them).
  double torque_tolerance = 0.02;
  double friction_tolerance = 0.02;
  /// The stored velocities integrated over a segment (trapezoids between configurations) give
  /// each joint's displacement to within this fraction of its travel: a coarse guard against
  /// velocities that belong to another motion (the law's acceleration switches on the timing's
  /// grid, finer than the configurations, so the trapezoids are only approximate: up to a third
  /// of the travel off on the shipped examples).
  double velocity_tolerance = 0.5;
};

/// One thing wrong with a path, with where it is: the interpreter points at the command that
/// produced that segment, a viewer at the moment.
struct ValidationProblem {
  enum class Kind {
    Shape,            ///< the path does not fit the scene (arms, joint counts, no segments)
    Endpoints,        ///< it does not start at the initial state or end at the goal
    Alternation,      ///< segments do not alternate or do not meet
    Grasps,           ///< a segment's grasps are unknown or do not fit its kind
    JointLimits,      ///< a configuration leaves an arm's joint limits
    ObjectMoves,      ///< the object moves in a transit path
    GraspLost,        ///< a working arm's end effector is off its grasp
    Collision,        ///< a configuration collides
    MotionCollision,  ///< the motion between two configurations collides
    Unsupported,      ///< 3D plans: in a transit path no arm holds the object and it is not resting
    Timing,           ///< timed paths: time runs backwards, a joint outruns its velocity limit, or the stored velocities disagree with the motion
    Torque,           ///< timed paths: a joint needs more torque than its limit (Simbody)
    Friction,         ///< timed paths: a one-arm carry's grip would slip
  };
  Kind kind = Kind::Shape;
  std::string message;              ///< the whole sentence, with its place ("segment 1, configuration 3: ...")
  int segment = -1;                 ///< -1 when it concerns the whole path
  int configuration = -1;           ///< within the segment; -1 when it concerns the whole segment
  std::vector<std::string> bodies;  ///< the colliding pair, or the arm at fault
  double t = -1.0;                  ///< MotionCollision: where on the motion from the previous configuration (0..1)
  const std::string& toString() const { return message; }
};
const char* toString(ValidationProblem::Kind kind);

struct ValidationReport {
  std::vector<ValidationProblem> problems;                    ///< at most max_problems
  std::size_t configurations = 0, segments = 0, samples = 0;  ///< what was checked
  double worst_grasp_error = 0.0;                             ///< largest end-effector error in transfers (m or rad)
  /// The same (m) halfway between consecutive configurations, where joints and object are
  /// interpolated separately: how dense the path is, not a failure.
  double worst_midstep_error = 0.0;
  /// Timed paths with velocities: the largest torque over its effort limit, and the largest
  /// friction use of a no-slip grip (1: at the bound), and how many configurations were checked.
  double worst_torque = 0.0, worst_friction = 0.0;
  std::size_t dynamics_checked = 0;
  bool ok() const { return problems.empty(); }
};

using ValidationProgress = std::function<void(std::size_t done, std::size_t total)>;

ValidationReport validatePath(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options = {},
                              const ValidationProgress& progress = {});

}  // namespace planner
