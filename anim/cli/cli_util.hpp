#pragma once
// Small helpers shared by the taskanim commands: argument parsers, atomic file writing.

#include <unistd.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "anim/render/atomic_file.hpp"
#include "anim/video/path_playback.hpp"
#include "anim/video/pipeline.hpp"
#include "planner/core/error.hpp"

namespace taskanim::cli {

/// Whether the arguments ask for the command's help.
inline bool wantsHelp(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

/// Prints "taskanim COMMAND: MESSAGE (see 'taskanim COMMAND --help')" and returns the usage
/// exit status, 2.
inline int usageError(const char* command, const std::string& message) {
  std::fprintf(stderr, "taskanim %s: %s (see 'taskanim %s --help')\n", command, message.c_str(), command);
  return 2;
}

/// One line of progress on stderr: rewritten in place on a terminal, otherwise a line at most
/// every two seconds (and always the last one). Nothing when quiet.
class StatusLine {
 public:
  explicit StatusLine(bool quiet) : quiet_(quiet), tty_(::isatty(2) == 1), started_(std::chrono::steady_clock::now()) {}
  bool quiet() const { return quiet_; }
  bool tty() const { return tty_; }
  /// Seconds since the line was made.
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count(); }
  /// `last`: the final state, which ends the line.
  void show(const std::string& text, bool last = false) {
    if (quiet_) return;
    const double t = elapsed();
    if (!tty_ && !last && t - last_line_ < 2.0) return;
    last_line_ = t;
    std::fprintf(stderr, "%s%s%s", tty_ ? "\r" : "", text.c_str(), tty_ && !last ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point started_;
  double last_line_ = -10.0;
};

/// Video progress: "PREFIXframe 120/300  37.5 fps  4.8 s left".
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet, std::string prefix = "") : line_(quiet), prefix_(std::move(prefix)) {}
  void operator()(const video::FrameProgress& p) {
    char text[128];
    std::snprintf(text, sizeof text, "frame %d/%d  %.1f fps  %.1f s left", p.done, p.total, p.fps, p.remaining);
    line_.show(prefix_ + text, p.done == p.total);
  }

 private:
  StatusLine line_;
  std::string prefix_;
};

/// A file as a result names it: absolute (so that the result can be moved), or as given when it
/// cannot be resolved.
inline std::string absolutePath(const std::string& file) {
  std::error_code error;
  const std::filesystem::path p = std::filesystem::canonical(file, error);
  return error ? file : p.string();
}

inline bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

inline std::optional<int> toInt(const std::string& s) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < -1000000 || v > 1000000) return std::nullopt;
  return int(v);
}

inline std::optional<double> toDouble(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

inline std::optional<Eigen::Vector3d> toVector(const std::string& s) {
  Eigen::Vector3d v;
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = s.find(',', start);
    if ((k < 2) != (comma != std::string::npos)) return std::nullopt;
    const auto x = toDouble(s.substr(start, k < 2 ? comma - start : std::string::npos));
    if (!x) return std::nullopt;
    v[k] = *x;
    start = comma + 1;
  }
  return v;
}

/// "WIDTHxHEIGHT" in pixels, each within [low, high].
inline std::optional<std::pair<int, int>> toSize(const std::string& s, int low, int high) {
  const auto x = s.find('x');
  if (x == std::string::npos) return std::nullopt;
  const auto w = toInt(s.substr(0, x)), h = toInt(s.substr(x + 1));
  if (!w || !h || *w < low || *h < low || *w > high || *h > high) return std::nullopt;
  return std::pair<int, int>{*w, *h};
}

using render::writeAtomically;

// A saved manipulation path as a video or a contact sheet, with progress on stderr.
inline void playPath(const planner::Workcell& cell, const planner::ManipulationPath& path, const std::string& output,
                     video::PathPlaybackOptions& o, bool quiet) {
  ProgressPrinter progress(quiet, "video: ");
  StatusLine panels(quiet);
  if (!quiet) {
    o.on_warning = [](const std::string& w) { std::fprintf(stderr, "render: warning: %s\n", w.c_str()); };
    o.on_frame = [&](const video::FrameProgress& p) { progress(p); };
    o.on_panel = [&](std::size_t done, std::size_t total) {
      char text[64];
      std::snprintf(text, sizeof text, "sheet: panel %zu/%zu", done, total);
      panels.show(text, done == total);
    };
  }
  if (endsWith(output, ".mp4")) {
    const video::PathVideoStats stats = video::renderPathVideo(cell, path, output, o);
    if (!quiet)
      std::fprintf(stderr, "wrote %s: %d frames (%.1f s of motion), %dx%d, in %.1f s\n", output.c_str(), stats.frames,
                   stats.duration, o.width, o.height, stats.seconds);
  } else {
    const std::size_t count = video::renderPathSheet(cell, path, output, o);
    if (!quiet) std::fprintf(stderr, "wrote %s (%zu panels)\n", output.c_str(), count);
  }
}

}  // namespace taskanim::cli
