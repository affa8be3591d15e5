#pragma once
// File path helpers shared by the readers.

#include <string>

namespace planner {

/// The directory of a file path, "." for a bare file name: what relative paths inside the file
/// are resolved against.
inline std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

}  // namespace planner
