// The carry certifier against the dense check it stands in for: on paths of two moving arms and
// a moving box in the PUMA cell, and on a box slid along the table microns above it, its answer
// is the validator's checker's at the fine step (CollisionContext::checkSegment), and most
// motions are certified without samples.

#include <gtest/gtest.h>

#include "planner/collision/collision_world.hpp"
#include "planner/plan3d/carry_certifier.hpp"
#include "puma_cell.hpp"
#include "test_util.hpp"

using namespace planner;
using planner::plan3d::CarryCertifier;

namespace {

constexpr double kStep = 0.001;

bool denseFree(CollisionContext& ctx, const std::vector<SystemConfig>& path) {
  if (ctx.check(path[0]).collision) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (ctx.checkSegment(path[i - 1], path[i], kStep).collision) return false;
  return true;
}

const CarryCertifier::Allowance kNothing = [](const SystemConfig&, const SystemConfig&) { return ContactAllowance{}; };

// The PUMA cell, its validator's checker and a carry certifier of it.
struct CarryCertifierTest : ::testing::Test {
  CollisionWorldPtr world = testutil::threePumaCell();
  CollisionContext ctx{world};
  CarryCertifier carry{world};
  KinematicModelPtr puma = testutil::robot("puma560");
};

}  // namespace

TEST_F(CarryCertifierTest, AnswersAsTheDenseCheckOnRandomCarries) {
  Rng rng(testutil::seed(17));
  int free_paths = 0, blocked = 0, motions = 0;
  for (int k = 0; k < testutil::cases(60); ++k) {
    std::vector<SystemConfig> path{testutil::randomPumaCellState(*puma, rng)};
    for (int i = 0; i < 2; ++i) {
      SystemConfig next = path.back();
      for (int a = 0; a < 2; ++a) next.arms[a] += 0.1 * (sampleConfiguration(*puma, rng) - next.arms[a]);
      next.object.translation() += Eigen::Vector3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      next.object.linear() = Eigen::AngleAxisd(rng.uniform(-0.3, 0.3), Eigen::Vector3d::UnitZ()).toRotationMatrix() * next.object.linear();
      path.push_back(next);
    }
    const bool dense = denseFree(ctx, path);
    EXPECT_EQ(carry.free(ctx, path, kNothing, kStep), dense) << "path " << k;
    free_paths += dense;
    blocked += !dense;
    motions += dense ? 2 : 0;
  }
  EXPECT_GT(free_paths, 5);
  EXPECT_GT(blocked, 5);
  EXPECT_GT(carry.stats().motions, 0u);
  EXPECT_LT(carry.sampled(), static_cast<std::size_t>(motions / 2)) << "most free motions certified without samples";
}

// The box slid along the table 2 microns above it, then lowered into it by 1 micron: left out
// by the certifier, sampled, and answered as the dense check answers (free, then not).
TEST_F(CarryCertifierTest, AGrazeAlongTheTableIsSampled) {
  Rng rng(testutil::seed(6));
  const double rest = 0.45 + 0.06;
  std::vector<SystemConfig> path(2);
  for (int tries = 0; tries < 1000; ++tries) {
    path[0] = testutil::randomPumaCellState(*puma, rng);
    path[0].object = testutil::translation(-0.2, 0, rest + 2e-6);
    path[1] = path[0];
    path[1].object = testutil::translation(0.2, 0.05, rest + 2e-6);
    if (denseFree(ctx, path)) break;
  }
  ASSERT_TRUE(denseFree(ctx, path));
  EXPECT_TRUE(carry.free(ctx, path, kNothing, kStep));
  EXPECT_EQ(carry.sampled(), 1u);
  path[1].object = testutil::translation(0.2, 0.05, rest - 1e-6);
  EXPECT_FALSE(denseFree(ctx, path));
  EXPECT_FALSE(carry.free(ctx, path, kNothing, kStep));
}
