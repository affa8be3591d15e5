// The 2D manipulation planner (thesis chapter 3, appendices A and B), each part against an
// independent answer: the arm grid against a cell-by-cell brute force, its components against a
// flood fill over cells, NF1 against the thesis's figure A.2, planned paths against the
// validator (URDF kinematics and FCL, none of the planner's geometry).
#include "planner/plan2d/plan2d.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <unordered_map>

#include "planner/core/error.hpp"
#include "planner/core/manipulation_path.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/validate/validator.hpp"
#include "test_util.hpp"

using namespace planner;
using namespace planner::plan2d;

namespace {

std::string tempDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_plan2d_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

// The shipped two-SCARA scene with some text replaced, written to a temporary folder.
std::string variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits,
                    const std::string& source = "assets/scenes/scara_2d.yaml") {
  std::ifstream in(testutil::sourcePath(source));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (std::size_t at; (at = s.find("../robots/")) != std::string::npos;)
    s.replace(at, 10, testutil::sourcePath("assets/robots/"));
  for (const auto& [from, to] : edits) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
  }
  const std::string path = tempDir() + "/" + name + ".yaml";
  std::ofstream(path) << s;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    loadPlanarScene(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const PlanarScene& shippedScene() {
  static const PlanarScene scene = loadPlanarScene(testutil::sourcePath("assets/scenes/scara_2d.yaml"));
  return scene;
}

// The same scene on a coarser arm grid (brute force over every cell stays quick).
PlanarScene coarse(int steps) {
  PlanarScene s = shippedScene();
  s.setArmSteps(steps);
  return s;
}

// Independent of the search: the fewest regrasps with which the object can reach each
// configuration, found level by level over (configuration, grasp) states: level 0 floods from
// the start with the grasps feasible there, carrying a grasp from a configuration to a
// neighbour where it is feasible and passes the closeness test; level k + 1 regrasps wherever
// level k reached (any feasible grasp there) and floods again. Uses only the search's
// predicates (GraspFeasibility), not its tree, its FS* bookkeeping or its order.
struct ExactFlood {
  int regrasps_to_goal = -1;  ///< -1: the goal is not reachable
  std::size_t reached = 0;    ///< configurations reached with any number of regrasps
};

ExactFlood exactFlood(const PlanarScene& s, const ArmGrid& grid, int max_levels) {
  GraspFeasibility f(s, grid);
  const int ny = s.ny, nr = s.rotations;
  auto index = [&](const ObjectCell& c) { return (std::size_t(c.ix) * ny + c.iy) * nr + c.ir; };
  auto cellOf = [&](std::size_t i) {
    return ObjectCell{int(i / (std::size_t(ny) * nr)), int(i / nr % ny), int(i % nr)};
  };
  std::unordered_map<std::size_t, std::uint32_t> held;  // grasps that can hold it there so far
  auto flood = [&](std::vector<ObjectCell> queue) {
    while (!queue.empty()) {
      const ObjectCell c = queue.back();
      queue.pop_back();
      const std::uint32_t m = held[index(c)];
      for (int dir = 0; dir < 6; ++dir) {
        ObjectCell d = c;
        const int sign = dir & 1 ? 1 : -1;
        if (dir < 2)
          d.ix += sign;
        else if (dir < 4)
          d.iy += sign;
        else
          d.ir = (d.ir + sign + nr) % nr;
        if (d.ix < 0 || d.iy < 0 || d.ix >= s.nx || d.iy >= s.ny || !f.admissible(d)) continue;
        const std::uint32_t candidates = m & f.feasible(d);
        if (candidates == 0) continue;
        std::uint32_t& hd = held[index(d)];
        const std::uint32_t fresh = f.closeness(c, dir, candidates) & ~hd;
        if (fresh == 0) continue;
        hd |= fresh;
        queue.push_back(d);
      }
    }
  };
  ExactFlood out;
  held[index(s.initial_object)] = f.feasible(s.initial_object);
  flood({s.initial_object});
  for (int level = 0;; ++level) {
    const auto g = held.find(index(s.goal_object));
    if (g != held.end() && g->second != 0 && out.regrasps_to_goal < 0) out.regrasps_to_goal = level;
    if (level >= max_levels) break;
    std::vector<ObjectCell> regrasped;
    for (auto& [i, m] : held) {
      if (m == 0) continue;
      const std::uint32_t fs = f.feasible(cellOf(i));
      if (fs & ~m) {
        m = fs;
        regrasped.push_back(cellOf(i));
      }
    }
    if (regrasped.empty()) break;
    flood(regrasped);
  }
  for (const auto& [i, m] : held) out.reached += m != 0;
  return out;
}

}  // namespace

