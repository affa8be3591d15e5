#include "planner/core/joint_reversals.hpp"

namespace planner {

int jointReversals(const std::vector<double>& values) {
  int reversals = 0, sign = 0;
  double extreme = values.empty() ? 0.0 : values.front();  // the farthest point in the present direction
  for (double v : values) {
    if (sign == 0) {
      if (std::abs(v - extreme) > kReversal) sign = v > extreme ? 1 : -1, extreme = v;
      continue;
    }
    if (sign * (v - extreme) > 0) {
      extreme = v;
    } else if (sign * (extreme - v) > kReversal) {
      ++reversals;
      sign = -sign;
      extreme = v;
    }
  }
  return reversals;
}

}  // namespace planner
