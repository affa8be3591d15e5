// The planners' shared parts: grasp assignments and masks, section 3.5's transfer runs (the
// fewest, checked against an exhaustive count), shortcut smoothing and paths on which no joint
// turns back more than once.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <limits>

#include "planner/core/random.hpp"
#include "planner/grasp/grasp_assignment.hpp"
#include "planner/search/open_list.hpp"
#include "planner/search/fewest_turns.hpp"
#include "planner/search/regrasps.hpp"
#include "planner/search/shortcut.hpp"
#include "planner/search/transfer_runs.hpp"
#include "test_util.hpp"

using namespace planner;

TEST(GraspAssignment, WorkingAndFreeManipulatorsAndMasks) {
  const GraspAssignment g{{{0, 3, 1}, {2, 0, 0}}};
  ASSERT_NE(g.of(2), nullptr);
  EXPECT_EQ(g.of(2)->location, 0);
  EXPECT_EQ(g.of(1), nullptr);  // free
  std::vector<int> bits;
  forEachGrasp(GraspMask(0b101001) | (GraspMask(1) << 63), [&](int i) { bits.push_back(i); });
  EXPECT_EQ(bits, (std::vector<int>{0, 3, 5, 63}));
  EXPECT_EQ(graspCount(GraspMask(0b1011)), 3);
}

namespace {

// The fewest runs that cover the path, by dynamic programming over every (configuration, grasp).
int fewestRuns(const std::vector<GraspMask>& feasible, const std::vector<GraspMask>& carried) {
  const std::size_t n = feasible.size();
  std::vector<int> best(n, std::numeric_limits<int>::max());
  best[0] = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (best[i] == std::numeric_limits<int>::max()) continue;
    forEachGrasp(feasible[i], [&](int g) {
      for (std::size_t j = i + 1; j < n && ((carried[j] >> g) & 1u); ++j) best[j] = std::min(best[j], best[i] + 1);
    });
  }
  return best[n - 1];
}

}  // namespace

TEST(TransferRuns, GreedyRunsAreTheFewestAndCoverThePath) {
  Rng rng(testutil::seed(17));
  for (int t = 0; t < testutil::cases(300); ++t) {
    const std::size_t n = 2 + static_cast<std::size_t>(rng.uniform(0, 30));
    std::vector<GraspMask> feasible(n), carried(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      feasible[i] = static_cast<GraspMask>(rng.uniform(1, 64));
      if (i > 0) carried[i] = feasible[i] & static_cast<GraspMask>(rng.uniform(0, 64));
    }
    // Runs can continue where the grasp both holds on and carries; make the path passable.
    for (std::size_t i = 1; i < n; ++i)
      if ((carried[i] & feasible[i - 1]) == 0)
        carried[i] |= feasible[i - 1] & feasible[i] ? feasible[i - 1] & feasible[i] : 0;
    const int optimum = fewestRuns(feasible, carried);
    const auto runs = longestRuns(feasible, carried);
    if (optimum == std::numeric_limits<int>::max()) {
      EXPECT_FALSE(runs.has_value());
      continue;
    }
    ASSERT_TRUE(runs.has_value());
    EXPECT_EQ(static_cast<int>(runs->size()), optimum);
    std::size_t at = 0;
    for (const auto& r : *runs) {
      EXPECT_EQ(r.from, at);
      EXPECT_TRUE((feasible[r.from] >> r.grasp) & 1u);
      for (std::size_t j = r.from + 1; j <= r.to; ++j) EXPECT_TRUE((carried[j] >> r.grasp) & 1u);
      at = r.to;
    }
    EXPECT_EQ(at, n - 1);
  }
}

