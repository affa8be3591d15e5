#pragma once
// The swivel chair (Koga 1994, section 4.6.3): its angle follows the object so that the object
// stays in front of the seated person, where the arms' workspace is best (McCormick 1982). The
// planner calls chairAngle for every object configuration, so the chair is part of every system
// configuration without being searched over.

#include <Eigen/Geometry>
#include <string>

#include "planner/model/kinematic_model.hpp"

namespace humanik {

class SwivelChair {
 public:
  /// `joint` is the chair's revolute joint in `model` (the generated figures: chair_swivel);
  /// the person faces +x of the joint's frame at zero. `azimuth` is where the object should be
  /// seen (rad, 0 = straight ahead, positive to the person's left).
  SwivelChair(planner::KinematicModelPtr model, const std::string& joint = "chair_swivel", double azimuth = 0.0);

  /// The chair angle that puts a point (in the model's root frame) at the preferred azimuth,
  /// the whole turn nearest `previous`, clamped to the joint's limits. A point on the swivel
  /// axis keeps `previous`.
  double angleFor(const Eigen::Vector3d& p_B, double previous = 0.0) const;
  /// Sets the chair joint of a full configuration for an object at p_B.
  void apply(Eigen::VectorXd& q, const Eigen::Vector3d& p_B) const;

  int qIndex() const { return q_index_; }
  double azimuth() const { return azimuth_; }

 private:
  planner::KinematicModelPtr model_;
  int q_index_ = -1;
  Eigen::Isometry3d X_BJ_ = Eigen::Isometry3d::Identity();  // the joint frame at zero
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();
  double lower_ = 0.0, upper_ = 0.0, azimuth_ = 0.0;
};

}  // namespace humanik
