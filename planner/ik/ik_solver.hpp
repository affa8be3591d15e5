#pragma once
// Inverse kinematics: the pose of a named end-effector frame -> joint positions.
//
// Thread safety: solve() and track() are const and keep no state, so one solver may be used
// from several threads at once.

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/result.hpp"
#include "planner/ik/body_posture.hpp"
#include "planner/model/geometry.hpp"
#include "planner/model/kinematic_model.hpp"

namespace planner {

enum class IkStatus {
  Success,        ///< q reaches the target
  OutOfReach,     ///< no configuration of this branch reaches the target
  JointLimit,     ///< the branch's solution exists but violates a joint limit (q is still filled)
  Orientation,    ///< the position is reachable within the limits, the orientation is not
  Singular,       ///< the target sits on a singularity where this branch is undefined
  NoConvergence,  ///< the numeric solver stopped short of the tolerance
};
const char* toString(IkStatus status);

/// An IK answer on the one result pattern (core/result.hpp): status, reason, and the solution.
struct IkResult : Outcome<IkStatus> {
  IkResult() { status = IkStatus::NoConvergence; }
  Eigen::VectorXd q;      ///< dim model.nq(); filled for Success and JointLimit
  double residual = 0.0;  ///< |position error| + |orientation error| (m + rad) at q
};

/// Where a hand's parts are in its frame (the IK's target frame), for generating grasps from an
/// object's shapes (planner/grasp/grasp_generation.hpp).
struct HandLayout {
  Eigen::Vector3d thumb = Eigen::Vector3d::UnitY();  ///< unit: the way the thumb lies from the palm's centre
  /// Where the tips of the thumb and the index finger meet in the closed "pinch" shape, and where
  /// the thumb tip meets the index's side in "two-finger".
  Eigen::Vector3d pinch = Eigen::Vector3d::Zero(), two_finger = Eigen::Vector3d::Zero();
  /// Unit: the way the thumb closes on the index there (from the thumb tip towards the index's),
  /// the hand half closed.
  Eigen::Vector3d pinch_axis = Eigen::Vector3d::UnitY(), two_finger_axis = Eigen::Vector3d::UnitY();
};

class IkSolver {
 public:
  /// `frame` is a link of `model` (URDF tool frames are links behind fixed joints).
  IkSolver(KinematicModelPtr model, const std::string& frame);
  virtual ~IkSolver() = default;
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;

  /// Number of solution branches (closed form: the distinct solutions; numeric: seeds).
  virtual int numBranches() const = 0;

  /// Solves for the pose X_BT of the end-effector frame T in the model's root frame B.
  /// Joints that do not move T keep the values of `rest` (dim nq; empty: zeros).
  virtual IkResult solve(const Eigen::Isometry3d& X_BT, int branch, const Eigen::VectorXd& rest = {}) const = 0;

  /// The solution that continues q_prev: the planners call this along a path so that the arm
  /// changes continuously. The default tries every branch and returns the nearest valid one
  /// (revolute angles shifted by 2*pi where the limits allow, to stay close to q_prev).
  virtual IkResult track(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q_prev) const;

  /// Re-solves a path of configurations (consecutive ones close, as track() makes them) for the
  /// same frame poses, choosing the solver's redundancy (a human arm's elbow swivel) so that the
  /// joints move as smoothly as it can; the first and last configurations stay as they are.
  /// Returns whether it changed the path. The default has no redundancy to choose (every solution
  /// of a six-joint arm is one of its discrete branches) and returns false.
  virtual bool smoothRedundancy(std::vector<Eigen::VectorXd>& path) const {
    (void)path;
    return false;
  }

  /// Re-solves the path of a frame that carries nothing (consecutive configurations close, the
  /// ends kept) so that it turns steadily from the one end's orientation to the other's: a human
  /// arm's wrist joints going one way each, the frame's positions kept. Returns whether it changed
  /// the path. The default has no wrist to choose for (a six-joint arm's orientation fixes its
  /// joints along a path) and returns false.
  virtual bool steadyTurns(std::vector<Eigen::VectorXd>& path) const {
    (void)path;
    return false;
  }

  /// Re-solves the path of a frame whose orientation is free between the path's ends (a hand that
  /// carries nothing, or that alone carries what may turn; consecutive configurations close, the
  /// ends and the configurations `kept` marks kept) so that none of the solver's joints turns
  /// back more than once (jointReversals): the frame's positions kept (a human arm: every joint
  /// one way, or out and back once). Returns whether it changed the path: false when no joint
  /// turns back more than once already or it finds no such path. The default has no freedom to
  /// spend on it and returns false.
  virtual bool steadyJoints(std::vector<Eigen::VectorXd>& path, const std::vector<bool>& kept) const {
    (void)path, (void)kept;
    return false;
  }

