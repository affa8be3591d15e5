#pragma once
// A 3D manipulation planning problem (thesis chapter 4): the workcell, its grasp set and the
// planner's resolutions, read from a scene's `plan3d:` section (docs/formats.md).

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "planner/grasp/grasp_set.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::plan3d {

/// The sphere a manipulator's frame (link `link` of `arm`) reaches: centred on the origin of the
/// second joint on its chain at home (the shoulder), radius the farthest distance of the frame
/// over 2000 seeded random configurations.
struct ArmReach {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  /// Where it reaches without effort (IkSolver::easyReach at home, world frame): the potential's
  /// regions count this sphere instead where there is one.
  std::optional<std::pair<Eigen::Vector3d, double>> easy;
  /// The sphere the potential's regions count.
  const Eigen::Vector3d& regionCentre() const { return easy ? easy->first : centre; }
  double regionRadius() const { return easy ? easy->second : radius; }
};
ArmReach armReach(const WorkcellArm& arm, int link);
/// The same for a manipulator, with its easy reach.
ArmReach armReach(const WorkcellArm& arm, const Manipulator& m);

struct Plan3dSettings {
  Eigen::AlignedBox3d workspace;  ///< where the object's reference point may go (m)
  int position_steps = 100;       ///< object grid: steps across the workspace's longest side
  int rotation_steps = 100;       ///< object grid: steps per turn about each axis
  double arm_step = 0.25;  ///< largest joint change of a working arm between adjacent object configurations (rad)
  double cell = 0.02;      ///< workspace bitmap of the potential (m)
  double grow = -1.0;      ///< obstacle growth of the bitmap (m); < 0: half the object's smallest width
  std::vector<Eigen::Vector3d> control_points;  ///< on the object, in its frame
  double approach = 0.03;      ///< the hand's straight approach to a grasp, along the grasp frame's -z (m)
  double transit_step = 0.01;  ///< transit motions checked every this much joint motion (rad)
  std::string transit_planner = "rrt-connect";  ///< "rrt-connect" or "rpp"
  int backtracks = 30;                          ///< RPP*: failed escapes allowed before giving up
  /// Sliding grasps (thesis 4.4): off unless the scene's `sliding:` turns them on.
  struct Sliding {
    bool enabled = false;
    double distance = 0.06;  ///< farthest a hand slides between two grasp locations (m)
    double angle = 0.35;     ///< and turns (rad)
    double step = 0.5;       ///< largest joint change of the sliding arm between the two grasps (rad)
  } sliding;

  double positionStep() const;
  double rotationStep() const;
};

struct Plan3dProblem {
  std::shared_ptr<const Workcell> cell;
  GraspSet grasps;
  std::vector<GraspClass> classes;
  PayloadRule payload;
  std::size_t too_weak = 0;       ///< assignments the classes made that cannot hold the object
  std::vector<ArmReach> reaches;  ///< every manipulator's, in the scene's order
  /// Per assignment: its sliding neighbours (definition 4.7), empty without sliding.
  std::vector<std::vector<int>> slides;
  /// The manipulator whose hand slides from assignment a to its neighbour b, or -1.
  int slider(int a, int b) const;
  Plan3dSettings settings;
};

/// A problem over `cell` with the default settings and no grasp classes yet: every manipulator's
/// reach, the workspace round them, the default control points, unlimited payloads.
Plan3dProblem plan3dProblemOver(std::shared_ptr<const Workcell> cell);
/// A problem over `cell` in code, with what a scene without a `plan3d:` section gets: every
/// manipulator's reach, the workspace round them (reachBox), the default control points,
/// payloads unlimited (every assignment can carry the object), no sliding, a 3 cm approach; its
/// grasp classes defaultGraspClasses, expanded (expandGraspClasses). Change `settings`,
/// `payload` or `classes` and call expandGraspClasses again to take them.
Plan3dProblem defaultPlan3dProblem(std::shared_ptr<const Workcell> cell);
/// One grasp class each for one and for two working manipulators (of all of them), every grasp
/// location and IK branch.
std::vector<GraspClass> defaultGraspClasses(const Workcell& cell);
/// problem.classes expanded into problem.grasps (kinds by problem.payload; the assignments
/// written explicitly are kept) and the sliding neighbours found. Throws planner::Error naming
/// the class that cannot be expanded (e.g. "grasp class 0 ('1 arm'): ...").
void expandGraspClasses(Plan3dProblem& problem);
/// Expands grasp class i of `problem` into its grasp set (as expandGraspClasses does for all).
void expandGraspClass(Plan3dProblem& problem, std::size_t i);
/// The most assignments one class may make.
inline constexpr std::size_t kMaxAssignments = 200000;

/// Reads the `plan3d:` section of a scene over its workcell (every problem, located; throws
/// planner::Error listing them). It starts from defaultPlan3dProblem and changes what the
/// section says; without classes or assignments it keeps the default classes.
Plan3dProblem loadPlan3dProblem(const SceneDocument& doc, std::shared_ptr<const Workcell> cell);
Plan3dProblem loadPlan3dProblem(const std::string& scene_path);

/// The assignment of the grasp set that holds the object in `state` (a held start or goal): its
/// working manipulators and grasp locations exactly the state's grasps, each manipulator's IK
/// branch one whose solution is the state's joints (else the assignment's with those grasps
/// whose branches come first); -1 when the state holds nothing or no assignment has its grasps.
int heldAssignment(const Plan3dProblem& problem, const TaskState& state);
/// "person.right at right_side_2, person.left at left_side_2": a state's grasps, for messages.
std::string describeGrasps(const TaskState& state);

/// Sliding neighbours (definition 4.7, as docs/plan3d.md reads it): two motion assignments of
/// the same manipulators with two or more working that differ in one manipulator's grasp
/// location only (same branch), the two locations within `sliding.distance` and `sliding.angle`,
/// and the others able to hold the object still while that hand slides (the payload rule:
/// static), so the slide needs no net torque from the sliding hand.
std::vector<std::vector<int>> slidingNeighbours(const Plan3dProblem& problem);

/// The default workspace: the box around the arms' reaches, above the floor (z >= 0).
Eigen::AlignedBox3d reachBox(const std::vector<ArmReach>& reaches);
/// The default control points: the object's bounding-box centre and the ends of its two
/// longest half-axes.
std::vector<Eigen::Vector3d> defaultControlPoints(const MovableObject& object);

}  // namespace planner::plan3d
