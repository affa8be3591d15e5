#pragma once
// How a scene asks to be shown: the optional `view:` section of a scene file (docs/formats.md),
// which the planner's reader skips and the renderer reads.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "anim/render/camera.hpp"
#include "planner/scene/scene_io.hpp"

namespace taskanim::render {

struct ViewSettings {
  bool top = false;                    ///< orthographic top view
  std::optional<double> azimuth;       ///< degrees about +z from +x
  std::optional<double> elevation;     ///< degrees above the horizontal
  std::optional<double> fov;           ///< vertical field of view, degrees
  std::optional<Eigen::Vector3d> eye;  ///< look-at camera (with target)
  std::optional<Eigen::Vector3d> target;
  std::string caption;
};

/// Reads the `view:` section of a scene file (all fields optional; none when it is absent).
/// Throws planner::Error as FILE:LINE:COL: message for a bad value or unknown key.
ViewSettings readViewSettings(const std::string& scene_path);
/// The same from a scene document already read (render reads a scene once).
ViewSettings readViewSettings(const planner::SceneDocument& doc);
/// The `view:` section of a parsed scene; `path` names it in errors.
ViewSettings readViewSection(const std::string& path, const YAML::Node& root);

/// The camera a view section asks for (projection, azimuth, elevation, field of view, eye and
/// target), the defaults for what it leaves out.
CameraSpec cameraOf(const ViewSettings& view);

}  // namespace taskanim::render
