// Reads the YAML scene format (docs/formats.md) into a Workcell, collecting every problem with
// its file, line and column.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "planner/core/error.hpp"
#include "planner/core/format.hpp"
#include "planner/core/paths.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/workcell.hpp"
#include "planner/scene/yaml_reader.hpp"

namespace planner {
namespace {

using yaml::formatNumber;
using yaml::join;
using yaml::kDeg;
using yaml::Place;
using yaml::Reader;

// Where a task state's parts were written, for messages about them.
struct StatePlaces {
  Place state, object, resting_on;
  std::map<std::string, Place> grasps;   // arm -> grasp entry
  std::map<std::string, Place> configs;  // arm -> config entry
  std::set<std::string> from_grasp;      // arms whose config is "grasp": solved by IK
};

Eigen::Matrix3d boxInertia(double mass, const Eigen::Vector3d& size) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  I(0, 0) = mass * (size.y() * size.y() + size.z() * size.z()) / 12.0;
  I(1, 1) = mass * (size.x() * size.x() + size.z() * size.z()) / 12.0;
  I(2, 2) = mass * (size.x() * size.x() + size.y() * size.y()) / 12.0;
  return I;
}

Eigen::AlignedBox3d shapesBounds(const std::vector<PlacedShape>& shapes) {
  Eigen::AlignedBox3d box;
  for (const auto& s : shapes) {
    const Eigen::AlignedBox3d local = s.shape.localBounds();
    for (int c = 0; c < 8; ++c) box.extend(s.X_BS * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return box;
}

}  // namespace

std::string Diagnostic::toString() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  return out + ": error: " + message;
}

const std::vector<std::string>& handShapes() {
  static const std::vector<std::string> shapes = {"power", "pinch", "two-finger", "flat-palm"};
  return shapes;
}

int MovableObject::findGrasp(const std::string& grasp) const {
  for (std::size_t i = 0; i < grasps.size(); ++i)
    if (grasps[i].name == grasp) return static_cast<int>(i);
  return -1;
}

int Workcell::findArm(const std::string& arm) const {
  for (std::size_t i = 0; i < arms.size(); ++i)
    if (arms[i].name == arm) return static_cast<int>(i);
  return -1;
}

int Workcell::findObstacle(const std::string& obstacle) const {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].name == obstacle) return static_cast<int>(i);
  return -1;
}

int Workcell::dof() const {
  int n = 6;
  for (const auto& arm : arms) n += arm.model->nq();
  return n;
}

std::shared_ptr<CollisionWorld> Workcell::buildCollisionWorld() const {
  auto world = std::make_shared<CollisionWorld>();
  for (const auto& arm : arms) world->addArm(arm.name, arm.model, arm.X_WB);
  if (!object.shapes.empty()) world->addObject(object.name, object.shapes);
  for (const auto& obstacle : obstacles) world->addObstacle(obstacle.name, obstacle.shapes, obstacle.X_WO);
  world->allowAlwaysColliding();
  return world;
}

ContactAllowance Workcell::allowedContacts(const CollisionWorld& world, const TaskState& state) const {
  ContactAllowance allowed;
  const int object_body = world.objectBody();
  if (object_body < 0) return allowed;
  if (!state.resting_on.empty())
    if (auto support = world.findBody(state.resting_on)) allowed.emplace_back(object_body, *support);
  for (const auto& [arm_name, grasp] : state.grasps) {
    const int a = findArm(arm_name);
    if (a < 0) continue;
    const auto& arm = arms[static_cast<std::size_t>(a)];
    const auto& model = *arm.model;
    // The hand: the links rigidly attached to the end effector, up to the last movable joint,
    // and the link just before it (the fingers' palm may sit there).
    int l = arm.end_effector_link;
    while (l > 0 && model.joint(model.link(l).parent_joint).type == JointType::Fixed) l = model.link(l).parent_link;
    for (int k = 0; k < model.numLinks(); ++k) {
      if (!model.isAncestorOrSelf(l, k)) continue;
      const int body = world.arm(a).link_body[static_cast<std::size_t>(k)];
      if (body >= 0) allowed.emplace_back(object_body, body);
    }
  }
  return allowed;
}

