#include "planner/scene/detail/yaml_reader.hpp"

#include <algorithm>
#include <sstream>

#include "planner/core/error.hpp"
#include "planner/model/mesh_file.hpp"

namespace planner::yaml {

YAML::Node loadFile(const std::string& path, const char* kind) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    fail(path, ": cannot read the ", kind, " file");
  } catch (const YAML::ParserException& e) {
    fail(path, ":", e.mark.line + 1, ":", e.mark.column + 1, ": error: YAML syntax: ", e.msg);
  }
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

Place Reader::place(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};
}

std::string Reader::resolve(const std::string& path) const {
  if (path.empty() || path[0] == '/') return path;
  return base_dir_ + "/" + path;
}

bool Reader::map(const YAML::Node& node, const std::string& what, const std::vector<std::string>& allowed,
                 const std::vector<std::string>& required) {
  if (!node.IsMap()) {
    error(node, what + ": expected a mapping of keys to values");
    return false;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      error(kv.first, what + ": unknown key '" + key + "' (expected one of: " + join(allowed) + ")");
  }
  bool ok = true;
  for (const auto& key : required)
    if (!node[key]) {
      error(node, what + ": missing key '" + key + "'");
      ok = false;
    }
  return ok;
}

std::optional<double> Reader::number(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) {
    try {
      const double v = node.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
  }
  error(node,
        what + ": expected a number, got '" + (node.IsScalar() ? node.Scalar() : std::string("a structure")) + "'");
  return std::nullopt;
}

