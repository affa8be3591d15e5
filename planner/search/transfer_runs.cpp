#include "planner/search/transfer_runs.hpp"

namespace planner {

std::optional<std::vector<TransferRun>> longestRuns(const std::vector<GraspMask>& feasible,
                                                    const std::vector<GraspMask>& carried) {
  std::vector<TransferRun> runs;
  const std::size_t n = feasible.size();
  for (std::size_t i = 0; i + 1 < n;) {
    int best = -1;
    std::size_t best_to = i;
    forEachGrasp(feasible[i], [&](int gi) {
      std::size_t j = i;
      while (j + 1 < n && (carried[j + 1] >> gi) & 1u) ++j;
      if (j > best_to) {
        best = gi;
        best_to = j;
      }
    });
    if (best < 0) return std::nullopt;
    runs.push_back({best, i, best_to});
    i = best_to;
  }
  return runs;
}

}  // namespace planner
