#pragma once
// The planar model of the 2D manipulation planner (thesis section 3.1): two SCARA-type arms seen
// from above, each reduced to its shoulder and elbow (the wrist turns the gripper with the
// object and the quill lifts it; neither changes the footprint), obstacles that are vertical
// cylinders of unbounded height, and an object that slides on its support in (x, y, theta) while
// the arms pass above it. Built from a workcell scene and its `plan2d:` section
// (docs/formats.md), so the same file renders and validates in 3D.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "planner/grasp/grasp_assignment.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::plan2d {

struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

/// Squared distance between segments [a0, a1] and [b0, b1].
double segmentDistance2(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                        const Eigen::Vector2d& b1);
/// Squared distance from point p to segment [a, b].
double pointSegmentDistance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// One arm in the plane. World angle of link 1 = base_angle + q_shoulder; of link 2 = that +
/// elbow_angle + q_elbow.
struct PlanarArm {
  std::string name;
  int arm = -1;  ///< index in the workcell
  Eigen::Vector2d shoulder = Eigen::Vector2d::Zero();
  double base_angle = 0.0, elbow_angle = 0.0;
  double l1 = 0.0, l2 = 0.0;               ///< shoulder-elbow and elbow-wrist lengths (m)
  double r1 = 0.0, r2 = 0.0;               ///< footprint radii of the two links (m)
  double wrist_radius = 0.0;               ///< footprint of the wrist and quill, at the upper arm's height (0: none)
  std::array<double, 2> lower{}, upper{};  ///< shoulder and elbow limits (rad)
  int q_shoulder = -1, q_elbow = -1, q_wrist = -1, q_quill = -1;  ///< indices in the arm's q (-1: none)
  double tool_yaw0 = 0.0;     ///< tool yaw in the world at q = 0, less the shoulder+elbow angles' share
  double tool_z0 = 0.0;       ///< tool height at q = 0
  double quill_rate = 0.0;    ///< d(tool z)/d(q_quill)
  double quill_raised = 0.0;  ///< quill value with the tool highest (transit)
  int nq = 0;

  Eigen::Vector2d elbow(double q1) const;
  Eigen::Vector2d wrist(double q1, double q2) const;
  /// The wrist when the elbow (at elbow(q1)) is already known.
  Eigen::Vector2d wrist(const Eigen::Vector2d& elbow, double q1, double q2) const;
  /// Shoulder and elbow angles that put the wrist at p, elbow sign +1 or -1 (the two IK
  /// branches: sin(q2) > 0 or < 0). False when p is out of reach.
  bool inverse(const Eigen::Vector2d& p, int elbow_sign, double& q1, double& q2,
               Eigen::Vector2d* elbow_point = nullptr) const;
  /// The two halves of inverse(): the elbow point for wrist p (false: out of reach), and the
  /// angles of the arm with its elbow at e and wrist at p.
  bool elbowFor(const Eigen::Vector2d& p, int elbow_sign, Eigen::Vector2d& e) const;
  void anglesFor(const Eigen::Vector2d& e, const Eigen::Vector2d& p, double& q1, double& q2) const;
  bool withinLimits(double q1, double q2) const;
  /// The wrist (at w) clear of the arm's own upper arm (shoulder to elbow e) by `grow`.
  bool wristClear(const Eigen::Vector2d& e, const Eigen::Vector2d& w, double grow) const;
  /// The largest displacement of any point of the two links' centre lines for a joint change.
  double displacement(double dq1, double dq2) const;
};

/// A footprint piece of the object in its own frame: a rectangle (half extents) or a disc.
struct ObjectPiece {
  bool disc = false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double angle = 0.0;
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

/// A place on the object where an arm can hold it (a scene grasp location).
struct GraspPoint {
  std::string name;
  int location = -1;                            ///< index in the object's grasp locations
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< in the object frame
  double yaw = 0.0;                             ///< the gripper's yaw relative to the object
  double z = 0.0;                               ///< height of the tool frame in the object frame
};

/// Definition 3.2 in the planners' common terms (grasp/grasp_assignment.hpp): both arms work,
/// manipulator a is PlanarScene::arms[a], the location is an index into PlanarScene::points and
/// branch 0 / 1 is the elbow bent + / -.
inline int elbowSign(const ManipulatorGrasp& g) {
  return g.branch == 0 ? 1 : -1;
}
/// The assignment with arm 0 at point pa (elbow sign ea) and arm 1 at pb (eb).
inline GraspAssignment planarGrasp(int pa, int ea, int pb, int eb) {
  return GraspAssignment{{{0, pa, ea > 0 ? 0 : 1}, {1, pb, eb > 0 ? 0 : 1}}};
}

/// An object configuration on the grid: workspace node (ix, iy) and rotation step ir.
struct ObjectCell {
  int ix = 0, iy = 0, ir = 0;
  bool operator==(const ObjectCell& o) const { return ix == o.ix && iy == o.iy && ir == o.ir; }
};

struct PlanarScene {
  std::shared_ptr<const Workcell> cell;
  std::array<PlanarArm, 2> arms;
  std::vector<Circle> obstacles;    ///< cylinders of unbounded height: arms and object
  std::vector<Circle> object_only;  ///< the arms' base columns: below the links, in the way of
                                    ///< the object and of the tools (wrist and quill)
  std::vector<Circle> low;          ///< low obstacles: the object's way only (all else passes above)
  std::vector<std::string> obstacle_names;
  std::vector<ObjectPiece> object;
  double object_radius = 0.0;  ///< largest distance of the footprint from the object origin
  double object_z = 0.0;       ///< height of the object frame (it stays on its support)
  std::vector<GraspPoint> points;
  std::vector<GraspAssignment> grasps;  ///< the grasp set G (definition 3.3)