std::optional<double> Reader::positive(const YAML::Node& node, const std::string& what) {
  auto v = number(node, what);
  if (v && *v <= 0) {
    error(node, what + ": must be positive, got " + formatNumber(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> Reader::text(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) return node.Scalar();
  error(node, what + ": expected a name or text");
  return std::nullopt;
}

std::optional<Eigen::VectorXd> Reader::numbers(const YAML::Node& node, const std::string& what, int count) {
  if (!node.IsSequence()) {
    error(node, what + ": expected a list of numbers like [0, 0, 1]");
    return std::nullopt;
  }
  if (count >= 0 && static_cast<int>(node.size()) != count) {
    error(node, what + ": expected " + std::to_string(count) + " numbers, got " + std::to_string(node.size()));
    return std::nullopt;
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(node.size()));
  bool ok = true;
  for (std::size_t i = 0; i < node.size(); ++i) {
    auto x = number(node[i], what + " entry " + std::to_string(i + 1));
    if (x)
      v[static_cast<Eigen::Index>(i)] = *x;
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return v;
}

std::optional<Eigen::Isometry3d> Reader::pose(const YAML::Node& node, const std::string& what) {
  if (!node || node.IsNull()) return Eigen::Isometry3d::Identity();
  if (!map(node, what, {"xyz", "rpy"})) return std::nullopt;
  return inlinePose(node, what);
}

std::optional<Eigen::Isometry3d> Reader::inlinePose(const YAML::Node& node, const std::string& what) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  bool ok = true;
  if (node["xyz"]) {
    if (auto p = numbers(node["xyz"], what + " xyz", 3))
      X.translation() = *p;
    else
      ok = false;
  }
  if (node["rpy"]) {
    if (auto r = numbers(node["rpy"], what + " rpy", 3)) {
      X.linear() = (Eigen::AngleAxisd((*r)[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd((*r)[1] * kDeg, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd((*r)[0] * kDeg, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return X;
}

// The q index of a joint a scene names, or nothing after saying why (a mimic joint, an unknown
// or fixed one).
std::optional<std::vector<int>> Reader::jointList(const YAML::Node& node, const KinematicModel& model,
                                                  const std::string& what) {
  if (!node.IsSequence() || node.size() == 0) {
    error(node, what + ": expected a list of joint names");
    return std::nullopt;
  }
  std::vector<int> out;
  for (const auto& item : node) {
    const auto qi = namedJoint(item, model, what);
    if (!qi) return std::nullopt;
    if (std::find(out.begin(), out.end(), *qi) != out.end()) {
      error(item, what + ": joint '" + item.Scalar() + "' is named twice");
      return std::nullopt;
    }
    out.push_back(*qi);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<int> Reader::namedJoint(const YAML::Node& key, const KinematicModel& model, const std::string& what) {
  const std::string name = key.IsScalar() ? key.Scalar() : std::string("?");
  const auto j = model.findJoint(name);
  if (j && model.joint(*j).isMimic()) {
    const Joint& follower = model.joint(*j);
    const std::string& leader = model.joint(follower.mimic_of).name;
    error(key, what + ": joint '" + name + "' of " + model.name() + " mimics joint '" + leader + "' (it moves as " +
                   formatNumber(follower.multiplier) + " x " + leader + (follower.offset != 0 ? " + offset" : "") +
                   "): give '" + leader + "' instead");
    return std::nullopt;
  }
  if (!j || model.joint(*j).q_index < 0) {
    std::vector<std::string> names;
    for (int i = 0; i < model.nq(); ++i) names.push_back(model.jointOfQ(i).name);
    std::string list;
    for (std::size_t i = 0; i < names.size() && i < 12; ++i) list += (i ? ", " : "") + names[i];
    if (names.size() > 12) list += ", ... (" + std::to_string(names.size()) + " in all)";
    error(key, what + ": no movable joint '" + name + "' in " + model.name() + " (joints: " + list + ")");
    return std::nullopt;
  }
  return model.joint(*j).q_index;
}

// Degrees (metres) to radians (metres), each value within its joint's limits.
bool Reader::checkJointLimits(Eigen::VectorXd& v, const std::vector<YAML::Node>& places, const KinematicModel& model,
                              const std::string& what) {
  bool ok = true;
  for (int i = 0; i < model.nq(); ++i) {
    const Joint& joint = model.jointOfQ(i);
    const bool angular = joint.type != JointType::Prismatic;
    const double value = angular ? v[i] * kDeg : v[i];
    const double shown_lo = angular ? joint.limits.lower / kDeg : joint.limits.lower;
    const double shown_hi = angular ? joint.limits.upper / kDeg : joint.limits.upper;
    const char* unit = angular ? " deg" : " m";
    if (value < joint.limits.lower - 1e-9 || value > joint.limits.upper + 1e-9) {
      error(places[static_cast<std::size_t>(i)], what + ": joint " + std::to_string(i + 1) + " (" + joint.name + ") " +
                                                     formatNumber(v[i]) + unit + " is outside its limits " +
                                                     formatNumber(shown_lo) + " .. " + formatNumber(shown_hi) + unit);
      ok = false;
    }
    v[i] = value;
  }
  return ok;
}

std::optional<Eigen::VectorXd> Reader::joints(const YAML::Node& node, const KinematicModel& model,
                                              const std::string& what) {
  std::optional<Eigen::VectorXd> v;
  std::vector<YAML::Node> places(static_cast<std::size_t>(model.nq()));
  for (auto& p : places) p.reset(node);
  if (node.IsMap()) {
    v = Eigen::VectorXd::Zero(model.nq());
    bool named_ok = true;
    for (const auto& kv : node) {
      const auto qi = namedJoint(kv.first, model, what);
      const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      auto x = qi ? number(kv.second, what + " " + name) : std::nullopt;
      if (!qi || !x) {
        named_ok = false;
        continue;
      }
      (*v)[*qi] = *x;
      places[static_cast<std::size_t>(*qi)].reset(kv.second);
    }
    if (!named_ok) return std::nullopt;
  } else {
    v = numbers(node, what, model.nq());
    if (!v) return std::nullopt;
    for (int i = 0; i < model.nq(); ++i) places[static_cast<std::size_t>(i)].reset(node[static_cast<std::size_t>(i)]);
  }
  if (!checkJointLimits(*v, places, model, what)) return std::nullopt;
  return v;
}

// One shape's geometry: exactly one of box, sphere, cylinder and mesh (nothing otherwise);
// `ok` turns false when the one given could not be read.
std::optional<Shape> Reader::shapeGeometry(const YAML::Node& s, const std::string& w, bool& ok) {
  int kinds = 0;
  Shape shape;
  auto take = [&](std::optional<Shape> got) {
    ++kinds;
    if (got)
      shape = *got;
    else
      ok = false;
  };
  if (s["box"]) take(boxShape(s["box"], w));
  if (s["sphere"]) {
    auto r = positive(s["sphere"], w + " sphere radius");
    take(r ? std::optional<Shape>(Shape::sphere(*r)) : std::nullopt);
  }
  if (s["cylinder"]) take(cylinderShape(s["cylinder"], w));
  if (s["mesh"])
    take(meshShape(s, w));
  else if (s["scale"])
    error(s["scale"], w + ": 'scale' applies to meshes only");
  if (kinds != 1) {
    error(s, w + ": give exactly one of box, sphere, cylinder or mesh");
    return std::nullopt;
  }
  return shape;
}

std::optional<Shape> Reader::boxShape(const YAML::Node& node, const std::string& w) {
  auto size = numbers(node, w + " box", 3);
  if (size && (size->array() <= 0).any()) {
    error(node, w + " box: every edge must be positive");
    return std::nullopt;
  }
  if (!size) return std::nullopt;
  return Shape::box(*size);
}

std::optional<Shape> Reader::cylinderShape(const YAML::Node& c, const std::string& w) {
  if (!map(c, w + " cylinder", {"radius", "length"}, {"radius", "length"})) return std::nullopt;
  auto r = positive(c["radius"], w + " cylinder radius");
  auto l = positive(c["length"], w + " cylinder length");
  if (!r || !l) return std::nullopt;
  return Shape::cylinder(*r, *l);
}

std::optional<Shape> Reader::meshShape(const YAML::Node& s, const std::string& w) {
  auto file = text(s["mesh"], w + " mesh");
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  bool ok = true;
  if (s["scale"]) {
    if (auto sc = numbers(s["scale"], w + " scale", 3))
      scale = *sc;
    else
      ok = false;
  }
  if (!file) return std::nullopt;
  const std::string path = resolve(*file);
  try {
    const Shape shape = Shape::fromMesh(loadMesh(path, scale), path);
    if (!ok) return std::nullopt;
    return shape;
  } catch (const Error& e) {
    error(s["mesh"], w + ": " + e.what());
    return std::nullopt;
  }
}

std::optional<Eigen::Vector4d> Reader::colour(const YAML::Node& node, const std::string& w) {
  auto c = numbers(node, w + " color");
  if (c && (c->size() == 3 || c->size() == 4) && (c->array() >= 0).all() && (c->array() <= 1).all())
    return Eigen::Vector4d((*c)[0], (*c)[1], (*c)[2], c->size() == 4 ? (*c)[3] : 1.0);
  error(node, w + " color: expected [r, g, b] or [r, g, b, a] with values from 0 to 1");
  return std::nullopt;
}

std::optional<std::vector<PlacedShape>> Reader::shapes(const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() == 0) {
    error(node, what + ": expected a non-empty list of shapes");
    return std::nullopt;
  }
  std::vector<PlacedShape> out;
  bool ok = true;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node s = node[i];
    const std::string w = what + " shape " + std::to_string(i + 1);
    if (!map(s, w, {"box", "sphere", "cylinder", "mesh", "scale", "xyz", "rpy", "color"})) {
      ok = false;
      continue;
    }
    bool shape_ok = true;
    const auto shape = shapeGeometry(s, w, shape_ok);
    if (!shape) {
      ok = false;
      continue;
    }
    PlacedShape placed;
    placed.shape = *shape;
    if (auto X = inlinePose(s, w))
      placed.X_BS = *X;
    else
      shape_ok = false;
    if (s["color"]) {
      if (auto c = colour(s["color"], w))
        placed.rgba = *c;
      else
        shape_ok = false;
    }
    if (shape_ok)
      out.push_back(std::move(placed));
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace planner::yaml
