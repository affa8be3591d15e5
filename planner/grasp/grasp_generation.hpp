#pragma once
// Grasps generated from an object's shapes for every hand of a workcell (docs/plan3d.md,
// "Generated grasps"): an object that lists none gets, per hand with fingers (IkSolver::
// handLayout, which humanik implements for a figure's hands), the candidates of its primitives
// (grasp_candidates.hpp) that the hand can take: the open hand clear of the object (its palm
// out of it) and, for the shapes that close, at least `min_touching` fingers coming to rest on
// it as the hand closes (hand_closing.hpp's closing, the check the planner's finger closing
// makes). They are ranked first by at how many of the scene's own poses of the object (where it
// starts and where it ends) the hand holds it there (its arm posed and solved by its IK, nothing
// but the object touching the arm), then by how many fingers close on the object, then by how
// far the thumb is turned from the object's up, then by name, and at most `cap` kept per hand:
// so that two-hand assignments stay few, and those kept are those the task can use.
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
  int reached = 0;    ///< at how many of the scene's poses of the object (start, goal) the hand holds it there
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
