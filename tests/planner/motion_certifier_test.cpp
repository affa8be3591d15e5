// Clearance bounds and certified motions against independent answers: the point speed bounds
// against the geometric Jacobian, the bodies' clearance against FCL's distance over the whole
// scene (CollisionContext), and certified motions against dense sampling by the validator's
// checker.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planner/collision/body_checker.hpp"
#include "planner/collision/collision_world.hpp"
#include "planner/collision/motion_certifier.hpp"
#include "planner/collision/sphere_tree.hpp"
#include "planner/model/kinematics.hpp"
#include "puma_cell.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

// Corners of every collision shape's box of a link, in the link's frame.
std::vector<Eigen::Vector3d> linkCorners(const Link& link) {
  std::vector<Eigen::Vector3d> out;
  for (const PlacedShape& s : link.collisions) {
    const Eigen::AlignedBox3d box = s.shape.localBounds();
    for (int c = 0; c < 8; ++c) out.push_back(s.X_BS * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return out;
}

// The distance from p to triangle (a, b, c): the closest point by its Voronoi regions (Ericson,
// Real-Time Collision Detection, 5.1.5).
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

}  // namespace

// Every point of a link's geometry moves no faster than the bound when one joint turns alone:
// the Jacobian's linear rows at the corners of the link's shapes, in random configurations.
TEST(MotionCertifier, PointSpeedBoundsHoldAgainstTheJacobian) {
  for (const std::string& path : {testutil::sourcePath("assets/robots/puma560.urdf"),
                                  testutil::sourcePath("assets/figures/seated_human.urdf")}) {
    const auto model = KinematicModel::fromUrdfFile(path);
    std::vector<double> extent(static_cast<std::size_t>(model->numLinks()), -1.0);
    for (int l = 0; l < model->numLinks(); ++l)
      for (const auto& p : linkCorners(model->link(l))) extent[static_cast<std::size_t>(l)] = std::max(extent[static_cast<std::size_t>(l)], p.norm());
    const auto bounds = pointSpeedBounds(*model, extent);
    KinematicData data(*model);
    Rng rng(testutil::seed(5));
    double tightest = 0;
    for (int k = 0; k < testutil::cases(20); ++k) {
      forwardKinematics(*model, data, sampleConfiguration(*model, rng));
      for (int l = 0; l < model->numLinks(); ++l)
        for (const auto& p : linkCorners(model->link(l))) {
          const Matrix6Xd J = frameJacobian(*model, data, l, p);
          for (int i = 0; i < model->nq(); ++i) {
            const double v = J.col(i).head<3>().norm(), b = bounds[static_cast<std::size_t>(l)][i];
            EXPECT_LE(v, b + 1e-9) << path << " link " << model->link(l).name << " q" << i;
            if (b > 0) tightest = std::max(tightest, v / b);
          }
        }
    }
    EXPECT_GT(tightest, 0.5) << path << ": the bounds are far looser than any motion";
  }
}

// The checker's clearance never exceeds FCL's distance between the bodies, is at most 0 for a
// pair that collides, and stays within 5 cm of the distance (the balls, boxes and sphere trees
// are that tight) on random states of the PUMA cell (meshes and boxes).
TEST(MotionCertifier, ClearanceIsALowerBoundWithinReach) {
  auto world = testutil::threePumaCell();
  CollisionContext ctx(world);
  BodyChecker checker(world);
  const auto puma = testutil::robot("puma560");
  Rng rng(testutil::seed(8));
  int colliding = 0, close = 0;
  for (int k = 0; k < testutil::cases(60); ++k) {
    const SystemConfig q = testutil::randomPumaCellState(*puma, rng);
    ctx.setConfiguration(q);
    const auto poses = ctx.bodyPoses();
    double least = std::numeric_limits<double>::infinity();
    for (int a = 0; a < world->numBodies(); ++a)
      for (int b = a + 1; b < world->numBodies(); ++b)
        if (checker.checks(a, b)) least = std::min(least, checker.clearance(a, poses[static_cast<std::size_t>(a)], b, poses[static_cast<std::size_t>(b)], 1e9));
    const double d = ctx.distance(q).distance;
    const bool hit = ctx.check(q).collision;
    EXPECT_LE(least, std::max(d, 0.0) + 1e-6) << "state " << k;
    if (hit) {
      ++colliding;
      EXPECT_LE(least, 0.0) << "state " << k << " collides";
    } else if (d > 1e-6) {
      ++close;
      EXPECT_GE(least, d - 0.05) << "state " << k;
    }
  }
  EXPECT_GT(colliding, 0);
  EXPECT_GT(close, 0);
}

// A sphere tree's bound against a ball never exceeds the mesh's distance to it (the nearest of
// its triangles, by brute force), and is within two leaf radii of it.
TEST(MotionCertifier, SphereTreesBoundTheMeshDistance) {
  const auto puma = testutil::robot("puma560");
  const Shape* mesh = nullptr;
  for (int l = 0; l < puma->numLinks() && !mesh; ++l)
    for (const auto& s : puma->link(l).collisions)
      if (s.shape.type == ShapeType::Mesh) mesh = &s.shape;
  ASSERT_NE(mesh, nullptr);
  const SphereTree tree = sphereTree(*mesh->mesh, 0.01);
  ASSERT_GT(tree.nodes.size(), 1u);
  const double radius = 0.05;
  const Shape ball = Shape::sphere(radius);
  Rng rng(testutil::seed(3));
  const Eigen::AlignedBox3d box = mesh->localBounds();
  int measured = 0;
  for (int k = 0; k < testutil::cases(200); ++k) {
    const Eigen::Vector3d c(rng.uniform(box.min().x() - 0.2, box.max().x() + 0.2), rng.uniform(box.min().y() - 0.2, box.max().y() + 0.2),
                            rng.uniform(box.min().z() - 0.2, box.max().z() + 0.2));
    double d = std::numeric_limits<double>::infinity();
    const auto& v = mesh->mesh->vertices;
    for (const auto& t : mesh->mesh->triangles)
      d = std::min(d, pointTriangleDistance(c, v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
                                            v[static_cast<std::size_t>(t[2])]));
    d -= radius;
    Eigen::Isometry3d X_ST = Eigen::Isometry3d::Identity();  // the tree's frame in the ball's
    X_ST.translation() = -c;
    const double bound = treeGapToShape(tree, X_ST, ball, ball.localBounds(), 1e9);
    EXPECT_LE(bound, std::max(d, 0.0) + 1e-9) << k;
    if (d > 0.025) {  // the leaves' spheres are apart from the ball: the bound is refined to them
      EXPECT_GE(bound, d - 0.02 - 1e-9) << k;
      ++measured;
    }
  }
  EXPECT_GT(measured, 20);
}

namespace {

// A random turn of up to `most` rad about a random axis.
Eigen::Matrix3d randomTurn(Rng& rng, double most) {
  Eigen::Vector3d axis(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  if (axis.norm() < 1e-3) axis = Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(rng.uniform(-most, most), axis.normalized()).toRotationMatrix();
}

std::vector<LinkPoses> stayingArms(BodyChecker& checker, const SystemConfig& q, int moving) {
  std::vector<LinkPoses> fixed(q.arms.size());
  for (std::size_t f = 0; f < q.arms.size(); ++f)
    if (static_cast<int>(f) != moving) checker.armPoses(static_cast<int>(f), q.arms[f], fixed[f]);
  return fixed;
}

// Random motions of arm 0 of the PUMA cell between free ends (`reach` of the way to a random
// configuration), the box still or (`object_moves`) moving on its own line and turn too: whatever
// the certifier calls free must not collide at the validator's samples (0.0005 rad apart), and it
// must certify most of what the samples find free.
void expectCertifiedOnlyWhereFree(std::uint64_t seed, int count, double reach, bool object_moves) {
  auto world = testutil::threePumaCell();
  CollisionContext ctx(world);
  BodyChecker checker(world);
  MotionCertifier certifier(checker);
  const auto puma = testutil::robot("puma560");
  std::vector<int> joints;
  for (int i = 0; i < puma->nq(); ++i) joints.push_back(i);
  Rng rng(testutil::seed(seed));
  int free_samples = 0, certified = 0, blocked = 0;
  for (int k = 0; k < testutil::cases(count); ++k) {
    SystemConfig a = testutil::randomPumaCellState(*puma, rng);
    SystemConfig b = a;
    b.arms[0] = a.arms[0] + reach * (sampleConfiguration(*puma, rng) - a.arms[0]);
    if (object_moves) {
      b.object.translation() += Eigen::Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.5, 0.2));
      b.object.linear() = randomTurn(rng, 1.5) * a.object.linear();
    }
    if (ctx.check(a).collision || ctx.check(b).collision) continue;
    bool says_free = false;
    if (object_moves) {
      certifier.bindMovingObject({{0, joints, 0, a.arms[0], {}}}, stayingArms(checker, a, 0));
      says_free = certifier.free(a.arms[0], b.arms[0], {a.object, b.object, {}});
    } else {
      certifier.bind({{0, joints, 0, a.arms[0], {}}}, stayingArms(checker, a, 0), &a.object);
      says_free = certifier.free(a.arms[0], b.arms[0]);
    }
    const bool dense_free = !ctx.checkSegment(a, b, 0.0005).collision;
    if (says_free) {
      EXPECT_TRUE(dense_free) << "motion " << k << " certified but collides";
    }
    free_samples += dense_free;
    certified += says_free;
    blocked += !dense_free;
  }
  EXPECT_GT(blocked, 0);
  EXPECT_GT(free_samples, 10);
  EXPECT_GE(certified, free_samples * 3 / 4) << "the certifier gives up on most free motions";
}

}  // namespace

