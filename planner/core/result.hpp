#pragma once
// The one pattern for expected failures (docs/api.md): a status of the stage's own kind, a
// reason in words, and where in the input it points when it points somewhere. planner::Error
// stays for misuse and unreadable input.
//
//   Outcome<PlanStatus> r = ...;
//   if (!r.ok()) std::cerr << r.reason << "\n";

#include <optional>
#include <string>

#include "planner/core/diagnostic.hpp"

namespace planner {

/// A place an outcome points at: a file position, or a step of a plan (segment, configuration).
struct OutcomePlace {
  std::string file;        ///< "" when not from a file
  SourcePlace at;          ///< line and column in `file`
  int segment = -1;        ///< manipulation path segment, -1 for none
  int configuration = -1;  ///< configuration within that segment, -1 for none
};

template <typename Status>
struct Outcome {
  Status status{};     ///< Status{} (the first enumerator) is success, by convention
  std::string reason;  ///< why not, in one sentence; empty on success
  std::optional<OutcomePlace> place;
  bool ok() const { return status == Status{}; }
};

}  // namespace planner
