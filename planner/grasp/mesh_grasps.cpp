#include "planner/grasp/mesh_grasps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <tuple>

#include "planner/core/random.hpp"

namespace planner::grasp {

namespace {

struct Triangle {
  Eigen::Vector3d a, b, c, n;  ///< in the object's frame; n unit
  double area = 0.0;
};

std::vector<Triangle> trianglesOf(const PlacedShape& s) {
  std::vector<Triangle> out;
  const auto& v = s.shape.mesh->vertices;
  for (const Eigen::Vector3i& t : s.shape.mesh->triangles) {
    Triangle x{s.X_BS * v[t[0]], s.X_BS * v[t[1]], s.X_BS * v[t[2]], {}, 0.0};
    const Eigen::Vector3d cross = (x.b - x.a).cross(x.c - x.a);
    x.area = 0.5 * cross.norm();
    if (x.area < 1e-12) continue;
    x.n = cross.normalized();
    out.push_back(x);
  }
  return out;
}

// Where the ray from p along unit d first meets a triangle other than `skip`, beyond `from`
// (Moller-Trumbore): its distance and triangle.
std::optional<std::pair<double, std::size_t>> firstHit(const std::vector<Triangle>& tris, const Eigen::Vector3d& p,
                                                       const Eigen::Vector3d& d, std::size_t skip, double from, double to) {
  std::optional<std::pair<double, std::size_t>> best;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (i == skip) continue;
    const Triangle& t = tris[i];
    const Eigen::Vector3d e1 = t.b - t.a, e2 = t.c - t.a, h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = p - t.a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double dist = e2.dot(q) / det;
    if (dist > from && dist < to && (!best || dist < best->first)) best = std::make_pair(dist, i);
  }
  return best;
}

struct ContactPair {
  Eigen::Vector3d centre, axis;  ///< the pair's midpoint, and the line across it (unit)
  double width = 0.0;
  Eigen::Vector3d rod = Eigen::Vector3d::Zero();  ///< unit: the way the part runs there (asRod)
};

// How far the part reaches from the pair's centre along u both ways: the nearer of the two
// crossings (`reach` when neither is met within it).
double extent(const std::vector<Triangle>& tris, const Eigen::Vector3d& centre, const Eigen::Vector3d& u, double reach) {
  const auto ahead = firstHit(tris, centre, u, tris.size(), 0.0, reach), behind = firstHit(tris, centre, -u, tris.size(), 0.0, reach);
  return std::min(ahead ? ahead->first : reach, behind ? behind->first : reach);
}

// Makes pair c a rod's (a temple, a rim, not a plate such as a lens): across the pair's line,
// the way the part runs farthest is its rod direction, and the part must end within `strip` of
// the centre both ways across that; the centre moves to the middle there. False for no rod.
bool asRod(const std::vector<Triangle>& tris, ContactPair& c, double strip) {
  const Eigen::Vector3d e1 = c.axis.unitOrthogonal(), e2 = c.axis.cross(e1);
  constexpr int kDirections = 24;
  constexpr double kLong = 0.05;
  double best = -1.0;
  for (int k = 0; k < kDirections; ++k) {
    const double theta = M_PI * k / kDirections;
    const Eigen::Vector3d u = std::cos(theta) * e1 + std::sin(theta) * e2;
    if (const double e = extent(tris, c.centre, u, kLong); e > best) best = e, c.rod = u;
  }
  const Eigen::Vector3d across = c.rod.cross(c.axis).normalized();
  const auto ahead = firstHit(tris, c.centre, across, tris.size(), 0.0, strip),
             behind = firstHit(tris, c.centre, -across, tris.size(), 0.0, strip);
  if (!ahead || !behind) return false;
  c.centre += 0.5 * (ahead->first - behind->first) * across;
  return true;
}

// Antipodal pairs of one mesh: sampled points whose inward line leaves the part again within
// the widths, the normals opposed, on a part narrow across them too; spread `spread` apart, at
// most `pairs`, in sampling order.
std::vector<ContactPair> contactPairs(const std::vector<Triangle>& tris, int seed, const MeshGraspOptions& o) {
  std::vector<double> cumulative;
  double total = 0.0;
  for (const Triangle& t : tris) cumulative.push_back(total += t.area);
  Rng rng(static_cast<std::uint64_t>(seed));
  std::vector<ContactPair> out;
  for (int k = 0; k < o.samples && static_cast<int>(out.size()) < o.pairs; ++k) {
    const double pick = rng.uniform(0.0, total);
    const auto i = static_cast<std::size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    const Triangle& t = tris[std::min(i, tris.size() - 1)];
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d p = t.a + u * (t.b - t.a) + v * (t.c - t.a);
    // Into the part, whichever way the mesh winds: the nearer of the two crossings that fits.
    std::optional<ContactPair> found;
    for (const double sign : {-1.0, 1.0}) {
      const Eigen::Vector3d d = sign * t.n;
      const auto hit = firstHit(tris, p, d, i, o.min_width, o.max_width);
      if (!hit || std::abs(tris[hit->second].n.dot(t.n)) < o.opposed) continue;
      if (!found || hit->first < found->width) found = ContactPair{p + 0.5 * hit->first * d, t.n, hit->first};
    }
    if (!found || !asRod(tris, *found, o.strip)) continue;
    const bool near = std::any_of(out.begin(), out.end(), [&](const ContactPair& c) {
      return (c.centre - found->centre).norm() < o.spread;
    });
    if (!near) out.push_back(*found);
  }
  return out;
}

// The palm frame that puts the layout's closing point `point` (closing along `axis`, across the
// palm) on the pair's centre, closing along its line, the palm's z along `into`.
Eigen::Isometry3d closingPose(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, const ContactPair& c,
                              const Eigen::Vector3d& into) {
  Eigen::Matrix3d local, object;
  local << axis, Eigen::Vector3d::UnitZ(), axis.cross(Eigen::Vector3d::UnitZ());
  object << c.axis, into, c.axis.cross(into);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = object * local.transpose();
  X.translation() = c.centre - X.linear() * point;
  return X;
}

// The candidates of one contact pair, a rod's, with the thumb on side `side` of it: the palm
// turned round the rod in options.turns steps from the pair's line, closing across the rod and,
// at each turn, the closing tilted about the palm's normal within the friction cone
// (options.tilts steps each way up to options.tilt), for the pinch and the two-finger hand.
void pairCandidates(const ContactPair& c, double side, const HandLayout& layout, const Eigen::Vector3d& up,
                    const MeshGraspOptions& options, int mesh, int pair, std::vector<GraspCandidate>& out) {
  const Eigen::Vector3d e1 = c.axis, e2 = c.rod.cross(c.axis).normalized();
  for (int a = 0; a < options.turns; ++a) {
    const double theta = 2 * M_PI * a / options.turns;
    const Eigen::Vector3d into = std::cos(theta) * e1 + std::sin(theta) * e2;
    const double turn = std::acos(std::clamp(-into.dot(up), -1.0, 1.0));  // 0: the palm from straight above
    for (int t = -options.tilts; t <= options.tilts; ++t) {
      const double tilt = options.tilts == 0 ? 0.0 : options.tilt * t / options.tilts;
      ContactPair across = c;
      across.axis = Eigen::AngleAxisd(tilt, into) * (side * c.rod.cross(into).normalized());
      char part[64];
      std::snprintf(part, sizeof part, "mesh%d_p%02d%c_a%d_t%+d", mesh, pair, side > 0 ? 'a' : 'b', a, t);
      for (const auto& [shape, point, axis] : {std::tuple{"pinch", layout.pinch, layout.pinch_axis},
                                               std::tuple{"two-finger", layout.two_finger, layout.two_finger_axis}})
        out.push_back({part, shape, closingPose(point, axis, across, into), turn + std::abs(tilt)});
    }
  }
}

}  // namespace

std::vector<GraspCandidate> meshCandidates(const MovableObject& o, const HandLayout& layout, const Eigen::Vector3d& up,
                                           const MeshGraspOptions& options) {
  std::vector<GraspCandidate> out;
  int meshes = 0;
  for (const PlacedShape& s : o.shapes) {
    if (s.shape.type != ShapeType::Mesh || !s.shape.mesh) continue;
    const int index = meshes++;
    const std::vector<Triangle> tris = trianglesOf(s);
    if (tris.empty()) continue;
    const std::vector<ContactPair> pairs = contactPairs(tris, 1 + index, options);
    for (std::size_t k = 0; k < pairs.size(); ++k)
      for (const double side : {1.0, -1.0})  // the thumb on either side of the part
        pairCandidates(pairs[k], side, layout, up, options, index, static_cast<int>(k), out);
  }
  return out;
}

}  // namespace planner::grasp
