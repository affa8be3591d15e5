#include "planner/collision/collision_world.hpp"

#include <fcl/fcl.h>

#include "planner/collision/detail/fcl_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <map>
#include <mutex>
#include <optional>

#include "planner/core/error.hpp"
#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

namespace {

// A mesh's bounding-volume hierarchy of boxes of type BV.
template <typename BV>
std::shared_ptr<fcl::CollisionGeometryd> meshModel(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<BV>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  model->beginModel();
  model->addSubModel(mesh.vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

// A mesh's two hierarchies (below), fitted once per mesh while it lives: the worlds built from
// one scene (its planner's, its measures', every task's of a scene with several objects) share
// its meshes, and fitting them is most of what building a world costs. FCL only reads them.
struct MeshHierarchies {
  std::weak_ptr<const TriangleMesh> mesh;
  std::shared_ptr<fcl::CollisionGeometryd> obbrss, obb;
};

MeshHierarchies hierarchiesOf(const TriangleMeshPtr& mesh) {
  static std::mutex mutex;
  static std::map<const TriangleMesh*, MeshHierarchies> fitted;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = fitted.find(mesh.get()); it != fitted.end() && it->second.mesh.lock() == mesh) return it->second;
  for (auto it = fitted.begin(); it != fitted.end();)  // meshes gone: their hierarchies go too
    it = it->second.mesh.expired() ? fitted.erase(it) : std::next(it);
  MeshHierarchies h{mesh, meshModel<fcl::OBBRSSd>(*mesh), meshModel<fcl::OBBd>(*mesh)};
  fitted[mesh.get()] = h;
  return h;
}

// The FCL geometry of a shape: for a mesh, an OBBRSS hierarchy (distance queries need it) and
// an OBB one for BodyChecker's collision tests (FCL fits an OBBRSS to a primitive on every test
// against an OBBRSS mesh, a box to an OBB directly).
detail::FclShape makeGeometry(const Shape& shape, const Eigen::Isometry3d& X_BS, const std::string& where) {
  switch (shape.type) {
    case ShapeType::Box:
      if ((shape.size.array() <= 0).any()) fail(where, ": box size must be positive, got ", shape.size.transpose());
      return detail::FclShape(std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z()), X_BS);
    case ShapeType::Sphere:
      if (shape.radius <= 0) fail(where, ": sphere radius must be positive, got ", shape.radius);
      return detail::FclShape(std::make_shared<fcl::Sphered>(shape.radius), X_BS);
    case ShapeType::Cylinder:
      if (shape.radius <= 0 || shape.length <= 0)
        fail(where, ": cylinder radius and length must be positive, got ", shape.radius, " and ", shape.length);
      return detail::FclShape(std::make_shared<fcl::Cylinderd>(shape.radius, shape.length), X_BS);
    case ShapeType::Mesh: {
      if (!shape.mesh || shape.mesh->triangles.empty()) fail(where, ": empty mesh '", shape.mesh_path, "'");
      const MeshHierarchies h = hierarchiesOf(shape.mesh);
      detail::FclShape out(h.obbrss, X_BS);
      out.narrow = h.obb;
      return out;
    }
  }
  fail(where, ": unknown shape");
}

BodyPair ordered(int a, int b) {
  return a < b ? BodyPair{a, b} : BodyPair{b, a};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
CollisionWorld::CollisionWorld() : geometry_(std::make_unique<detail::FclGeometry>()) {}
CollisionWorld::~CollisionWorld() = default;

int CollisionWorld::addBody(CollisionBody body) {
  if (findBody(body.name)) fail("collision world: a body named '", body.name, "' exists already");
  const int index = numBodies();
  std::vector<detail::FclShape> shapes;
  for (std::size_t i = 0; i < body.shapes.size(); ++i)
    shapes.push_back(makeGeometry(body.shapes[i].shape, body.shapes[i].X_BS,
                                  "body '" + body.name + "' shape " + std::to_string(i)));
  geometry_->bodies.push_back(std::move(shapes));
  bodies_.push_back(std::move(body));
  for (auto& row : allowed_) row.push_back(false);
  allowed_.emplace_back(static_cast<std::size_t>(index + 1), false);
  return index;
}

int CollisionWorld::addArm(const std::string& name, KinematicModelPtr model, const Eigen::Isometry3d& X_WB) {
  if (!model) fail("collision world: arm '", name, "' has no model");
  for (const auto& a : arms_)
    if (a.name == name) fail("collision world: an arm named '", name, "' exists already");
  CollisionArm arm;
  arm.name = name;
  arm.model = model;
  arm.X_WB = X_WB;
  arm.link_body.assign(static_cast<std::size_t>(model->numLinks()), -1);
  const int arm_index = numArms();
  for (int l = 0; l < model->numLinks(); ++l) {
    const Link& link = model->link(l);
    if (link.collisions.empty()) continue;
    CollisionBody body;
    body.name = name + "/" + link.name;
    body.kind = BodyKind::ArmLink;
    body.arm = arm_index;
    body.link = l;
    body.shapes = link.collisions;
    body.fixed = model->rigidBase(l) == 0;  // the root link and links welded to it never move
    arm.link_body[static_cast<std::size_t>(l)] = addBody(std::move(body));
  }
  // Adjacent links touch at their joint and are not checked. Links welded together by fixed
  // joints form one rigid group (a motor housing on its link). Two groups are adjacent when one
  // is the nearest group with geometry above the other (groups without shapes in between, such
  // as a wrist housing drawn inside its neighbour, are passed through).
  auto group = [&](int l) { return model->rigidBase(l); };
  std::vector<bool> group_has_shape(static_cast<std::size_t>(model->numLinks()), false);
  for (int l = 0; l < model->numLinks(); ++l)
    if (arm.link_body[static_cast<std::size_t>(l)] >= 0) group_has_shape[static_cast<std::size_t>(group(l))] = true;
  auto shapedParentGroup = [&](int g) {
    for (int p = g > 0 ? model->link(g).parent_link : -1; p >= 0;) {
      const int gp = group(p);
      if (group_has_shape[static_cast<std::size_t>(gp)]) return gp;
      p = gp > 0 ? model->link(gp).parent_link : -1;
    }
    return -1;
  };
  for (int la = 0; la < model->numLinks(); ++la)
    for (int lb = la + 1; lb < model->numLinks(); ++lb) {
      const int ba = arm.link_body[static_cast<std::size_t>(la)], bb = arm.link_body[static_cast<std::size_t>(lb)];
      if (ba < 0 || bb < 0) continue;
      const int ga = group(la), gb = group(lb);
      if (ga == gb || shapedParentGroup(gb) == ga || shapedParentGroup(ga) == gb) allow(ba, bb);
    }
  arms_.push_back(std::move(arm));
  return arm_index;
}

int CollisionWorld::addObject(const std::string& name, std::vector<PlacedShape> shapes) {
  if (object_body_ >= 0)
    fail("collision world: only one movable object is supported, '", name, "' would be the second");
  if (shapes.empty()) fail("collision world: object '", name, "' has no shapes");
  CollisionBody body;
  body.name = name;
  body.kind = BodyKind::Object;
  body.shapes = std::move(shapes);
  object_body_ = addBody(std::move(body));
  return object_body_;
}

int CollisionWorld::addObstacle(const std::string& name, std::vector<PlacedShape> shapes,
                                const Eigen::Isometry3d& X_WO) {
  if (shapes.empty()) fail("collision world: obstacle '", name, "' has no shapes");
  CollisionBody body;
  body.name = name;
  body.kind = BodyKind::Obstacle;
  body.shapes = std::move(shapes);
  body.X_WB = X_WO;
  body.fixed = true;
  return addBody(std::move(body));
}

void CollisionWorld::allow(int a, int b) {
  if (a < 0 || b < 0 || a >= numBodies() || b >= numBodies())
    fail("collision world: allow(", a, ", ", b, "): no such body");
  allowed_[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = true;
  allowed_[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = true;
}

void CollisionWorld::forbid(int a, int b) {
  if (a < 0 || b < 0 || a >= numBodies() || b >= numBodies())
    fail("collision world: forbid(", a, ", ", b, "): no such body");
  allowed_[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = false;
  allowed_[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = false;
}

bool CollisionWorld::allowed(int a, int b) const {
  return allowed_.at(static_cast<std::size_t>(a)).at(static_cast<std::size_t>(b));
}

std::optional<int> CollisionWorld::findBody(const std::string& name) const {
  for (int i = 0; i < numBodies(); ++i)
    if (bodies_[static_cast<std::size_t>(i)].name == name) return i;
  return std::nullopt;
}

std::vector<BodyPair> CollisionWorld::allowedPairs() const {
  std::vector<BodyPair> pairs;
  for (int a = 0; a < numBodies(); ++a)
    for (int b = a + 1; b < numBodies(); ++b)
      if (allowed(a, b)) pairs.emplace_back(a, b);
  return pairs;
}

std::size_t CollisionWorld::triangleCount() const {
  std::size_t n = 0;
  for (const auto& body : bodies_)
    for (const auto& s : body.shapes) n += s.shape.triangleCount();
  return n;
}

namespace {

// The link pairs (arm, link, link) found always colliding for one list of arms, kept while its
// models live: every world of a scene (its check's, its planner's, its measures') has the same
// arms, samples the same configurations and finds the same pairs, and sampling is, after fitting
// the meshes, most of what building a world costs.
struct AlwaysColliding {
  std::vector<std::weak_ptr<const KinematicModel>> models;
  int samples = 0;
  std::uint64_t seed = 0;
  std::vector<std::array<int, 3>> pairs;
  bool matches(const std::vector<CollisionArm>& arms, int n, std::uint64_t s) const {
    if (models.size() != arms.size() || samples != n || seed != s) return false;
    for (std::size_t a = 0; a < arms.size(); ++a)
      if (models[a].lock() != arms[a].model) return false;
    return true;
  }
};

std::mutex always_mutex;
std::vector<AlwaysColliding> always_found;

}  // namespace

std::vector<BodyPair> CollisionWorld::allowAlwaysColliding(int samples, std::uint64_t seed) {
  std::optional<std::vector<std::array<int, 3>>> pairs;
  {
    const std::lock_guard<std::mutex> lock(always_mutex);
    for (const auto& f : always_found)
      if (f.matches(arms_, samples, seed)) pairs = f.pairs;
  }
  if (!pairs) pairs = sampleAlwaysColliding(samples, seed);
  std::vector<BodyPair> added;
  for (const auto& [arm, l, k] : *pairs) {
    const auto& links = arms_[static_cast<std::size_t>(arm)].link_body;
    const int a = links[static_cast<std::size_t>(l)], b = links[static_cast<std::size_t>(k)];
    if (allowed(a, b)) continue;
    allow(a, b);
    added.push_back(ordered(a, b));
  }
  std::sort(added.begin(), added.end());
  return added;
}

// The arms' link pairs that collide in every one of `samples` random configurations (arm,
// link, link), remembered for the next world of the same arms.
std::vector<std::array<int, 3>> CollisionWorld::sampleAlwaysColliding(int samples, std::uint64_t seed) {
  // A context over this world without owning it (the world outlives this call).
  CollisionWorldPtr self(this, [](const CollisionWorld*) {});
  CollisionContext context(self);
  Rng rng(seed);
  const int n = numBodies();
  std::vector<int> count(static_cast<std::size_t>(n * n), 0);
  SystemConfig q;
  for (const auto& arm : arms_) q.arms.push_back(Eigen::VectorXd::Zero(arm.model->nq()));
  // Move the object far away: only self pairs of arms are of interest here.
  q.object.translation() = Eigen::Vector3d::Constant(1e6);
  for (int s = 0; s < samples; ++s) {
    for (std::size_t a = 0; a < arms_.size(); ++a) q.arms[a] = sampleConfiguration(*arms_[a].model, rng);
    const CollisionReport report = context.check(q, {}, true);
    for (const auto& [a, b] : report.pairs) ++count[static_cast<std::size_t>(a * n + b)];
  }
  AlwaysColliding found{{}, samples, seed, {}};
  for (const auto& arm : arms_) found.models.push_back(arm.model);
  for (std::size_t arm = 0; arm < arms_.size(); ++arm) {
    const auto& links = arms_[arm].link_body;
    for (std::size_t l = 0; l < links.size(); ++l)
      for (std::size_t k = l + 1; k < links.size(); ++k) {
        if (links[l] < 0 || links[k] < 0) continue;
        const BodyPair p = ordered(links[l], links[k]);
        if (samples > 0 && count[static_cast<std::size_t>(p.first * n + p.second)] == samples)
          found.pairs.push_back({static_cast<int>(arm), static_cast<int>(l), static_cast<int>(k)});
      }
  }
  const std::lock_guard<std::mutex> lock(always_mutex);
  always_found.erase(std::remove_if(always_found.begin(), always_found.end(),
                                    [](const AlwaysColliding& f) {
                                      for (const auto& m : f.models)
                                        if (m.expired()) return true;
                                      return false;
                                    }),
                     always_found.end());
  always_found.push_back(found);
  return found.pairs;
}

std::string CollisionReport::describe(const CollisionWorld& world) const {
  if (!collision) return "no collision";
  std::string text;
  for (const auto& [a, b] : pairs) {
    if (!text.empty()) text += "; ";
    text += world.body(a).name + " hits " + world.body(b).name;
  }
  return text;
}

// ---------------------------------------------------------------------------------------------
struct CollisionContext::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<int> object_body;   ///< body of each FCL object
  std::vector<int> object_shape;  ///< shape index within its body
  std::vector<const fcl::CollisionGeometryd*> narrow;  ///< each object's shape for pairwise tests
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<KinematicData> arm_data;
  bool registered = false;
};

namespace {

struct QueryData {
  const CollisionWorld* world;
  const std::vector<int>* object_body;
  const std::vector<const fcl::CollisionGeometryd*>* narrow;
  const ContactAllowance* extra;
  bool all_pairs = false;
  CollisionReport report;
  // distance queries
  DistanceReport nearest;
  bool done = false;
};

bool skipPair(const QueryData& d, int a, int b) {
  if (a == b) return true;
  const CollisionWorld& w = *d.world;
  if (w.body(a).fixed && w.body(b).fixed) return true;
  if (w.allowed(a, b)) return true;
  const BodyPair p = ordered(a, b);
  for (const auto& e : *d.extra)
    if (ordered(e.first, e.second) == p) return true;
  return false;
}

int bodyOf(const fcl::CollisionObjectd* o) {
  return *static_cast<const int*>(o->getUserData());
}

// The object's index in the context (its user data points into object_body).
std::size_t objectIndex(const QueryData& d, const fcl::CollisionObjectd* o) {
  return static_cast<std::size_t>(static_cast<const int*>(o->getUserData()) - d.object_body->data());
}

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw) {
  auto& d = *static_cast<QueryData*>(raw);
  if (d.done) return true;
  const int a = bodyOf(o1), b = bodyOf(o2);
  if (skipPair(d, a, b)) return false;
  const BodyPair p = ordered(a, b);
  if (d.all_pairs && std::find(d.report.pairs.begin(), d.report.pairs.end(), p) != d.report.pairs.end()) return false;
  // The pair tested on the shapes' narrow-phase geometry (a mesh's OBB hierarchy: FCL fits an
  // OBBRSS to a primitive on every test against an OBBRSS mesh, which costs more than the test).
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide((*d.narrow)[objectIndex(d, o1)], o1->getTransform(), (*d.narrow)[objectIndex(d, o2)],
               o2->getTransform(), request, result);
  if (result.isCollision()) {
    d.report.collision = true;
    d.report.pairs.push_back(p);
    if (!d.all_pairs) d.done = true;
  }
  return d.done;
}

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw, double& dist) {
  auto& d = *static_cast<QueryData*>(raw);
  const int a = bodyOf(o1), b = bodyOf(o2);
  if (skipPair(d, a, b)) return false;
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = true;
  fcl::DistanceResultd result;
  fcl::distance(o1, o2, request, result);
  if (result.min_distance < d.nearest.distance) {
    d.nearest.distance = result.min_distance;
    const bool swap = a > b;
    d.nearest.pair = ordered(a, b);
    d.nearest.p_a = swap ? result.nearest_points[1] : result.nearest_points[0];
    d.nearest.p_b = swap ? result.nearest_points[0] : result.nearest_points[1];
  }
  dist = d.nearest.distance;
  return dist <= 0.0;
}

}  // namespace

CollisionContext::CollisionContext(CollisionWorldPtr world)
    : world_(std::move(world)), impl_(std::make_unique<Impl>()) {
  if (!world_) fail("CollisionContext: no world");
  const auto& geometry = world_->geometry();
  impl_->object_body.reserve(static_cast<std::size_t>(world_->numBodies()) * 2);
  for (int b = 0; b < world_->numBodies(); ++b)
    for (std::size_t s = 0; s < geometry.bodies[static_cast<std::size_t>(b)].size(); ++s) {
      impl_->object_body.push_back(b);
      impl_->object_shape.push_back(static_cast<int>(s));
    }
  for (std::size_t i = 0; i < impl_->object_body.size(); ++i) {
    const auto& shape =
        geometry
            .bodies[static_cast<std::size_t>(impl_->object_body[i])][static_cast<std::size_t>(impl_->object_shape[i])];
    auto object = std::make_unique<fcl::CollisionObjectd>(shape.geometry);
    object->setUserData(&impl_->object_body[i]);
    impl_->narrow.push_back(shape.narrow.get());
    impl_->objects.push_back(std::move(object));
  }
  for (int a = 0; a < world_->numArms(); ++a) impl_->arm_data.emplace_back(*world_->arm(a).model);
  body_poses_.assign(static_cast<std::size_t>(world_->numBodies()), Eigen::Isometry3d::Identity());
}

CollisionContext::~CollisionContext() = default;

void CollisionContext::setConfiguration(const SystemConfig& q) {
  const CollisionWorld& w = *world_;
  if (static_cast<int>(q.arms.size()) != w.numArms())
    fail("collision check: the configuration has ", q.arms.size(), " arms, the world has ", w.numArms());
  for (int a = 0; a < w.numArms(); ++a) {
    const CollisionArm& arm = w.arm(a);
    KinematicData& data = impl_->arm_data[static_cast<std::size_t>(a)];
    forwardKinematics(*arm.model, data, q.arms[static_cast<std::size_t>(a)], arm.X_WB);
    for (int l = 0; l < arm.model->numLinks(); ++l) {
      const int b = arm.link_body[static_cast<std::size_t>(l)];
      if (b >= 0) body_poses_[static_cast<std::size_t>(b)] = data.X_WL[static_cast<std::size_t>(l)];
    }
  }
  for (int b = 0; b < w.numBodies(); ++b) {
    const CollisionBody& body = w.body(b);
    if (body.kind == BodyKind::Obstacle) body_poses_[static_cast<std::size_t>(b)] = body.X_WB;
    if (body.kind == BodyKind::Object) body_poses_[static_cast<std::size_t>(b)] = q.object;
  }
  const auto& geometry = w.geometry();
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    const int b = impl_->object_body[i];
    const auto& shape = geometry.bodies[static_cast<std::size_t>(b)][static_cast<std::size_t>(impl_->object_shape[i])];
    const Eigen::Isometry3d X = body_poses_[static_cast<std::size_t>(b)] * shape.X_BS;
    impl_->objects[i]->setTransform(X.linear(), X.translation());
    impl_->objects[i]->computeAABB();
  }
  if (!impl_->registered) {
    std::vector<fcl::CollisionObjectd*> raw;
    for (auto& o : impl_->objects) raw.push_back(o.get());
    impl_->manager.registerObjects(raw);
    impl_->manager.setup();
    impl_->registered = true;
  } else {
    impl_->manager.update();
  }
}

CollisionReport CollisionContext::check(const SystemConfig& q, const ContactAllowance& extra, bool all_pairs) {
  setConfiguration(q);
  QueryData d{world_.get(), &impl_->object_body, &impl_->narrow, &extra, all_pairs, {}, {}, false};
  impl_->manager.collide(&d, collideCallback);
  std::sort(d.report.pairs.begin(), d.report.pairs.end());
  return d.report;
}

SegmentReport CollisionContext::checkSegment(const SystemConfig& a, const SystemConfig& b, double resolution,
                                             const ContactAllowance& extra) {
  if (!(resolution > 0)) fail("segment check: resolution must be positive, got ", resolution);
  const double length = maxStep(a, b);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / resolution)));
  SegmentReport report;
  // End points first, then the midpoints of ever finer halvings, each sample once: a
  // collision in the middle of a long segment is found after a few checks.
  std::vector<int> order{0, steps};
  std::vector<std::pair<int, int>> intervals{{0, steps}};
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const auto [lo, hi] = intervals[i];
    if (hi - lo < 2) continue;
    const int mid = (lo + hi) / 2;
    order.push_back(mid);
    intervals.emplace_back(lo, mid);
    intervals.emplace_back(mid, hi);
  }
  for (int k : order) {
    const double t = static_cast<double>(k) / steps;
    ++report.samples;
    CollisionReport r = check(interpolate(a, b, t), extra);
    if (r.collision) {
      report.collision = true;
      report.t = t;
      report.at = std::move(r);
      break;
    }
  }
  return report;
}

DistanceReport CollisionContext::distance(const SystemConfig& q, const ContactAllowance& extra) {
  setConfiguration(q);
  QueryData d{world_.get(), &impl_->object_body, &impl_->narrow, &extra, true, {}, {}, false};
  d.nearest.distance = std::numeric_limits<double>::infinity();
  impl_->manager.distance(&d, distanceCallback);
  return d.nearest;
}

}  // namespace planner
