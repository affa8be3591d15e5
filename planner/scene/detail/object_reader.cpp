#include "planner/scene/detail/object_reader.hpp"

#include <algorithm>

#include "planner/core/spelling.hpp"
#include "planner/scene/prop.hpp"

namespace planner::yaml {

namespace {

Eigen::Matrix3d boxInertia(double mass, const Eigen::Vector3d& size) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  I(0, 0) = mass * (size.y() * size.y() + size.z() * size.z()) / 12.0;
  I(1, 1) = mass * (size.x() * size.x() + size.z() * size.z()) / 12.0;
  I(2, 2) = mass * (size.x() * size.x() + size.y() * size.y()) / 12.0;
  return I;
}

void readInertia(ObjectReading& c, const YAML::Node& node, MovableObject& o) {
  // [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz] about the centre of mass, kg·m².
  auto I = c.r.numbers(node, "object inertia");
  if (I && (I->size() == 3 || I->size() == 6)) {
    o.I_C.diagonal() = I->head<3>();
    if (I->size() == 6) {
      o.I_C(0, 1) = o.I_C(1, 0) = (*I)[3];
      o.I_C(0, 2) = o.I_C(2, 0) = (*I)[4];
      o.I_C(1, 2) = o.I_C(2, 1) = (*I)[5];
    }
    const Eigen::Vector3d d = o.I_C.diagonal();
    if ((d.array() <= 0).any() || d.x() + d.y() < d.z() || d.x() + d.z() < d.y() || d.y() + d.z() < d.x())
      c.r.error(node, "object inertia: the diagonal must be positive and obey the triangle inequality");
  } else if (I) {
    c.r.error(node, "object inertia: expected [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz]");
  }
}

// One grasp location entry; appended to the object when sound.
void readGrasp(ObjectReading& c, const YAML::Node& g, std::size_t i, MovableObject& o) {
  const std::string w = "object grasp " + std::to_string(i + 1);
  if (!c.r.map(g, w, {"name", "xyz", "rpy", "hand"}, {"name"})) return;
  auto n = c.r.text(g["name"], w + " name");
  if (!n) return;
  auto X = c.r.inlinePose(g, "grasp '" + *n + "'");
  if (!X) return;
  if (o.findGrasp(*n) >= 0) {
    c.r.error(g["name"], "grasp '" + *n + "': the name is used twice");
    return;
  }
  std::string hand;
  if (g["hand"]) {
    auto h = c.r.text(g["hand"], "grasp '" + *n + "' hand");
    if (!h) return;
    const auto& shapes = handShapes();
    if (std::find(shapes.begin(), shapes.end(), *h) == shapes.end()) {
      c.r.error(g["hand"], "grasp '" + *n + "': unknown hand shape '" + *h + "' (expected " + join(shapes) + ")");
      return;
    }
    hand = *h;
  }
  o.grasps.push_back({*n, *X, hand, ""});
  c.grasp_places[*n] = c.r.place(g);
}

void readPlacements(ObjectReading& c, const YAML::Node& p, MovableObject& o) {
  if (!p.IsSequence()) c.r.error(p, "object placements: expected a list");
  for (std::size_t i = 0; p.IsSequence() && i < p.size(); ++i) {
    const std::string w = "object placement " + std::to_string(i + 1);
    if (!c.r.map(p[i], w, {"name", "rpy"}, {"name", "rpy"})) continue;
    auto n = c.r.text(p[i]["name"], w + " name");
    auto X = c.r.inlinePose(p[i], w);
    if (n && X) o.placements.push_back({*n, X->linear()});
  }
}

// `mounted: {on: OBSTACLE, axis: [x, y, z]}`; the obstacle is checked once they are read.
void readMount(ObjectReading& c, const YAML::Node& node, MovableObject& o) {
  if (!c.r.map(node, "object mounted", {"on", "axis"}, {"on", "axis"})) return;
  auto on = c.r.text(node["on"], "object mounted on");
  auto axis = c.r.numbers(node["axis"], "object mounted axis", 3);
  if (!on || !axis) return;
  if (axis->norm() < 1e-9) {
    c.r.error(node["axis"], "object mounted axis: must not be zero");
    return;
  }
  o.mount.on = *on;
  o.mount.axis = axis->normalized();
  c.mount_place = c.r.place(node["on"]);
}

// `mass` (kg) or `density` (kg/m^3 of the shapes' volume): exactly one when `need`.
void readMass(ObjectReading& c, const YAML::Node& obj, MovableObject& o, bool need) {
  if (obj["mass"] && obj["density"]) {
    c.r.error(obj["density"], "object '" + o.name + "': give its mass or its density, not both");
  } else if (obj["mass"]) {
    if (auto m = c.r.positive(obj["mass"], "object mass (kg)")) o.mass = *m;
  } else if (obj["density"]) {
    auto d = c.r.positive(obj["density"], "object density (kg/m^3)");
    const double volume = shapesVolume(o.shapes);
    if (d && volume <= 0.0)
      c.r.error(obj["density"], "object '" + o.name + "': its shapes enclose no volume to take the density of");
    else if (d)
      o.mass = *d * volume;
  } else if (need) {
    c.r.error(obj, "object '" + o.name + "': give its mass (kg) or its density (kg/m^3)");
  }
}

// A symmetry axis: x, y or z, or [x, y, z].
std::optional<Eigen::Vector3d> readAxis(ObjectReading& c, const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) {
    const std::string a = node.Scalar();
    if (a == "x" || a == "y" || a == "z") return Eigen::Vector3d::Unit(a[0] - 'x');
  }
  auto v = c.r.numbers(node, what + " axis (x, y, z or [x, y, z])", 3);
  if (v && v->norm() < 1e-9) {
    c.r.error(node, what + " axis: must not be zero");
    return std::nullopt;
  }
  return v ? std::optional<Eigen::Vector3d>(Eigen::Vector3d(*v)) : std::nullopt;
}

