// TaskAnim benchmarks (Google Benchmark). Build and run: `make bench`.
// Figures and the command that produced them are recorded in docs/benchmarks.md.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "anim/render/renderer.hpp"
#include "anim/render/text.hpp"
#include "anim/render/workcell_view.hpp"
#include "anim/video/pipeline.hpp"
#include "anim/video/video_writer.hpp"
#include "benchmarks/timing_paths.hpp"
#include "humanik/arm_ik.hpp"
#include "planner/collision/collision_world.hpp"
#include "planner/core/random.hpp"
#include "planner/dynamics/dynamics.hpp"
#include "planner/ik/ik_solver.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan2d/plan2d.hpp"
#include "planner/scene/workcell.hpp"
#include "planner/timing/timing.hpp"

using namespace planner;

namespace {

std::string source(const std::string& relative) {
  return std::string(TASKANIM_SOURCE_DIR) + "/" + relative;
}

// Reachable targets: FK of random configurations.
std::vector<Eigen::Isometry3d> targets(const KinematicModel& model, int frame, int count) {
  Rng rng(99);
  KinematicData data(model);
  std::vector<Eigen::Isometry3d> out;
  for (int i = 0; i < count; ++i) out.push_back(linkPose(model, data, sampleConfiguration(model, rng), frame));
  return out;
}

void ikSolve(benchmark::State& state, const char* robot, const char* kind) {
  const auto model = KinematicModel::fromUrdfFile(source(std::string("assets/robots/") + robot + ".urdf"));
  const auto ik = makeIkSolver(kind, model, "tool");
  const auto goals = targets(*model, ik->frame(), 256);
  std::size_t i = 0, solved = 0;
  for (auto _ : state) {
    const std::size_t k = i++;
    const IkResult r =
        ik->solve(goals[k % goals.size()], static_cast<int>(k % static_cast<std::size_t>(ik->numBranches())));
    solved += r.ok();
    benchmark::DoNotOptimize(r.q.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["solved_fraction"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
}

void ikTrack(benchmark::State& state, const char* robot, const char* kind) {
  const auto model = KinematicModel::fromUrdfFile(source(std::string("assets/robots/") + robot + ".urdf"));
  const auto ik = makeIkSolver(kind, model, "tool");
  KinematicData data(*model);
  Eigen::VectorXd q0(6);
  q0 << 0.3, -0.5, 0.8, 0.2, -0.4, 0.6;
  const Eigen::Isometry3d start = linkPose(*model, data, q0, ik->frame());
  std::vector<Eigen::Isometry3d> path;
  for (int k = 0; k < 200; ++k) {
    Eigen::Isometry3d X = start;
    const double s = 0.001 * (k % 100 < 50 ? k % 100 : 100 - k % 100);
    X.translation() += Eigen::Vector3d(s, -0.5 * s, 0.3 * s);
    path.push_back(X);
  }
  Eigen::VectorXd q = q0;
  std::size_t i = 0;
  for (auto _ : state) {
    const IkResult r = ik->track(path[i++ % path.size()], q);
    if (r.ok()) q = r.q;
    benchmark::DoNotOptimize(q.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

BENCHMARK_CAPTURE(ikSolve, puma560_closed_form, "puma560", "puma560");
BENCHMARK_CAPTURE(ikSolve, general6r_numeric, "general6r", "numeric");
BENCHMARK_CAPTURE(ikSolve, planar3_closed_form, "planar3", "planar3");
BENCHMARK_CAPTURE(ikSolve, scara_closed_form, "scara", "scara");
// A UR5 from a ROS-style description package (three parallel middle axes), closed form beside
// the numeric solver on the same targets.
BENCHMARK_CAPTURE(ikSolve, ur5_closed_form, "ur5_description/urdf/ur5_gripper", "ur");
BENCHMARK_CAPTURE(ikSolve, ur5_numeric, "ur5_description/urdf/ur5_gripper", "numeric");
BENCHMARK_CAPTURE(ikTrack, puma560_closed_form, "puma560", "puma560");
BENCHMARK_CAPTURE(ikTrack, general6r_numeric, "general6r", "numeric");

void forwardKinematicsAndJacobian(benchmark::State& state) {
  const auto model = KinematicModel::fromUrdfFile(source("assets/robots/puma560.urdf"));
  KinematicData data(*model);
  Rng rng(1);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < 256; ++i) qs.push_back(sampleConfiguration(*model, rng));
  Matrix6Xd J(6, model->nq());
  const int tool = model->linkIndex("tool");
  std::size_t i = 0;
  for (auto _ : state) {
    forwardKinematics(*model, data, qs[i++ % qs.size()]);
    frameJacobian(*model, data, tool, Eigen::Vector3d::Zero(), J);
    benchmark::DoNotOptimize(J.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(forwardKinematicsAndJacobian);

// Collision checks of the three-PUMA workcell (three arms, the box, table, divider, column,
// floor). Configurations: every arm uniformly random within its limits, or each arm near home
// (mostly collision-free, so every pair goes through the broadphase and narrowphase).
struct PumaCell {
  std::shared_ptr<Workcell> cell = loadScene(source("assets/scenes/three_puma_box.yaml"));
  std::shared_ptr<CollisionWorld> world = cell->buildCollisionWorld();
  std::vector<SystemConfig> configs(bool near_home) const {
    Rng rng(near_home ? 2 : 3);
    std::vector<SystemConfig> out;
    for (int i = 0; i < 512; ++i) {
      SystemConfig q = cell->initial.config;
      for (std::size_t a = 0; a < cell->arms.size(); ++a) {
        const auto& model = *cell->arms[a].model;
        if (near_home) {
          for (int j = 0; j < model.nq(); ++j) q.arms[a][j] = cell->arms[a].home[j] + rng.uniform(-0.4, 0.4);
        } else {
          q.arms[a] = sampleConfiguration(model, rng);
        }
      }
      out.push_back(q);
    }
    return out;
  }
};

void collisionCheck(benchmark::State& state, bool near_home) {
  const PumaCell setup;
  CollisionContext context(setup.world);
  const auto configs = setup.configs(near_home);
  const ContactAllowance allowed = setup.cell->allowedContacts(*setup.world, setup.cell->initial);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += context.check(configs[i++ % configs.size()], allowed).collision;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["colliding_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(collisionCheck, three_puma_random, false);
BENCHMARK_CAPTURE(collisionCheck, three_puma_near_home, true);

void collisionDistance(benchmark::State& state) {
  const PumaCell setup;
  CollisionContext context(setup.world);
  const auto configs = setup.configs(true);
  const ContactAllowance allowed = setup.cell->allowedContacts(*setup.world, setup.cell->initial);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(context.distance(configs[i++ % configs.size()], allowed).distance);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(collisionDistance);

void inverseDynamics(benchmark::State& state) {
  const auto model = KinematicModel::fromUrdfFile(source("assets/robots/puma560.urdf"));
  Dynamics dyn(model);
  Rng rng(4);
  const Eigen::VectorXd q = sampleConfiguration(*model, rng), qd = Eigen::VectorXd::Constant(6, 0.5),
                        qdd = Eigen::VectorXd::Constant(6, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(dyn.inverseDynamics(q, qd, qdd).data());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(inverseDynamics);

// Time-optimal parameterization of random planar3 spline paths (torque bounds of eq. 5.37):
// building the constraint rows (three Newton-Euler passes per grid point) and solving.
void toppPlanar3(benchmark::State& state) {
  using namespace planner::timing;
  auto model = KinematicModel::fromUrdfFile(source("assets/robots/planar3.urdf"));
  const int N = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<OpenChainPath>> paths;
  for (unsigned seed = 1; seed <= 16; ++seed) {
    paths.push_back(std::make_unique<OpenChainPath>(ArmPath{
        "", model, Eigen::Isometry3d::Identity(), bench::spline(bench::waypoints(bench::PathFamily::Random, seed))}));
  }
  const std::vector<double> grid = uniformGrid(0.0, 1.0, N);
  std::size_t i = 0;
  double T = 0.0;
  for (auto _ : state) {
    T += solveTiming(*paths[i % paths.size()], grid, {}).profile.time;
    ++i;
  }
  benchmark::DoNotOptimize(T);
  state.counters["grid_points_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * (N + 1), benchmark::Counter::kIsRate);
}
BENCHMARK(toppPlanar3)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);

// Rendering and video on the three-PUMA cell: an orbit of the initial state, 4x MSAA, shadows,
// ground, as `taskanim render ... --orbit` draws it. Frames per second = items per second.
// Wall-clock time: llvmpipe rasterises on its own threads.
struct OrbitScene {
  std::shared_ptr<Workcell> cell = loadScene(source("assets/scenes/three_puma_box.yaml"));
  taskanim::render::Renderer renderer;
  taskanim::render::WorkcellView view;
  taskanim::render::FrameContent frame;
  Eigen::AlignedBox3d bounds;
  taskanim::render::CameraSpec spec;
  OrbitScene(int w, int h) : renderer(options(w, h)), view(*cell, renderer) {
    frame = view.frame(cell->initial.config);
    bounds = renderer.bounds(frame, true);
  }
  static taskanim::render::RenderOptions options(int w, int h) {
    taskanim::render::RenderOptions o;
    o.width = w;
    o.height = h;
    return o;
  }
  void draw(int i, int n, taskanim::render::Image& image) {
    renderer.render(frame,
                    spec.orbit(bounds, double(renderer.options().width) / renderer.options().height, double(i % n) / n),
                    image);
  }
};

std::string scratchVideo() {
  return "/tmp/taskanim_bench_" + std::to_string(::getpid()) + ".mp4";
}

void renderOrbit(benchmark::State& state) {
  OrbitScene scene(int(state.range(0)), int(state.range(1)));
  taskanim::render::Image image;
  int i = 0;
  for (auto _ : state) scene.draw(i++, 300, image);
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = double(scene.view.triangleCount());
}
BENCHMARK(renderOrbit)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();

// Encoding alone: 30 pre-rendered orbit frames, cycled, into one MP4 (the flush at the end is
// included in the last iteration's time).
void encodeOnly(benchmark::State& state, const char* preset, bool deterministic) {
  const int w = int(state.range(0)), h = int(state.range(1));
  std::vector<taskanim::render::Image> frames(30);
  {
    OrbitScene scene(w, h);
    for (int i = 0; i < 30; ++i) scene.draw(i, 30, frames[i]);
  }
  taskanim::video::VideoOptions o;
  o.width = w;
  o.height = h;
  o.preset = preset;
  o.deterministic = deterministic;
  const std::string path = scratchVideo();
  {
    taskanim::video::VideoWriter writer(path, o);
    std::size_t i = 0;
    for (auto _ : state) writer.write(frames[i++ % frames.size()]);
    writer.finish();
  }
  std::remove(path.c_str());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(encodeOnly, ultrafast, "ultrafast", false)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(encodeOnly, ultrafast_deterministic, "ultrafast", true)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(encodeOnly, veryfast, "veryfast", false)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// End to end, as the CLI runs it: render on this thread, overlays and encoding on the other,
// a 3-second orbit (90 frames at 30 fps) per iteration, written to disk.
void renderAndEncode(benchmark::State& state, const char* preset, bool deterministic) {
  const int w = int(state.range(0)), h = int(state.range(1));
  OrbitScene scene(w, h);
  const taskanim::render::OverlayFonts fonts;
  taskanim::video::VideoOptions o;
  o.width = w;
  o.height = h;
  o.preset = preset;
  o.deterministic = deterministic;
  const std::string path = scratchVideo();
  const int n = 90;
  for (auto _ : state) {
    taskanim::video::VideoWriter writer(path, o);
    taskanim::video::renderVideo(
        n, [&](int i, taskanim::render::Image& image) { scene.draw(i, n, image); }, writer, {},
        [&](int i, taskanim::render::Image& image) {
          taskanim::render::drawOverlay(image, {"", i / 30.0, "three_puma_box"}, fonts);
        });
  }
  std::remove(path.c_str());
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK_CAPTURE(renderAndEncode, ultrafast, "ultrafast", false)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(renderAndEncode, ultrafast_deterministic, "ultrafast", true)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(renderAndEncode, veryfast, "veryfast", false)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

// --- 2D manipulation planner (thesis chapter 3) -------------------------------------------------
// The arm grid of the two-SCARA example at several resolutions (labels + components), and the
// object-path search on the 128^4 grid with and without regrasp minimisation.
const planner::plan2d::PlanarScene& scaraScene() {
  static const planner::plan2d::PlanarScene s =
      planner::plan2d::loadPlanarScene(std::string(TASKANIM_SOURCE_DIR) + "/assets/scenes/scara_2d.yaml");
  return s;
}

void plan2dArmGrid(benchmark::State& state) {
  planner::plan2d::PlanarScene s = scaraScene();
  s.setArmSteps(static_cast<int>(state.range(0)));
  planner::plan2d::ArmGridStats st;
  for (auto _ : state) {
    const planner::plan2d::ArmGrid grid(s, {}, static_cast<int>(state.range(1)));
    st = grid.stats();
    benchmark::DoNotOptimize(st.components);
  }
  state.counters["cells"] = static_cast<double>(st.cells);
  state.counters["components"] = st.components;
  state.counters["MiB"] = st.bytes / 1048576.0;
  state.counters["ns_per_cell"] = benchmark::Counter(
      static_cast<double>(st.cells), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(plan2dArmGrid)
    ->Args({64, 0})
    ->Args({96, 0})
    ->Args({128, 0})
    ->Args({160, 0})
    ->Args({128, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

void plan2dSearch(benchmark::State& state) {
  static const planner::plan2d::ArmGrid grid(scaraScene());
  planner::plan2d::Plan2dOptions o;
  o.min_regrasps = state.range(0) != 0;
  int regrasps = -1;
  for (auto _ : state) {
    const planner::plan2d::Plan2dResult r = planner::plan2d::plan(scaraScene(), grid, o);
    regrasps = r.regrasps;
    benchmark::DoNotOptimize(r.expanded);
  }
  state.counters["regrasps"] = regrasps;
}
BENCHMARK(plan2dSearch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();

// ---------------------------------------------------------------------------------------------
// humanik: the seated figure's arm IK (docs/humanik.md). Targets are the right palm's poses for
// arm postures drawn uniformly within the joint limits (the chair turned anywhere), so every
// target is reachable; a planner calls the solver for every grasp at every object configuration.
namespace {

struct FigureTargets {
  KinematicModelPtr model;
  std::vector<Eigen::Isometry3d> X;
  std::vector<Eigen::VectorXd> rest;
};

const FigureTargets& figureTargets() {
  static const FigureTargets t = [] {
    FigureTargets f;
    f.model = KinematicModel::fromUrdfFile(source("assets/figures/seated_human.urdf"));
    const humanik::ArmChain arm(*f.model, humanik::Side::Right);
    KinematicData data(*f.model);
    Rng rng(2024);
    const int palm = f.model->linkIndex("right_palm");
    for (int i = 0; i < 4096; ++i) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(f.model->nq());
      for (int k = 0; k < 7; ++k) q[arm.q_index[k]] = rng.uniform(arm.lower[k], arm.upper[k]);
      q[arm.chair_q] = rng.uniform(-M_PI, M_PI);
      f.X.push_back(linkPose(*f.model, data, q, palm));
      for (int k = 0; k < 7; ++k) q[arm.q_index[k]] = 0;
      f.rest.push_back(q);
    }
    return f;
  }();
  return t;
}

void humanikArmIk(benchmark::State& state) {
  const FigureTargets& t = figureTargets();
  const humanik::ArmIk ik(t.model, "right_palm");
  std::size_t i = 0, solved = 0, n = 0;
  for (auto _ : state) {
    const IkResult r = ik.solve(t.X[i], 0, t.rest[i]);
    benchmark::DoNotOptimize(r.q.data());
    solved += r.ok();
    ++n;
    i = (i + 1) % t.X.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  state.counters["solved_%"] = 100.0 * solved / std::max<std::size_t>(1, n);
}
BENCHMARK(humanikArmIk);

// The same problem in the shoulder frame only (no chair, no copy of the 53 joint values).
void humanikArmOnly(benchmark::State& state) {
  const FigureTargets& t = figureTargets();
  const humanik::ArmIk ik(t.model, "right_palm");
  std::vector<Eigen::Isometry3d> X_SH;
  for (std::size_t i = 0; i < t.X.size(); ++i)
    X_SH.push_back(ik.chain().shoulderPose(t.rest[i][ik.chain().chair_q]).inverse() * t.X[i] * ik.X_HT().inverse());
  std::size_t i = 0, n = 0, moved = 0;
  for (auto _ : state) {
    const humanik::ArmSolution s = ik.solveArm(X_SH[i]);
    benchmark::DoNotOptimize(s.q.data());
    moved += s.limit_active;
    ++n;
    i = (i + 1) % X_SH.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  // How often the sensorimotor swivel violated a limit and the elbow was moved.
  state.counters["limit_active_%"] = 100.0 * moved / std::max<std::size_t>(1, n);
}
BENCHMARK(humanikArmOnly);

// The foundation's damped least-squares solver on the same targets: the independent second
// solver, for scale (it does not prefer the sensorimotor elbow posture).
void humanikNumericPeer(benchmark::State& state) {
  const FigureTargets& t = figureTargets();
  const auto ik = makeIkSolver("numeric", t.model, "right_palm");
  std::size_t i = 0, solved = 0, n = 0;
  for (auto _ : state) {
    const IkResult r = ik->solve(t.X[i], 0, t.rest[i]);
    benchmark::DoNotOptimize(r.q.data());
    solved += r.ok();
    ++n;
    i = (i + 1) % 256;
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  state.counters["solved_%"] = 100.0 * solved / std::max<std::size_t>(1, n);
}
BENCHMARK(humanikNumericPeer)->Unit(benchmark::kMicrosecond);

}  // namespace
