#pragma once
// Collision checking over FCL for a workcell: arms (one body per link), one movable object and
// static obstacles.
//
// CollisionWorld holds the geometry and the allowed pairs; it is built once and then shared,
// read-only, between threads. Each thread queries through its own CollisionContext, which owns
// the FCL objects and broadphase (they keep per-query transforms).

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/system_config.hpp"
#include "planner/model/kinematic_model.hpp"

namespace planner {

enum class BodyKind { ArmLink, Object, Obstacle };

struct CollisionBody {
  std::string name;  ///< "arm/link", the object's name, or the obstacle's name
  BodyKind kind = BodyKind::Obstacle;
  int arm = -1;   ///< for ArmLink: arm index
  int link = -1;  ///< for ArmLink: link index in that arm's model
  std::vector<PlacedShape> shapes;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< obstacles only: fixed pose
  bool fixed = false;  ///< never moves (obstacles, arm root links): fixed-fixed pairs are skipped
};

struct CollisionArm {
  std::string name;
  KinematicModelPtr model;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< the arm's base in the world
  std::vector<int> link_body;  ///< body index of every link (-1: the link has no collision shape)
};

/// A pair of bodies, first < second.
using BodyPair = std::pair<int, int>;

namespace detail {
struct FclGeometry;
}

class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Adds an arm; links with collision shapes become bodies named "name/link".
  int addArm(const std::string& name, KinematicModelPtr model, const Eigen::Isometry3d& X_WB);
  /// Adds the movable object (at most one); its pose comes from SystemConfig::object.
  int addObject(const std::string& name, std::vector<PlacedShape> shapes);
  int addObstacle(const std::string& name, std::vector<PlacedShape> shapes, const Eigen::Isometry3d& X_WO);

  /// Pairs never checked. Adjacent links of an arm are allowed when the arm is added.
  void allow(int a, int b);
  void forbid(int a, int b);
  bool allowed(int a, int b) const;
  /// Also allows the pairs of one arm's links that collide in every one of `samples` random
  /// configurations (seeded): parts that always overlap by design, such as a wrist's
  /// housings. Returns the pairs it added. Worlds of the same arms (the same models, in the same
  /// order) share what the sampling found while the models live.
  std::vector<BodyPair> allowAlwaysColliding(int samples = 300, std::uint64_t seed = 1);

  int numBodies() const { return static_cast<int>(bodies_.size()); }
  const CollisionBody& body(int index) const { return bodies_.at(static_cast<std::size_t>(index)); }
  std::optional<int> findBody(const std::string& name) const;
  int numArms() const { return static_cast<int>(arms_.size()); }
  const CollisionArm& arm(int index) const { return arms_.at(static_cast<std::size_t>(index)); }
  int objectBody() const { return object_body_; }
  std::vector<BodyPair> allowedPairs() const;
  std::size_t triangleCount() const;

  const detail::FclGeometry& geometry() const { return *geometry_; }

 private:
  std::vector<std::array<int, 3>> sampleAlwaysColliding(int samples, std::uint64_t seed);
  int addBody(CollisionBody body);
  std::vector<CollisionBody> bodies_;
  std::vector<CollisionArm> arms_;
  std::vector<std::vector<bool>> allowed_;
  int object_body_ = -1;
  std::unique_ptr<detail::FclGeometry> geometry_;
};
using CollisionWorldPtr = std::shared_ptr<const CollisionWorld>;

/// Contacts allowed for one query on top of the world's list: the grasping hand against the
/// object, the object against the table it rests on.
using ContactAllowance = std::vector<BodyPair>;

struct CollisionReport {
  bool collision = false;
  std::vector<BodyPair> pairs;  ///< the first pair, or every pair when asked for all
  /// "left/link_3 hits table; ..." or "no collision".
  std::string describe(const CollisionWorld& world) const;
};

struct SegmentReport {
  bool collision = false;
  double t = 1.0;      ///< a colliding sample (0..1); found coarse-to-fine, not always the first
  int samples = 0;     ///< configurations checked
  CollisionReport at;  ///< what collides there
};

struct DistanceReport {
  double distance = 0.0;  ///< smallest distance between checked pairs (<= 0 when colliding), m
  BodyPair pair{-1, -1};
  Eigen::Vector3d p_a = Eigen::Vector3d::Zero();  ///< nearest points in the world
  Eigen::Vector3d p_b = Eigen::Vector3d::Zero();
};

class CollisionContext {
 public:
  explicit CollisionContext(CollisionWorldPtr world);
  ~CollisionContext();
  CollisionContext(const CollisionContext&) = delete;
  CollisionContext& operator=(const CollisionContext&) = delete;

  /// Places every body for q (one joint vector per arm, dims as the arms' models).
  void setConfiguration(const SystemConfig& q);
  /// Checks one configuration; `all_pairs` collects every colliding pair instead of the first.
  CollisionReport check(const SystemConfig& q, const ContactAllowance& extra = {}, bool all_pairs = false);
  /// Checks the straight segment a -> b (interpolate()) with steps no larger than `resolution`
  /// (rad, m; see maxStep), end points included, coarse-to-fine so that a collision is found early.
  SegmentReport checkSegment(const SystemConfig& a, const SystemConfig& b, double resolution,
                             const ContactAllowance& extra = {});
  /// The smallest distance between bodies that are checked against each other.
  DistanceReport distance(const SystemConfig& q, const ContactAllowance& extra = {});
  /// Pose of every body after setConfiguration.
  const std::vector<Eigen::Isometry3d>& bodyPoses() const { return body_poses_; }
  const CollisionWorld& world() const { return *world_; }

 private:
  struct Impl;
  CollisionWorldPtr world_;
  std::vector<Eigen::Isometry3d> body_poses_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planner
