#pragma once
// Shortcut smoothing of a waypoint path (thesis appendix B.3): subpaths of decreasing length
// (half the path, a quarter, ..., one step) are replaced by the straight segment between their
// ends where the caller says that segment is free. Deterministic; the ends stay.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace planner {

/// `free(a, b)`: whether the straight motion a -> b is allowed.
template <typename Point, typename Free>
void shortcutPath(std::vector<Point>& w, Free&& free) {
  for (std::size_t span = w.size() / 2; span >= 1; span /= 2) {
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const std::size_t j = std::min(i + span, w.size() - 1);
      if (j > i + 1 && free(w[i], w[j]))
        w.erase(w.begin() + static_cast<long>(i) + 1, w.begin() + static_cast<long>(j));
    }
    if (span == 1) break;
  }
}

}  // namespace planner