TEST(Plan2dGeometry, SegmentDistanceMatchesDenseSampling) {
  std::mt19937_64 rng(testutil::seed(5));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < testutil::cases(300); ++c) {
    const Eigen::Vector2d a0(u(rng), u(rng)), a1(u(rng), u(rng)), b0(u(rng), u(rng)), b1(u(rng), u(rng));
    double best = 1e300;
    const int n = 400;
    for (int i = 0; i <= n; ++i) best = std::min(best, pointSegmentDistance2(a0 + (a1 - a0) * (double(i) / n), b0, b1));
    for (int i = 0; i <= n; ++i) best = std::min(best, pointSegmentDistance2(b0 + (b1 - b0) * (double(i) / n), a0, a1));
    const double d = std::sqrt(segmentDistance2(a0, a1, b0, b1));
    // Sampling overestimates by at most half a sample spacing times the crossing angle's factor.
    EXPECT_LE(d, std::sqrt(best) + 1e-12);
    EXPECT_GE(d, std::sqrt(best) - 2.0 * 2.83 / n) << c;
  }
}

TEST(Plan2dGeometry, PlanarArmAgreesWithUrdfForwardKinematicsAndItsInverse) {
  const PlanarScene& s = shippedScene();
  std::mt19937_64 rng(testutil::seed(6));
  for (int a = 0; a < 2; ++a) {
    const PlanarArm& A = s.arms[a];
    const WorkcellArm& wa = s.cell->arms[static_cast<std::size_t>(A.arm)];
    KinematicData data(*wa.model);
    std::uniform_real_distribution<double> u1(A.lower[0], A.upper[0]), u2(A.lower[1], A.upper[1]);
    for (int c = 0; c < testutil::cases(200); ++c) {
      const double q1 = u1(rng), q2 = u2(rng);
      Eigen::VectorXd q = Eigen::VectorXd::Zero(wa.model->nq());
      q[A.q_shoulder] = q1;
      q[A.q_elbow] = q2;
      const Eigen::Isometry3d X = linkPose(*wa.model, data, q, wa.end_effector_link, wa.X_WB);
      EXPECT_LT((A.wrist(q1, q2) - X.translation().head<2>()).norm(), 1e-12);
      // The inverse of the branch with the sign of the bend gives back the angles and the elbow.
      const int sign = std::sin(q2 + A.elbow_angle) >= 0 ? 1 : -1;
      double r1 = 0, r2 = 0;
      Eigen::Vector2d E;
      ASSERT_TRUE(A.inverse(A.wrist(q1, q2), sign, r1, r2, &E));
      EXPECT_NEAR(r1, q1, 1e-9);
      EXPECT_NEAR(r2, q2, 1e-9);
      EXPECT_LT((E - A.elbow(q1)).norm(), 1e-9);
    }
  }
}

TEST(ArmGrid, EveryCellEqualsABruteForceCheckOfItsConfiguration) {
  for (int steps : {16, 24}) {
    const PlanarScene s = coarse(steps);
    const ArmGrid grid(s, {}, 2);
    long long free = 0, mismatches = 0;
    for (int a = 0; a < steps; ++a)
      for (int b = 0; b < steps; ++b)
        for (int c = 0; c < steps; ++c)
          for (int d = 0; d < steps; ++d) {
            const ArmCell cell{a, b, c, d};
            const bool expect = s.systemFree(grid.angles(cell), s.margin);
            free += expect;
            mismatches += expect != grid.isFree(cell);
          }
    EXPECT_EQ(mismatches, 0) << steps;
    EXPECT_EQ(grid.stats().free_cells, free);
    EXPECT_GT(free, 0);
  }
}

