#include "planner/core/diagnostic.hpp"

namespace planner {

std::string Diagnostic::toString() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  return out + ": error: " + message;
}

}  // namespace planner