// One arm among the others, the box and the table.
TEST(MotionCertifier, CertifiedMotionsNeverCollide) { expectCertifiedOnlyWhereFree(12, 80, 0.6, false); }

// The box moving too, as SystemConfig's interpolation moves it (a carry).
TEST(MotionCertifier, AMovingObjectIsCertifiedOnlyWhereSamplingFindsItFree) {
  expectCertifiedOnlyWhereFree(21, 120, 0.3, true);
}

// The box passed down through the table between two free poses, the arms still: refused. The
// same box slid along the table 5 mm above it: certified; with a 1 cm margin the pair is left
// out for the caller instead (and the answer holds for the rest).
TEST(MotionCertifier, AnObjectThroughTheTableIsRefusedAndAGrazeLeftOutWhenAsked) {
  auto world = testutil::threePumaCell();
  CollisionContext ctx(world);
  BodyChecker checker(world);
  const auto puma = testutil::robot("puma560");
  Rng rng(testutil::seed(4));
  SystemConfig a;
  const double top = 0.425 + 0.025, half_height = 0.06;
  for (int tries = 0; tries < 1000; ++tries) {  // arms clear of the table's middle, above and below
    a = testutil::randomPumaCellState(*puma, rng);
    bool clear = true;
    for (const auto& X : {testutil::translation(0, 0, top - 0.3), testutil::translation(-0.2, 0, top + half_height + 0.005),
                          testutil::translation(0.2, 0.1, top + half_height + 0.005), testutil::translation(0, 0, top + 0.2)}) {
      a.object = X;
      clear = clear && !ctx.check(a).collision;
    }
    if (clear) break;
  }
  ASSERT_FALSE(ctx.check(a).collision);
  MotionCertifier certifier(checker);
  certifier.bindMovingObject({}, stayingArms(checker, a, -1));
  const Eigen::VectorXd none(0);
  EXPECT_FALSE(certifier.free(none, none, {a.object, testutil::translation(0, 0, top - 0.3), {}}));
  const Eigen::Isometry3d from = testutil::translation(-0.2, 0, top + half_height + 0.005);
  const Eigen::Isometry3d to = testutil::translation(0.2, 0.1, top + half_height + 0.005);
  EXPECT_TRUE(certifier.free(none, none, {from, to, {}}));
  EXPECT_TRUE(certifier.leftOut().empty());
  MotionCertifier margin(checker, 0.01);
  margin.bindMovingObject({}, stayingArms(checker, a, -1));
  EXPECT_TRUE(margin.free(none, none, {from, to, {}}));
  const auto left = margin.leftOut();
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0], BodyPair(world->objectBody(), *world->findBody("table")));
  // Allowed, the pair is not checked at all.
  EXPECT_TRUE(margin.free(none, none, {from, to, {{world->objectBody(), *world->findBody("table")}}}));
  EXPECT_TRUE(margin.leftOut().empty());
}
