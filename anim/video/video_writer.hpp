#pragma once
// MP4 (H.264, yuv420p) through Debian's libavcodec/libx264 and libavformat. Frames stream in
// one at a time; the file appears under its name only when finish() succeeds.

#include <memory>
#include <string>

#include "anim/render/image.hpp"

namespace taskanim::video {

struct VideoOptions {
  int width = 1280;  ///< even
  int height = 720;  ///< even
  int fps = 30;
  int crf = 20;                      ///< x264 constant rate factor, 0 (lossless) .. 51
  std::string preset = "ultrafast";  ///< x264 preset: ultrafast .. placebo
  /// One encoder thread and bit-exact muxing: the same frames give the same bytes.
  bool deterministic = false;
  /// Encoder threads when not deterministic. 0: one for the ultrafast and superfast presets
  /// (it keeps up with the renderer and leaves the other core to it), else x264's own choice.
  int threads = 0;
};

/// Checks sizes, fps, crf and the preset name; throws planner::Error naming the bad value.
void validate(const VideoOptions& options);

class VideoWriter {
 public:
  /// Opens the encoder and a temporary file beside `path`. Throws planner::Error.
  VideoWriter(const std::string& path, const VideoOptions& options);
  /// Without finish(), the temporary file is removed and nothing appears at `path`.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one frame (RGBA, the options' size).
  void write(const render::Image& frame);
  /// Flushes the encoder, writes the trailer, moves the file into place.
  void finish();
  int framesWritten() const;
  const VideoOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taskanim::video
