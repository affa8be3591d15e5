#include "planner/grasp/grasp_generation.hpp"

#include <algorithm>
#include <cmath>

#include "planner/collision/collision_world.hpp"
#include "planner/grasp/mesh_grasps.hpp"
#include "planner/plan3d/hand_closing.hpp"
#include "planner/plan3d/hand_fingers.hpp"
#include "planner/scene/hold.hpp"

namespace planner::grasp {

namespace {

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
    for (const std::string& shape : {"power", "pinch", "two-finger"}) empty_[shape] = stoppedAt(Eigen::Isometry3d::Identity(), shape, true);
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

// The scene's own poses of object 0, where its task needs a hand: where it starts and where it
// ends (for a worn goal, the worn pose), each with the state it is in there.
std::vector<TaskState> taskPoses(const Workcell& cell, int object) {
  if (object != 0) return {};
  return {cell.initial, cell.goal};
}

// At how many of `poses` hand m holds the object at X_OG (holdAt); `posed[i]` is its arm posed
// to the object at poses[i].
int reachedAt(const Workcell& cell, CollisionContext& context, int m, const Eigen::Isometry3d& X_OG,
              const std::vector<TaskState>& poses, const std::vector<Eigen::VectorXd>& posed) {
  int n = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) n += holdAt(cell, context, m, poses[i], posed[i], X_OG, "generated").ok() ? 1 : 0;
  return n;
}

}  // namespace

std::vector<GeneratedGrasp> generateGrasps(const Workcell& cell, int object, int manipulator,
                                           const GenerationOptions& options, CollisionWorldPtr world) {
  const Manipulator& man = cell.manipulator(manipulator);
  const std::optional<HandLayout> layout = man.ik ? man.ik->handLayout() : std::nullopt;
  if (!layout) return {};
  const MovableObject& o = cell.movable(object);
  HandCheck check(cell, o, manipulator);
  std::vector<GeneratedGrasp> out;
  std::vector<GraspCandidate> candidates = primitiveCandidates(o, *layout, upOf(o), options.candidates);
  for (GraspCandidate& c : meshCandidates(o, *layout, upOf(o), options.mesh)) candidates.push_back(std::move(c));
  const std::vector<TaskState> poses = taskPoses(cell, object);
  const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(man.arm)];
  std::vector<Eigen::VectorXd> posed;  // once per pose, not per candidate
  for (const TaskState& s : poses) posed.push_back(arm.posed(arm.home, s.config.object));
  CollisionContext context(world ? world : cell.buildCollisionWorld());
  for (const GraspCandidate& c : candidates) {
    const int touching = check.touching(c);
    const int needed = c.shape == "flat-palm" ? 0 : c.shape == "power" ? options.min_touching : 2;
    if (touching < 0 || touching < needed) continue;
    GraspLocation g{handName(man) + "." + c.shape + "." + c.part, c.X_OG, c.shape, man.name};
    const int reached = reachedAt(cell, context, manipulator, c.X_OG, poses, posed);
    out.push_back({std::move(g), touching, c.turn, reached});
  }
  std::stable_sort(out.begin(), out.end(), [](const GeneratedGrasp& a, const GeneratedGrasp& b) {
    if (a.reached != b.reached) return a.reached > b.reached;
    if (a.touching != b.touching) return a.touching > b.touching;
    if (std::abs(a.turn - b.turn) > 1e-9) return a.turn < b.turn;
    return a.location.name < b.location.name;
  });
  if (out.size() > static_cast<std::size_t>(options.cap)) out.resize(static_cast<std::size_t>(options.cap));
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
