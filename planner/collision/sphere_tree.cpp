#include "planner/collision/sphere_tree.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <array>
#include <limits>
#include <utility>

namespace planner {

namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

// The sphere round a triangle's corners, centred on their box.
SphereTree::Node sphereOf(const Triangle& t) {
  Eigen::AlignedBox3d box;
  for (const auto& p : t) box.extend(p);
  SphereTree::Node n;
  n.centre = box.center();
  for (const auto& p : t) n.radius = std::max(n.radius, (p - n.centre).norm());
  return n;
}

// The mesh's triangles, each halved across its longest edge until its sphere is no larger than
// `leaf_radius` (at most 12 times: a 4096th of a long triangle).
std::vector<Triangle> smallTriangles(const TriangleMesh& mesh, double leaf_radius) {
  std::vector<Triangle> out;
  std::vector<std::pair<Triangle, int>> todo;
  for (const auto& t : mesh.triangles)
    todo.push_back({Triangle{mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                             mesh.vertices[static_cast<std::size_t>(t[2])]},
                    0});
  while (!todo.empty()) {
    auto [t, depth] = todo.back();
    todo.pop_back();
    if (depth >= 12 || sphereOf(t).radius <= leaf_radius) {
      out.push_back(t);
      continue;
    }
    int e = 0;  // the longest edge runs from corner e to corner e + 1
    for (int k = 1; k < 3; ++k)
      if ((t[static_cast<std::size_t>((k + 1) % 3)] - t[static_cast<std::size_t>(k)]).squaredNorm() >
          (t[static_cast<std::size_t>((e + 1) % 3)] - t[static_cast<std::size_t>(e)]).squaredNorm())
        e = k;
    const auto i = static_cast<std::size_t>(e), j = static_cast<std::size_t>((e + 1) % 3), o = static_cast<std::size_t>((e + 2) % 3);
    const Eigen::Vector3d m = 0.5 * (t[i] + t[j]);
    todo.push_back({Triangle{t[i], m, t[o]}, depth + 1});
    todo.push_back({Triangle{m, t[j], t[o]}, depth + 1});
  }
  return out;
}

struct Builder {
  std::vector<Triangle> triangles;
  std::vector<Eigen::Vector3d> centroids;
  SphereTree tree;

  // The sphere round the corners of triangles [begin, end) of `order`.
  SphereTree::Node sphereOfRange(const std::vector<int>& order, std::size_t begin, std::size_t end) const {
    Eigen::AlignedBox3d box;
    for (std::size_t i = begin; i < end; ++i)
      for (const auto& p : triangles[static_cast<std::size_t>(order[i])]) box.extend(p);
    SphereTree::Node node;
    node.centre = box.center();
    for (std::size_t i = begin; i < end; ++i)
      for (const auto& p : triangles[static_cast<std::size_t>(order[i])]) node.radius = std::max(node.radius, (p - node.centre).norm());
    return node;
  }

  int build(std::vector<int>& order, std::size_t begin, std::size_t end) {
    const int index = static_cast<int>(tree.nodes.size());
    tree.nodes.push_back(end - begin == 1 ? sphereOf(triangles[static_cast<std::size_t>(order[begin])])
                                          : sphereOfRange(order, begin, end));
    if (end - begin <= 1) return index;
    Eigen::AlignedBox3d spread;
    for (std::size_t i = begin; i < end; ++i) spread.extend(centroids[static_cast<std::size_t>(order[i])]);
    Eigen::Index axis = 0;
    spread.sizes().maxCoeff(&axis);
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(order.begin() + static_cast<long>(begin), order.begin() + static_cast<long>(middle),
                     order.begin() + static_cast<long>(end), [&](int x, int y) {
                       return centroids[static_cast<std::size_t>(x)][axis] < centroids[static_cast<std::size_t>(y)][axis];
                     });
    const int first = build(order, begin, middle);
    const int second = build(order, middle, end);
    tree.nodes[static_cast<std::size_t>(index)].first = first;
    tree.nodes[static_cast<std::size_t>(index)].second = second;
    return index;
  }
};

}  // namespace

SphereTree sphereTree(const TriangleMesh& mesh, double leaf_radius) {
  Builder b{smallTriangles(mesh, leaf_radius), {}, {}};
  std::vector<int> order;
  for (const auto& t : b.triangles) {
    b.centroids.push_back((t[0] + t[1] + t[2]) / 3.0);
    order.push_back(static_cast<int>(order.size()));
  }
  if (!order.empty()) b.build(order, 0, order.size());
  return std::move(b.tree);
}

std::shared_ptr<const SphereTree> sharedSphereTree(const TriangleMeshPtr& mesh, double leaf_radius) {
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    std::shared_ptr<const SphereTree> tree;
  };
  static std::mutex lock;
  static std::map<std::pair<const TriangleMesh*, double>, Entry> built;
  const std::lock_guard<std::mutex> guard(lock);
  for (auto it = built.begin(); it != built.end();)  // meshes that are gone (their address may come back)
    it = it->second.mesh.expired() ? built.erase(it) : std::next(it);
  Entry& e = built[{mesh.get(), leaf_radius}];
  if (!e.tree) e = {mesh, std::make_shared<const SphereTree>(sphereTree(*mesh, leaf_radius))};
  return e.tree;
}

// Both traversals keep the least bound of the leaves they reach and of the nodes they prune (a
// node is pruned when its bound is no less than `enough` or than the least found so far); they
// stop as soon as a leaf meets the other side.
double treeGapToShape(const SphereTree& t, const Eigen::Isometry3d& X_ST, const Shape& shape,
                      const Eigen::AlignedBox3d& local, double enough) {
  if (t.nodes.empty()) return std::numeric_limits<double>::infinity();
  double least = std::numeric_limits<double>::infinity();
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const SphereTree::Node& n = t.nodes[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    const double gap = distanceToShape(shape, local, X_ST * n.centre) - n.radius;
    if (gap >= std::min(enough, least) || n.leaf()) {
      least = std::min(least, gap);
      if (least <= 0) return least;
      continue;
    }
    stack.push_back(n.second);
    stack.push_back(n.first);
  }
  return least;
}

double treeGap(const SphereTree& a, const Eigen::Isometry3d& X_BA, const SphereTree& b, double enough) {
  if (a.nodes.empty() || b.nodes.empty()) return std::numeric_limits<double>::infinity();
  double least = std::numeric_limits<double>::infinity();
  std::vector<std::pair<int, int>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const SphereTree::Node& x = a.nodes[static_cast<std::size_t>(i)];
    const SphereTree::Node& y = b.nodes[static_cast<std::size_t>(j)];
    const double gap = (X_BA * x.centre - y.centre).norm() - x.radius - y.radius;
    if (gap >= std::min(enough, least) || (x.leaf() && y.leaf())) {
      least = std::min(least, gap);
      if (least <= 0) return least;
      continue;
    }
    if (y.leaf() || (!x.leaf() && x.radius >= y.radius)) {
      stack.emplace_back(x.second, j);
      stack.emplace_back(x.first, j);
    } else {
      stack.emplace_back(i, y.second);
      stack.emplace_back(i, y.first);
    }
  }
  return least;
}

}  // namespace planner