TEST(ArmGrid, ComponentsEqualAFloodFillOverCells) {
  const int n = 24;
  const PlanarScene s = coarse(n);
  const ArmGrid grid(s, {}, 1);
  // Independent: a per-cell flood fill with the 8 neighbours of a 4D grid. An axis wraps when its
  // joint turns a full circle; the SCARA's limits do not, so none wraps here.
  auto index = [&](const ArmCell& c) { return ((std::size_t(c[0]) * n + c[1]) * n + c[2]) * n + c[3]; };
  std::vector<int> label(std::size_t(n) * n * n * n, -1);
  int next = 0;
  std::map<int, int> to_grid;  // flood label -> grid label (must be a bijection)
  std::map<int, int> from_grid;
  for (std::size_t i = 0; i < label.size(); ++i) {
    const ArmCell seed{int(i / (n * n * n)), int(i / (n * n) % n), int(i / n % n), int(i % n)};
    if (label[i] >= 0 || !grid.isFree(seed)) continue;
    const int l = next++;
    std::vector<ArmCell> stack{seed};
    label[i] = l;
    while (!stack.empty()) {
      const ArmCell c = stack.back();
      stack.pop_back();
      EXPECT_TRUE(to_grid.emplace(l, grid.component(c)).first->second == grid.component(c));
      for (int axis = 0; axis < 4; ++axis)
        for (int dir : {-1, 1}) {
          ArmCell d = c;
          d[axis] += dir;
          if (d[axis] < 0 || d[axis] >= n || !grid.isFree(d) || label[index(d)] >= 0) continue;
          label[index(d)] = l;
          stack.push_back(d);
        }
    }
    EXPECT_TRUE(from_grid.emplace(to_grid[l], l).second) << "two flood components share grid label " << to_grid[l];
  }
  EXPECT_EQ(next, grid.stats().components);
}

TEST(ArmGrid, PathsToTheSeedAndBetweenCellsMoveOneStepAtATimeThroughFreeCells) {
  const ArmGrid grid(coarse(32), {}, 2);
  std::mt19937_64 rng(testutil::seed(8));
  std::uniform_int_distribution<int> u(0, 31);
  auto randomFree = [&]() {
    for (;;) {
      const ArmCell c{u(rng), u(rng), u(rng), u(rng)};
      if (grid.isFree(c)) return c;
    }
  };
  auto checkSteps = [&](const std::vector<ArmCell>& path) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      ASSERT_TRUE(grid.isFree(path[i]));
      if (i == 0) continue;
      int changed = 0, total = 0;
      for (int k = 0; k < 4; ++k) {
        changed += path[i][k] != path[i - 1][k];
        total += std::abs(path[i][k] - path[i - 1][k]);
      }
      ASSERT_EQ(changed, 1);
      ASSERT_EQ(total, 1);
    }
  };
  for (int c = 0; c < testutil::cases(100); ++c) {
    const ArmCell a = randomFree();
    const std::vector<ArmCell> to_seed = grid.pathToSeed(a);
    EXPECT_EQ(to_seed.front(), a);
    checkSteps(to_seed);
    for (const auto& x : to_seed) EXPECT_EQ(grid.component(x), grid.component(a));
    ArmCell b = randomFree();
    if (grid.component(b) != grid.component(a)) {
      EXPECT_THROW(grid.cellPath(a, b), Error);
      continue;
    }
    const std::vector<ArmCell> ab = grid.cellPath(a, b);
    EXPECT_EQ(ab.front(), a);
    EXPECT_EQ(ab.back(), b);
    checkSteps(ab);
  }
}

