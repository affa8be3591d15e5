#pragma once
// A workcell (thesis section 2.1): arms, each offering one or more manipulators (an end-effector
// frame with its IK), one movable object with grasp locations and stable placements, static
// obstacles, and the initial and goal system configurations. Loaded from the YAML scene format
// of docs/formats.md.

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/collision/collision_world.hpp"
#include "planner/core/diagnostic.hpp"
#include "planner/core/system_config.hpp"
#include "planner/ik/ik_solver.hpp"
#include "planner/model/kinematic_model.hpp"
#include "planner/scene/symmetry.hpp"

namespace planner {

/// What an arm's head looks at while one of its hands works on the object (a person's neck;
/// docs/formats.md, arms `look_at`): the object itself, a fixed point of the world, or a point on
/// the object (a frame of it: the mug's handle).
struct Gaze {
  enum class Kind { kObject, kWorld, kOnObject };
  Kind kind = Kind::kObject;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< world (kWorld) or object frame (kOnObject)
  std::string name;                                 ///< as the scene wrote it ("" for the object)
  /// The point looked at (world) with the object at X_WO.
  Eigen::Vector3d target(const Eigen::Isometry3d& X_WO) const;
};

struct WorkcellArm {
  std::string name;
  KinematicModelPtr model;
  std::string urdf_path;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< the arm's base in the world
  /// The first manipulator's frame, link and IK, for tools that use one end effector per arm
  /// (the 2D planner, reach studies, timing).
  std::string end_effector;
  int end_effector_link = -1;
  IkSolverPtr ik;
  Eigen::VectorXd home;            ///< the non-obstructive configuration q_home (thesis 4.1)
  std::vector<int> manipulators;   ///< indices into Workcell::manipulators, in the scene's order
  /// Joints that follow the object while one of the arm's manipulators works on it (a person's
  /// chair, trunk and head), from the first of its manipulators' IK that offers them; null: none.
  BodyPosturePtr posture;
  Gaze gaze;  ///< where the posture's head looks
  /// q with the posture joints set for the object at X_WO, the head looking at `gaze` (q itself
  /// without a posture).
  Eigen::VectorXd posed(Eigen::VectorXd q, const Eigen::Isometry3d& X_WO) const;
};

/// A manipulator (thesis 4.1): a frame of an arm that grasps, the IK that places it and the
/// joints that IK moves (a robot's tool; one of a person's two palms). An arm written with one
/// `end_effector` offers one manipulator named after the arm; `end_effectors:` offers several,
/// named "arm.end_effector". Two manipulators of one arm move disjoint joints; the joints none
/// of them moves stay where the arm's configuration has them (home, unless a state says).
struct Manipulator {
  std::string name;
  int arm = -1;
  std::string frame;
  int link = -1;
  IkSolverPtr ik;
  std::vector<int> joints;  ///< q indices of the arm's model that `ik` moves, ascending
};

/// Copies the entries `joints` of `from` into `into` (both an arm's configuration).
void copyJoints(const std::vector<int>& joints, const Eigen::VectorXd& from, Eigen::VectorXd& into);

/// A grasp location: the pose X_OG of the end-effector frame G in the object frame O.
struct GraspLocation {
  std::string name;
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  /// How a hand with fingers shapes itself here: "power", "pinch", "two-finger", "flat-palm",
  /// or "" (no fingers to close: a gripper, or not said). Renderers close a figure's fingers
  /// onto the object in this way (docs/humanik.md).
  std::string hand;
  /// The manipulator a generated grasp was made for (its hand's own side and fingers:
  /// planner/grasp/grasp_generation.hpp); "" for one written in a scene or prop (any may take it).
  std::string manipulator;
};

/// The hand shapes a grasp location may name.
const std::vector<std::string>& handShapes();

/// A stable placement: an orientation of the object in which it rests on a horizontal surface.
struct Placement {
  std::string name;
  Eigen::Matrix3d R_WO = Eigen::Matrix3d::Identity();
};

/// An object mounted on an obstacle (a wheel on its axle): it turns only about `axis` (its own
/// frame's, through its origin) and stays where it is without any arm holding it: the thesis's
/// static grasp assignment with no arms (section 4.6.1).
struct Mount {
  std::string on;                                     ///< the obstacle it is mounted on ("": not mounted)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();    ///< unit, in the object frame
  bool mounted() const { return !on.empty(); }
  /// The signed turn about the axis that takes pose a to pose b, when b is a so turned about its
  /// own origin (within `tolerance` m and rad); nothing otherwise.
  std::optional<double> turnBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                    double tolerance = 1e-6) const;
};