TEST(Shortcut, KeepsTheEndsAndOnlyFreeSegments) {
  // Points on a zigzag; a segment is free when it does not cross the wall x = 5 between y 2..8.
  auto free = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    if ((a.x() - 5) * (b.x() - 5) >= 0) return true;
    const double t = (5 - a.x()) / (b.x() - a.x());
    const double y = a.y() + t * (b.y() - a.y());
    return y < 2 || y > 8;
  };
  std::vector<Eigen::Vector2d> w;
  for (int i = 0; i <= 10; ++i) w.emplace_back(i, i % 2 == 0 ? 0.0 : 1.0);
  w.insert(w.begin() + 5, Eigen::Vector2d(4.5, 9.5));
  w.insert(w.begin() + 6, Eigen::Vector2d(5.5, 9.5));
  const std::size_t before = w.size();
  const auto first = w.front(), last = w.back();
  shortcutPath(w, free);
  EXPECT_LT(w.size(), before);
  EXPECT_EQ(w.front(), first);
  EXPECT_EQ(w.back(), last);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) EXPECT_TRUE(free(w[i], w[i + 1])) << i;
  // Nothing to do for a path of two points; every detour of a free path is cut.
  std::vector<Eigen::Vector2d> two{{0, 0}, {1, 0}};
  shortcutPath(two, free);
  EXPECT_EQ(two.size(), 2u);
  std::vector<Eigen::Vector2d> detour{{0, 0}, {1, 3}, {2, 0}, {3, 3}, {4, 0}};
  shortcutPath(detour, [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
  EXPECT_LE(detour.size(), 3u);
}

// The state carried along the path (shortcutPathFrom): each motion is checked from the state
// the path so far brings, shortcuts included; once a step of the path is refused from it, the
// rest of the pass is checked without one (null).
TEST(Shortcut, TheCarriedStateFollowsThePathAndIsDroppedWhereAStepRefusesIt) {
  // Points 0..6 on a line; the state is the distance travelled so far. From a known state a
  // motion is allowed while the travel stays within 10; from none, any motion of one step is.
  std::vector<int> w{0, 1, 2, 3, 4, 5, 6};
  std::vector<std::pair<int, int>> unknown;  // motions checked without a state
  shortcutPathFrom(w, std::optional<int>(0), [&](int a, int b, const int* from) -> std::optional<int> {
    if (!from) {
      unknown.emplace_back(a, b);
      return b - a == 1 ? std::optional<int>(0) : std::nullopt;
    }
    return *from + (b - a) <= 10 ? std::optional<int>(*from + (b - a)) : std::nullopt;
  });
  EXPECT_EQ(w, (std::vector<int>{0, 3, 6}));  // 0 -> 3 -> 6 travels 6: the first pass cuts both halves
  EXPECT_TRUE(unknown.empty());

  // A budget of 2: the pass's first shortcut (0 -> 3) is refused and the steps 0 -> 1 -> 2 use it
  // up; the step 2 -> 3 is refused from the state, and what follows is checked without one.
  std::vector<int> v{0, 1, 2, 3, 4, 5, 6};
  unknown.clear();
  shortcutPathFrom(v, std::optional<int>(0), [&](int a, int b, const int* from) -> std::optional<int> {
    if (!from) {
      unknown.emplace_back(a, b);
      return b - a == 1 ? std::optional<int>(0) : std::nullopt;
    }
    return *from + (b - a) <= 2 ? std::optional<int>(*from + (b - a)) : std::nullopt;
  });
  EXPECT_EQ(v, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  ASSERT_FALSE(unknown.empty());
  EXPECT_EQ(unknown.front(), std::make_pair(3, 6));
}

TEST(OpenList, SmallestKeyFirstAndTiesInInsertionOrder) {
  OpenList open;
  open.push(2.0, 10);
  open.push(1.0, 11);
  open.push(2.0, 12);
  open.push(1.0, 13);
  EXPECT_EQ(open.size(), 4u);
  std::vector<int> order;
  while (!open.empty()) order.push_back(open.pop());
  EXPECT_EQ(order, (std::vector<int>{11, 13, 10, 12}));
}

TEST(Regrasps, FsStarNarrowsThenRestartsWithARegrasp) {
  RegraspCount c{0b0111, 0};
  c = afterStep(c, 0b0110);  // grasps 1 and 2 carry it on
  EXPECT_EQ(c.held, 0b0110u);
  EXPECT_EQ(c.regrasps, 0);
  c = afterStep(c, 0b1000);  // only grasp 3: a regrasp at the parent
  EXPECT_EQ(c.held, 0b1000u);
  EXPECT_EQ(c.regrasps, 1);
  EXPECT_TRUE(dominates({0b1100, 1}, {0b0100, 1}));   // no more regrasps, superset of FS*
  EXPECT_FALSE(dominates({0b1100, 2}, {0b0100, 1}));  // more regrasps
  EXPECT_FALSE(dominates({0b1000, 0}, {0b0100, 1}));  // not a superset
}

TEST(FewestTurns, CountsTurnsPerJointAndIgnoresJitter) {
  const std::vector<Eigen::VectorXd> zigzag{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 0),
                                            Eigen::Vector2d(3, 1), Eigen::Vector2d(3.001, 0.999)};
  EXPECT_EQ(legTurns(zigzag), 2);  // y: up, down, up; the last step back is jitter (under kReversal)
  EXPECT_EQ(legTurns({zigzag[0], zigzag[1]}), 0);
  EXPECT_EQ(legTurns({zigzag[0], zigzag[1], zigzag[2]}), 1);
}

namespace {

// Whether segment a-b keeps out of every disc (centre, radius): exactly, by the nearest point.
bool clearOfDiscs(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<Eigen::Vector3d>& discs) {
  for (const auto& d : discs) {
    const Eigen::Vector2d c = d.head<2>(), ab = b - a;
    const double t = std::clamp((c - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
    if ((a + t * ab - c).norm() < d.z()) return false;
  }
  return true;
}

}  // namespace

TEST(FewestTurns, WanderingFreePathsBecomeFreeOnesThatTurnEachJointAtMostOnce) {
  // Discs on the line between the ends, a free path wandering above them (a random planner's).
  Rng rng(testutil::seed(11));
  int done = 0, wandering = 0;
  const int n = testutil::cases(50);
  for (int c = 0; c < n; ++c) {
    std::vector<Eigen::Vector3d> discs;
    for (int k = 0; k < 1 + static_cast<int>(rng.below(3)); ++k)
      discs.emplace_back(rng.uniform(-1.0, 1.0), rng.uniform(-0.3, 0.3), rng.uniform(0.2, 0.5));
    const auto free = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return clearOfDiscs(a, b, discs); };
    std::vector<Eigen::VectorXd> path{Eigen::Vector2d(-2.0, 0.0)};
    for (int k = 0; k < 9; ++k) path.push_back(Eigen::Vector2d(-1.8 + 0.4 * k + rng.uniform(-0.3, 0.3), rng.uniform(1.0, 2.0)));
    path.push_back(Eigen::Vector2d(2.0, 0.0));
    bool path_free = true;
    for (std::size_t i = 1; i < path.size(); ++i) path_free = path_free && free(path[i - 1], path[i]);
    if (!path_free || legTurns(path) <= 1) continue;
    ++wandering;
    const auto out = fewestTurns(path, free);
    if (!out) continue;
    EXPECT_EQ(out->front(), path.front());
    EXPECT_EQ(out->back(), path.back());
    EXPECT_LE(legTurns(*out), 1) << c;
    for (std::size_t i = 1; i < out->size(); ++i) EXPECT_TRUE(free((*out)[i - 1], (*out)[i])) << c;
    ++done;
  }
  EXPECT_GT(wandering, n / 2);
  EXPECT_GE(done, wandering * 9 / 10);  // a via high above the discs is nearly always free
  // Where only the path's own legs are free, there is no such path: nothing.
  const std::vector<Eigen::VectorXd> zigzag{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 0),
                                            Eigen::Vector2d(3, 1), Eigen::Vector2d(4, 0)};
  const auto own_legs = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    for (std::size_t i = 1; i < zigzag.size(); ++i)
      if (a == zigzag[i - 1] && b == zigzag[i]) return true;
    return false;
  };
  EXPECT_FALSE(fewestTurns(zigzag, own_legs));
}
