#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "planner/collision/collision_world.hpp"
#include "planner/model/kinematics.hpp"
#include "puma_cell.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

PlacedShape placed(Shape shape, const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) {
  PlacedShape s;
  s.shape = std::move(shape);
  s.X_BS.translation() = p;
  return s;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << x, y, z;
  return X;
}

// planar3 at the origin and a sphere of radius 0.1 on its forearm's line at x = 1.5.
std::shared_ptr<CollisionWorld> planarWorld() {
  auto world = std::make_shared<CollisionWorld>();
  world->addArm("arm", testutil::robot("planar3"), Eigen::Isometry3d::Identity());
  world->addObstacle("ball", {placed(Shape::sphere(0.1))}, at(1.5, 0, 0));
  return world;
}

SystemConfig planar(double q1, double q2 = 0, double q3 = 0) {
  SystemConfig c;
  c.arms.push_back(Eigen::Vector3d(q1, q2, q3));
  c.object = at(0, 5, 0);
  return c;
}

}  // namespace

TEST(Collision, ArmAgainstObstacleHandComputed) {
  CollisionContext ctx(planarWorld());
  const auto hit = ctx.check(planar(0.0));
  ASSERT_TRUE(hit.collision);
  EXPECT_EQ(hit.describe(ctx.world()), "arm/link_B hits ball");
  EXPECT_FALSE(ctx.check(planar(0.3)).collision);
  // Lifting by theta puts the ball 1.5 sin(theta) from link B's axis; minus half the link's
  // thickness (0.03) and the radius (0.1).
  for (double theta : {0.15, 0.2, 0.35}) {
    const DistanceReport d = ctx.distance(planar(theta));
    EXPECT_NEAR(d.distance, 1.5 * std::sin(theta) - 0.13, 1e-5) << theta;  // FCL's GJK tolerance
    EXPECT_EQ(ctx.world().body(d.pair.first).name + " " + ctx.world().body(d.pair.second).name, "arm/link_B ball");
  }
  EXPECT_LE(ctx.distance(planar(0.0)).distance, 0.0);
}

TEST(Collision, SelfCollisionAndAdjacency) {
  auto world = planarWorld();
  CollisionContext ctx(world);
  // Adjacent links (and the motor housings welded to them) are allowed.
  const auto A = *world->findBody("arm/link_A"), B = *world->findBody("arm/link_B"), C = *world->findBody("arm/link_C");
  EXPECT_TRUE(world->allowed(A, B));
  EXPECT_TRUE(world->allowed(B, *world->findBody("arm/elbow_motor")));
  EXPECT_TRUE(world->allowed(C, *world->findBody("arm/wrist_motor")));
  EXPECT_FALSE(world->allowed(A, C));
  // Folding the elbow back by pi - 0.05 lays link C over link A (z 0.02 .. 0.10 against +-0.03).
  const auto folded = ctx.check(planar(0.0, M_PI - 0.05, 0.0), {}, true);
  ASSERT_TRUE(folded.collision);
  bool a_c = false;
  for (const auto& p : folded.pairs) a_c |= (p == BodyPair{A, C});
  EXPECT_TRUE(a_c) << folded.describe(*world);
  // Overriding: allowing the pair silences it.
  world->allow(A, C);
  const auto after = ctx.check(planar(0.0, M_PI - 0.05, 0.0), {}, true);
  for (const auto& p : after.pairs) EXPECT_NE(p, (BodyPair{A, C}));
}

TEST(Collision, SegmentsAreCheckedAtTheResolution) {
  CollisionContext ctx(planarWorld());
  // Sweeping from +0.5 to -0.5 rad crosses the ball (free at both ends).
  const auto sweep = ctx.checkSegment(planar(0.5), planar(-0.5), 0.01);
  ASSERT_TRUE(sweep.collision);
  EXPECT_NEAR(sweep.t, 0.5, 0.1);
  EXPECT_LT(sweep.samples, 5);  // the middle is checked early
  const auto free = ctx.checkSegment(planar(0.5), planar(0.6), 0.01);
  EXPECT_FALSE(free.collision);
  EXPECT_EQ(free.samples, 11);  // 0.1 rad at 0.01 rad: 10 steps, 11 samples
  EXPECT_ERROR_CONTAINS(ctx.checkSegment(planar(0.5), planar(0.6), 0.0), "resolution must be positive");
}