// `{axis, through, turns}`: turns an integer of 2 or more, or `continuous`.
std::optional<SymmetryTurn> readTurn(ObjectReading& c, const YAML::Node& node, const std::string& what) {
  if (!c.r.map(node, what, {"axis", "through", "turns"}, {"axis", "turns"})) return std::nullopt;
  SymmetryTurn t;
  auto axis = readAxis(c, node["axis"], what);
  bool ok = axis.has_value();
  if (axis) t.axis = *axis;
  if (node["through"]) {
    auto p = c.r.numbers(node["through"], what + " through (m)", 3);
    ok = ok && p;
    if (p) t.through = *p;
  }
  const YAML::Node n = node["turns"];
  if (n.IsScalar() && n.Scalar() == "continuous") {
    t.turns = 0;
  } else {
    auto k = c.r.number(n, what + " turns");
    if (k && (*k != std::floor(*k) || *k < 2 || *k > 360)) {
      c.r.error(n, what + " turns: expected a whole number from 2 to 360, or continuous; got " + n.Scalar());
      k.reset();
    }
    ok = ok && k;
    if (k) t.turns = static_cast<int>(*k);
  }
  return ok ? std::optional<SymmetryTurn>(t) : std::nullopt;
}

}  // namespace

void readSymmetry(ObjectReading& c, const YAML::Node& node, MovableObject& o) {
  o.symmetry = Symmetry();
  if (node.IsScalar() && node.Scalar() == "none") return;
  if (!node.IsSequence()) {
    c.r.error(node, "object '" + o.name + "' symmetry: expected a list of {axis, turns} (or none)");
    return;
  }
  std::vector<SymmetryTurn> turns;
  for (std::size_t i = 0; i < node.size(); ++i)
    if (auto t = readTurn(c, node[i], "object '" + o.name + "' symmetry " + std::to_string(i + 1))) turns.push_back(*t);
  if (turns.size() != node.size()) return;
  std::string why;
  auto s = Symmetry::fromTurns(turns, &why);
  if (s && !o.shapes.empty()) why = symmetryMisfit(*s, shapesBounds(o.shapes), 1e-3);
  if (!s || !why.empty()) {
    c.r.error(node, "object '" + o.name + "' symmetry: " + why);
    return;
  }
  o.symmetry = *s;
}

