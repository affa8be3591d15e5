#pragma once
// A workcell as something to draw: every visual of every arm link, the movable object and the
// obstacles, uploaded to a Renderer once; FrameContent for any system configuration.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "anim/render/renderer.hpp"
#include "planner/core/system_config.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::render {

class WorkcellView {
 public:
  /// Tessellates and uploads every shape. Arms are drawn with their URDF visuals (their
  /// collision shapes when a model has no visuals at all).
  WorkcellView(const planner::Workcell& cell, Renderer& renderer);

  /// The frame for a system configuration (arm joints and object pose).
  FrameContent frame(const planner::SystemConfig& config);
  /// Triangles drawn per frame.
  std::size_t triangleCount() const { return triangles_; }

 private:
  struct Piece {
    int mesh;
    Eigen::Isometry3d X_BS;  ///< in its body (link, object, obstacle)
    Material material;
  };
  const planner::Workcell& cell_;
  std::vector<std::vector<std::vector<Piece>>> arm_links_;  ///< [arm][link] -> pieces
  std::vector<planner::KinematicData> kinematics_;
  std::vector<Piece> object_;
  std::vector<DrawItem> obstacles_;
  Eigen::AlignedBox2d floor_;  ///< footprint of the floor slabs' top faces
  std::size_t triangles_ = 0;
};

}  // namespace taskanim::render
