// BodyChecker::clearance: lower bounds on the distance between two placed bodies, cheapest first,
// for certifying motions (motion_certifier.hpp). Each bound is conservative: the boxes and balls
// cover the shapes, so their gaps never exceed the shapes' distance.

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/collision/body_checker.hpp"
#include "planner/collision/detail/fcl_geometry.hpp"
#include "planner/core/error.hpp"

namespace planner {

namespace {

// The gap between two axis-aligned boxes (0 when they overlap).
double boxGap(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi, const Eigen::Vector3d& blo,
              const Eigen::Vector3d& bhi) {
  const Eigen::Vector3d d = (blo - ahi).cwiseMax(alo - bhi).cwiseMax(0.0);
  return d.norm();
}

// FCL's GJK stops within a tolerance of the distance; take that much off.
constexpr double kSolverTolerance = 1e-4;
// The leaves of a mesh's sphere tree (m): its bounds are within twice this of the distance.
constexpr double kLeafRadius = 0.02;

// The widest gap between two oriented boxes along the 15 axes of the separating axis test (faces
// of either, edges crossed): a lower bound on the distance of anything inside them, exact for
// most boxes that face each other. At most 0 when no axis separates them.
double orientedBoxGap(const Eigen::Isometry3d& A, const Eigen::Vector3d& ha, const Eigen::Isometry3d& B,
                      const Eigen::Vector3d& hb) {
  const Eigen::Matrix3d& Ra = A.linear();
  const Eigen::Matrix3d& Rb = B.linear();
  const Eigen::Vector3d t = B.translation() - A.translation();
  double best = -std::numeric_limits<double>::infinity();
  auto along = [&](const Eigen::Vector3d& u) {
    const double ra = ha.dot((Ra.transpose() * u).cwiseAbs()), rb = hb.dot((Rb.transpose() * u).cwiseAbs());
    best = std::max(best, std::abs(u.dot(t)) - ra - rb);
  };
  for (int i = 0; i < 3; ++i) {
    along(Ra.col(i));
    along(Rb.col(i));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d u = Ra.col(i).cross(Rb.col(j));
      const double n = u.norm();
      if (n > 1e-6) along(u / n);
    }
  return best;
}

}  // namespace

Eigen::AlignedBox3d BodyChecker::bodyBounds(int body) const {
  Eigen::AlignedBox3d box;
  for (const ShapeRef& sh : shapes_.at(static_cast<std::size_t>(body))) {
    box.extend(sh.centre - sh.half);
    box.extend(sh.centre + sh.half);
  }
  return box;
}

void BodyChecker::place(int body, const Eigen::Isometry3d& X_WB) {
  if (placed_.empty()) {
    placed_.resize(shapes_.size());
    placed_at_.assign(shapes_.size(), Eigen::Isometry3d::Identity());
    for (int o : obstacles_) place(o, world_->body(o).X_WB);
  }
  const auto b = static_cast<std::size_t>(body);
  placed_at_[b] = X_WB;
  boxesOf(body, X_WB, placed_[b]);
}

// The smallest gap between a ball covering a's shape and b's shape (the side with fewer balls),
// or the first gap at or below `floor`.
double BodyChecker::ballsGap(const ShapeRef& a, const Eigen::Isometry3d& X_WA, const ShapeRef& b,
                             const Eigen::Isometry3d& X_WB, double floor) const {
  if (a.balls.size() > b.balls.size()) return ballsGap(b, X_WB, a, X_WA, floor);
  const auto& gb = world_->geometry().bodies[static_cast<std::size_t>(b.body)][b.shape];
  const Shape& shape = world_->body(b.body).shapes[b.shape].shape;
  const Eigen::Isometry3d X_SA = (X_WB * gb.X_BS).inverse() * X_WA;
  double gap = std::numeric_limits<double>::infinity();
  for (const Ball& ball : a.balls) {
    gap = std::min(gap, distanceToShape(shape, b.local, X_SA * ball.centre) - ball.radius);
    if (gap <= floor) break;
  }
  return gap;
}

const SphereTree& BodyChecker::treeOf(const ShapeRef& s) {
  if (trees_.empty()) trees_.resize(shapes_.size());
  auto& body = trees_[static_cast<std::size_t>(s.body)];
  if (body.empty()) body.resize(shapes_[static_cast<std::size_t>(s.body)].size());
  auto& tree = body[s.shape];
  if (!tree) tree = sharedSphereTree(world_->body(s.body).shapes[s.shape].shape.mesh, kLeafRadius);
  return *tree;
}

// A pair of shapes of which one at least is a mesh: its sphere tree against the other shape (or
// the other mesh's tree), the shapes at Ta and Tb. +inf when neither is a mesh.
double BodyChecker::meshGap(const ShapeRef& a, const Eigen::Isometry3d& Ta, const ShapeRef& b,
                            const Eigen::Isometry3d& Tb, double enough) {
  const Shape& sa = world_->body(a.body).shapes[a.shape].shape;
  const Shape& sb = world_->body(b.body).shapes[b.shape].shape;
  const bool ma = sa.type == ShapeType::Mesh && sa.mesh, mb = sb.type == ShapeType::Mesh && sb.mesh;
  if (!ma && !mb) return std::numeric_limits<double>::infinity();
  if (ma && mb) return treeGap(treeOf(a), Tb.inverse() * Ta, treeOf(b), enough);
  if (ma) return treeGapToShape(treeOf(a), Tb.inverse() * Ta, sb, b.local, enough);
  return treeGapToShape(treeOf(b), Ta.inverse() * Tb, sa, a.local, enough);
}

// One pair of shapes: their boxes' gap, the balls' gap, a mesh's sphere tree, then (still below `enough`, or the
// tree's leaves touching) FCL's distance.
double BodyChecker::shapesClearance(const ShapeRef& a, const Eigen::Isometry3d& X_WA, const ShapeRef& b,
                                    const Eigen::Isometry3d& X_WB, double enough) {
  const auto& geometry = world_->geometry().bodies;
  const Eigen::Isometry3d Ta = X_WA * geometry[static_cast<std::size_t>(a.body)][a.shape].X_BS;
  const Eigen::Isometry3d Tb = X_WB * geometry[static_cast<std::size_t>(b.body)][b.shape].X_BS;
  Eigen::Isometry3d Ca = Ta, Cb = Tb;  // the shapes' own boxes, placed
  Ca.translation() = Ta * a.local.center();
  Cb.translation() = Tb * b.local.center();
  const double boxes = orientedBoxGap(Ca, 0.5 * a.local.sizes(), Cb, 0.5 * b.local.sizes());
  if (boxes >= enough) return boxes;
  const double balls = std::max(boxes, ballsGap(a, X_WA, b, X_WB, -std::numeric_limits<double>::infinity()));
  if (balls >= enough) return balls;
  const double tree = meshGap(a, Ta, b, Tb, enough);
  const double bound = std::isfinite(tree) ? std::max(balls, tree) : balls;
  // A positive bound is a bound: the piece it does not certify is halved. FCL decides only
  // whether the shapes touch where the cheap bounds cannot tell.
  if (bound > 0) return bound;
  const auto& ga = geometry[static_cast<std::size_t>(a.body)][a.shape];
  const auto& gb = geometry[static_cast<std::size_t>(b.body)][b.shape];
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  ++distances_;
  fcl::distance(ga.geometry.get(), fcl::Transform3d(Ta.matrix()), gb.geometry.get(), fcl::Transform3d(Tb.matrix()),
                request, result);
  return std::max(balls, result.min_distance - kSolverTolerance);
}

double BodyChecker::clearance(int a, const Eigen::Isometry3d& X_WA, int b, const Eigen::Isometry3d& X_WB,
                              double enough) {
  place(a, X_WA);
  place(b, X_WB);
  return placedClearance(a, b, enough);
}

double BodyChecker::placedClearance(int a, int b, double enough) {
  if (placed_.empty()) fail("BodyChecker::placedClearance: no body was placed");
  const WorldBoxes& A = placed_[static_cast<std::size_t>(a)];
  const WorldBoxes& B = placed_[static_cast<std::size_t>(b)];
  if (A.shapes.empty() || B.shapes.empty()) return std::numeric_limits<double>::infinity();
  const double whole = boxGap(A.lo, A.hi, B.lo, B.hi);
  if (whole >= enough) return whole;
  const Eigen::Isometry3d& X_WA = placed_at_[static_cast<std::size_t>(a)];
  const Eigen::Isometry3d& X_WB = placed_at_[static_cast<std::size_t>(b)];
  const auto& sha = shapes_[static_cast<std::size_t>(a)];
  const auto& shb = shapes_[static_cast<std::size_t>(b)];
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sha.size(); ++i)
    for (std::size_t j = 0; j < shb.size(); ++j) {
      double d = boxGap(A.shapes[i].first, A.shapes[i].second, B.shapes[j].first, B.shapes[j].second);
      if (d < enough) d = std::max(d, shapesClearance(sha[i], X_WA, shb[j], X_WB, enough));
      least = std::min(least, d);
      if (least <= 0) return least;
    }
  return least;
}

}  // namespace planner