struct MovableObject {
  std::string name;
  Mount mount;
  std::vector<PlacedShape> shapes;
  double mass = 0.0;                               ///< kg
  Eigen::Vector3d p_OC = Eigen::Vector3d::Zero();  ///< centre of mass in the object frame
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();   ///< inertia about it, object axes
  bool inertia_from_bounds = false;                ///< I_C was computed, not given
  std::vector<GraspLocation> grasps;
  std::vector<Placement> placements;
  /// Named frames in the object frame (a mug's handle, the glasses' bridge): places a task
  /// script can name (docs/formats.md, "Props").
  std::map<std::string, Eigen::Isometry3d> frames;
  /// The turns that leave it looking the same (docs/formats.md, "Symmetry"): a resting goal is
  /// reached in any pose that looks like it.
  Symmetry symmetry;
  int findGrasp(const std::string& name) const;
};

struct Obstacle {
  std::string name;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<PlacedShape> shapes;
};

/// A horizontal surface objects may be put down on (a `supports:` obstacle's box top face).
struct SupportSurface {
  int obstacle = -1;
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  ///< the face's centre, z up
  Eigen::Vector2d half = Eigen::Vector2d::Zero();           ///< half extents along the face frame's x, y
};

/// An object that moves with a link of an arm while other objects move (docs/plan3d.md, "Objects
/// riding along"): worn (glasses on the face) or held by a hand (a cup the left hand keeps). Its
/// pose is the link's times X_LO in every configuration; it is checked for collisions as a part
/// of that link.
struct Ride {
  int arm = -1;
  int link = -1;  ///< the link it moves with: the wearer's link under the worn frame, or the hand's
  Eigen::Isometry3d X_LO = Eigen::Isometry3d::Identity();
  int manipulator = -1;  ///< the hand that holds it; -1 when worn
  std::string grasp;     ///< the grasp location it is held at ("" when worn)
  bool sameAttachment(const Ride& o) const;
};

/// Where a movable object rests: its pose and the obstacle under it ("" when none is named); or,
/// with `ride`, the link it rides on (X_WO then its pose in the state the rest was read in).
struct ObjectRest {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::string on;
  std::optional<Ride> ride;
};

/// A movable object of a scene with several (`objects:`) other than the one a task moves: where
/// it rests at the start and at the goal. While another object moves it is an obstacle where it
/// rests (object_tasks.hpp).
struct OtherObject {
  MovableObject object;
  ObjectRest initial, goal;
};

/// An object worn by a figure (glasses on a face): its pose is fixed to a frame of an arm's model
/// in the state's configuration, and it rests on that frame's link.
struct Worn {
  int arm = -1;
  std::string frame;                                     ///< the link named in the scene (nose_bridge)
  int link = -1;                                         ///< its index
  Eigen::Isometry3d X_FO = Eigen::Isometry3d::Identity();  ///< the object in that frame
  int body_link = -1;  ///< the link it rests on: the frame's nearest link with collision shapes
  /// The last straight stretch of the object's way onto the wearer, as the offset of where it
  /// starts from the worn pose, in the frame's axes (m; glasses: in front and above the face).
  Eigen::Vector3d approach = Eigen::Vector3d::Zero();
};

