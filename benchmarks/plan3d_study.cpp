// The 3D planner's study (docs/benchmarks.md): every shipped example over seeds 1..N, both
// stages (object path, manipulation path) timed, every result checked by the validator, with
// the IK calls and collision checks (narrow-phase shape pairs) of each run. Scenes are read as
// taskanim plan reads them (humanik's IK for figures).
//
//   taskanim_plan3d_study [SCENE.yaml ...] [--seeds N] [--time-limit S]
//
// Prints one markdown table row per scene: median, min and max of the planner's wall time (solve),
// the success rate (planned and valid), and the median stage times and counts.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "humanik/figure.hpp"
#include "planner/core/error.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/validate/validator.hpp"

using namespace planner;
using namespace planner::plan3d;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Runs {
  std::vector<double> total, object, manipulation, ik, checks;
  int ok = 0, planned = 0;
};

double stat(const PlanResult& r, const char* key) {
  const auto it = r.stats.find(key);
  return it == r.stats.end() ? 0.0 : it->second;
}

Runs study(const std::string& scene, int seeds, double limit) {
  const SceneDocument doc = readSceneDocument(scene);
  const std::shared_ptr<const Workcell> cell = loadSceneDocument(doc, humanik::makeIkSolver);  // as taskanim plan
  Runs runs;
  for (int seed = 1; seed <= seeds; ++seed) {
    Plan3dOptions options;
    options.seed = static_cast<std::uint64_t>(seed);
    // Made for every seed (the grasp set read again), timed from solve(): for a scene with
    // several objects that includes reading each task's problem.
    const auto planner = scenePlanner(doc, cell, options);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = planner->solve(Termination::after(limit));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double obj = stat(r, "seconds_object_path"), man = stat(r, "seconds_manipulation_path");
    runs.total.push_back(wall);
    runs.object.push_back(stat(r, "seconds_potential") + obj);
    runs.manipulation.push_back(man);
    runs.ik.push_back(stat(r, "ik_calls"));
    runs.checks.push_back(stat(r, "collision_checks"));
    if (!r.ok()) {
      std::fprintf(stderr, "%s seed %d: %s\n", scene.c_str(), seed, r.reason.c_str());
      continue;
    }
    ++runs.planned;
    const ValidationReport v = validatePath(*cell, r.path);
    if (v.ok())
      ++runs.ok;
    else
      std::fprintf(stderr, "%s seed %d: INVALID: %s\n", scene.c_str(), seed, v.problems.front().message.c_str());
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenes;
  int seeds = 10;
  double limit = 60;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--time-limit" && i + 1 < argc)
      limit = std::atof(argv[++i]);
    else if (!a.empty() && a[0] != '-')
      scenes.push_back(a);
    else {
      std::fprintf(stderr, "usage: taskanim_plan3d_study [SCENE.yaml ...] [--seeds N] [--time-limit S]\n");
      return 2;
    }
  }
  if (scenes.empty())
    for (const char* s : {"general6r_window", "general6r_bar", "general6r_tee", "general6r_slide", "general6r_wheel", "puma_handover", "three_puma_box", "dual_puma_handover", "puma_table_handover", "puma_box_swap", "human_glasses", "human_chess_box", "human_hand_over"})
      scenes.push_back(std::string(TASKANIM_SOURCE_DIR) + "/assets/scenes/" + s + ".yaml");
  std::printf(
      "| scene | median s | min s | max s | valid | object path s (median) | manipulation path s (median) | IK calls | "
      "collision checks |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  try {
    for (const auto& scene : scenes) {
      const Runs r = study(scene, seeds, limit);
      const std::string name = scene.substr(scene.find_last_of('/') + 1);
      std::printf("| %s | %.2f | %.2f | %.2f | %d/%d | %.2f | %.2f | %.0f | %.0f |\n", name.c_str(), median(r.total),
                  *std::min_element(r.total.begin(), r.total.end()), *std::max_element(r.total.begin(), r.total.end()),
                  r.ok, seeds, median(r.object), median(r.manipulation), median(r.ik), median(r.checks));
      std::fflush(stdout);
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