  /// Other solutions for the same frame pose that the solver's redundancy allows, beside `q` (a
  /// solution for X_BT, every other joint as it is there): a human arm's elbow moved round its
  /// swivel circle, nearest first. The planners try them where q collides, so that an elbow
  /// clears what the arm's own rule would put it through. The default has none (a six-joint
  /// arm's other solutions are its branches).
  virtual std::vector<Eigen::VectorXd> alternatives(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q) const {
    (void)X_BT, (void)q;
    return {};
  }

  /// Where the frame reaches without effort from configuration q: a centre in the model's root
  /// frame and a radius (a person's shoulder and the arm's length with the hand; the object's
  /// potential makes the way outside it dearer). Nothing (the default) where the whole
  /// workspace is as easy (a robot).
  virtual std::optional<std::pair<Eigen::Vector3d, double>> easyReach(const Eigen::VectorXd& q) const {
    (void)q;
    return std::nullopt;
  }

  /// The frame's hand closed all the way in the shape a grasp location's `hand` names ("power",
  /// "pinch", "two-finger", "flat-palm"): q with its finger joints so set, the rest as they are.
  /// Where a finger meets the object first is the caller's to find (hand_closing.hpp). Nothing
  /// when the frame has no fingers to close (the default: a robot's tool, whose gripper the
  /// model does not move) or `hand` is empty; throws planner::Error for a shape it does not know.
  virtual std::optional<Eigen::VectorXd> closedHand(const Eigen::VectorXd& q, const std::string& hand) const {
    (void)q, (void)hand;
    return std::nullopt;
  }

  /// The layout of the frame's hand; nothing when it has no fingers (the default: a robot's
  /// tool).
  virtual std::optional<HandLayout> handLayout() const { return std::nullopt; }

  /// A short name of the method ("planar3", "scara", "spherical-wrist", "ur", "numeric").
  virtual std::string method() const = 0;

  /// The q indices this solver moves, ascending (every other joint keeps its `rest` value). The
  /// default: the movable joints between the model's root and the frame.
  virtual std::vector<int> movedJoints() const;

  /// The joints that follow the object when this solver's frame works on it (a person's chair,
  /// trunk and head: body_posture.hpp), or null (the default: they stay where they are).
  virtual BodyPosturePtr bodyPosture() const { return nullptr; }

  const KinematicModel& model() const { return *model_; }
  const KinematicModelPtr& modelPtr() const { return model_; }
  int frame() const { return frame_; }
  const std::string& frameName() const { return model_->link(frame_).name; }

 protected:
  /// Finishes a raw solution: puts revolute angles into the limits by multiples of 2*pi
  /// (nearest to `near` when given), sets status JointLimit if that fails, and the residual.
  IkResult finish(Eigen::VectorXd q, const Eigen::Isometry3d& X_BT, const Eigen::VectorXd* near = nullptr) const;
  /// Pose error between the frame at q and the target: |dp| + |dtheta|.
  double poseError(const Eigen::VectorXd& q, const Eigen::Isometry3d& X_BT) const;

  KinematicModelPtr model_;
  int frame_;
};
using IkSolverPtr = std::shared_ptr<const IkSolver>;

/// Chooses the solver for a model by name: "planar3", "scara", "spherical-wrist" (PUMA 560 and
/// other arms with three intersecting wrist axes), "ur" (three parallel middle axes: Universal
/// Robots and their kin) or "numeric"; "auto" picks the closed form
/// whose structure the chain matches, else numeric. Throws planner::Error for unknown names or a
/// chain that does not fit the asked closed form.
IkSolverPtr makeIkSolver(const std::string& kind, KinematicModelPtr model, const std::string& frame);
/// The names makeIkSolver knows, in the order its messages list them.
const std::vector<std::string>& ikSolverKinds();
/// "a, b, c or d" for messages that list the kinds (with `extra` appended, e.g. "humanik").
std::string listOfIkSolverKinds(const std::vector<std::string>& extra = {});

/// Makes an IK solver from a scene file's `ik:` name. Libraries that add solvers (humanik)
/// provide one that knows their names and defers to makeIkSolver for the rest.
using IkFactory =
    std::function<IkSolverPtr(const std::string& kind, KinematicModelPtr model, const std::string& frame)>;

/// Wraps an angle into (-pi, pi].
double wrapAngle(double angle);

}  // namespace planner