/// An area of a support's top face the object's origin may end anywhere in (a goal region).
struct GoalArea {
  std::string place;                                     ///< the named place it comes from
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();  ///< its centre on the face, z up
  Eigen::Vector2d half = Eigen::Vector2d::Zero();          ///< half extents along X_WA's x and y
  /// The point of the area (on its face) nearest p's projection onto it.
  Eigen::Vector3d clamp(const Eigen::Vector3d& p) const;
  /// The move along the face that takes the area's point nearest `from` to its point nearest
  /// `to` (both clamped): what a goal pose there shifts by, keeping its height.
  Eigen::Vector3d along(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const { return clamp(to) - clamp(from); }
};

/// The initial or goal state of the task.
struct TaskState {
  SystemConfig config;
  std::map<std::string, std::string> grasps;  ///< manipulator name -> grasp location holding the object
  /// What the object rests on ("" if held or free): an obstacle, or for a worn object the
  /// collision body "ARM/LINK" of the figure's link it rests on.
  std::string resting_on;
  std::optional<Worn> worn;  ///< set when the object is worn (then resting_on is the arm's body)
  /// A mounted object's goal: how far it turns from its initial pose about its axis (rad, signed,
  /// may exceed a turn); NaN when the goal pose alone says (the shortest turn to it).
  double turned = std::numeric_limits<double>::quiet_NaN();
  /// A resting goal's look-alikes when its yaw is free (`yaw: free`): the object's symmetry with
  /// any turn about the vertical through its centre of mass (set by Workcell::freeGoalYaw);
  /// unset, the object's own symmetry.
  std::optional<Symmetry> free_yaw;
  /// A resting goal anywhere within an area (`goal: {place: table.left}`): the object's origin
  /// may be anywhere in it, config.object being the pose at its centre (GoalArea, places.hpp).
  std::optional<GoalArea> area;
};

/// `object`'s symmetry with any turn about the vertical through its centre of mass, at X_WO: the
/// look-alikes of a goal whose yaw is free (TaskState::free_yaw).
Symmetry freeYawSymmetry(const MovableObject& object, const Eigen::Isometry3d& X_WO);

/// A named place (planner/scene/places.hpp, docs/formats.md "Places"): an area of an obstacle's
/// top face, or a frame of an arm.
struct NamedPlace {
  enum class Kind { kArea, kFrame };
  std::string name;
  Kind kind = Kind::kArea;
  /// An area: the obstacle whose top face it lies on, its centre on that face (world, z up, x
  /// and y along its sides) and its half extents along them.
  int obstacle = -1;
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  std::optional<double> yaw;            ///< what is put there turns to this yaw (world, rad); free when unset
  std::vector<std::string> placements;  ///< the object's placements allowed there (empty: every one)
  /// A frame: the arm, its link and the frame's pose in the link.
  int arm = -1, link = -1;
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
};

struct Workcell {
  std::string name;
  std::string source;  ///< the scene file
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  std::vector<WorkcellArm> arms;
  std::vector<Manipulator> manipulators;  ///< every arm's, arm by arm
  MovableObject object;  ///< the object the task moves (a scene's `object`, or the first of its `objects`)
  /// A scene's other movable objects (`objects:` after the first), empty for one object. A
  /// workcell of one task (taskCell) has none: they are obstacles there.
  std::vector<OtherObject> others;
  std::vector<Obstacle> obstacles;
  std::vector<SupportSurface> supports;  ///< where the object may be put down (`supports:`)
  /// The places the scene declares (`places:`; planner/scene/places.hpp adds the ones every
  /// obstacle top and arm link has).
  std::vector<NamedPlace> places;
  TaskState initial;
  TaskState goal;
  /// Objects that ride on the arms' links (attachRider): their shapes are the links' already.
  struct Rider {
    std::string object;
    Ride ride;
  };
  std::vector<Rider> riders;