TEST(Collision, ObjectGraspAllowanceAndMeshes) {
  auto world = std::make_shared<CollisionWorld>();
  world->addArm("puma", testutil::robot("puma560"), Eigen::Isometry3d::Identity());
  const int box = world->addObject("box", {placed(Shape::box(Eigen::Vector3d(0.1, 0.1, 0.1)))});
  const int wall = world->addObstacle("wall", {placed(Shape::box(Eigen::Vector3d(0.1, 2, 2)))}, at(0.45, 0, 0.8));
  CollisionContext ctx(world);
  SystemConfig q;
  q.arms.push_back((Eigen::VectorXd(6) << 0, -M_PI / 2, M_PI / 2, 0, 0, 0).finished());
  q.object = at(-2, 0, 0);
  EXPECT_FALSE(ctx.check(q).collision) << ctx.check(q).describe(*world);
  // The box in the gripper: a collision unless the grasp contact is allowed.
  const int tool_link = *world->findBody("puma/link_6");
  ctx.setConfiguration(q);
  q.object = ctx.bodyPoses()[static_cast<std::size_t>(tool_link)] * at(0, 0, 0.1);
  const auto grasped = ctx.check(q, {}, true);
  ASSERT_TRUE(grasped.collision);
  EXPECT_EQ(grasped.describe(*world), "puma/link_6 hits box");
  EXPECT_FALSE(ctx.check(q, {{tool_link, box}}).collision);
  // The upper arm is a mesh (OBJ through assimp): shoulder forward at q2 = 0 reaches the wall.
  q.object = at(-2, 0, 0);
  q.arms[0] << 0, 0, M_PI / 2, 0, 0, 0;
  const auto mesh_hit = ctx.check(q, {}, true);
  ASSERT_TRUE(mesh_hit.collision);
  const BodyPair upper_arm_wall{*world->findBody("puma/link_2"), wall};
  EXPECT_NE(std::find(mesh_hit.pairs.begin(), mesh_hit.pairs.end(), upper_arm_wall), mesh_hit.pairs.end())
      << mesh_hit.describe(*world);
}

