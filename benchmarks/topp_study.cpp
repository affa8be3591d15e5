// taskanim_topp_study: single time-optimal solves for instruction counts (valgrind callgrind)
// and the robustness study, on the planar3 paths of timing_paths.hpp.
//   taskanim_topp_study solve FAMILY SEED N     one solve; prints T
//   taskanim_topp_study study N [COUNT]         COUNT random paths (default 500) and 50 of each
//                                               hard family at N intervals; one line per path
// FAMILY: 0 random, 1 stops in the middle, 2 barely moves, 3 one joint still.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchmarks/timing_paths.hpp"
#include "planner/core/error.hpp"
#include "planner/timing/timing.hpp"

using namespace planner::timing;

namespace {

planner::KinematicModelPtr planar3() {
  return planner::KinematicModel::fromUrdfFile(std::string(TASKANIM_SOURCE_DIR) + "/assets/robots/planar3.urdf");
}

// Solves one path; returns T, or a negative number with the message in `why`.
double solve(const planner::KinematicModelPtr& model, bench::PathFamily family, unsigned seed, int N,
             std::string* why) {
  OpenChainPath d(ArmPath{"", model, Eigen::Isometry3d::Identity(), bench::spline(bench::waypoints(family, seed))});
  try {
    const TimingSolution sol = solveTiming(d, uniformGrid(0.0, 1.0, N), {});
    if (!sol.ok()) {
      if (why) *why = sol.reason;
      return -1.0;
    }
    return sol.profile.time;
  } catch (const planner::Error& e) {
    if (why) *why = e.what();
    return -1.0;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  auto model = planar3();
  if (mode == "solve" && argc == 5) {
    std::string why;
    const double T = solve(model, static_cast<bench::PathFamily>(std::atoi(argv[2])),
                           static_cast<unsigned>(std::atoi(argv[3])), std::atoi(argv[4]), &why);
    if (T < 0) {
      std::fprintf(stderr, "failed: %s\n", why.c_str());
      return 1;
    }
    std::printf("%.12g\n", T);
    return 0;
  }
  if (mode == "study" && (argc == 3 || argc == 4)) {
    const int N = std::atoi(argv[2]);
    const int count = argc == 4 ? std::atoi(argv[3]) : 500;
    int failures = 0, total = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int f = 0; f < 4; ++f) {
      const int n = f == 0 ? count : 50;
      for (int seed = 1; seed <= n; ++seed) {
        std::string why;
        const double T = solve(model, static_cast<bench::PathFamily>(f), static_cast<unsigned>(seed), N, &why);
        ++total;
        if (T < 0) {
          ++failures;
          std::printf("%d %d FAIL %s\n", f, seed, why.c_str());
        } else {
          std::printf("%d %d %.12g\n", f, seed, T);
        }
      }
      std::fprintf(stderr, "family '%s' done\n", bench::familyName(static_cast<bench::PathFamily>(f)));
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "%d paths at N = %d: %d failures, %.2f s\n", total, N, failures, secs);
    return failures == 0 ? 0 : 1;
  }
  std::fprintf(stderr, "usage: taskanim_topp_study solve FAMILY SEED N | study N [COUNT]\n");
  return 2;
}