  int findArm(const std::string& name) const;
  int findManipulator(const std::string& name) const;
  /// For messages: "arm 'left'" (an arm's one manipulator) or "end effector 'person.right_palm'".
  std::string describeManipulator(const std::string& name) const;
  const Manipulator& manipulator(int index) const { return manipulators.at(static_cast<std::size_t>(index)); }
  const WorkcellArm& armOf(int manipulator_index) const {
    return arms.at(static_cast<std::size_t>(manipulator(manipulator_index).arm));
  }
  int findObstacle(const std::string& name) const;
  /// Where the object's own search must bring it: the goal pose, or for a worn goal the start of
  /// its approach (the rest of the way is the straight approach).
  Eigen::Isometry3d searchGoal() const;
  /// Whether the goal rests on a support: not worn, held or mounted (what a free yaw, a symmetry
  /// or a goal area may loosen).
  bool goalRests() const;
  /// The symmetry the goal is reached up to: the object's when its goal rests on a support
  /// (goalRests), else none.
  const Symmetry& goalSymmetry() const;
  /// Makes the resting goal's yaw free (sets goal.free_yaw); call again after changing the goal's
  /// orientation or the object.
  void freeGoalYaw();
  /// The goal pose nearest X_WO: the look-alike of the goal pose nearest it (goalSymmetry;
  /// which discrete element in `element`) and, for a goal area (TaskState::area), moved along
  /// the area's face so that the object's origin is X_WO's clamped into the area. The search's
  /// goal test and the validator use it; `reference` stands for the goal pose (the search's
  /// own goal, searchGoal()).
  Eigen::Isometry3d nearestGoal(const Eigen::Isometry3d& X_WO, std::size_t* element = nullptr) const {
    return nearestGoal(goal.config.object, X_WO, element);
  }
  Eigen::Isometry3d nearestGoal(const Eigen::Isometry3d& reference, const Eigen::Isometry3d& X_WO,
                                std::size_t* element) const;
  /// Whether the object at X_WO is at its goal pose (nearestGoal) to `tolerance`.
  bool atGoalPose(const Eigen::Isometry3d& X_WO, double tolerance) const;
  /// Movable objects, 0 the one the task moves and k > 0 others[k - 1]: their count, the k-th,
  /// its index by name (-1 when none is so named).
  int objectCount() const { return 1 + static_cast<int>(others.size()); }
  const MovableObject& movable(int k) const { return k == 0 ? object : others.at(static_cast<std::size_t>(k - 1)).object; }
  int findObject(const std::string& name) const;
  /// The obstacle the object rests on at X_WO by the scene's own states: its mount (wherever it
  /// has turned to), or the support of the initial or goal state when the object is there (to
  /// `tolerance` m and rad); its index, or -1.
  int stateSupport(const Eigen::Isometry3d& X_WO, double tolerance) const;
  /// The body the object rests on at X_WO by the scene's own states, by name: an obstacle's (as
  /// stateSupport) or a worn object's link ("person/head"); "" when none.
  std::string stateRestBody(const Eigen::Isometry3d& X_WO, double tolerance) const;
  /// The support surface the object rests on at X_WO, or -1: its orientation one of its
  /// placements turned about the vertical (to `angle` rad), its lowest point on the surface (to
  /// `height` m), its centre of mass above the face.
  int restingSurface(const Eigen::Isometry3d& X_WO, double height = 1e-3, double angle = 1e-3) const {
    return restingSurface(object, X_WO, height, angle);
  }
  /// The same for any of the scene's movable objects (`objects:`).
  int restingSurface(const MovableObject& o, const Eigen::Isometry3d& X_WO, double height = 1e-3,
                     double angle = 1e-3) const;
  /// Whether the scene has a movable object (a scene may have none: motions with nothing held).
  bool hasObject() const { return !object.name.empty(); }
  /// Degrees of freedom of the composite C-space: every arm's plus the object's six (if any).
  int dof() const;
  /// The collision world of the cell (arms, object, obstacles; adjacency and always-colliding
  /// pairs allowed).
  std::shared_ptr<CollisionWorld> buildCollisionWorld() const;
  /// Contacts a state allows: the grasping arms' hands against the object, and the object on
  /// its support.
  ContactAllowance allowedContacts(const CollisionWorld& world, const TaskState& state) const;
  /// The pairs (object, hand link) of manipulator `m`: its frame's links up to the last movable
  /// joint and beyond (fingers), which may touch the object it grasps.
  ContactAllowance handContacts(const CollisionWorld& world, int m) const;
  /// X_BG: where manipulator `m` must put its frame, in its arm's base frame, to hold the object
  /// at X_WO with grasp location `grasp`.
  Eigen::Isometry3d graspTarget(int m, int grasp, const Eigen::Isometry3d& X_WO) const;
  /// The same for any frame X_OG on the object (a hand sliding between two grasp locations).
  Eigen::Isometry3d handTarget(int m, const Eigen::Isometry3d& X_WO, const Eigen::Isometry3d& X_OG) const;
  /// The other way round: X_WO, where the object is when manipulator `m`'s frame is at X_BG (its
  /// arm's base frame) holding it with grasp location `grasp`.
  Eigen::Isometry3d heldObject(int m, int grasp, const Eigen::Isometry3d& X_BG) const;
  /// Manipulator m's frame in the world with the arms at q.
  Eigen::Isometry3d framePose(int m, const SystemConfig& q) const;
  /// Where an object riding `ride` is (world) with the arms at q.
  Eigen::Isometry3d ridingPose(const Ride& ride, const SystemConfig& q) const;
};

/// `object` made a part of the arm's link it rides on (`ride`): its collision shapes and visuals
/// added to the link's in a copy of the arm's model, its mass merged into the link's (parallel
/// axes), recorded in `cell.riders`. A held object's hand may touch it (the hand's links are
/// allowed against the link it rides on in the collision world).
void attachRider(Workcell& cell, const MovableObject& object, const Ride& ride);

struct SceneCheck {
  std::vector<Diagnostic> problems;       ///< empty when the scene is sound
  std::vector<std::string> notes;         ///< what was checked, for the report
  std::shared_ptr<Workcell> workcell;     ///< null when the file could not be read into a workcell
  std::shared_ptr<CollisionWorld> world;  ///< the cell's collision world, when it got that far
  bool ok() const { return problems.empty() && workcell != nullptr; }
};

/// Reads a scene and checks it: every problem found (unknown URDF, missing mesh, unknown frame,
/// bad values, colliding initial or goal configuration, unreachable grasp), not just the first.
/// `ik` makes the arms' IK solvers from their `ik:` names (empty: makeIkSolver).
SceneCheck checkScene(const std::string& path, const IkFactory& ik = {});

/// Reads a scene; throws planner::Error listing every problem when it is not sound.
std::shared_ptr<Workcell> loadScene(const std::string& path, const IkFactory& ik = {});
/// The scene read and its object's grasps generated (where it lists none), but not checked: for
/// tools that show a scene no arm can plan in yet (`taskanim grasps`). Throws planner::Error with
/// the located problems of the reading.
std::shared_ptr<Workcell> readScene(const std::string& path, const IkFactory& ik = {});

}  // namespace planner