TEST(Nf1, ReproducesThesisFigureA2) {
  // Figure A.2: 8 rows x 10 columns, goal at row 3 column 2, a 3 x 2 block at rows 3-5,
  // columns 5-6; numbers from the figure (-1: blocked).
  const int expected[8][10] = {{3, 2, 3, 4, 5, 6, 7, 8, 9, 10},     {2, 1, 2, 3, 4, 5, 6, 7, 8, 9},
                               {1, 0, 1, 2, -1, -1, 7, 8, 9, 10},   {2, 1, 2, 3, -1, -1, 8, 9, 10, 11},
                               {3, 2, 3, 4, -1, -1, 9, 10, 11, 12}, {4, 3, 4, 5, 6, 7, 8, 9, 10, 11},
                               {5, 4, 5, 6, 7, 8, 9, 10, 11, 12},   {6, 5, 6, 7, 8, 9, 10, 11, 12, 13}};
  const int nx = 10, ny = 8;  // x = column, y = row
  std::vector<std::uint8_t> blocked(nx * ny, 0);
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y) blocked[std::size_t(x) * ny + y] = expected[y][x] < 0;
  const std::vector<int> V = nf1(blocked, nx, ny, 1, 2, 1000);
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y)
      EXPECT_EQ(V[std::size_t(x) * ny + y], expected[y][x] < 0 ? 1000 : expected[y][x]) << x << "," << y;
}