  // Grids.
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< workspace node (0, 0)
  double spacing = 0.01;                             ///< between workspace nodes (m)
  int nx = 200, ny = 200, rotations = 128;
  int arm_steps = 128;
  Eigen::Vector2d control_point = Eigen::Vector2d::Zero();  ///< a, in the object frame
  double rotation_weight = 1.0;                             ///< rho of eq. A.1, per rotation step
  double margin = 0.0;         ///< clearance added to every arm check (m), from the arm grid step
  double object_margin = 0.0;  ///< clearance of object checks (m), from the object grid steps

  ObjectCell initial_object, goal_object;
  std::array<Eigen::VectorXd, 2> initial_arms, goal_arms;  ///< full joint vectors

  /// Sets the arm grid's steps per joint and the clearance that goes with them.
  void setArmSteps(int steps);

  double angleOf(int ir) const;
  Eigen::Vector2d positionOf(int ix, int iy) const;
  Eigen::Isometry3d objectPose(const ObjectCell& c) const;
  Eigen::Isometry3d objectPose(const Eigen::Vector3d& xytheta) const;
  /// Where arm `arm` holds grasp point `point` for an object at (x, y, theta).
  Eigen::Vector2d graspPosition(int point, const Eigen::Vector3d& xytheta) const;
  std::string describe(const GraspAssignment& g) const;
  std::string describe(const ObjectCell& c) const;

  /// The object's footprint at (x, y, theta) is clear of every obstacle by `grow`.
  bool objectFree(const Eigen::Vector3d& xytheta, double grow) const;
  /// Arm `arm` at (q1, q2) is within its limits and clear of the obstacles by `grow`.
  bool armFree(int arm, double q1, double q2, double grow) const;
  /// The tool of arm A (wrist and quill at W, reaching below the links) clear of the base columns.
  bool toolClear(const PlanarArm& A, const Eigen::Vector2d& W, double grow) const;
  /// armFree for an arm given by its elbow and wrist points (angles within the limits).
  bool linksFree(int arm, const Eigen::Vector2d& elbow, const Eigen::Vector2d& wrist, double grow) const;
  /// armsApart for arms given by their elbow and wrist points.
  bool linksApart(const Eigen::Vector2d& elbow_a, const Eigen::Vector2d& wrist_a, const Eigen::Vector2d& elbow_b,
                  const Eigen::Vector2d& wrist_b, double grow) const;
  /// Both arms within their limits, clear of the obstacles and of each other by `grow`.
  bool systemFree(const Eigen::Vector4d& q, double grow) const;

  /// Full joint vectors of both arms for planar angles q = (qA1, qA2, qB1, qB2): the wrists turn
  /// the tools to `tool_yaw` (world) and the quills are at `quill`.
  std::array<Eigen::VectorXd, 2> jointVectors(const Eigen::Vector4d& q, const std::array<double, 2>& wrist,
                                              const std::array<double, 2>& quill) const;
  Eigen::Vector4d planarAngles(const std::array<Eigen::VectorXd, 2>& arms) const;
};

/// Builds the planar model of a scene with a `plan2d:` section. Throws planner::Error listing
/// every problem as FILE:LINE:COL: error: ... (not planar, unknown grasp, off-grid start, ...).
PlanarScene loadPlanarScene(const std::string& path);
/// The same from a scene document read once (the workcell is read and checked from it first).
PlanarScene loadPlanarScene(const SceneDocument& doc);

/// Heading of a rotation about z (the angle of its x axis in the x-y plane).
inline double yawOf(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

}  // namespace planner::plan2d
