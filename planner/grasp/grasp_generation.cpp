#include "planner/grasp/grasp_generation.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <set>

#include "planner/collision/collision_world.hpp"
#include "planner/grasp/mesh_grasps.hpp"
#include "planner/plan3d/hand_closing.hpp"
#include "planner/plan3d/hand_fingers.hpp"
#include "planner/scene/hold.hpp"

namespace planner::grasp {

namespace {

constexpr double kHalfwayApart = 0.2;  ///< m: start and goal this far apart get a halfway pose

// The object's up in its own frame: the world's up in its first placement (z without one).
Eigen::Vector3d upOf(const MovableObject& o) {
  return o.placements.empty() ? Eigen::Vector3d(Eigen::Vector3d::UnitZ())
                              : Eigen::Vector3d(o.placements.front().R_WO.transpose() * Eigen::Vector3d::UnitZ());
}

// The hand alone with the object: the arms of `cell`, no obstacles or other objects, `object`
// the movable one; the hand's arm raised off the body (its frame 0.25 m above and 0.15 m ahead of
// where it rests, solved by its IK), so that only the object is near the hand.
struct Probe {
  Workcell cell;
  SystemConfig q;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  ///< the hand's frame at q
};

Probe probeFor(const Workcell& cell, const MovableObject& object, int m) {
  Probe p{cell, cell.initial.config, {}};
  p.cell.obstacles.clear();
  p.cell.supports.clear();
  p.cell.others.clear();
  p.cell.riders.clear();
  p.cell.object = object;
  const Manipulator& man = cell.manipulator(m);
  const auto arm = static_cast<std::size_t>(man.arm);
  for (std::size_t a = 0; a < cell.arms.size(); ++a) p.q.arms[a] = cell.arms[a].home;
  const Eigen::Isometry3d X_BW = cell.arms[arm].X_WB.inverse();
  Eigen::Isometry3d raised = cell.framePose(m, p.q);
  raised.translation() += Eigen::Vector3d(0.15, 0, 0.25);
  for (int branch = 0; branch < man.ik->numBranches(); ++branch) {
    const IkResult r = man.ik->solve(X_BW * raised, branch, p.q.arms[arm]);
    if (r.status != IkStatus::Success) continue;
    p.q.arms[arm] = r.q;
    break;
  }
  p.X_WG = cell.framePose(m, p.q);
  return p;
}

// The body of the hand's own link (the palm): the nearest link with a collision shape from the
// frame's link towards the root.
int handBody(const Workcell& cell, const CollisionWorld& world, const Manipulator& man) {
  const KinematicModel& model = *cell.arms[static_cast<std::size_t>(man.arm)].model;
  for (int l = man.link; l >= 0; l = model.link(l).parent_link)
    if (const int b = world.arm(man.arm).link_body[static_cast<std::size_t>(l)]; b >= 0) return b;
  return -1;
}

// Checks candidates for one hand: the palm clear of the object, the fingers closing on it.
class HandCheck {
 public:
  HandCheck(const Workcell& cell, const MovableObject& object, int m)
      : probe_(probeFor(cell, object, m)),
        man_(probe_.cell.manipulator(m)),
        world_(probe_.cell.buildCollisionWorld()),
        context_(world_),
        hand_(probe_.cell, man_),
        palm_(handBody(probe_.cell, *world_, man_)) {
    for (const char* shape : {"power", "pinch", "two-finger"}) empty_[shape] = stoppedAt(Eigen::Isometry3d::Identity(), shape, true);
  }

  /// The fingers that close on the object with the hand at X_OG; -1 when the palm is in it or
  /// an open finger meets something else.
  int touching(const GraspCandidate& c) {
    if (!palmClear(c.X_OG)) return -1;
    if (c.shape == "flat-palm") return 0;
    const std::vector<bool> stopped = stoppedAt(c.X_OG, c.shape, false);
    if (stopped.empty()) return -1;
    const std::vector<bool>& empty = empty_[c.shape];
    int n = 0;
    for (std::size_t f = 0; f < stopped.size(); ++f) n += stopped[f] && !(f < empty.size() && empty[f]) ? 1 : 0;
    return n;
  }

