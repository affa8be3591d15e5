#pragma once
// Rendering and encoding in parallel: frames are drawn on the calling thread (which owns the
// GL context) and encoded on a second thread, through a small bounded queue of recycled
// images, so no more than a few frames are ever in memory.

#include <functional>

#include "anim/render/image.hpp"
#include "anim/video/video_writer.hpp"

namespace taskanim::video {

struct FrameProgress {
  int done = 0;  ///< frames encoded
  int total = 0;
  double elapsed = 0;    ///< seconds since the start
  double fps = 0;        ///< frames per second so far
  double remaining = 0;  ///< estimated seconds left
};
using ProgressFn = std::function<void(const FrameProgress&)>;
/// Draws frame `index` into `image` (already the video's size or empty; resize as needed).
using RenderFn = std::function<void(int index, render::Image& image)>;
/// CPU-only finishing of a rendered frame (overlays), run on the encoding thread so that the
/// rendering thread can start on the next frame.
using FinishFn = std::function<void(int index, render::Image& image)>;

struct PipelineTimes {
  double total = 0;   ///< wall time, seconds
  double render = 0;  ///< time spent in the render callback
  double encode = 0;  ///< time spent in the encoder
};

/// Renders `total` frames and writes them to `writer` (which it finishes). `progress`, when
/// given, is called on the calling thread after frames complete, at most about 10 times a second
/// and once at the end. An exception from either side stops both and is rethrown here; the
/// writer's file then never appears.
PipelineTimes renderVideo(int total, const RenderFn& render, VideoWriter& writer, const ProgressFn& progress = {},
                          const FinishFn& finish = {}, int queue_depth = 3);

}  // namespace taskanim::video
