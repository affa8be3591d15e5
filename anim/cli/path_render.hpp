#pragma once
// Pictures of a manipulation path: an MP4 of it played at display speed, and a contact sheet of
// the moments where the grasps change (like the thesis's figures 3.5 and 3.6), both in the
// scene's view (the 2D scenes ask for the top view), with the object's path traced.

#include <string>

#include "anim/render/workcell_view.hpp"

#include "planner/core/manipulation_path.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::cli {

struct PathRenderOptions {
  int width = 1280, height = 720;  ///< video; sheet panels are a third of it
  int fps = 30, crf = 20;
  std::string preset = "ultrafast";
  bool deterministic = false;
  bool quiet = false;
  std::string caption;
  render::GeometryShown shown = render::GeometryShown::Visual;
};

/// Writes OUT.mp4 (atomically, as the video writer does). Progress on stderr unless quiet.
void renderPathVideo(const planner::Workcell& cell, const std::string& scene_path,
                     const planner::ManipulationPath& path, const std::string& output,
                     const PathRenderOptions& options);
/// Writes a contact sheet PNG: the start, every grasp and regrasp, and the goal.
void renderPathSheet(const planner::Workcell& cell, const std::string& scene_path,
                     const planner::ManipulationPath& path, const std::string& output,
                     const PathRenderOptions& options);

}  // namespace taskanim::cli
