#pragma once
// Shortcut smoothing of a waypoint path (thesis appendix B.3): subpaths of decreasing length
// (half the path, a quarter, ..., one step) are replaced by the straight segment between their
// ends where the caller says that segment is free. Deterministic; the ends stay.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace planner {

/// shortcutPath with a state carried along the path from w.front() (a redundant arm where the
/// path so far brings it): `reach(a, b, from)` is the state at b after the straight motion
/// a -> b from state `from` at a, or nothing where that motion is not allowed; `from` is null
/// where the state is not known. In each pass the state is followed from `start` over the
/// path's points, shortcuts included; where a step of the path itself is not allowed from it,
/// the rest of that pass is checked without one. Without a start state (nullopt) every motion
/// is checked from null, and no step is checked on its own.
template <typename Point, typename State, typename Reach>
void shortcutPathFrom(std::vector<Point>& w, const std::optional<State>& start, Reach&& reach) {
  for (std::size_t span = w.size() / 2; span >= 1; span /= 2) {
    std::optional<State> here = start;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const std::size_t j = std::min(i + span, w.size() - 1);
      const State* from = here ? &*here : nullptr;
      std::optional<State> next;
      if (j > i + 1 && (next = reach(w[i], w[j], from)))
        w.erase(w.begin() + static_cast<long>(i) + 1, w.begin() + static_cast<long>(j));
      else if (here)
        next = reach(w[i], w[i + 1], from);
      if (here) here = std::move(next);
    }
    if (span == 1) break;
  }
}

/// `free(a, b)`: whether the straight motion a -> b is allowed.
template <typename Point, typename Free>
void shortcutPath(std::vector<Point>& w, Free&& free) {
  struct Stateless {};
  shortcutPathFrom(w, std::optional<Stateless>{}, [&](const Point& a, const Point& b, const Stateless*) {
    return free(a, b) ? std::optional<Stateless>(Stateless{}) : std::nullopt;
  });
}

}  // namespace planner
