// The 2D planner's growth study (docs/benchmarks.md): for each arm grid size, the time and memory
// of labelling the grid and finding its components, and the time of the object-path search with
// and without regrasp minimisation, all in one process, side by side.
//
//   taskanim_plan2d_study [SCENE.yaml] [--steps 64,96,128,160] [--repeat N] [--threads N]
//
// Each figure is the median of N runs (default 3). Peak RSS is the process's at the end of each
// size (it only grows, so run one size per process for that column: --steps 160).

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/plan2d/plan2d.hpp"

using namespace planner::plan2d;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double peakMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_path = std::string(TASKANIM_SOURCE_DIR) + "/assets/scenes/scara_2d.yaml";
  std::vector<int> steps{64, 96, 128, 160};
  int repeat = 3, threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc) {
      steps.clear();
      std::string list = argv[++i];
      for (std::size_t at = 0; at < list.size();) {
        const std::size_t comma = list.find(',', at);
        steps.push_back(std::atoi(list.substr(at, comma - at).c_str()));
        at = comma == std::string::npos ? list.size() : comma + 1;
      }
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (!a.empty() && a[0] != '-') {
      scene_path = a;
    } else {
      std::fprintf(stderr,
                   "usage: taskanim_plan2d_study [SCENE.yaml] [--steps 64,96,128,160] [--repeat N] [--threads N]\n");
      return 2;
    }
  }
  try {
    PlanarScene scene = loadPlanarScene(scene_path);
    std::printf(
        "| arm grid | cells | free | components | label (s) | components (s) | total (s) | ns/cell | grid MiB | "
        "peak RSS MiB | search (s) | regrasps | search, minimised (s) | regrasps |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int n : steps) {
      scene.setArmSteps(n);
      std::vector<double> label, comp, plain_t, min_t;
      ArmGridStats st;
      std::string plain_r, min_r;
      for (int k = 0; k < repeat; ++k) {
        const ArmGrid grid(scene, {}, threads);
        st = grid.stats();
        label.push_back(st.label_seconds);
        comp.push_back(st.component_seconds);
        Plan2dOptions o;
        const Plan2dResult a = plan(scene, grid, o);
        o.min_regrasps = true;
        const Plan2dResult b = plan(scene, grid, o);
        plain_t.push_back(a.search_seconds + a.extract_seconds);
        min_t.push_back(b.search_seconds + b.extract_seconds);
        plain_r = a.status == Plan2dStatus::Success ? std::to_string(a.regrasps) : toString(a.status);
        min_r = b.status == Plan2dStatus::Success ? std::to_string(b.regrasps) : toString(b.status);
      }
      const double total = median(label) + median(comp);
      std::printf("| %d^4 | %.0f M | %.1f%% | %d | %.2f | %.2f | %.2f | %.2f | %.0f | %.0f | %.3f | %s | %.3f | %s |\n",
                  n, st.cells / 1e6, 100.0 * st.free_cells / st.cells, st.components, median(label), median(comp),
                  total, 1e9 * total / st.cells, st.bytes / 1048576.0, peakMiB(), median(plain_t), plain_r.c_str(),
                  median(min_t), min_r.c_str());
      std::fflush(stdout);
    }
  } catch (const planner::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
