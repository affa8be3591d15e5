#pragma once
// Strict YAML reading with located messages, shared by the scene format and the timing problem
// format (docs/formats.md): every problem is collected as FILE:LINE:COL with what was expected.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/model/kinematic_model.hpp"
#include "planner/model/mesh_file.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::yaml {

inline constexpr double kDeg = M_PI / 180.0;

/// Parses a whole YAML file; throws planner::Error "PATH: cannot read the KIND file" or
/// "PATH:LINE:COL: error: YAML syntax: ...".
inline YAML::Node loadFile(const std::string& path, const char* kind) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    fail(path, ": cannot read the ", kind, " file");
  } catch (const YAML::ParserException& e) {
    fail(path, ":", e.mark.line + 1, ":", e.mark.column + 1, ": error: YAML syntax: ", e.msg);
  }
}

inline std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

inline std::string formatNumber(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

struct Place {
  int line = 0, column = 0;
};

class Reader {
 public:
  Reader(std::string file, std::string base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  std::vector<Diagnostic> problems;

  Place place(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    if (m.is_null()) return {};
    return {m.line + 1, m.column + 1};
  }
  void error(const Place& at, const std::string& message) { problems.push_back({file_, at.line, at.column, message}); }
  void error(const YAML::Node& node, const std::string& message) { error(place(node), message); }

  std::string resolve(const std::string& path) const {
    if (path.empty() || path[0] == '/') return path;
    return base_dir_ + "/" + path;
  }

  /// A map with only the given keys; reports unknown keys and the missing `required` ones.
  bool map(const YAML::Node& node, const std::string& what, const std::vector<std::string>& allowed,
           const std::vector<std::string>& required = {}) {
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

  std::optional<double> number(const YAML::Node& node, const std::string& what) {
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

  std::optional<double> positive(const YAML::Node& node, const std::string& what) {
    auto v = number(node, what);
    if (v && *v <= 0) {
      error(node, what + ": must be positive, got " + formatNumber(*v));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> text(const YAML::Node& node, const std::string& what) {
    if (node.IsScalar()) return node.Scalar();
    error(node, what + ": expected a name or text");
    return std::nullopt;
  }

  std::optional<Eigen::VectorXd> numbers(const YAML::Node& node, const std::string& what, int count = -1) {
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

  /// {xyz: [x, y, z] (m), rpy: [roll, pitch, yaw] (degrees, fixed axes x, y, z as in URDF)}
  std::optional<Eigen::Isometry3d> pose(const YAML::Node& node, const std::string& what) {
    if (!node || node.IsNull()) return Eigen::Isometry3d::Identity();
    if (!map(node, what, {"xyz", "rpy"})) return std::nullopt;
    return inlinePose(node, what);
  }

  /// The optional xyz and rpy keys of an entry that has other keys too (an obstacle, a grasp, a
  /// shape); the entry's keys are checked by its caller.
  std::optional<Eigen::Isometry3d> inlinePose(const YAML::Node& node, const std::string& what) {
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

  /// A list of shapes: {box: [x, y, z]} | {sphere: r} | {cylinder: {radius, length}} |
  /// {mesh: file, scale: [sx, sy, sz]}, each with optional xyz/rpy placement and color.
  std::optional<std::vector<PlacedShape>> shapes(const YAML::Node& node, const std::string& what) {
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
      PlacedShape placed;
      int kinds = 0;
      bool shape_ok = true;
      if (s["box"]) {
        ++kinds;
        auto size = numbers(s["box"], w + " box", 3);
        if (size && (size->array() <= 0).any()) {
          error(s["box"], w + " box: every edge must be positive");
          size.reset();
        }
        if (size)
          placed.shape = Shape::box(*size);
        else
          shape_ok = false;
      }
      if (s["sphere"]) {
        ++kinds;
        if (auto r = positive(s["sphere"], w + " sphere radius"))
          placed.shape = Shape::sphere(*r);
        else
          shape_ok = false;
      }
      if (s["cylinder"]) {
        ++kinds;
        const YAML::Node c = s["cylinder"];
        if (map(c, w + " cylinder", {"radius", "length"}, {"radius", "length"})) {
          auto r = positive(c["radius"], w + " cylinder radius");
          auto l = positive(c["length"], w + " cylinder length");
          if (r && l)
            placed.shape = Shape::cylinder(*r, *l);
          else
            shape_ok = false;
        } else {
          shape_ok = false;
        }
      }
      if (s["mesh"]) {
        ++kinds;
        auto file = text(s["mesh"], w + " mesh");
        Eigen::Vector3d scale = Eigen::Vector3d::Ones();
        if (s["scale"]) {
          if (auto sc = numbers(s["scale"], w + " scale", 3))
            scale = *sc;
          else
            shape_ok = false;
        }
        if (file) {
          const std::string path = resolve(*file);
          try {
            placed.shape = Shape::fromMesh(loadMesh(path, scale), path);
          } catch (const Error& e) {
            error(s["mesh"], w + ": " + e.what());
            shape_ok = false;
          }
        } else {
          shape_ok = false;
        }
      } else if (s["scale"]) {
        error(s["scale"], w + ": 'scale' applies to meshes only");
      }
      if (kinds != 1) {
        error(s, w + ": give exactly one of box, sphere, cylinder or mesh");
        ok = false;
        continue;
      }
      if (auto X = inlinePose(s, w))
        placed.X_BS = *X;
      else
        shape_ok = false;
      if (s["color"]) {
        auto c = numbers(s["color"], w + " color");
        if (c && (c->size() == 3 || c->size() == 4) && (c->array() >= 0).all() && (c->array() <= 1).all()) {
          placed.rgba = Eigen::Vector4d((*c)[0], (*c)[1], (*c)[2], c->size() == 4 ? (*c)[3] : 1.0);
        } else {
          error(s["color"], w + " color: expected [r, g, b] or [r, g, b, a] with values from 0 to 1");
          shape_ok = false;
        }
      }
      if (shape_ok)
        out.push_back(std::move(placed));
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    return out;
  }

  /// Joint values: revolute and continuous joints in degrees, prismatic joints in metres.
  /// Joint values in degrees (metres for prismatic joints): a list of all nq values in joint
  /// order, or a map from joint names to values where unnamed joints are at zero (handy for
  /// figures with dozens of joints).
  std::optional<Eigen::VectorXd> joints(const YAML::Node& node, const KinematicModel& model, const std::string& what) {
    std::optional<Eigen::VectorXd> v;
    std::vector<YAML::Node> places(static_cast<std::size_t>(model.nq()));
    for (auto& p : places) p.reset(node);
    if (node.IsMap()) {
      v = Eigen::VectorXd::Zero(model.nq());
      bool named_ok = true;
      for (const auto& kv : node) {
        const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
        const auto j = model.findJoint(name);
        if (j && model.joint(*j).isMimic()) {
          const Joint& follower = model.joint(*j);
          error(kv.first, what + ": joint '" + name + "' of " + model.name() + " mimics joint '" +
                              model.joint(follower.mimic_of).name + "' (it moves as " +
                              formatNumber(follower.multiplier) + " x " + model.joint(follower.mimic_of).name +
                              (follower.offset != 0 ? " + offset" : "") + "): give '" + model.joint(follower.mimic_of).name + "' instead");
          named_ok = false;
          continue;
        }
        if (!j || model.joint(*j).q_index < 0) {
          std::vector<std::string> names;
          for (int i = 0; i < model.nq(); ++i) names.push_back(model.jointOfQ(i).name);
          std::string list;
          for (std::size_t i = 0; i < names.size() && i < 12; ++i) list += (i ? ", " : "") + names[i];
          if (names.size() > 12) list += ", ... (" + std::to_string(names.size()) + " in all)";
          error(kv.first, what + ": no movable joint '" + name + "' in " + model.name() + " (joints: " + list + ")");
          named_ok = false;
          continue;
        }
        auto x = number(kv.second, what + " " + name);
        if (!x) {
          named_ok = false;
          continue;
        }
        const int qi = model.joint(*j).q_index;
        (*v)[qi] = *x;
        places[static_cast<std::size_t>(qi)].reset(kv.second);
      }
      if (!named_ok) return std::nullopt;
    } else {
      v = numbers(node, what, model.nq());
      if (!v) return std::nullopt;
      for (int i = 0; i < model.nq(); ++i) places[static_cast<std::size_t>(i)].reset(node[static_cast<std::size_t>(i)]);
    }
    bool ok = true;
    for (int i = 0; i < model.nq(); ++i) {
      const Joint& joint = model.jointOfQ(i);
      const bool angular = joint.type != JointType::Prismatic;
      const double value = angular ? (*v)[i] * kDeg : (*v)[i];
      const double shown_lo = angular ? joint.limits.lower / kDeg : joint.limits.lower;
      const double shown_hi = angular ? joint.limits.upper / kDeg : joint.limits.upper;
      const char* unit = angular ? " deg" : " m";
      if (value < joint.limits.lower - 1e-9 || value > joint.limits.upper + 1e-9) {
        error(places[static_cast<std::size_t>(i)], what + ": joint " + std::to_string(i + 1) + " (" + joint.name +
                                                       ") " + formatNumber((*v)[i]) + unit + " is outside its limits " +
                                                       formatNumber(shown_lo) + " .. " + formatNumber(shown_hi) + unit);
        ok = false;
      }
      (*v)[i] = value;
    }
    if (!ok) return std::nullopt;
    return v;
  }

 private:
  std::string file_;
  std::string base_dir_;
};

}  // namespace planner::yaml