void readFrames(ObjectReading& c, const YAML::Node& node, MovableObject& o) {
  if (!node.IsMap()) {
    c.r.error(node, "object frames: expected a map from names to {xyz, rpy}");
    return;
  }
  for (const auto& kv : node) {
    auto name = c.r.text(kv.first, "object frame name");
    if (!name) continue;
    if (auto X = c.r.pose(kv.second, "object frame '" + *name + "'")) o.frames[*name] = *X;
  }
}

void readObjectBody(ObjectReading& c, const YAML::Node& obj, MovableObject& o, bool need_mass) {
  if (auto n = c.r.text(obj["name"], "object name")) o.name = *n;
  if (auto s = c.r.shapes(obj["shapes"], "object '" + o.name + "'")) o.shapes = *s;
  readMass(c, obj, o, need_mass);
  const Eigen::AlignedBox3d bounds = shapesBounds(o.shapes);
  o.p_OC = o.shapes.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(bounds.center());
  if (obj["center_of_mass"])
    if (auto com = c.r.numbers(obj["center_of_mass"], "object center_of_mass", 3)) o.p_OC = *com;
  if (obj["inertia"])
    readInertia(c, obj["inertia"], o);
  else
    defaultInertia(o);
  if (obj["grasps"]) {
    const YAML::Node g = obj["grasps"];
    if (!g.IsSequence()) c.r.error(g, "object grasps: expected a list");
    for (std::size_t i = 0; g.IsSequence() && i < g.size(); ++i) readGrasp(c, g[i], i, o);
  }
  if (obj["placements"]) readPlacements(c, obj["placements"], o);
  if (obj["mounted"]) readMount(c, obj["mounted"], o);
  if (obj["frames"]) readFrames(c, obj["frames"], o);
  if (obj["symmetry"]) readSymmetry(c, obj["symmetry"], o);
}


void readPropEntry(ObjectReading& c, const YAML::Node& obj, const std::string& what, MovableObject& o) {
  if (!c.r.map(obj, what, kPropEntryKeys, {"prop"})) return;
  auto name = c.r.text(obj["prop"], what + " prop");
  if (!name) return;
  const std::string file = findProp(*name, c.r.baseDir());
  if (file.empty()) {
    c.r.error(obj["prop"], what + ": no prop '" + *name + "' in the props library" +
                               didYouMean(*name, propNames(c.r.baseDir())) + " (docs/formats.md, \"Props\")");
    return;
  }
  PropRead read = readProp(file);
  if (!read.prop) {
    for (Diagnostic& d : read.problems) c.r.problems.push_back(std::move(d));
    return;
  }
  o = std::move(read.prop->object);
  if (obj["name"])
    if (auto n = c.r.text(obj["name"], what + " name")) o.name = *n;
  if (obj["mass"] || obj["density"]) {
    readMass(c, obj, o, false);
    if (o.inertia_from_bounds) defaultInertia(o);
  }
  if (obj["grasps"]) {
    o.grasps.clear();
    const YAML::Node g = obj["grasps"];
    if (!g.IsSequence()) c.r.error(g, "object grasps: expected a list");
    for (std::size_t i = 0; g.IsSequence() && i < g.size(); ++i) readGrasp(c, g[i], i, o);
  } else {
    for (const GraspLocation& g : o.grasps) c.grasp_places[g.name] = c.r.place(obj["prop"]);
  }
  if (obj["placements"]) {
    o.placements.clear();
    readPlacements(c, obj["placements"], o);
  }
  if (obj["frames"]) readFrames(c, obj["frames"], o);
  if (obj["symmetry"]) readSymmetry(c, obj["symmetry"], o);
}

void defaultInertia(MovableObject& o) {
  if (o.shapes.empty()) return;
  o.I_C = boxInertia(o.mass, shapesBounds(o.shapes).sizes());
  o.inertia_from_bounds = true;
}

}  // namespace planner::yaml
