#include "anim/render/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "planner/core/error.hpp"

namespace taskanim::render {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // The temporary keeps the extension so that tools that look at it (libavformat) still can.
  const auto slash = path_.find_last_of('/');
  const auto dot = path_.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string stem = has_ext ? path_.substr(0, dot) : path_;
  const std::string ext = has_ext ? path_.substr(dot) : "";
  temp_ = stem + ".tmp-" + std::to_string(::getpid()) + ext;
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), path_.c_str()) != 0)
    planner::fail(path_, ": cannot move the finished file into place: ", std::strerror(errno));
  committed_ = true;
}

void writeAtomically(const std::string& path, const char* what, const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath());
    if (!out) planner::fail(path, ": cannot write the ", what);
    write(out);
    out.flush();
    if (!out) planner::fail(path, ": writing the ", what, " failed");
  }
  file.commit();
}

}  // namespace taskanim::render
