#pragma once
// Grasps generated from an object's shapes for every hand of a workcell (docs/plan3d.md,
// "Generated grasps"): an object that lists none gets, per hand with fingers (IkSolver::
// handLayout, which humanik implements for a figure's hands), the candidates of its primitives
// (grasp_candidates.hpp) that the hand can take: the open hand clear of the object (its palm
// out of it) and, for the shapes that close, at least `min_touching` fingers coming to rest on
// it as the hand closes (hand_closing.hpp's closing, the check the planner's finger closing
// makes). They are ranked by where the scene needs them: the hand holding the object at the
// scene's own poses of it (where it starts, where it ends and, when those are 20 cm or more
// apart, halfway between them in the air, where hands change; its arm posed and solved by its
// IK, nothing but the object touching the arm). Those held at every such pose come first, then
// in turn the best of those held at each pose (one pose's many do not crowd out another's few),
// then the rest; within each, more fingers closing on the object first, then less turned from
// the object's up, then by name (the rest: hands that close before flat palms, by turn and
// name). At most `cap` are kept per hand (two-hand assignments stay few, and those kept are
// those the task can use); a candidate's fingers are checked only when its group is reached.
//
//   planner::grasp::addGeneratedGrasps(cell);   // objects with no grasps get them (scene loading does)
//
// Each generated location is named HAND.SHAPE.PART ("right.power.cylinder0_h0_a03_up"; HAND the
// manipulator's name within its arm) and marked with its manipulator (GraspLocation::
// manipulator); defaultGraspClasses gives each hand only its own.

#include <memory>
#include <vector>

#include "planner/grasp/grasp_candidates.hpp"
#include "planner/grasp/mesh_grasps.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::grasp {

struct GenerationOptions {
  CandidateOptions candidates;
  MeshGraspOptions mesh;
  int cap = 32;          ///< most grasps kept per hand and object
  int min_touching = 3;  ///< fingers that must close on the object in a power grasp (a pinch: thumb and index)
};

struct GeneratedGrasp {
  GraspLocation location;
  int touching = 0;   ///< fingers that close on the object (flat palm: none closes)
  double turn = 0.0;  ///< rad: the thumb away from the object's up
  int reached = 0;    ///< at how many of the scene's poses of the object (start, goal, halfway) the hand holds it there
};

/// The grasps of hand `manipulator` on movable object `object` of `cell` (ranked, at most
/// options.cap); none for a hand without fingers. `world`: the cell's collision world, when the
/// caller has it (else one is built).
std::vector<GeneratedGrasp> generateGrasps(const Workcell& cell, int object, int manipulator,
                                           const GenerationOptions& options = {}, CollisionWorldPtr world = nullptr);

/// Gives every movable object of `cell` that has no grasp locations those generated for each of
/// its hands; returns how many it added.
int addGeneratedGrasps(Workcell& cell, const GenerationOptions& options = {});

}  // namespace planner::grasp
