#pragma once
// Pictures of a manipulation path: an MP4 of it played at display speed, and a contact sheet of
// the moments where the grasps change (like the thesis's figures 3.5 and 3.6), both in the
// scene's view (the 2D scenes ask for the top view), with the object's path traced. Library
// code: progress and warnings go to the caller's callbacks.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "anim/render/view_settings.hpp"
#include "anim/render/workcell_view.hpp"
#include "anim/video/pipeline.hpp"
#include "planner/core/manipulation_path.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::video {

struct PathPlaybackOptions {
  int width = 1280, height = 720;  ///< video; sheet panels are a third of it
  int fps = 30, crf = 20;
  std::string preset = "ultrafast";
  bool deterministic = false;
  std::string caption;
  render::GeometryShown shown = render::GeometryShown::Visual;
  render::ViewSettings view;  ///< the scene's view: section (camera)
  /// The camera asked for on the command line, over `view`'s; none: `view`'s.
  std::optional<render::CameraSpec> camera;
  /// Called with what could not be drawn as the files say (textures), once each.
  std::function<void(const std::string&)> on_warning;
  /// Called as frames are encoded (video) ...
  std::function<void(const FrameProgress&)> on_frame;
  /// ... or panels drawn (sheet): done, total.
  std::function<void(std::size_t, std::size_t)> on_panel;
};

struct PathVideoStats {
  int frames = 0;
  double duration = 0.0;  ///< of the motion (s)
  double seconds = 0.0;   ///< wall time
};

/// Writes OUT.mp4 (atomically, as the video writer does).
PathVideoStats renderPathVideo(const planner::Workcell& cell, const planner::ManipulationPath& path,
                               const std::string& output, const PathPlaybackOptions& options);
/// Writes a contact sheet PNG: the start, every grasp and regrasp, and the goal (at most 24
/// panels); returns the number of panels.
std::size_t renderPathSheet(const planner::Workcell& cell, const planner::ManipulationPath& path,
                            const std::string& output, const PathPlaybackOptions& options);

}  // namespace taskanim::video