TEST(Collision, AlwaysCollidingPairsAreFound) {
  auto world = std::make_shared<CollisionWorld>();
  world->addArm("puma", testutil::robot("puma560"), Eigen::Isometry3d::Identity());
  const auto added = world->allowAlwaysColliding(200, 5);
  // The PUMA's shapes are drawn apart: no non-adjacent pair overlaps everywhere.
  EXPECT_TRUE(added.empty()) << added.size();
  // A base housing that encloses its neighbour's neighbour at every joint angle is found.
  const std::string xml = R"(<robot name="hug">
    <link name="base"><collision><geometry><sphere radius="1.0"/></geometry></collision></link>
    <link name="a"><collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.05 0.05"/></geometry></collision></link>
    <link name="b"><collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.05 0.05"/></geometry></collision></link>
    <link name="c"><collision><origin xyz="0 0 3"/><geometry><sphere radius="0.05"/></geometry></collision></link>
    <joint name="j1" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
    <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.2 0 0"/><axis xyz="0 1 0"/>
      <limit lower="-0.1" upper="0.1" effort="1" velocity="1"/></joint>
  </robot>)";
  auto crowded = std::make_shared<CollisionWorld>();
  crowded->addArm("arm", KinematicModel::fromUrdfString(xml, ".", "hug.urdf"), Eigen::Isometry3d::Identity());
  const auto found = crowded->allowAlwaysColliding(100, 5);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(crowded->body(found[0].first).name + " " + crowded->body(found[0].second).name, "arm/base arm/b");
  for (const auto& [a, b] : found) EXPECT_EQ(crowded->body(a).arm, crowded->body(b).arm);
  for (const auto& [a, b] : added) EXPECT_EQ(world->body(a).arm, world->body(b).arm);
  // Same seed, same answer.
  auto again = std::make_shared<CollisionWorld>();
  again->addArm("puma", testutil::robot("puma560"), Eigen::Isometry3d::Identity());
  EXPECT_EQ(again->allowAlwaysColliding(200, 5), added);
  // A second world of the same model takes what the first found (and allows it); a model read
  // anew from the same text finds it again by sampling; another seed samples anew too.
  for (const auto& model : {crowded->arm(0).model, KinematicModel::fromUrdfString(xml, ".", "hug.urdf")}) {
    auto twin = std::make_shared<CollisionWorld>();
    twin->addArm("arm", model, Eigen::Isometry3d::Identity());
    EXPECT_EQ(twin->allowAlwaysColliding(100, 5), found);
    EXPECT_TRUE(twin->allowed(found[0].first, found[0].second));
    EXPECT_EQ(twin->allowAlwaysColliding(100, 5), std::vector<BodyPair>{});  // allowed already: nothing added
  }
  auto other = std::make_shared<CollisionWorld>();
  other->addArm("arm", crowded->arm(0).model, Eigen::Isometry3d::Identity());
  EXPECT_EQ(other->allowAlwaysColliding(0, 5), std::vector<BodyPair>{});  // no samples: nothing is always
}

TEST(Collision, ContextsOnOneWorldWorkInParallel) {
  CollisionWorldPtr world = planarWorld();
  std::vector<int> hits(2, 0);
  auto run = [&](int which) {
    CollisionContext ctx(world);
    for (int k = 0; k < 400; ++k)
      hits[static_cast<std::size_t>(which)] += ctx.check(planar(-0.5 + k * 0.0025)).collision;
  };
  std::thread t0(run, 0), t1(run, 1);
  t0.join();
  t1.join();
  EXPECT_EQ(hits[0], hits[1]);
  EXPECT_GT(hits[0], 0);
  EXPECT_LT(hits[0], 400);
}

TEST(Collision, WrongSizesAreReported) {
  CollisionContext ctx(planarWorld());
  SystemConfig none;
  EXPECT_ERROR_CONTAINS(ctx.check(none), "has 0 arms, the world has 1");
  auto world = std::make_shared<CollisionWorld>();
  EXPECT_ERROR_CONTAINS(world->addObstacle("bad", {placed(Shape::box(Eigen::Vector3d(1, 0, 1)))}, at(0, 0, 0)),
                        "box size must be positive");
}

// Two answers from FCL that must agree: the collision check (broadphase + boolean narrowphase)
// and the distance query (GJK/EPA over every checked pair), on random states of the PUMA cell.
TEST(Collision, CheckAndDistanceAgreeOnTheThreePumaCell) {
  auto world = testutil::threePumaCell();
  const auto puma = testutil::robot("puma560");
  CollisionContext ctx(world);
  Rng rng(testutil::seed(31));
  int colliding = 0, total = testutil::cases(150), undecided = 0;
  for (int k = 0; k < total; ++k) {
    const SystemConfig q = testutil::randomPumaCellState(*puma, rng);
    const bool hit = ctx.check(q).collision;
    const double d = ctx.distance(q).distance;
    if (std::abs(d) < 1e-6) {
      ++undecided;  // touching: either answer is right
      continue;
    }
    EXPECT_EQ(hit, d < 0) << "state " << k << " distance " << d;
    colliding += hit;
  }
  EXPECT_GT(colliding, 0);
  EXPECT_LT(colliding, total);
  EXPECT_LT(undecided, total / 10);
}
