// Checks a workcell as a whole: configurations collision-free, homes free, grasps reachable.

#include <algorithm>
#include <map>

#include "planner/scene/hold.hpp"
#include "planner/scene/object_tasks.hpp"
#include "planner/scene/scene_io.hpp"

namespace planner {
namespace {

struct Checker {
  const Workcell& cell;
  const ScenePlaces* places;
  std::shared_ptr<CollisionWorld> world;
  CollisionContext context;
  SceneCheck& out;
  bool count_reach = true;  // count every reachable grasp (for the notes), not just find one

  void error(const SourcePlace& at, const std::string& message) {
    out.problems.push_back({places ? places->file : cell.source, at.line, at.column, message});
  }
  const StatePlaces* statePlaces(const TaskState* state) const {
    if (!places) return nullptr;
    return state == &cell.initial ? &places->initial : &places->goal;
  }
  SourcePlace armPlace(const std::string& arm) const {
    if (!places || !places->arms.count(arm)) return {};
    return places->arms.at(arm);
  }
  // Only the collisions that involve arm `a`.
  CollisionReport armPairs(const CollisionReport& report, std::size_t a) const {
    CollisionReport mine;
    for (const auto& p : report.pairs)
      if (world->body(p.first).arm == static_cast<int>(a) || world->body(p.second).arm == static_cast<int>(a))
        mine.pairs.push_back(p);
    mine.collision = !mine.pairs.empty();
    return mine;
  }
};

void checkStateCollisions(Checker& k, const TaskState& state, const std::string& what) {
  const CollisionReport report = k.context.check(state.config, k.cell.allowedContacts(*k.world, state), true);
  const StatePlaces* sp = k.statePlaces(&state);
  if (report.collision)
    k.error(sp ? sp->state : SourcePlace{}, what + " configuration collides: " + report.describe(*k.world));
  else
    k.out.notes.push_back(what + " configuration: collision-free");
}

// Every arm's home must be collision-free with the object where it starts and ends (home is
// where idle arms wait, thesis 4.1). Only collisions of that arm count here; the others are
// reported with the states.
bool holdsInState(const Workcell& cell, const TaskState& state, std::size_t a) {
  for (int m : cell.arms[a].manipulators)
    if (state.grasps.count(cell.manipulator(m).name)) return true;
  return holdsRider(cell, static_cast<int>(a));  // it keeps its posture, not sent home while it holds
}

void checkHomes(Checker& k, const std::vector<const TaskState*>& states) {
  for (std::size_t a = 0; a < k.cell.arms.size(); ++a) {
    for (const auto* state : states) {
      if (holdsInState(k.cell, *state, a)) continue;
      TaskState s = *state;
      s.config.arms[a] = k.cell.arms[a].home;
      const CollisionReport report =
          k.armPairs(k.context.check(s.config, k.cell.allowedContacts(*k.world, s), true), a);
      if (report.collision) {
        k.error(k.armPlace(k.cell.arms[a].name), "arm '" + k.cell.arms[a].name + "': home configuration collides (" +
                                                     std::string(state == &k.cell.initial ? "initial" : "goal") +
                                                     " object pose): " + report.describe(*k.world));
        break;
      }
    }
  }
}

// What manipulator `m` makes of the grasp locations with the object at `state` (the other arms
// at home): how many it reaches collision-free, how many its IK does not reach, and what the
// others collide with (each first colliding pair, counted).
struct GraspReach {
  int reachable = 0, out_of_reach = 0;
  std::map<std::string, int> collisions;
  /// "0/32: 20 out of reach, 12 collide (person/left_hand hits person/pelvis 12)"; with a
  /// grasp reached, the why of the others only when `detail`.
  std::string describe(std::size_t own, bool detail) const;
};

std::string GraspReach::describe(std::size_t own, bool detail) const {
  std::string out = std::to_string(reachable) + "/" + std::to_string(own);
  if (reachable > 0 && !detail) return out;
  std::vector<std::pair<int, std::string>> most;  // the pairs, most often first
  int colliding = 0;
  for (const auto& [pair, n] : collisions) {
    colliding += n;
    most.emplace_back(-n, pair);
  }
  std::sort(most.begin(), most.end());
  std::string what;
  for (std::size_t i = 0; i < most.size() && i < 3; ++i)
    what += (what.empty() ? "" : "; ") + most[i].second + " " + std::to_string(-most[i].first);
  if (most.size() > 3) what += "; " + std::to_string(most.size() - 3) + " more";
  out += ": " + std::to_string(out_of_reach) + " out of reach";
  if (colliding > 0) out += ", " + std::to_string(colliding) + " collide (" + what + ")";
  return out;
}

GraspReach reachableGrasps(Checker& k, const TaskState& state, std::size_t m) {
  const Manipulator& man = k.cell.manipulators[m];
  const auto& arm = k.cell.arms[static_cast<std::size_t>(man.arm)];
  // A person's body turned and leant to the object, as the planner poses it.
  const Eigen::VectorXd posed = arm.posed(arm.home, state.config.object);
  GraspReach out;
  for (std::size_t g = 0; g < k.cell.object.grasps.size() && (k.count_reach || out.reachable == 0); ++g) {
    const GraspLocation& location = k.cell.object.grasps[g];
    if (!location.manipulator.empty() && location.manipulator != man.name) continue;
    const HoldAttempt hold = holdAt(k.cell, k.context, static_cast<int>(m), state, posed, location.X_OG, location.name);
    if (!hold.held) {
      ++out.out_of_reach;
    } else if (!hold.collisions.collision) {
      ++out.reachable;
    } else {
      CollisionReport first;  // the first pair alone
      first.collision = true;
      first.pairs = {hold.collisions.pairs.front()};
      ++out.collisions[first.describe(*k.world)];
    }
  }
  return out;
}

// The grasp locations manipulator `man` may take: those written for anyone, and those generated
// for it.
std::size_t ownGrasps(const Workcell& cell, const Manipulator& man) {
  std::size_t n = 0;
  for (const GraspLocation& g : cell.object.grasps) n += g.manipulator.empty() || g.manipulator == man.name ? 1 : 0;
  return n;
}

// Which grasp locations each arm reaches, collision-free, where the object starts and ends: an
// object no arm can take hold of cannot be manipulated at all.
void checkReach(Checker& k, const TaskState& state, const std::string& what) {
  std::string summary;
  int total = 0;
  for (std::size_t m = 0; m < k.cell.manipulators.size() && (k.count_reach || total == 0); ++m) {
    const GraspReach reach = reachableGrasps(k, state, m);
    total += reach.reachable;
    summary += (summary.empty() ? "" : ", ") + k.cell.manipulators[m].name + " " +
               reach.describe(ownGrasps(k.cell, k.cell.manipulators[m]), k.count_reach);
  }
  if (k.cell.object.grasps.empty()) return;
  const StatePlaces* sp = k.statePlaces(&state);
  if (total == 0)
    k.error(sp ? sp->object : SourcePlace{}, what + ": no arm reaches any grasp location of '" + k.cell.object.name +
                                                 "' without collision here (" + summary + ")");
  else if (k.count_reach)
    k.out.notes.push_back(what + " object pose: grasps reachable collision-free: " + summary);
}

// Several objects: each object's start and goal checked in the workcell of a task that moves it
// (the others obstacles where they rest then), the messages said once.
SceneCheck checkObjects(const Workcell& cell, const ScenePlaces* places, bool count_reach) {
  SceneCheck out;
  const std::vector<ObjectRest> rests[2] = {initialRests(cell), goalRests(cell)};
  for (int o = 0; o < cell.objectCount(); ++o)
    for (int end = 0; end < 2; ++end) {
      const TaskState& state = end ? cell.goal : cell.initial;
      const Workcell task = taskCell(cell, o, rests[end], rests[end][static_cast<std::size_t>(o)], state.config.arms,
                                     state.config.arms);
      ScenePlaces at = places ? *places : ScenePlaces{};
      for (StatePlaces* sp : {&at.initial, &at.goal})
        if (sp->objects.count(task.object.name)) sp->object = sp->objects.at(task.object.name);
      const auto world = task.buildCollisionWorld();
      SceneCheck sub;
      Checker k{task, places ? &at : nullptr, world, CollisionContext(world), sub, count_reach};
      const TaskState& s = end ? task.goal : task.initial;
      const std::string what = std::string(end ? "goal" : "initial") + " (" + task.object.name + ")";
      checkStateCollisions(k, s, what);
      checkHomes(k, {&s});
      checkReach(k, s, what);
      for (auto& p : sub.problems)
        if (std::none_of(out.problems.begin(), out.problems.end(),
                         [&](const Diagnostic& q) { return q.toString() == p.toString(); }))
          out.problems.push_back(p);
      out.notes.insert(out.notes.end(), sub.notes.begin(), sub.notes.end());
    }
  out.world = cell.buildCollisionWorld();
  return out;
}

}  // namespace

SceneCheck checkWorkcell(const Workcell& cell, const ScenePlaces* places, bool count_reach) {
  if (!cell.others.empty()) {
    SceneCheck out = checkObjects(cell, places, count_reach);
    if (!out.workcell && out.problems.empty()) out.workcell = std::make_shared<Workcell>(cell);
    return out;
  }
  SceneCheck out;
  const auto world = cell.buildCollisionWorld();
  out.world = world;
  Checker k{cell, places, world, CollisionContext(world), out, count_reach};
  checkStateCollisions(k, cell.initial, "initial");
  checkStateCollisions(k, cell.goal, "goal");
  checkHomes(k, {&cell.initial, &cell.goal});
  checkReach(k, cell.initial, "initial");
  checkReach(k, cell.goal, "goal");
  for (const auto& [name, grasp_name] : cell.initial.grasps)
    out.notes.push_back("initial: " + cell.describeManipulator(name) + " reaches grasp '" + grasp_name + "'");
  for (const auto& [name, grasp_name] : cell.goal.grasps)
    out.notes.push_back("goal: " + cell.describeManipulator(name) + " reaches grasp '" + grasp_name + "'");
  if (out.problems.empty()) out.workcell = std::make_shared<Workcell>(cell);  // checked, in memory
  return out;
}

}  // namespace planner