Eigen::Isometry3d Workcell::graspTarget(int arm, int grasp, const Eigen::Isometry3d& X_WO) const {
  return arms.at(static_cast<std::size_t>(arm)).X_WB.inverse() * X_WO *
         object.grasps.at(static_cast<std::size_t>(grasp)).X_OG;
}

namespace {

SceneCheck readAndCheck(const std::string& path, const IkFactory& ik_factory) {
  SceneCheck result;
  Reader r(path, directoryOf(path));
  YAML::Node root;
  {
    std::ifstream in(path);
    if (!in) {
      result.problems.push_back({path, 0, 0, "cannot open the scene file"});
      return result;
    }
    try {
      root = YAML::Load(in);
    } catch (const YAML::ParserException& e) {
      result.problems.push_back({path, e.mark.line + 1, e.mark.column + 1, "YAML syntax: " + e.msg});
      return result;
    }
  }
  auto cell = std::make_shared<Workcell>();
  cell->source = path;
  if (!r.map(root, "scene", {"name", "gravity", "arms", "object", "obstacles", "initial", "goal", "view", "plan2d"},
             {"name", "arms", "object", "initial", "goal"})) {
    result.problems = r.problems;
    return result;
  }
  if (auto name = r.text(root["name"], "scene name")) cell->name = *name;
  if (root["gravity"])
    if (auto g = r.numbers(root["gravity"], "gravity", 3)) cell->gravity = *g;

  // Arms.
  const YAML::Node arms = root["arms"];
  std::map<std::string, Place> arm_places;
  if (!arms.IsSequence() || arms.size() == 0) {
    r.error(arms, "arms: expected a list of arms");
  } else {
    for (std::size_t i = 0; i < arms.size(); ++i) {
      const YAML::Node a = arms[i];
      const std::string fallback = "arm " + std::to_string(i + 1);
      if (!r.map(a, fallback, {"name", "urdf", "base", "end_effector", "ik", "home"},
                 {"name", "urdf", "end_effector", "home"}))
        continue;
      WorkcellArm arm;
      const auto name = r.text(a["name"], fallback + " name");
      if (!name) continue;
      arm.name = *name;
      const std::string what = "arm '" + arm.name + "'";
      if (cell->findArm(arm.name) >= 0 || arm_places.count(arm.name)) {
        r.error(a["name"], what + ": the name is used twice");
        continue;
      }
      arm_places[arm.name] = r.place(a);
      if (a["base"])
        if (auto X = r.pose(a["base"], what + " base")) arm.X_WB = *X;
      const auto urdf = r.text(a["urdf"], what + " urdf");
      if (!urdf) continue;
      arm.urdf_path = r.resolve(*urdf);
      if (!std::ifstream(arm.urdf_path).good()) {
        r.error(a["urdf"], what + ": URDF file '" + *urdf + "' not found (looked for " + arm.urdf_path + ")");
        continue;
      }
      try {
        arm.model = KinematicModel::fromUrdfFile(arm.urdf_path);
      } catch (const Error& e) {
        r.error(a["urdf"], what + ": " + e.what());
        continue;
      }
      if (auto ee = r.text(a["end_effector"], what + " end_effector")) {
        arm.end_effector = *ee;
        if (auto link = arm.model->findLink(*ee)) {
          arm.end_effector_link = *link;
        } else {
          std::vector<std::string> names;
          for (int l = 0; l < arm.model->numLinks(); ++l) names.push_back(arm.model->link(l).name);
          r.error(a["end_effector"], what + ": no frame '" + *ee + "' in " + *urdf + " (it has: " + join(names) + ")");
          continue;
        }
      } else {
        continue;
      }
      std::string ik_kind = "auto";
      if (a["ik"])
        if (auto k = r.text(a["ik"], what + " ik")) ik_kind = *k;
      try {
        arm.ik = ik_factory ? ik_factory(ik_kind, arm.model, arm.end_effector)
                            : makeIkSolver(ik_kind, arm.model, arm.end_effector);
      } catch (const Error& e) {
        r.error(a["ik"] ? a["ik"] : a, what + ": " + e.what());
        continue;
      }
      if (auto home = r.joints(a["home"], *arm.model, what + " home"))
        arm.home = *home;
      else
        continue;
      cell->arms.push_back(std::move(arm));
    }
  }

  // The movable object.
  const YAML::Node obj = root["object"];
  std::map<std::string, Place> grasp_places;
  if (r.map(obj, "object", {"name", "shapes", "mass", "center_of_mass", "inertia", "grasps", "placements"},
            {"name", "shapes", "mass"})) {
    MovableObject& o = cell->object;
    if (auto n = r.text(obj["name"], "object name")) o.name = *n;
    if (auto s = r.shapes(obj["shapes"], "object '" + o.name + "'")) o.shapes = *s;
    if (auto m = r.positive(obj["mass"], "object mass (kg)")) o.mass = *m;
    const Eigen::AlignedBox3d bounds = shapesBounds(o.shapes);
    o.p_OC = o.shapes.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(bounds.center());
    if (obj["center_of_mass"])
      if (auto c = r.numbers(obj["center_of_mass"], "object center_of_mass", 3)) o.p_OC = *c;
    if (obj["inertia"]) {
      // [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz] about the centre of mass, kg·m².
      auto I = r.numbers(obj["inertia"], "object inertia");
      if (I && (I->size() == 3 || I->size() == 6)) {
        o.I_C.diagonal() = I->head<3>();
        if (I->size() == 6) {
          o.I_C(0, 1) = o.I_C(1, 0) = (*I)[3];
          o.I_C(0, 2) = o.I_C(2, 0) = (*I)[4];
          o.I_C(1, 2) = o.I_C(2, 1) = (*I)[5];
        }
        const Eigen::Vector3d d = o.I_C.diagonal();
        if ((d.array() <= 0).any() || d.x() + d.y() < d.z() || d.x() + d.z() < d.y() || d.y() + d.z() < d.x())
          r.error(obj["inertia"], "object inertia: the diagonal must be positive and obey the triangle inequality");
      } else if (I) {
        r.error(obj["inertia"], "object inertia: expected [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz]");
      }
    } else if (!o.shapes.empty()) {
      o.I_C = boxInertia(o.mass, bounds.sizes());
      o.inertia_from_bounds = true;
    }
    if (obj["grasps"]) {
      const YAML::Node g = obj["grasps"];
      if (!g.IsSequence()) r.error(g, "object grasps: expected a list");
      for (std::size_t i = 0; g.IsSequence() && i < g.size(); ++i) {
        const std::string w = "object grasp " + std::to_string(i + 1);
        if (!r.map(g[i], w, {"name", "xyz", "rpy", "hand"}, {"name"})) continue;
        auto n = r.text(g[i]["name"], w + " name");
        if (!n) continue;
        auto X = r.inlinePose(g[i], "grasp '" + *n + "'");
        if (!X) continue;
        if (o.findGrasp(*n) >= 0) {
          r.error(g[i]["name"], "grasp '" + *n + "': the name is used twice");
          continue;
        }
        std::string hand;
        if (g[i]["hand"]) {
          auto h = r.text(g[i]["hand"], "grasp '" + *n + "' hand");
          if (!h) continue;
          const auto& shapes = handShapes();
          if (std::find(shapes.begin(), shapes.end(), *h) == shapes.end()) {
            r.error(g[i]["hand"],
                    "grasp '" + *n + "': unknown hand shape '" + *h + "' (expected " + join(shapes) + ")");
            continue;
          }
          hand = *h;
        }
        o.grasps.push_back({*n, *X, hand});
        grasp_places[*n] = r.place(g[i]);
      }
    }
    if (obj["placements"]) {
      const YAML::Node p = obj["placements"];
      if (!p.IsSequence()) r.error(p, "object placements: expected a list");
      for (std::size_t i = 0; p.IsSequence() && i < p.size(); ++i) {
        const std::string w = "object placement " + std::to_string(i + 1);
        if (!r.map(p[i], w, {"name", "rpy"}, {"name", "rpy"})) continue;
        auto n = r.text(p[i]["name"], w + " name");
        auto X = r.inlinePose(p[i], w);
        if (n && X) o.placements.push_back({*n, X->linear()});
      }
    }
  }

  // Obstacles.
  if (root["obstacles"]) {
    const YAML::Node obs = root["obstacles"];
    if (!obs.IsSequence()) r.error(obs, "obstacles: expected a list");
    for (std::size_t i = 0; obs.IsSequence() && i < obs.size(); ++i) {
      const std::string w = "obstacle " + std::to_string(i + 1);
      if (!r.map(obs[i], w, {"name", "xyz", "rpy", "shapes"}, {"name", "shapes"})) continue;
      Obstacle o;
      auto n = r.text(obs[i]["name"], w + " name");
      if (!n) continue;
      o.name = *n;
      if (cell->findObstacle(o.name) >= 0 || o.name == cell->object.name || arm_places.count(o.name)) {
        r.error(obs[i]["name"], "obstacle '" + o.name + "': the name is used twice");
        continue;
      }
      auto X = r.inlinePose(obs[i], "obstacle '" + o.name + "'");
      auto s = r.shapes(obs[i]["shapes"], "obstacle '" + o.name + "'");
      if (!X || !s) continue;
      o.X_WO = *X;
      o.shapes = *s;
      cell->obstacles.push_back(std::move(o));
    }
  }

  // Initial and goal states.
  const bool arms_complete = arms.IsSequence() && cell->arms.size() == arms.size();
  auto readState = [&](const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& places) {
    places.state = r.place(node);
    if (!r.map(node, what, {"object", "resting_on", "grasps", "arms"}, {"object"})) return;
    places.object = r.place(node["object"]);
    if (auto X = r.pose(node["object"], what + " object")) state.config.object = *X;
    if (node["resting_on"]) {
      places.resting_on = r.place(node["resting_on"]);
      if (auto s = r.text(node["resting_on"], what + " resting_on")) {
        if (cell->findObstacle(*s) < 0) {
          std::vector<std::string> names;
          for (const auto& o : cell->obstacles) names.push_back(o.name);
          r.error(node["resting_on"], what + ": no obstacle '" + *s + "' to rest on (obstacles: " + join(names) + ")");
        } else {
          state.resting_on = *s;
        }
      }
    }
    if (node["grasps"]) {
      const YAML::Node g = node["grasps"];
      if (r.map(g, what + " grasps", [&] {
            std::vector<std::string> names;
            for (const auto& [n, p] : arm_places) names.push_back(n);
            return names;
          }())) {
        for (const auto& kv : g) {
          const std::string arm = kv.first.as<std::string>();
          auto grasp = r.text(kv.second, what + " grasp of arm '" + arm + "'");
          if (!grasp) continue;
          if (cell->object.findGrasp(*grasp) < 0) {
            std::vector<std::string> names;
            for (const auto& gl : cell->object.grasps) names.push_back(gl.name);
            r.error(kv.second,
                    what + ": arm '" + arm + "' holds unknown grasp '" + *grasp + "' (grasps: " + join(names) + ")");
            continue;
          }
          state.grasps[arm] = *grasp;
          places.grasps[arm] = r.place(kv.second);
        }
      }
    }
    // Arm configurations: "home", "grasp" (solved by IK from the arm's grasp) or joint values.
    state.config.arms.clear();
    for (const auto& arm : cell->arms) state.config.arms.push_back(arm.home);
    if (node["arms"]) {
      const YAML::Node a = node["arms"];
      std::vector<std::string> names;
      for (const auto& [n, p] : arm_places) names.push_back(n);
      if (!r.map(a, what + " arms", names)) return;
      for (const auto& kv : a) {
        const std::string arm_name = kv.first.as<std::string>();
        const int ai = cell->findArm(arm_name);
        if (ai < 0) continue;  // unknown (reported) or failed to load (reported)
        places.configs[arm_name] = r.place(kv.second);
        if (kv.second.IsScalar() && kv.second.Scalar() == "home") continue;
        if (kv.second.IsScalar() && kv.second.Scalar() == "grasp") {
          places.from_grasp.insert(arm_name);
          continue;
        }
        const auto& model = *cell->arms[static_cast<std::size_t>(ai)].model;
        if (kv.second.IsScalar()) {
          r.error(kv.second, what + " arm '" + arm_name + "': expected 'home', 'grasp' or " +
                                 std::to_string(model.nq()) + " joint values, got '" + kv.second.Scalar() + "'");
          continue;
        }
        if (auto q = r.joints(kv.second, model, what + " arm '" + arm_name + "'"))
          state.config.arms[static_cast<std::size_t>(ai)] = *q;
      }
    }
  };
  StatePlaces initial_places, goal_places;
  readState(root["initial"], "initial", cell->initial, initial_places);
  readState(root["goal"], "goal", cell->goal, goal_places);

  // Semantic checks, possible once the parts loaded.
  const bool parts_ok = r.problems.empty() && arms_complete;
  if (parts_ok) {
    auto checkState = [&](TaskState& state, const StatePlaces& places, const std::string& what) {
      // Grasps: reachable by IK; arms marked "grasp" take that solution (nearest to home).
      for (const auto& [arm_name, grasp_name] : state.grasps) {
        const int ai = cell->findArm(arm_name);
        const int gi = cell->object.findGrasp(grasp_name);
        const auto& arm = cell->arms[static_cast<std::size_t>(ai)];
        const Eigen::Isometry3d target = cell->graspTarget(ai, gi, state.config.object);
        const IkResult ik = arm.ik->track(target, arm.home);
        const Place at = places.grasps.at(arm_name);
        if (!ik.ok()) {
          // Every branch's verdict, and the target as it would be written in a scene file.
          std::map<std::string, int> verdicts;
          for (int b = 0; b < arm.ik->numBranches(); ++b)
            ++verdicts[toString(arm.ik->solve(target, b, arm.home).status)];
          std::string tally;
          for (const auto& [status, count] : verdicts)
            tally += (tally.empty() ? "" : ", ") + std::to_string(count) + " " + status;
          r.error(at, what + ": arm '" + arm_name + "' cannot reach grasp '" + grasp_name + "' (" + arm.ik->method() +
                          " IK, " + std::to_string(arm.ik->numBranches()) + " branches: " + tally +
                          "; target in the arm's base frame " + formatPose(target) + ")");
          continue;
        }
        if (places.from_grasp.count(arm_name)) {
          state.config.arms[static_cast<std::size_t>(ai)] = ik.q;
        } else if (places.configs.count(arm_name)) {
          KinematicData data(*arm.model);
          const Eigen::Isometry3d X =
              linkPose(*arm.model, data, state.config.arms[static_cast<std::size_t>(ai)], arm.end_effector_link);
          const double dp = (X.translation() - target.translation()).norm();
          const double dr = Eigen::AngleAxisd(X.linear().transpose() * target.linear()).angle();
          if (dp > 1e-3 || dr > 1e-2)
            r.error(places.configs.at(arm_name), what + ": arm '" + arm_name + "' holds grasp '" + grasp_name +
                                                     "' but its joints put the end effector " + formatNumber(dp) +
                                                     " m and " + formatNumber(dr / kDeg) + " deg away from it");
        } else {
          r.error(at, what + ": arm '" + arm_name + "' holds grasp '" + grasp_name +
                          "': set its configuration to 'grasp' (solved by IK) or to joint values at the grasp");
        }
      }
      for (const auto& arm_name : places.from_grasp)
        if (!state.grasps.count(arm_name))
          r.error(places.configs.at(arm_name), what + ": arm '" + arm_name + "' is set to 'grasp' but holds no grasp");
    };
    checkState(cell->initial, initial_places, "initial");
    checkState(cell->goal, goal_places, "goal");
    if (r.problems.empty()) {
      const auto world = cell->buildCollisionWorld();
      result.world = world;
      CollisionContext context(world);
      auto collide = [&](const TaskState& state, const StatePlaces& places, const std::string& what) {
        const CollisionReport report = context.check(state.config, cell->allowedContacts(*world, state), true);
        if (report.collision)
          r.error(places.state, what + " configuration collides: " + report.describe(*world));
        else
          result.notes.push_back(what + " configuration: collision-free");
      };
      collide(cell->initial, initial_places, "initial");
      collide(cell->goal, goal_places, "goal");
      // Every arm's home must be collision-free with the object where it starts and ends
      // (home is where idle arms wait, thesis 4.1). Only collisions of that arm count here; the
      // others are reported above.
      auto armPairs = [&](const CollisionReport& report, std::size_t a) {
        CollisionReport mine;
        for (const auto& p : report.pairs)
          if (world->body(p.first).arm == static_cast<int>(a) || world->body(p.second).arm == static_cast<int>(a))
            mine.pairs.push_back(p);
        mine.collision = !mine.pairs.empty();
        return mine;
      };
      for (std::size_t a = 0; a < cell->arms.size(); ++a) {
        for (const auto* state : {&cell->initial, &cell->goal}) {
          if (state->grasps.count(cell->arms[a].name)) continue;
          TaskState s = *state;
          s.config.arms[a] = cell->arms[a].home;
          const CollisionReport report = armPairs(context.check(s.config, cell->allowedContacts(*world, s), true), a);
          if (report.collision) {
            r.error(arm_places.at(cell->arms[a].name), "arm '" + cell->arms[a].name +
                                                           "': home configuration collides (" +
                                                           std::string(state == &cell->initial ? "initial" : "goal") +
                                                           " object pose): " + report.describe(*world));
            break;
          }
        }
      }
      // Which grasp locations each arm reaches, collision-free, where the object starts and
      // ends: an object no arm can take hold of cannot be manipulated at all.
      for (const auto* state : {&cell->initial, &cell->goal}) {
        const std::string what = state == &cell->initial ? "initial" : "goal";
        const StatePlaces& places = state == &cell->initial ? initial_places : goal_places;
        std::string summary;
        int total = 0;
        for (std::size_t a = 0; a < cell->arms.size(); ++a) {
          const auto& arm = cell->arms[a];
          int reachable = 0;
          for (std::size_t g = 0; g < cell->object.grasps.size(); ++g) {
            const IkResult ik = arm.ik->track(
                cell->graspTarget(static_cast<int>(a), static_cast<int>(g), state->config.object), arm.home);
            if (!ik.ok()) continue;
            TaskState held;
            held.config = state->config;
            for (std::size_t b = 0; b < cell->arms.size(); ++b) held.config.arms[b] = cell->arms[b].home;
            held.config.arms[a] = ik.q;
            held.resting_on = state->resting_on;
            held.grasps[arm.name] = cell->object.grasps[g].name;
            if (!armPairs(context.check(held.config, cell->allowedContacts(*world, held), true), a).collision)
              ++reachable;
          }
          total += reachable;
          summary += (summary.empty() ? "" : ", ") + arm.name + " " + std::to_string(reachable) + "/" +
                     std::to_string(cell->object.grasps.size());
        }
        if (!cell->object.grasps.empty()) {
          if (total == 0)
            r.error(places.object, what + ": no arm reaches any grasp location of '" + cell->object.name +
                                       "' without collision here (" + summary + ")");
          else
            result.notes.push_back(what + " object pose: grasps reachable collision-free: " + summary);
        }
      }
      for (const auto& [arm_name, grasp_name] : cell->initial.grasps)
        result.notes.push_back("initial: arm '" + arm_name + "' reaches grasp '" + grasp_name + "'");
      for (const auto& [arm_name, grasp_name] : cell->goal.grasps)
        result.notes.push_back("goal: arm '" + arm_name + "' reaches grasp '" + grasp_name + "'");
    }
  }
  result.problems = r.problems;
  if (result.problems.empty()) result.workcell = cell;
  return result;
}

}  // namespace

SceneCheck checkScene(const std::string& path, const IkFactory& ik) {
  // The reader validates as it goes; what still escapes it (a key that is itself a list, a
  // value yaml-cpp cannot convert) becomes a located problem, never a crash.
  try {
    return readAndCheck(path, ik);
  } catch (const YAML::Exception& e) {
    SceneCheck failed;
    failed.problems.push_back({path, e.mark.is_null() ? 0 : e.mark.line + 1, e.mark.is_null() ? 0 : e.mark.column + 1,
                               "cannot read this part of the scene: " + e.msg});
    return failed;
  } catch (const Error& e) {
    SceneCheck failed;
    failed.problems.push_back({path, 0, 0, e.what()});
    return failed;
  }
}

std::shared_ptr<Workcell> loadScene(const std::string& path, const IkFactory& ik) {
  SceneCheck check = checkScene(path, ik);
  if (!check.ok()) {
    std::string text;
    for (const auto& p : check.problems) text += (text.empty() ? "" : "\n") + p.toString();
    throw Error(text);
  }
  return check.workcell;
}

}  // namespace planner
