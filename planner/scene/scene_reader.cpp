// Reads the workcell sections of a scene document (docs/formats.md) into a Workcell, collecting
// every problem with its file, line and column. Each step reads one part of the format.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <tuple>

#include "planner/core/error.hpp"
#include "planner/core/format.hpp"
#include "planner/ik/numeric_ik.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/detail/object_reader.hpp"
#include "planner/scene/detail/places_reader.hpp"
#include "planner/scene/places.hpp"
#include "planner/core/spelling.hpp"
#include "planner/scene/detail/yaml_reader.hpp"
#include "planner/scene/scene_io.hpp"

namespace planner {
namespace {

using yaml::formatNumber;
using yaml::join;
using yaml::kDeg;
using yaml::Reader;

struct Context {
  Reader& r;
  Workcell& cell;
  ScenePlaces& places;
  bool objects_list = false;  ///< the scene lists `objects:` (states then say where each rests)
  bool no_object = false;     ///< the scene has no movable object (states give the arms only)
  bool visuals = true;        ///< load the arms' visual shapes (SceneDocument::visuals)
  /// Several objects: the `worn:` / `held:` entries of the state being read, resolved once its
  /// arms are (object k, its entry).
  std::vector<std::pair<int, YAML::Node>> rides;
  /// The arms' `look_at` entries, resolved once the objects and places are read (arm, entry).
  std::vector<std::pair<int, YAML::Node>> gazes;
};

// ---- arms ----------------------------------------------------------------------------------

// The URDF of an arm entry, loaded; false after reporting why not.
bool readArmModel(Context& c, const YAML::Node& a, const std::string& what, WorkcellArm& arm) {
  const auto urdf = c.r.text(a["urdf"], what + " urdf");
  if (!urdf) return false;
  arm.urdf_path = c.r.resolve(*urdf);
  if (!std::ifstream(arm.urdf_path).good()) {
    c.r.error(a["urdf"], what + ": URDF file '" + *urdf + "' not found (looked for " + arm.urdf_path + ")");
    return false;
  }
  try {
    arm.model = KinematicModel::fromUrdfFile(arm.urdf_path, PackagePath::fromEnvironment(), c.visuals);
  } catch (const Error& e) {
    c.r.error(a["urdf"], what + ": " + e.what());
    return false;
  }
  return true;
}

// The link of a frame named in an arm entry; false after reporting why not.
bool readFrame(Context& c, const YAML::Node& node, const std::string& what, const std::string& urdf,
               const WorkcellArm& arm, Manipulator& m) {
  const auto frame = c.r.text(node, what + " frame");
  if (!frame) return false;
  m.frame = *frame;
  if (auto link = arm.model->findLink(*frame)) {
    m.link = *link;
    return true;
  }
  std::vector<std::string> names;
  for (int l = 0; l < arm.model->numLinks(); ++l) names.push_back(arm.model->link(l).name);
  c.r.error(node, what + ": no frame '" + *frame + "' in " + urdf + " (it has: " + join(names) + ")");
  return false;
}

std::string jointNames(const KinematicModel& model, const std::vector<int>& q) {
  std::vector<std::string> names;
  for (int i : q) names.push_back(model.jointOfQ(i).name);
  return join(names);
}

// The manipulator's IK from its kind; with `joints` (node not null) a numeric solver moves only
// those, and any other solver must move exactly them. False after reporting why not.
bool readManipulatorIk(Context& c, const YAML::Node& at, const YAML::Node* joints, const std::string& what,
                       const std::string& kind, const IkFactory& ik_factory, const WorkcellArm& arm, Manipulator& m) {
  try {
    m.ik = ik_factory ? ik_factory(kind, arm.model, m.frame) : makeIkSolver(kind, arm.model, m.frame);
    m.joints = m.ik->movedJoints();
    if (!joints) return true;
    const auto listed = c.r.jointList(*joints, *arm.model, what + " joints");
    if (!listed) return false;
    if (m.ik->method() == "numeric" && *listed != m.joints) {
      NumericIkOptions options;
      options.joints = *listed;
      m.ik = std::make_shared<NumericIk>(arm.model, m.frame, options);
      m.joints = m.ik->movedJoints();
    } else if (*listed != m.joints) {
      c.r.error(*joints, what + ": its " + m.ik->method() + " IK moves " + jointNames(*arm.model, m.joints) +
                            ", not the joints listed (" + jointNames(*arm.model, *listed) + ")");
      return false;
    }
  } catch (const Error& e) {
    c.r.error(at, what + ": " + e.what());
    return false;
  }
  return true;
}

// Two manipulators of one arm move joints of their own, and neither's frame moves with the
// other's joints (so each one's IK holds whatever the other does).
bool disjointJoints(Context& c, const YAML::Node& at, const std::string& arm_name, const KinematicModel& model,
                    const std::vector<Manipulator>& ms) {
  auto has = [](const std::vector<int>& list, int q) { return std::find(list.begin(), list.end(), q) != list.end(); };
  for (std::size_t i = 0; i < ms.size(); ++i)
    for (std::size_t j = 0; j < ms.size(); ++j) {
      if (i == j) continue;
      for (int q : ms[i].joints)
        if (i < j && has(ms[j].joints, q)) {
          c.r.error(at, "arm '" + arm_name + "': end effectors '" + ms[i].name + "' and '" + ms[j].name +
                            "' both move joint '" + model.jointOfQ(q).name +
                            "' (list each one's own joints with `joints:`)");
          return false;
        }
      for (int q : model.chainTo(ms[i].link))
        if (has(ms[j].joints, q)) {
          c.r.error(at, "arm '" + arm_name + "': the frame of end effector '" + ms[i].name + "' moves with joint '" +
                            model.jointOfQ(q).name + "', which end effector '" + ms[j].name + "' moves");
          return false;
        }
    }
  return true;
}

// The arm's manipulators: one `end_effector` (named after the arm) or a list `end_effectors`.
bool readEndEffectors(Context& c, const YAML::Node& a, const std::string& what, const IkFactory& ik_factory,
                      const WorkcellArm& arm, std::vector<Manipulator>& out) {
  std::string arm_ik = "auto";
  if (a["ik"])
    if (auto k = c.r.text(a["ik"], what + " ik")) arm_ik = *k;
  if (a["end_effector"] && a["end_effectors"]) {
    c.r.error(a["end_effectors"], what + ": give either end_effector or end_effectors, not both");
    return false;
  }
  if (!a["end_effector"] && !a["end_effectors"]) {
    c.r.error(a, what + ": missing key 'end_effector' (or a list 'end_effectors')");
    return false;
  }
  if (a["end_effector"]) {
    Manipulator m;
    m.name = arm.name;
    if (!readFrame(c, a["end_effector"], what, a["urdf"].Scalar(), arm, m)) return false;
    if (!readManipulatorIk(c, a["ik"] ? a["ik"] : a, nullptr, what, arm_ik, ik_factory, arm, m)) return false;
    out.push_back(std::move(m));
    return true;
  }
  const YAML::Node list = a["end_effectors"];
  if (!list.IsSequence() || list.size() == 0) {
    c.r.error(list, what + " end_effectors: expected a list of {name, frame, ik, joints}");
    return false;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string w = what + " end effector " + std::to_string(i + 1);
    if (!c.r.map(e, w, {"name", "frame", "ik", "joints"}, {"name", "frame"})) return false;
    auto n = c.r.text(e["name"], w + " name");
    if (!n) return false;
    Manipulator m;
    m.name = arm.name + "." + *n;
    for (const auto& other : out)
      if (other.name == m.name) return c.r.error(e["name"], w + ": the name '" + *n + "' is used twice"), false;
    std::string kind = arm_ik;
    if (e["ik"])
      if (auto k = c.r.text(e["ik"], w + " ik")) kind = *k;
    const std::string ew = what + " end effector '" + *n + "'";
    const YAML::Node joints = e["joints"];
    if (!readFrame(c, e["frame"], ew, a["urdf"].Scalar(), arm, m) ||
        !readManipulatorIk(c, e["ik"] ? e["ik"] : e, joints ? &joints : nullptr, ew, kind, ik_factory, arm, m))
      return false;
    out.push_back(std::move(m));
  }
  return disjointJoints(c, list, arm.name, *arm.model, out);
}

void readArm(Context& c, const YAML::Node& a, std::size_t i, const IkFactory& ik_factory) {
  const std::string fallback = "arm " + std::to_string(i + 1);
  if (!c.r.map(a, fallback, {"name", "urdf", "base", "end_effector", "end_effectors", "ik", "home", "look_at"},
               {"name", "urdf", "home"}))
    return;
  WorkcellArm arm;
  const auto name = c.r.text(a["name"], fallback + " name");
  if (!name) return;
  arm.name = *name;
  const std::string what = "arm '" + arm.name + "'";
  if (c.cell.findArm(arm.name) >= 0 || c.places.arms.count(arm.name)) {
    c.r.error(a["name"], what + ": the name is used twice");
    return;
  }
  c.places.arms[arm.name] = c.r.place(a);
  if (a["base"])
    if (auto X = c.r.pose(a["base"], what + " base")) arm.X_WB = *X;
  std::vector<Manipulator> ms;
  if (!readArmModel(c, a, what, arm) || !readEndEffectors(c, a, what, ik_factory, arm, ms)) return;
  auto home = c.r.joints(a["home"], *arm.model, what + " home");
  if (!home) return;
  arm.home = *home;
  arm.end_effector = ms.front().frame;
  arm.end_effector_link = ms.front().link;
  arm.ik = ms.front().ik;
  for (const auto& m : ms)
    if (!arm.posture) arm.posture = m.ik->bodyPosture();
  const int index = static_cast<int>(c.cell.arms.size());
  if (a["look_at"]) c.gazes.emplace_back(index, a["look_at"]);
  for (auto& m : ms) {
    m.arm = index;
    arm.manipulators.push_back(static_cast<int>(c.cell.manipulators.size()));
    c.places.manipulators[m.name] = c.r.place(a);
    c.cell.manipulators.push_back(std::move(m));
  }
  c.cell.arms.push_back(std::move(arm));
}

void readArms(Context& c, const YAML::Node& arms, const IkFactory& ik_factory) {
  if (!arms.IsSequence() || arms.size() == 0) {
    c.r.error(arms, "arms: expected a list of arms");
    return;
  }
  for (std::size_t i = 0; i < arms.size(); ++i) readArm(c, arms[i], i, ik_factory);
}

// An arm's `look_at`: a point [x, y, z] (world, m) or a name (gazeAt); only for an arm with a
// posture that turns a head.
void resolveGaze(Context& c, int arm, const YAML::Node& node) {
  WorkcellArm& a = c.cell.arms[static_cast<std::size_t>(arm)];
  const std::string what = "arm '" + a.name + "' look_at";
  if (!a.posture) {
    c.r.error(node, what + ": the arm has no head to turn (only a figure solved by humanik looks)");
    return;
  }
  if (node.IsSequence()) {
    if (auto p = c.r.numbers(node, what + " point (m)", 3)) {
      a.gaze.kind = Gaze::Kind::kWorld;
      a.gaze.point = *p;
      a.gaze.name = formatVector(*p);
    }
    return;
  }
  auto name = c.r.text(node, what);
  if (!name) return;
  std::string why;
  if (auto g = gazeAt(c.cell, *name, &why))
    a.gaze = *g;
  else
    c.r.error(node, what + ": " + why);
}

// ---- the movable object --------------------------------------------------------------------

// One object entry (the scene's `object`, or an entry of `objects`) into `o`: written out, or
// a prop of the library placed by name.
void readObject(Context& c, const YAML::Node& obj, const std::string& what, MovableObject& o) {
  yaml::ObjectReading r{c.r, c.places.grasps, c.places.mount};
  if (obj.IsMap() && obj["prop"]) {
    yaml::readPropEntry(r, obj, what, o);
    return;
  }
  if (!c.r.map(obj, what, yaml::kObjectKeys, {"name", "shapes"})) return;
  yaml::readObjectBody(r, obj, o);
}

// `objects:` (several movable objects): the first becomes the workcell's object, the others
// its `others`; names unique, none mounted (a mounted object is a scene's only one).
void readObjects(Context& c, const YAML::Node& list) {
  if (!list.IsSequence() || list.size() == 0) {
    c.r.error(list, "objects: expected a list of one or more objects");
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    MovableObject o;
    readObject(c, list[i], "object " + std::to_string(i + 1), o);
    if (o.name.empty()) continue;
    if (i > 0 && c.cell.findObject(o.name) >= 0) {
      c.r.error(list[i]["name"], "objects: the name '" + o.name + "' is used twice");
      continue;
    }
    if (o.mount.mounted() && list.size() > 1)
      c.r.error(list[i]["mounted"], "object '" + o.name + "': a mounted object must be the scene's only movable object");
    if (i == 0)
      c.cell.object = std::move(o);
    else
      c.cell.others.push_back({std::move(o), {}, {}});
  }
}

// ---- obstacles -----------------------------------------------------------------------------

void readObstacles(Context& c, const YAML::Node& obs) {
  if (!obs.IsSequence()) c.r.error(obs, "obstacles: expected a list");
  for (std::size_t i = 0; obs.IsSequence() && i < obs.size(); ++i) {
    const std::string w = "obstacle " + std::to_string(i + 1);
    if (!c.r.map(obs[i], w, {"name", "xyz", "rpy", "shapes"}, {"name", "shapes"})) continue;
    Obstacle o;
    auto n = c.r.text(obs[i]["name"], w + " name");
    if (!n) continue;
    o.name = *n;
    if (c.cell.findObstacle(o.name) >= 0 || c.cell.findObject(o.name) >= 0 || c.places.arms.count(o.name)) {
      c.r.error(obs[i]["name"], "obstacle '" + o.name + "': the name is used twice");
      continue;
    }
    auto X = c.r.inlinePose(obs[i], "obstacle '" + o.name + "'");
    auto s = c.r.shapes(obs[i]["shapes"], "obstacle '" + o.name + "'");
    if (!X || !s) continue;
    o.X_WO = *X;
    o.shapes = *s;
    c.cell.obstacles.push_back(std::move(o));
  }
}

// ---- supports -------------------------------------------------------------------------------

// The top face of a box placed at X, if one of its axes is vertical.

// `supports: [OBSTACLE, ...]`: the top faces of those obstacles' boxes.
void readSupports(Context& c, const YAML::Node& node) {
  if (!node.IsSequence()) {
    c.r.error(node, "supports: expected a list of obstacle names");
    return;
  }
  for (const auto& item : node) {
    auto name = c.r.text(item, "supports");
    if (!name) continue;
    const int o = c.cell.findObstacle(*name);
    if (o < 0) {
      std::vector<std::string> names;
      for (const auto& x : c.cell.obstacles) names.push_back(x.name);
      c.r.error(item, "supports: no obstacle '" + *name + "' (obstacles: " + join(names) + ")");
      continue;
    }
    const Obstacle& obstacle = c.cell.obstacles[static_cast<std::size_t>(o)];
    std::size_t before = c.cell.supports.size();
    for (const auto& shape : obstacle.shapes)
      if (shape.shape.type == ShapeType::Box)
        if (auto f = boxTopFace(shape.shape, obstacle.X_WO * shape.X_BS)) {
          f->obstacle = o;
          c.cell.supports.push_back(*f);
        }
    if (c.cell.supports.size() == before)
      c.r.error(item, "supports: obstacle '" + *name + "' has no box with a horizontal top face to put things on");
  }
}

// ---- initial and goal states ---------------------------------------------------------------

std::vector<std::string> armNames(const ScenePlaces& places) {
  std::vector<std::string> names;
  for (const auto& [n, p] : places.arms) names.push_back(n);
  return names;
}

void readRestingOn(Context& c, const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& sp) {
  sp.resting_on = c.r.place(node);
  auto s = c.r.text(node, what + " resting_on");
  if (!s) return;
  if (c.cell.findObstacle(*s) >= 0) {
    state.resting_on = *s;
    return;
  }
  std::vector<std::string> names;
  for (const auto& o : c.cell.obstacles) names.push_back(o.name);
  c.r.error(node, what + ": no obstacle '" + *s + "' to rest on (obstacles: " + join(names) + ")");
}

std::vector<std::string> manipulatorNames(const ScenePlaces& places) {
  std::vector<std::string> names;
  for (const auto& [n, p] : places.manipulators) names.push_back(n);
  return names;
}

void readStateGrasps(Context& c, const YAML::Node& g, const std::string& what, TaskState& state, StatePlaces& sp) {
  if (!c.r.map(g, what + " grasps", manipulatorNames(c.places))) return;
  for (const auto& kv : g) {
    const std::string name = kv.first.as<std::string>();
    auto grasp = c.r.text(kv.second, what + " grasp of " + c.cell.describeManipulator(name));
    if (!grasp) continue;
    if (c.cell.object.findGrasp(*grasp) < 0) {
      std::vector<std::string> names;
      for (const auto& gl : c.cell.object.grasps) names.push_back(gl.name);
      c.r.error(kv.second,
                what + ": " + c.cell.describeManipulator(name) + " holds unknown grasp '" + *grasp + "' (grasps: " + join(names) + ")");
      continue;
    }
    state.grasps[name] = *grasp;
    sp.grasps[name] = c.r.place(kv.second);
  }
}

// Arm configurations: "home", "grasp" (solved by IK from the arm's grasp) or joint values.
void readStateArms(Context& c, const YAML::Node& a, const std::string& what, TaskState& state, StatePlaces& sp) {
  if (!c.r.map(a, what + " arms", armNames(c.places))) return;
  for (const auto& kv : a) {
    const std::string arm_name = kv.first.as<std::string>();
    const int ai = c.cell.findArm(arm_name);
    if (ai < 0) continue;  // unknown (reported) or failed to load (reported)
    sp.configs[arm_name] = c.r.place(kv.second);
    if (kv.second.IsScalar() && kv.second.Scalar() == "home") continue;
    if (kv.second.IsScalar() && kv.second.Scalar() == "grasp") {
      sp.from_grasp.insert(arm_name);
      continue;
    }
    const auto& model = *c.cell.arms[static_cast<std::size_t>(ai)].model;
    if (kv.second.IsScalar()) {
      c.r.error(kv.second, what + " arm '" + arm_name + "': expected 'home', 'grasp' or " + std::to_string(model.nq()) +
                               " joint values, got '" + kv.second.Scalar() + "'");
      continue;
    }
    if (auto q = c.r.joints(kv.second, model, what + " arm '" + arm_name + "'"))
      state.config.arms[static_cast<std::size_t>(ai)] = *q;
  }
}

// One entry of a state's `objects:`: {xyz, rpy, resting_on} of object k.
void readObjectRest(Context& c, const YAML::Node& entry, const std::string& what, int k, TaskState& state,
                    StatePlaces& sp) {
  const std::string name = c.cell.movable(k).name;
  const std::string w = what + " object '" + name + "'";
  sp.objects[name] = c.r.place(entry);
  if (entry.IsMap() && (entry["worn"] || entry["held"])) {
    if (!c.r.map(entry, w, {"worn", "held"}, {})) return;
    if (k == 0)
      return c.r.error(entry, w + ": the first of `objects:` cannot ride (worn or held); list an object that rests first");
    c.rides.emplace_back(k, entry);
    return;
  }
  if (!c.r.map(entry, w, {"xyz", "rpy", "resting_on"}, {"resting_on"})) return;
  const auto X = c.r.inlinePose(entry, w);
  TaskState rest;
  readRestingOn(c, entry["resting_on"], w, rest, sp);
  if (!X || rest.resting_on.empty()) return;
  if (k == 0) {
    state.config.object = *X;
    state.resting_on = rest.resting_on;
    sp.object = sp.objects[name];
    sp.has_pose = true;
    return;
  }
  OtherObject& o = c.cell.others[static_cast<std::size_t>(k - 1)];
  (what == "goal" ? o.goal : o.initial) = {*X, rest.resting_on, std::nullopt};
}

// A state's `objects:` (scenes with several objects): where each rests; the initial state names
// every object, the goal those that move (the others stay where they start).
void readObjectRests(Context& c, const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& sp) {
  const bool goal = what == "goal";
  std::vector<std::string> names;
  for (int k = 0; k < c.cell.objectCount(); ++k) names.push_back(c.cell.movable(k).name);
  if (goal) {
    state.config.object = c.cell.initial.config.object;
    state.resting_on = c.cell.initial.resting_on;
    for (auto& o : c.cell.others) o.goal = o.initial;
  }
  if (!c.r.map(node, what + " objects", names, goal ? std::vector<std::string>{} : names)) return;
  for (const auto& kv : node)
    if (const int k = c.cell.findObject(kv.first.as<std::string>()); k >= 0) readObjectRest(c, kv.second, what, k, state, sp);
}

int restingLink(const KinematicModel& model, int link);

// An object's `worn: {arm, frame, xyz, rpy}` (on a frame of an arm, as a worn goal is) or
// `held: {by, grasp}` (by a manipulator at one of the object's grasp locations) in the state's
// configuration q: where it is and the link it rides on.
std::optional<ObjectRest> readRide(Context& c, const YAML::Node& entry, const std::string& w, int k,
                                   const SystemConfig& q) {
  const MovableObject& object = c.cell.movable(k);
  Ride ride;
  if (entry["worn"]) {
    const YAML::Node& n = entry["worn"];
    if (!c.r.map(n, w + " worn", {"arm", "frame", "xyz", "rpy"}, {"arm", "frame"})) return std::nullopt;
    const auto arm = c.r.text(n["arm"], w + " worn arm");
    const auto frame = c.r.text(n["frame"], w + " worn frame");
    const auto X_FO = c.r.inlinePose(n, w + " worn");
    if (!arm || !frame || !X_FO) return std::nullopt;
    ride.arm = c.cell.findArm(*arm);
    if (ride.arm < 0) return c.r.error(n["arm"], w + " worn: no arm '" + *arm + "'"), std::nullopt;
    const KinematicModel& model = *c.cell.arms[static_cast<std::size_t>(ride.arm)].model;
    const auto link = model.findLink(*frame);
    if (!link) return c.r.error(n["frame"], w + " worn: no frame '" + *frame + "' in arm '" + *arm + "'"), std::nullopt;
    KinematicData data(model);
    const Eigen::VectorXd& qa = q.arms[static_cast<std::size_t>(ride.arm)];
    ride.link = std::max(0, restingLink(model, *link));
    ride.X_LO = linkPose(model, data, qa, ride.link).inverse() * linkPose(model, data, qa, *link) * *X_FO;
  } else {
    const YAML::Node& n = entry["held"];
    if (!c.r.map(n, w + " held", {"by", "grasp"}, {"by", "grasp"})) return std::nullopt;
    const auto by = c.r.text(n["by"], w + " held by");
    const auto grasp = c.r.text(n["grasp"], w + " held grasp");
    if (!by || !grasp) return std::nullopt;
    ride.manipulator = c.cell.findManipulator(*by);
    if (ride.manipulator < 0) return c.r.error(n["by"], w + " held: no manipulator '" + *by + "'"), std::nullopt;
    const int g = object.findGrasp(*grasp);
    if (g < 0) return c.r.error(n["grasp"], w + " held: object '" + object.name + "' has no grasp '" + *grasp + "'"), std::nullopt;
    const Manipulator& man = c.cell.manipulator(ride.manipulator);
    const KinematicModel& model = *c.cell.arms[static_cast<std::size_t>(man.arm)].model;
    KinematicData data(model);
    const Eigen::VectorXd& qa = q.arms[static_cast<std::size_t>(man.arm)];
    ride.arm = man.arm;
    ride.link = model.rigidBase(man.link);  // the hand the frame is welded to
    ride.grasp = *grasp;
    ride.X_LO = linkPose(model, data, qa, ride.link).inverse() * linkPose(model, data, qa, man.link) *
                object.grasps[static_cast<std::size_t>(g)].X_OG.inverse();
  }
  ObjectRest rest;
  rest.ride = ride;
  rest.X_WO = c.cell.ridingPose(ride, q);
  rest.on = c.cell.arms[static_cast<std::size_t>(ride.arm)].name + "/" +
            c.cell.arms[static_cast<std::size_t>(ride.arm)].model->link(ride.link).name;
  return rest;
}

// A state of a scene with several objects: `objects:` and `arms:` only (no grasps).
void readObjectsState(Context& c, const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& sp) {
  sp.state = c.r.place(node);
  if (!c.r.map(node, what, {"objects", "arms"}, {"objects"})) return;
  c.rides.clear();
  readObjectRests(c, node["objects"], what, state, sp);
  state.config.arms.clear();
  for (const auto& arm : c.cell.arms) state.config.arms.push_back(arm.home);
  if (node["arms"]) readStateArms(c, node["arms"], what, state, sp);
  for (const auto& [k, entry] : c.rides) {
    const std::string w = what + " object '" + c.cell.movable(k).name + "'";
    if (auto rest = readRide(c, entry, w, k, state.config)) {
      OtherObject& o = c.cell.others[static_cast<std::size_t>(k - 1)];
      (what == "goal" ? o.goal : o.initial) = *rest;
    }
  }
}

// The link a worn object rests on: the frame's own, or the nearest above it with collision shapes.
int restingLink(const KinematicModel& model, int link) {
  for (int l = link; l >= 0; l = model.link(l).parent_link)
    if (!model.link(l).collisions.empty()) return l;
  return -1;
}

// `worn: {arm, frame, xyz, rpy}`: the object fixed to a frame of an arm in this state's
// configuration (glasses on the face), resting on that frame's link.
void readWorn(Context& c, const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& sp) {
  const std::string w = what + " worn";
  if (!c.r.map(node, w, {"arm", "frame", "xyz", "rpy", "approach"}, {"arm", "frame"})) return;
  Eigen::Vector3d approach = Eigen::Vector3d::Zero();
  if (node["approach"]) {
    const auto v = c.r.numbers(node["approach"], w + " approach", 3);
    if (!v) return;
    approach = *v;
  }
  sp.object = sp.resting_on = c.r.place(node);
  sp.has_pose = true;
  const auto arm_name = c.r.text(node["arm"], w + " arm");
  const auto frame = c.r.text(node["frame"], w + " frame");
  const auto X_FO = c.r.inlinePose(node, w);
  if (!arm_name || !frame || !X_FO) return;
  const int a = c.cell.findArm(*arm_name);
  if (a < 0) {
    c.r.error(node["arm"], w + ": no arm '" + *arm_name + "' (arms: " + join(armNames(c.places)) + ")");
    return;
  }
  const WorkcellArm& arm = c.cell.arms[static_cast<std::size_t>(a)];
  const auto link = arm.model->findLink(*frame);
  const int body = link ? restingLink(*arm.model, *link) : -1;
  if (!link || body < 0) {
    c.r.error(node["frame"], w + ": " + (link ? "frame '" + *frame + "' of arm '" + *arm_name +
                                                     "' is on no link with collision shapes to rest on"
                                               : "no frame '" + *frame + "' in arm '" + *arm_name + "'"));
    return;
  }
  KinematicData data(*arm.model);
  state.config.object = arm.X_WB * linkPose(*arm.model, data, state.config.arms[static_cast<std::size_t>(a)], *link) * *X_FO;
  state.worn = Worn{a, *frame, *link, *X_FO, body, approach};
  state.resting_on = arm.name + "/" + arm.model->link(body).name;
}

// A state of a scene without a movable object: `arms:` only.
void readArmsState(Context& c, const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& sp) {
  sp.state = c.r.place(node);
  if (!c.r.map(node, what + " (a scene without a movable object: arms only)", {"arms"}, {})) return;
  state.config.arms.clear();
  for (const auto& arm : c.cell.arms) state.config.arms.push_back(arm.home);
  if (node["arms"]) readStateArms(c, node["arms"], what, state, sp);
}

// `yaw: free` (or `fixed`, the default) of a goal that rests on a support.
void readGoalYaw(Context& c, const YAML::Node& node, const std::string& what, TaskState& state) {
  const YAML::Node y = node["yaw"];
  auto v = c.r.text(y, what + " yaw");
  if (!v) return;
  if (*v != "free" && *v != "fixed") {
    c.r.error(y, what + " yaw: expected free or fixed, got '" + *v + "'");
    return;
  }
  if (*v == "fixed") {
    state.free_yaw.reset();  // a goal area's too
    return;
  }
  if (&state != &c.cell.goal || !c.cell.goalRests()) {
    c.r.error(y, what + " yaw: free only for a goal where the object rests on a support");
    return;
  }
  state.free_yaw = freeYawSymmetry(c.cell.object, state.config.object);
}

// `place: NAME` (with `at: [x, y]`, an exact spot in it): the object rests on an area place,
// a goal anywhere in it without `at` (restOn).
void readStatePlace(Context& c, const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& sp) {
  for (const char* other : {"object", "resting_on", "worn", "grasps"})
    if (node[other]) {
      c.r.error(node[other], what + ": `place` says where the object rests; give no `" + other + "`");
      return;
    }
  auto name = c.r.text(node["place"], what + " place");
  if (!name) return;
  const auto place = findPlace(c.cell, *name);
  if (!place) {
    c.r.error(node["place"], what + ": no place '" + *name + "'" + didYouMean(*name, placeNames(c.cell)));
    return;
  }
  std::optional<Eigen::Vector2d> offset;
  if (node["at"]) {
    const auto v = c.r.numbers(node["at"], what + " at (m, in the place)", 2);
    if (!v) return;
    offset = Eigen::Vector2d((*v)[0], (*v)[1]);
  }
  if (!offset && what != "goal") {
    c.r.error(node["place"], what + ": only a goal may rest anywhere in a place; say where with `at: [x, y]`");
    return;
  }
  if (const std::string why = restOn(c.cell, *place, offset, state); !why.empty())
    c.r.error(node["at"] ? node["at"] : node["place"], what + ": " + why);
  sp.object = sp.resting_on = c.r.place(node["place"]);
  sp.has_pose = true;
}

void readState(Context& c, const YAML::Node& node, const std::string& what, TaskState& state, StatePlaces& sp) {
  if (c.no_object) return readArmsState(c, node, what, state, sp);
  if (c.objects_list) return readObjectsState(c, node, what, state, sp);
  sp.state = c.r.place(node);
  const bool goal = what == "goal";
  // A mounted object's goal may say how far it turns instead of (or as well as) its pose.
  const bool turns = goal && c.cell.object.mount.mounted() && node.IsMap() && node["turned"];
  const bool worn = node.IsMap() && node["worn"];
  const bool placed = node.IsMap() && node["place"];
  if (!c.r.map(node, what, {"object", "resting_on", "grasps", "arms", "turned", "worn", "yaw", "place", "at"},
               turns || worn || placed ? std::vector<std::string>{} : std::vector<std::string>{"object"}))
    return;
  if (node["at"] && !placed) {
    c.r.error(node["at"], what + " at: an offset in a place; give the `place` too");
    return;
  }
  if (worn && (node["object"] || node["resting_on"])) {
    c.r.error(node["worn"], what + ": a worn object's pose and support come from `worn`; give no `object` or `resting_on`");
    return;
  }
  if (node["turned"] && !turns) {
    c.r.error(node["turned"], what + " turned: only a mounted object's goal says how far it turns (object mounted)");
    return;
  }
  if (turns)
    if (auto t = c.r.number(node["turned"], what + " turned (deg)")) state.turned = *t * kDeg;
  if (!worn && !placed) {  // readWorn and readStatePlace place a worn or placed object
    sp.object = c.r.place(node["object"] ? node["object"] : node["turned"]);
    sp.has_pose = static_cast<bool>(node["object"]);
  }
  if (placed) readStatePlace(c, node, what, state, sp);
  if (node["object"])
    if (auto X = c.r.pose(node["object"], what + " object")) state.config.object = *X;
  if (node["resting_on"]) readRestingOn(c, node["resting_on"], what, state, sp);
  if (node["grasps"]) readStateGrasps(c, node["grasps"], what, state, sp);
  state.config.arms.clear();
  for (const auto& arm : c.cell.arms) state.config.arms.push_back(arm.home);
  if (node["arms"]) readStateArms(c, node["arms"], what, state, sp);
  if (worn) readWorn(c, node["worn"], what, state, sp);
  if (node["yaw"]) readGoalYaw(c, node, what, state);
}

// ---- grasps of the states ------------------------------------------------------------------

std::string ikTally(const Manipulator& m, const Eigen::VectorXd& home, const Eigen::Isometry3d& target) {
  // Every branch's verdict, and the target as it would be written in a scene file.
  std::map<std::string, int> verdicts;
  for (int b = 0; b < m.ik->numBranches(); ++b) ++verdicts[toString(m.ik->solve(target, b, home).status)];
  std::string tally;
  for (const auto& [status, count] : verdicts)
    tally += (tally.empty() ? "" : ", ") + std::to_string(count) + " " + status;
  return tally;
}

// A manipulator that holds a grasp: an arm set to "grasp" takes the IK solution nearest to its
// configuration so far (home, or its other manipulators' grasps); given joint values must put
// the manipulator's frame at the grasp.
void resolveGrasp(Context& c, TaskState& state, const StatePlaces& sp, const std::string& what,
                  const std::string& name, const std::string& grasp_name) {
  const int mi = c.cell.findManipulator(name);
  const int gi = c.cell.object.findGrasp(grasp_name);
  const Manipulator& m = c.cell.manipulator(mi);
  const WorkcellArm& arm = c.cell.arms[static_cast<std::size_t>(m.arm)];
  Eigen::VectorXd& q = state.config.arms[static_cast<std::size_t>(m.arm)];
  const Eigen::Isometry3d target = c.cell.graspTarget(mi, gi, state.config.object);
  const bool solve = sp.from_grasp.count(arm.name) > 0;
  if (solve) q = arm.posed(q, state.config.object);
  const IkResult ik = m.ik->track(target, solve ? q : arm.posed(arm.home, state.config.object));
  const SourcePlace at = sp.grasps.at(name);
  if (!ik.ok()) {
    c.r.error(at, what + ": " + c.cell.describeManipulator(name) + " cannot reach grasp '" + grasp_name + "' (" + m.ik->method() +
                      " IK, " + std::to_string(m.ik->numBranches()) + " branches: " + ikTally(m, arm.home, target) +
                      "; target in the arm's base frame " + formatPose(target) + ")");
    return;
  }
  if (solve) {
    copyJoints(m.joints, ik.q, q);
  } else if (sp.configs.count(arm.name)) {
    KinematicData data(*arm.model);
    const Eigen::Isometry3d X = linkPose(*arm.model, data, q, m.link);
    const double dp = (X.translation() - target.translation()).norm();
    const double dr = Eigen::AngleAxisd(X.linear().transpose() * target.linear()).angle();
    if (dp > 1e-3 || dr > 1e-2)
      c.r.error(sp.configs.at(arm.name), what + ": " + c.cell.describeManipulator(name) + " holds grasp '" + grasp_name +
                                             "' but its joints put the end effector " + formatNumber(dp) + " m and " +
                                             formatNumber(dr / kDeg) + " deg away from it");
  } else {
    c.r.error(at, what + ": " + c.cell.describeManipulator(name) + " holds grasp '" + grasp_name + "': set arm '" + arm.name +
                      "' to 'grasp' (solved by IK) or to joint values at the grasp");
  }
}

void resolveGrasps(Context& c, TaskState& state, const StatePlaces& sp, const std::string& what) {
  for (const auto& [name, grasp_name] : state.grasps) resolveGrasp(c, state, sp, what, name, grasp_name);
  for (const auto& arm_name : sp.from_grasp) {
    bool holds = false;
    for (int m : c.cell.arms[static_cast<std::size_t>(c.cell.findArm(arm_name))].manipulators)
      holds = holds || state.grasps.count(c.cell.manipulator(m).name) > 0;
    if (!holds)
      c.r.error(sp.configs.at(arm_name), what + ": arm '" + arm_name + "' is set to 'grasp' but holds no grasp");
  }
}

// A mounted object: its obstacle exists; it rests on it in both states; the goal pose is the
// initial one turned about the axis (by `turned` when the goal says so).
void resolveMount(Context& c) {
  MovableObject& o = c.cell.object;
  if (!o.mount.mounted()) return;
  if (c.cell.findObstacle(o.mount.on) < 0) {
    std::vector<std::string> names;
    for (const auto& x : c.cell.obstacles) names.push_back(x.name);
    c.r.error(c.places.mount, "object mounted: no obstacle '" + o.mount.on + "' (obstacles: " + join(names) + ")");
    return;
  }
  for (auto [state, sp, what] : {std::tuple{&c.cell.initial, &c.places.initial, "initial"},
                                 std::tuple{&c.cell.goal, &c.places.goal, "goal"}}) {
    if (state->resting_on.empty()) state->resting_on = o.mount.on;
    if (state->resting_on != o.mount.on)
      c.r.error(sp->resting_on, std::string(what) + ": a mounted object rests on its mount '" + o.mount.on + "', not on '" +
                                    state->resting_on + "'");
  }
  const Eigen::Isometry3d& X0 = c.cell.initial.config.object;
  TaskState& goal = c.cell.goal;
  if (std::isnan(goal.turned)) {
    if (!o.mount.turnBetween(X0, goal.config.object))
      c.r.error(c.places.goal.object, "goal: the mounted object only turns about its axis, and its goal pose " +
                                          formatPose(goal.config.object) + " is not its initial pose turned so");
    return;
  }
  const Eigen::Isometry3d turned = X0 * Eigen::AngleAxisd(goal.turned, o.mount.axis);
  if (!c.places.goal.has_pose) {
    goal.config.object = turned;
  } else if ((turned.translation() - goal.config.object.translation()).norm() > 1e-6 ||
             Eigen::AngleAxisd(turned.linear().transpose() * goal.config.object.linear()).angle() > 1e-6) {
    c.r.error(c.places.goal.object, "goal: the object turned by " + formatNumber(goal.turned / kDeg) + " deg is at " +
                                        formatPose(turned) + ", not at the goal pose " + formatPose(goal.config.object));
  }
}

}  // namespace

SceneRead readWorkcell(const SceneDocument& doc, const IkFactory& ik_factory) {
  SceneRead result;
  result.places.file = doc.file;
  if (!doc.ok()) {
    result.problems = doc.problems;
    return result;
  }
  Reader r(doc.file, doc.base_dir);
  auto cell = std::make_shared<Workcell>();
  cell->source = doc.file;
  Context c{r, *cell, result.places, false, false, doc.visuals, {}, {}};
  const YAML::Node& root = doc.root;
  if (!r.map(root, "scene",
             {"name", "gravity", "arms", "object", "objects", "obstacles", "supports", "places", "initial", "goal", "view",
              "plan2d", "plan3d"},
             {"name", "arms", "initial", "goal"})) {
    result.problems = r.problems;
    return result;
  }
  if (root["object"] && root["objects"]) {
    r.error(root, "scene: expected one of 'object' (one movable object) or 'objects' (a list of them), not both");
    result.problems = r.problems;
    return result;
  }
  c.objects_list = static_cast<bool>(root["objects"]);
  c.no_object = !root["object"] && !root["objects"];
  if (auto name = r.text(root["name"], "scene name")) cell->name = *name;
  if (root["gravity"])
    if (auto g = r.numbers(root["gravity"], "gravity", 3)) cell->gravity = *g;
  readArms(c, root["arms"], ik_factory);
  if (c.objects_list)
    readObjects(c, root["objects"]);
  else if (!c.no_object)
    readObject(c, root["object"], "object", cell->object);
  if (root["obstacles"]) readObstacles(c, root["obstacles"]);
  if (root["supports"]) readSupports(c, root["supports"]);
  if (root["places"]) yaml::readPlaces(r, root["places"], *cell);
  for (const auto& [arm, node] : c.gazes) resolveGaze(c, arm, node);
  readState(c, root["initial"], "initial", cell->initial, result.places.initial);
  readState(c, root["goal"], "goal", cell->goal, result.places.goal);
  // Semantic steps, possible once the parts loaded.
  const bool arms_complete = root["arms"].IsSequence() && cell->arms.size() == root["arms"].size();
  if (r.problems.empty()) resolveMount(c);
  if (r.problems.empty() && arms_complete) {
    resolveGrasps(c, cell->initial, result.places.initial, "initial");
    resolveGrasps(c, cell->goal, result.places.goal, "goal");
  }
  result.problems = r.problems;
  result.workcell = cell;
  return result;
}

}  // namespace planner