TEST(Plan2d, ShippedExampleSucceedsBothWaysAndEveryPathValidates) {
  const PlanarScene& s = shippedScene();
  const ArmGrid grid(s);
  EXPECT_EQ(grid.stats().cells, 128LL * 128 * 128 * 128);
  Plan2dOptions plain, min;
  min.min_regrasps = true;
  const Plan2dResult a = plan(s, grid, plain), b = plan(s, grid, min);
  ASSERT_EQ(a.status, Plan2dStatus::Success) << a.reason;
  ASSERT_EQ(b.status, Plan2dStatus::Success) << b.reason;
  EXPECT_LE(b.regrasps, a.regrasps);
  EXPECT_LT(b.regrasps, a.regrasps) << "the example is chosen so that minimising matters";
  EXPECT_EQ(b.search_regrasps, b.regrasps);
  for (const Plan2dResult* r : {&a, &b}) {
    EXPECT_EQ(r->path.transferCount(), r->transfers);
    EXPECT_EQ(r->path.segments.size(), std::size_t(2 * r->transfers + 1));
    const ValidationReport v = validatePath(*s.cell, r->path);
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
    EXPECT_LT(v.worst_grasp_error, 1e-9);
    EXPECT_GT(v.samples, v.segments);
  }
  // Deterministic, and the file keeps the joint values bit for bit (orientations go through a
  // quaternion: to 1e-15).
  const Plan2dResult again = plan(s, grid, min);
  EXPECT_EQ(toJson(again.path), toJson(b.path));
  const std::string file = tempDir() + "/roundtrip.json";
  std::ofstream(file) << toJson(b.path);
  const ManipulationPath back = readManipulationPath(file);
  ASSERT_EQ(back.segments.size(), b.path.segments.size());
  for (std::size_t i = 0; i < back.segments.size(); ++i) {
    ASSERT_EQ(back.segments[i].configs.size(), b.path.segments[i].configs.size());
    EXPECT_EQ(back.segments[i].kind, b.path.segments[i].kind);
    for (std::size_t k = 0; k < back.segments[i].configs.size(); ++k) {
      const SystemConfig &x = back.segments[i].configs[k], &y = b.path.segments[i].configs[k];
      for (std::size_t a = 0; a < x.arms.size(); ++a) EXPECT_EQ(x.arms[a], y.arms[a]);
      EXPECT_LT((x.object.matrix() - y.object.matrix()).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(Plan2d, MinimisedRegraspsEqualAnExactSearchOverGraspStates) {
  const PlanarScene& s = shippedScene();
  const ArmGrid grid(s);
  Plan2dOptions min;
  min.min_regrasps = true;
  const Plan2dResult a = plan(s, grid, {}), b = plan(s, grid, min);
  ASSERT_EQ(b.status, Plan2dStatus::Success);
  const ExactFlood exact = exactFlood(s, grid, a.regrasps);
  EXPECT_EQ(exact.regrasps_to_goal, b.regrasps);
  EXPECT_LE(exact.regrasps_to_goal, a.regrasps);
}

TEST(Plan2d, EachKindOfFailureHasItsOwnReason) {
  struct Case {
    std::string name;
    std::vector<std::pair<std::string, std::string>> edits;
    Plan2dStatus status;
    std::string text;
  };
  const std::vector<Case> cases = {
      {"components",
       {{"  - name: floor\n",
         "  - name: divider\n    xyz: [-0.2, 0.3, 0.5]\n    shapes: [{cylinder: {radius: 0.04, "
         "length: 1.0}}]\n  - name: floor\n"},
        {"obstacles: [post_a, post_b, post_c]", "obstacles: [post_a, post_b, post_c, divider]"},
        {"  object: {xyz: [0.25, 0.45, 0.08], rpy: [0, 0, 90]}\n  resting_on: floor\n  arms: {left: home, right: home}",
         "  object: {xyz: [0.25, 0.45, 0.08], rpy: [0, 0, 90]}\n  resting_on: floor\n  arms: {left: [30, 20, 0, 0], "
         "right: home}"}},
       Plan2dStatus::DifferentComponents,
       "lie in different connected components of the arms' free space"},
      {"start_arms_blocked",
       {{"  - name: floor\n",
         "  - name: close_post\n    xyz: [-0.366, 0.167, 0.5]\n    shapes: [{cylinder: {radius: "
         "0.03, length: 1.0}}]\n  - name: floor\n"},
        {"obstacles: [post_a, post_b, post_c]", "obstacles: [post_a, post_b, post_c, close_post]"}},
       Plan2dStatus::StartArmsBlocked,
       "the arms' initial configuration (160.0, 15.0, 20.0, -15.0 deg) is not on a free cell of the arm grid"},
      {"start_out_of_reach",
       {{"  object: {xyz: [-0.25, 0.45, 0.08]}", "  object: {xyz: [-0.70, 0.45, 0.08]}"}},
       Plan2dStatus::NoGraspAtStart,
       "no grasp assignment of the 24 holds the object at its initial configuration (x -0.700 m, y 0.450 m"},
      {"goal_out_of_reach",
       {{"  object: {xyz: [0.25, 0.45, 0.08], rpy: [0, 0, 90]}",
         "  object: {xyz: [0.70, 0.45, 0.08], rpy: [0, 0, 90]}"}},
       Plan2dStatus::NoGraspAtGoal,
       "holds the object at its goal configuration (x 0.700 m, y 0.450 m, theta 90.00 deg)"},
  };
  for (const Case& c : cases) {
    const PlanarScene s = loadPlanarScene(variant(c.name, c.edits));
    const Plan2dResult r = plan(s);
    EXPECT_EQ(r.status, c.status) << c.name << ": " << r.reason;
    EXPECT_NE(r.reason.find(c.text), std::string::npos) << c.name << ": " << r.reason;
    EXPECT_TRUE(r.path.segments.empty());
  }
}

TEST(Plan2d, NoPathAfterExploringTheGridInTheShippedBlockedScene) {
  const PlanarScene s = loadPlanarScene(testutil::sourcePath("assets/scenes/scara_2d_blocked.yaml"));
  for (bool minimise : {false, true}) {
    Plan2dOptions o;
    o.min_regrasps = minimise;
    const Plan2dResult r = plan(s, o);
    EXPECT_EQ(r.status, Plan2dStatus::GoalUnreachable) << r.reason;
    EXPECT_NE(r.reason.find("the object cannot reach its goal on the grid: BFP* explored all"), std::string::npos)
        << r.reason;
    EXPECT_GT(r.reachable_cells, 10000u);
    EXPECT_EQ(r.grid_cells, 200u * 200u * 128u);
  }
  // Resolution completeness (section 3.8): BFP* reached exactly the configurations an
  // exhaustive flood over (configuration, grasp) states with any number of regrasps reaches.
  const ArmGrid grid(s);
  const Plan2dResult r = plan(s, grid, {});
  const ExactFlood exact = exactFlood(s, grid, 1000);
  EXPECT_EQ(exact.regrasps_to_goal, -1);
  EXPECT_EQ(exact.reached, r.reachable_cells);
}

TEST(Plan2dScene, ProblemsAreLocatedAndNamed) {
  const std::string off =
      errorOf(variant("off_grid", {{"  object: {xyz: [-0.25, 0.45, 0.08]}", "  object: {xyz: [-0.253, 0.45, 0.08]}"}}));
  EXPECT_NE(off.find("off_grid.yaml:50:11: error: initial object: (-0.253, 0.45, 0 deg) is not on the planning grid; "
                     "the nearest grid configuration is (-0.25, 0.45, 0 deg)"),
            std::string::npos)
      << off;
  const std::string grasp =
      errorOf(variant("bad_grasp", {{"grasps: [end, middle, front]", "grasps: [end, middle, frnt]"}}));
  EXPECT_NE(grasp.find("error: plan2d grasps: object 'bar' has no grasp location 'frnt' (it has: end, middle, front)"),
            std::string::npos)
      << grasp;
  const std::string box =
      errorOf(variant("box_obstacle", {{"obstacles: [post_a, post_b, post_c]", "obstacles: [post_a, floor]"}}));
  EXPECT_NE(box.find("plan2d obstacles: obstacle 'floor' has a box that is not a vertical cylinder"), std::string::npos)
      << box;
  const std::string radius = errorOf(variant("radius", {{"link_radius: [0.06, 0.05]", "link_radius: [0.06, -1]"}}));
  EXPECT_NE(radius.find("plan2d link_radius: both radii must be positive"), std::string::npos) << radius;
  const std::string none = errorOf(testutil::sourcePath("assets/scenes/three_puma_box.yaml"));
  EXPECT_NE(none.find("scene 'three_puma_box': no plan2d: section"), std::string::npos) << none;
}

TEST(Validator, FindsEveryKindOfBrokenPath) {
  const PlanarScene& s = shippedScene();
  const Plan2dResult r = plan(s);
  ASSERT_EQ(r.status, Plan2dStatus::Success);
  auto problemsOf = [&](const ManipulationPath& p) {
    std::string all;
    for (const auto& x : validatePath(*s.cell, p).problems) all += x.message + "\n";
    return all;
  };
  ASSERT_EQ(problemsOf(r.path), "");
  {  // the object moves in a transit path
    ManipulationPath p = r.path;
    p.segments[0].configs.back().object.translation().x() += 0.01;
    EXPECT_NE(problemsOf(p).find("the object moves (by 0.01) in a transit path"), std::string::npos) << problemsOf(p);
  }
  {  // a working arm lets go of its grasp point
    ManipulationPath p = r.path;
    p.segments[1].configs[3].arms[0][0] += 0.001;
    EXPECT_NE(problemsOf(p).find("segment 1, configuration 3: arm 'left' is"), std::string::npos) << problemsOf(p);
    EXPECT_NE(problemsOf(p).find("away from grasp"), std::string::npos);
  }
  {  // an arm through a post
    ManipulationPath p = r.path;
    SystemConfig& q = p.segments[0].configs[1];
    q.arms[0][0] = std::atan2(0.55, 0.31);  // the left arm stretched straight through post_c
    q.arms[0][1] = 0.0;
    EXPECT_NE(problemsOf(p).find("collision: "), std::string::npos) << problemsOf(p);
    // The problems are structured: which segment and configuration, which bodies, what kind.
    bool located = false;
    for (const auto& x : validatePath(*s.cell, p).problems)
      if (x.kind == ValidationProblem::Kind::Collision) {
        EXPECT_EQ(x.segment, 0);
        EXPECT_EQ(x.configuration, 1);
        ASSERT_EQ(x.bodies.size(), 2u);
        EXPECT_NE(x.message.find(x.bodies[0]), std::string::npos) << x.message;
        located = true;
      } else if (x.kind == ValidationProblem::Kind::MotionCollision) {
        EXPECT_GE(x.t, 0.0);
        EXPECT_LE(x.t, 1.0);
        EXPECT_EQ(x.segment, 0);
      }
    EXPECT_TRUE(located);
    EXPECT_STREQ(toString(ValidationProblem::Kind::MotionCollision), "motion collision");
  }
  {  // joint limits, start state, alternation
    ManipulationPath p = r.path;
    p.segments[0].configs.front().arms[0][0] = -0.5;
    const std::string text = problemsOf(p);
    EXPECT_NE(text.find("segment 0, configuration 0: arm 'left' is outside its joint limits"), std::string::npos)
        << text;
    EXPECT_NE(text.find("the path does not start at the scene's initial state"), std::string::npos) << text;
    ManipulationPath q = r.path;
    q.segments[1].kind = PathSegment::Kind::Transit;
    EXPECT_NE(problemsOf(q).find("are both transit paths"), std::string::npos);
  }
}

TEST(ManipulationPathFile, BadFilesAreNamedWithTheirPlace) {
  const std::string dir = tempDir();
  auto errorOfFile = [&](const std::string& name, const std::string& text) {
    const std::string f = dir + "/" + name;
    std::ofstream(f) << text;
    try {
      readManipulationPath(f);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOfFile("syntax.json", "{\n  \"format\": ,").find("syntax.json:2:13: error: JSON syntax (byte 15)"),
            std::string::npos)
      << errorOfFile("syntax.json", "{\n  \"format\": ,");
  EXPECT_NE(
      errorOfFile("format.json", "{\"format\": \"other\"}").find("format: expected \"taskanim-manipulation-path\""),
      std::string::npos);
  const std::string head =
      "{\"format\": \"taskanim-manipulation-path\", \"version\": 1, \"planner\": \"plan2d\", \"scene\": \"x.yaml\", "
      "\"arms\": [\"a\"], \"segments\": [{\"kind\": \"transit\", \"grasps\": [], \"configurations\": [";
  EXPECT_NE(errorOfFile("q.json", head + "{\"q\": [[0, \"x\"]], \"object\": [0,0,0,1,0,0,0]}]}]}")
                .find("segments[0].configurations[0].q[0][1]: expected a number, got \"x\""),
            std::string::npos);
  EXPECT_NE(errorOfFile("quat.json", head + "{\"q\": [[0]], \"object\": [0,0,0,2,0,0,0]}]}]}")
                .find("segments[0].configurations[0].object: the orientation quaternion is not of unit length"),
            std::string::npos);
  EXPECT_NE(errorOfFile("empty.json", "").find("empty.json:1:1: error: JSON syntax"), std::string::npos);
  // Rests are inner configurations, in order.
  const std::string three = "{\"q\": [[0]], \"object\": [0,0,0,1,0,0,0]}, {\"q\": [[0.5]], \"object\": [0,0,0,1,0,0,0]}, "
                            "{\"q\": [[1]], \"object\": [0,0,0,1,0,0,0]}]";
  const std::string rested = head.substr(0, head.size() - std::string("\"configurations\": [").size());
  EXPECT_NE(errorOfFile("rest.json", rested + "\"rests\": [2], \"configurations\": [" + three + "}]}")
                .find("segments[0].rests[0]: a rest is the index of an inner configuration, after the one before it "
                      "(1 to 1), got 2"),
            std::string::npos)
      << errorOfFile("rest.json", rested + "\"rests\": [2], \"configurations\": [" + three + "}]}");
}

TEST(ManipulationPathFile, RestsAreWrittenInVersion4AndReadBack) {
  ManipulationPath path;
  path.planner = "plan3d";
  path.scene = "x.yaml";
  path.arms = {"a"};
  PathSegment seg;
  for (double q : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    SystemConfig c;
    c.arms = {Eigen::VectorXd::Constant(1, q)};
    seg.configs.push_back(c);
  }
  path.segments = {seg};
  EXPECT_NE(toJson(path).find("\"version\": 1"), std::string::npos);  // no rests: the lowest version
  path.segments[0].rests = {1, 3};
  const std::string text = toJson(path);
  EXPECT_NE(text.find("\"version\": 4"), std::string::npos);
  const std::string f = tempDir() + "/rests.json";
  std::ofstream(f) << text;
  EXPECT_EQ(readManipulationPath(f).segments[0].rests, (std::vector<int>{1, 3}));
}
