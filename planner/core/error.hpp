#pragma once
// The one exception type of TaskAnim. Expected failures (IK out of reach, a plan that does not
// exist) are statuses; an Error is misuse or bad input, and its message names the place, the
// value and what was expected: "scene.yaml:12:7: arm 'left': unknown URDF 'pum560.urdf'".

#include <sstream>
#include <stdexcept>
#include <string>

namespace planner {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

namespace detail {
inline void appendAll(std::ostringstream&) {}
template <typename T, typename... Rest>
void appendAll(std::ostringstream& out, const T& first, const Rest&... rest) {
  out << first;
  appendAll(out, rest...);
}
}  // namespace detail

/// Builds a message from its parts with operator<< and throws it as a planner::Error.
template <typename... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::ostringstream out;
  out.precision(10);
  detail::appendAll(out, parts...);
  throw Error(out.str());
}

}  // namespace planner