 private:
  SystemConfig placed(const Eigen::Isometry3d& X_OG, bool away) const {
    SystemConfig q = probe_.q;
    q.object = probe_.X_WG * X_OG.inverse();
    if (away) q.object.translation() += Eigen::Vector3d(0, 0, 100);  // the hand closing on nothing
    return q;
  }
  bool palmClear(const Eigen::Isometry3d& X_OG) {
    const CollisionReport r = context_.check(placed(X_OG, false), {}, true);
    const int object = world_->objectBody();
    for (const auto& [a, b] : r.pairs)
      if ((a == object && b == palm_) || (b == object && a == palm_)) return false;
    return true;
  }
  std::vector<bool> stoppedAt(const Eigen::Isometry3d& X_OG, const std::string& shape, bool away) {
    long long checks = 0;
    const auto grip = plan3d::gripAt(probe_.cell, man_, hand_, placed(X_OG, away), shape, checks);
    return grip ? grip->stopped : std::vector<bool>{};
  }

  Probe probe_;
  const Manipulator& man_;
  std::shared_ptr<CollisionWorld> world_;
  CollisionContext context_;
  plan3d::HandFingers hand_;
  int palm_ = -1;
  std::map<std::string, std::vector<bool>> empty_;
};

// "right" of "person.right"; the arm's name for an arm's one manipulator.
std::string handName(const Manipulator& man) {
  const auto dot = man.name.rfind('.');
  return dot == std::string::npos ? man.name : man.name.substr(dot + 1);
}

// The scene's own poses of object 0, where its task needs a hand: where it starts, where it
// ends (for a worn goal, the worn pose), each with the state it is in there, and, when those are
// apart, halfway between them in the air (where a change of hands happens).
std::vector<TaskState> taskPoses(const Workcell& cell, int object) {
  if (object != 0) return {};
  std::vector<TaskState> out{cell.initial, cell.goal};
  const Eigen::Isometry3d &a = cell.initial.config.object, &b = cell.goal.config.object;
  if ((a.translation() - b.translation()).norm() < kHalfwayApart) return out;
  TaskState halfway = cell.initial;
  halfway.grasps.clear();
  halfway.resting_on.clear();
  halfway.worn.reset();
  halfway.config.object.linear() = Eigen::Quaterniond(a.linear()).slerp(0.5, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  halfway.config.object.translation() = 0.5 * (a.translation() + b.translation());
  out.push_back(std::move(halfway));
  return out;
}

// At which of `poses` hand m holds the object at X_OG (holdAt), one bit each; `posed[i]` is its
// arm posed to the object at poses[i].
unsigned reachMask(const Workcell& cell, CollisionContext& context, int m, const Eigen::Isometry3d& X_OG,
                   const std::vector<TaskState>& poses, const std::vector<Eigen::VectorXd>& posed) {
  unsigned mask = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (holdAt(cell, context, m, poses[i], posed[i], X_OG, "generated").ok()) mask |= 1u << i;
  return mask;
}

struct Ranked {
  const GraspCandidate* candidate = nullptr;
  unsigned mask = 0;  ///< the task poses it is held at
  int touching = -1;
};

// The tie-break of every group: less turned from the object's up first, then by name.
bool lessTurned(const Ranked& a, const Ranked& b) {
  if (std::abs(a.candidate->turn - b.candidate->turn) > 1e-9) return a.candidate->turn < b.candidate->turn;
  return a.candidate->shape + "." + a.candidate->part < b.candidate->shape + "." + b.candidate->part;
}

// The candidates of one group that the hand takes (the palm clear, enough fingers closing),
// best first: more fingers closing, then less turned, then by name.
std::vector<Ranked> taken(std::vector<Ranked> group, HandCheck& check, const GenerationOptions& options) {
  std::vector<Ranked> out;
  for (Ranked& r : group) {
    const GraspCandidate& c = *r.candidate;
    r.touching = check.touching(c);
    const int needed = c.shape == "flat-palm" ? 0 : c.shape == "power" ? options.min_touching : 2;
    if (r.touching >= 0 && r.touching >= needed) out.push_back(r);
  }
  std::stable_sort(out.begin(), out.end(), [](const Ranked& a, const Ranked& b) {
    if (a.touching != b.touching) return a.touching > b.touching;
    return lessTurned(a, b);
  });
  return out;
}

// Up to `cap` of the ranked candidates, every task pose getting its share: first those held at
// every pose, then in turn the best of those held at each pose (so that one pose's many do not
// crowd out another's few), then the rest. A group's fingers are checked only when it is reached.
std::vector<Ranked> selected(const std::vector<Ranked>& all, std::size_t poses, HandCheck& check,
                             const GenerationOptions& options) {
  const unsigned every = (1u << poses) - 1;
  auto group = [&](auto&& in) {
    std::vector<Ranked> g;
    for (const Ranked& r : all)
      if (in(r.mask)) g.push_back(r);
    return taken(std::move(g), check, options);
  };
  const auto cap = static_cast<std::size_t>(options.cap);
  std::vector<Ranked> out = group([&](unsigned m) { return poses > 0 && m == every; });
  std::vector<std::vector<Ranked>> each;
  if (out.size() < cap)
    for (std::size_t i = 0; i < poses; ++i) each.push_back(group([&](unsigned m) { return m != every && (m >> i & 1u); }));
  std::set<const GraspCandidate*> in;
  for (const Ranked& r : out) in.insert(r.candidate);
  for (std::size_t k = 0; out.size() < cap; ++k) {
    bool more = false;
    for (const auto& list : each)
      if (k < list.size()) {
        more = true;
        if (out.size() < cap && in.insert(list[k].candidate).second) out.push_back(list[k]);
      }
    if (!more) break;
  }
  // The rest, held at none of the poses: the hands that close first, then by turn and name; their
  // fingers are checked one by one until the cap is full.
  std::vector<Ranked> rest;
  for (const Ranked& r : all)
    if (r.mask == 0) rest.push_back(r);
  std::stable_sort(rest.begin(), rest.end(), [](const Ranked& a, const Ranked& b) {
    const bool a_closes = a.candidate->shape != "flat-palm", b_closes = b.candidate->shape != "flat-palm";
    if (a_closes != b_closes) return a_closes;  // a hand that closes before a flat palm
    return lessTurned(a, b);
  });
  for (std::size_t k = 0; k < rest.size() && out.size() < cap; ++k)
    if (std::vector<Ranked> one = taken({rest[k]}, check, options); !one.empty()) out.push_back(one.front());
  if (out.size() > cap) out.resize(cap);
  return out;
}

}  // namespace

std::vector<GeneratedGrasp> generateGrasps(const Workcell& cell, int object, int manipulator,
                                           const GenerationOptions& options, CollisionWorldPtr world) {
  const Manipulator& man = cell.manipulator(manipulator);
  const std::optional<HandLayout> layout = man.ik ? man.ik->handLayout() : std::nullopt;
  if (!layout) return {};
  const MovableObject& o = cell.movable(object);
  HandCheck check(cell, o, manipulator);
  std::vector<GraspCandidate> candidates = primitiveCandidates(o, *layout, upOf(o), options.candidates);
  for (GraspCandidate& c : meshCandidates(o, *layout, upOf(o), options.mesh)) candidates.push_back(std::move(c));
  const std::vector<TaskState> poses = taskPoses(cell, object);
  const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(man.arm)];
  std::vector<Eigen::VectorXd> posed;  // once per pose, not per candidate
  for (const TaskState& s : poses) posed.push_back(arm.posed(arm.home, s.config.object));
  CollisionContext context(world ? world : cell.buildCollisionWorld());
  std::vector<Ranked> all;
  for (const GraspCandidate& c : candidates) all.push_back({&c, reachMask(cell, context, manipulator, c.X_OG, poses, posed)});
  std::vector<GeneratedGrasp> out;
  for (const Ranked& r : selected(all, poses.size(), check, options)) {
    const GraspCandidate& c = *r.candidate;
    GraspLocation g{handName(man) + "." + c.shape + "." + c.part, c.X_OG, c.shape, man.name};
    out.push_back({std::move(g), r.touching, c.turn, static_cast<int>(std::bitset<32>(r.mask).count())});
  }
  return out;
}

int addGeneratedGrasps(Workcell& cell, const GenerationOptions& options) {
  int added = 0;
  for (int k = 0; k < cell.objectCount(); ++k) {
    if (!cell.movable(k).grasps.empty() || cell.movable(k).name.empty()) continue;
    std::vector<GraspLocation> grasps;
    const CollisionWorldPtr world = cell.buildCollisionWorld();  // one for every hand
    for (int m = 0; m < static_cast<int>(cell.manipulators.size()); ++m)
      for (GeneratedGrasp& g : generateGrasps(cell, k, m, options, world)) grasps.push_back(std::move(g.location));
    added += static_cast<int>(grasps.size());
    (k == 0 ? cell.object : cell.others[static_cast<std::size_t>(k - 1)].object).grasps = std::move(grasps);
  }
  return added;
}

}  // namespace planner::grasp
