#pragma once
// The options that play a planned path (taskanim plan2d, taskanim plan): --video, --sheet,
// --size, --fps, --deterministic, with their messages.

#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/option_table.hpp"
#include "anim/video/path_playback.hpp"

namespace taskanim::cli {

struct PlaybackTargets {
  std::string video;  ///< .mp4, or ""
  std::string sheet;  ///< .png, or ""
  video::PathPlaybackOptions options;
};

inline void addPlaybackOptions(OptionTable& table, PlaybackTargets& p) {
  table.value("--video", [&p](const std::string& v) {
    if (!endsWith(v, ".mp4")) return "--video '" + v + "': the file name must end in .mp4";
    p.video = v;
    return std::string();
  });
  table.value("--sheet", [&p](const std::string& v) {
    if (!endsWith(v, ".png")) return "--sheet '" + v + "': the file name must end in .png";
    p.sheet = v;
    return std::string();
  });
  table.value("--size", [&p](const std::string& v) {
    const auto size = toSize(v, 64, 8192);
    if (!size || size->first % 2 || size->second % 2)
      return "--size '" + v + "': expected WIDTHxHEIGHT, even, each within 64 .. 8192";
    p.options.width = size->first;
    p.options.height = size->second;
    return std::string();
  });
  table.value("--fps", [&p](const std::string& v) {
    const auto n = toInt(v);
    if (!n || *n < 1 || *n > 240) return "--fps '" + v + "': expected 1 .. 240";
    p.options.fps = *n;
    return std::string();
  });
  table.flag("--deterministic", p.options.deterministic);
}

}  // namespace taskanim::cli
