#pragma once
// Where a finding in an input file points, and the finding itself: what every reader and
// checker (scenes, timing problems, the scene sections other modules read) reports.

#include <string>
#include <vector>

namespace planner {

/// A line and column in a file, 1-based; 0 when there is no single place.
struct SourcePlace {
  int line = 0;
  int column = 0;
};

/// One finding about an input file, with its place: "scene.yaml:12:7: error: arm 'left': ...".
struct Diagnostic {
  std::string file;
  int line = 0;    ///< 1-based; 0 when the problem has no single place
  int column = 0;  ///< 1-based
  std::string message;
  std::string toString() const;
};

/// Throws planner::Error with every diagnostic, one FILE:LINE:COL: error: ... a line, when there
/// are any.
void throwIfAny(const std::vector<Diagnostic>& problems);

}  // namespace planner
