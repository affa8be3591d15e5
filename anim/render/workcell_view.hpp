#pragma once
// A workcell as something to draw: every visual of every arm link, the movable object and the
// obstacles, uploaded to a Renderer once; FrameContent for any system configuration.

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "anim/render/renderer.hpp"
#include "planner/core/system_config.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::render {

/// Which geometry of the arms is drawn: what people see (URDF visuals), what the planner
/// collides with (collision shapes, in one flat colour), or the collision shapes translucent
/// over the visuals. Objects and obstacles have one geometry for both.
enum class GeometryShown { Visual, Collision, Both };
/// "visual", "collision" or "both"; nothing for another word.
std::optional<GeometryShown> geometryShownFromString(const std::string& text);

class WorkcellView {
 public:
  /// Tessellates and uploads every shape. Arms are drawn with their URDF visuals (their
  /// collision shapes when a model has no visuals at all), or as `shown` says.
  WorkcellView(const planner::Workcell& cell, Renderer& renderer, GeometryShown shown = GeometryShown::Visual);

  /// The frame for a system configuration (arm joints and object pose); a scene's other movable
  /// objects (`objects:`) where they start.
  FrameContent frame(const planner::SystemConfig& config);
  /// The same with every movable object at `poses` (Workcell::movable order; the configuration's
  /// object pose is not used).
  FrameContent frame(const planner::SystemConfig& config, const std::vector<Eigen::Isometry3d>& poses);
  /// Triangles drawn per frame.
  std::size_t triangleCount() const { return triangles_; }
  /// What could not be drawn as the files say (a texture that could not be read, say), one
  /// line each, for the caller to report.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Piece {
    int mesh;
    Eigen::Isometry3d X_BS;  ///< in its body (link, object, obstacle)
    Material material;
    bool casts_shadow = true;
  };
  const planner::Workcell& cell_;
  std::vector<std::vector<std::vector<Piece>>> arm_links_;  ///< [arm][link] -> pieces
  std::vector<planner::KinematicData> kinematics_;
  std::vector<std::vector<Piece>> objects_;  ///< per movable object
  std::vector<DrawItem> obstacles_;
  Eigen::AlignedBox2d floor_;  ///< footprint of the floor slabs' top faces
  std::size_t triangles_ = 0;
  std::map<std::string, int> textures_;  ///< image file -> renderer texture (-1: unreadable)
  std::vector<std::string> warnings_;
  int textureOf(const planner::PlacedShape& shape, Renderer& renderer);
};

}  // namespace taskanim::render
