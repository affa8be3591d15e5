#pragma once
// An object's symmetry (docs/formats.md, "Symmetry"): the turns that leave it looking the same,
// so that a goal is reached in any pose that looks like it. A finite group of rigid turns of
// the object frame (a square parcel: four quarter turns about its long axis), possibly with a
// continuous turn about one axis (a cylinder). The object-path potential, the search's goal
// test and the validator all ask `nearest` and `same` of the same Symmetry.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace planner {

/// One generator as a scene or prop writes it: `turns` equal turns about `axis` through
/// `through` (object frame), or a continuous turn (turns == 0).
struct SymmetryTurn {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d through = Eigen::Vector3d::Zero();
  int turns = 0;  ///< 2, 3, 4, ...; 0 = continuous
};

class Symmetry {
 public:
  /// No symmetry: the identity alone.
  Symmetry();
  /// The group the generators make (at most one continuous turn; the discrete elements closed
  /// under composition, at most kMaxElements), or the reason they make none.
  static std::optional<Symmetry> fromTurns(const std::vector<SymmetryTurn>& generators, std::string* why);
  static constexpr std::size_t kMaxElements = 48;

  /// The discrete elements X_OO' (identity first).
  const std::vector<Eigen::Isometry3d>& elements() const { return elements_; }
  bool continuous() const { return continuous_; }
  const Eigen::Vector3d& axis() const { return axis_; }
  const Eigen::Vector3d& through() const { return through_; }
  /// Only the identity.
  bool none() const { return elements_.size() == 1 && !continuous_; }

  /// The pose that looks like `goal` nearest X (rotation first, then translation), and which
  /// discrete element it is (`element`, when given).
  Eigen::Isometry3d nearest(const Eigen::Isometry3d& goal, const Eigen::Isometry3d& X,
                            std::size_t* element = nullptr) const;
  /// Poses that look like `goal`: each discrete element, and for a continuous turn `turns` equal
  /// steps of it (goal first).
  std::vector<Eigen::Isometry3d> lookAlikes(const Eigen::Isometry3d& goal, int turns = 12) const;
  /// Whether X looks like `goal` to `tolerance` (m and rad, as samePose).
  bool same(const Eigen::Isometry3d& goal, const Eigen::Isometry3d& X, double tolerance) const;
  /// The points (object frame) a potential can follow: for a continuous turn, the points
  /// projected onto its axis (two distinct ones at least, `extent` apart), else as given.
  std::vector<Eigen::Vector3d> followedPoints(const std::vector<Eigen::Vector3d>& points, double extent) const;
  /// A continuous turn by `angle` about the axis (identity when not continuous).
  Eigen::Isometry3d turn(double angle) const;
  /// The turns it was made from.
  const std::vector<SymmetryTurn>& generators() const { return generators_; }
  /// The group with one more turn (a goal whose yaw is free: any turn about the vertical). Where
  /// the two do not make a group (two continuous turns about different axes; too many poses),
  /// the extra turn alone.
  Symmetry with(const SymmetryTurn& extra) const;

 private:
  std::vector<SymmetryTurn> generators_;
  std::vector<Eigen::Isometry3d> elements_;
  bool continuous_ = false;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ(), through_ = Eigen::Vector3d::Zero();
};

/// In words: "none", "4 look-alike poses", "any turn about [0, 0, 1]" (with the discrete count).
std::string describeSymmetry(const Symmetry& s);

/// A turn of `angle` about `axis` through `through`.
Eigen::Isometry3d turnAbout(const Eigen::Vector3d& axis, const Eigen::Vector3d& through, double angle);

/// Why the symmetry does not map the box `bounds` (the object's shapes' bounds, object frame)
/// onto itself to `tolerance` m, or "": a cheap check that a written symmetry fits the shapes.
std::string symmetryMisfit(const Symmetry& s, const Eigen::AlignedBox3d& bounds, double tolerance);

}  // namespace planner
