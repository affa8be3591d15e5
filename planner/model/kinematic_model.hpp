#pragma once
// An immutable kinematic tree loaded from URDF: links (inertia, collision and visual shapes)
// joined by revolute, continuous, prismatic and fixed joints. Computations go through a
// separate KinematicData (see kinematics.hpp), so one model serves many threads.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/model/geometry.hpp"
#include "planner/model/package_path.hpp"

namespace planner {

enum class JointType { Revolute, Continuous, Prismatic, Fixed };
const char* toString(JointType type);

struct JointLimits {
  double lower = 0.0;     ///< rad or m; -inf for continuous joints
  double upper = 0.0;     ///< rad or m; +inf for continuous joints
  double velocity = 0.0;  ///< rad/s or m/s (0 when the URDF gives none)
  double effort = 0.0;    ///< N·m or N (0 when the URDF gives none)
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  /// Pose of the joint frame J in the parent link P at q = 0; the child link frame is J moved
  /// by the joint (URDF convention: child frame == joint frame).
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in J
  JointLimits limits;
  /// Index into q, -1 for fixed joints. A mimic joint shares its leader's index.
  int q_index = -1;
  /// Mimic joints (URDF <mimic>): the joint that drives this one (its final leader, through
  /// chains of mimics), -1 for a joint of its own. Its position is multiplier * q + offset.
  int mimic_of = -1;
  double multiplier = 1.0;
  double offset = 0.0;

  bool isMimic() const { return mimic_of >= 0; }
  /// The joint's position for the model's q (0 for fixed joints).
  double position(const Eigen::VectorXd& q) const {
    return q_index < 0 ? 0.0 : mimic_of < 0 ? q[q_index] : multiplier * q[q_index] + offset;
  }
  /// d(position)/dq[q_index]: 1, or the mimic multiplier.
  double rate() const { return mimic_of < 0 ? 1.0 : multiplier; }
};

struct Inertial {
  double mass = 0.0;                               ///< kg
  Eigen::Vector3d p_LC = Eigen::Vector3d::Zero();  ///< centre of mass C in link L
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();   ///< inertia about C, axes of L, kg·m²
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root
  int parent_link = -1;   ///< -1 for the root
  std::vector<int> child_joints;
  Inertial inertial;
  std::vector<PlacedShape> visuals;
  std::vector<PlacedShape> collisions;
};

class KinematicModel;
using KinematicModelPtr = std::shared_ptr<const KinematicModel>;

class KinematicModel {
 public:
  /// Loads a URDF file; mesh file names resolve relative to the file's folder, package://
  /// names on `packages` (package_path.hpp). Throws planner::Error naming the file and the
  /// element at fault. `visuals` false leaves the links' visual shapes out, their mesh files
  /// unread (what plans and checks need: the collision shapes; a renderer needs them).
  static KinematicModelPtr fromUrdfFile(const std::string& path,
                                        const PackagePath& packages = PackagePath::fromEnvironment(),
                                        bool visuals = true);
  /// Parses URDF text; `base_dir` resolves relative mesh names, `source` names it in errors.
  static KinematicModelPtr fromUrdfString(const std::string& xml, const std::string& base_dir,
                                          const std::string& source = "<string>",
                                          const PackagePath& packages = PackagePath::fromEnvironment(),
                                          bool visuals = true);

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  int nq() const { return static_cast<int>(q_joints_.size()); }
  int numLinks() const { return static_cast<int>(links_.size()); }
  int numJoints() const { return static_cast<int>(joints_.size()); }

  /// Links in depth-first order: link 0 is the root and every parent precedes its children.
  const Link& link(int index) const { return links_.at(static_cast<std::size_t>(index)); }
  /// Joints in the same order; joint j's child link comes after its parent link.
  const Joint& joint(int index) const { return joints_.at(static_cast<std::size_t>(index)); }
  /// The joint that moves q[q_index] (the leader, when mimic joints follow it).
  const Joint& jointOfQ(int q_index) const { return joints_.at(static_cast<std::size_t>(q_joints_.at(q_index))); }

  std::optional<int> findLink(const std::string& name) const;
  std::optional<int> findJoint(const std::string& name) const;
  /// Like findLink, but throws planner::Error listing the model's links when there is none.
  int linkIndex(const std::string& name) const;

  /// Joint limits as vectors (dim nq).
  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  Eigen::VectorXd velocityLimits() const;
  Eigen::VectorXd effortLimits() const;
  /// True if q (dim nq) is within the position limits, to `tolerance`.
  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 0.0) const;

  /// True if `ancestor` is `link` or lies on the path from the root to `link`.
  bool isAncestorOrSelf(int ancestor, int link) const;
  /// The link that `link` is welded to: up its fixed joints to the first link a joint moves
  /// (`link` itself when its own joint moves); 0, the root, for a link that never moves.
  int rigidBase(int link) const;
  /// q indices of the movable joints from the root to `link`, root first (each once: a mimic
  /// joint on the way adds its leader's index if the leader is not on the way itself).
  std::vector<int> chainTo(int link) const;
  /// True if a mimic joint lies between the root and `link`.
  bool chainHasMimic(int link) const;
  /// Indices of the joints that mimic joint `leader` (empty for most).
  std::vector<int> followersOf(int leader) const;
  /// Number of mimic joints.
  int numMimics() const;

  /// Sum of triangles over all collision (or visual) shapes.
  std::size_t triangleCount(bool visual) const;
  double totalMass() const;

  /// Builds a model from parts (used by the URDF loader and by tests). Validates the tree and
  /// gives mimic joints (mimic_of set to their leader) their leader's q index.
  KinematicModel(std::string name, std::string source, std::vector<Link> links, std::vector<Joint> joints);

 private:
  Eigen::VectorXd limitVector(double JointLimits::*field) const;

  std::string name_;
  std::string source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> q_joints_;
};

}  // namespace planner
