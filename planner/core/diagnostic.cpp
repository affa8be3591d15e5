#include "planner/core/diagnostic.hpp"

#include "planner/core/error.hpp"

namespace planner {

std::string Diagnostic::toString() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  return out + ": error: " + message;
}

void throwIfAny(const std::vector<Diagnostic>& problems) {
  if (problems.empty()) return;
  std::string text;
  for (const auto& p : problems) text += (text.empty() ? "" : "\n") + p.toString();
  throw Error(text);
}

}  // namespace planner
