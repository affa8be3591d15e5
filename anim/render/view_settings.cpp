#include "anim/render/view_settings.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

#include "planner/core/error.hpp"
#include "planner/scene/detail/yaml_reader.hpp"

namespace taskanim::render {
namespace {

[[noreturn]] void failAt(const std::string& path, const YAML::Node& node, const std::string& message) {
  const YAML::Mark m = node.Mark();
  planner::fail(path, ":", m.line + 1, ":", m.column + 1, ": error: view: ", message);
}

double number(const std::string& path, const YAML::Node& node, const std::string& what, double lo, double hi) {
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    failAt(path, node,
           what + ": expected a number, got '" +
               (node.IsScalar() ? node.Scalar() : "a " + std::string(node.IsMap() ? "mapping" : "list")) + "'");
  }
  if (!std::isfinite(v) || v < lo || v > hi)
    failAt(path, node,
           what + ": " + node.Scalar() + " is not within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

Eigen::Vector3d vector3(const std::string& path, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3) failAt(path, node, what + ": expected [x, y, z] in metres");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = number(path, node[k], what, -1e4, 1e4);
  return v;
}

}  // namespace

ViewSettings readViewSettings(const std::string& path) {
  return readViewSection(path, planner::yaml::loadFile(path, "scene"));
}

ViewSettings readViewSettings(const planner::SceneDocument& doc) {
  if (!doc.ok()) planner::fail(doc.problems.front().toString());
  return readViewSection(doc.file, doc.root);
}

ViewSettings readViewSection(const std::string& path, const YAML::Node& root) {
  ViewSettings v;
  if (!root.IsMap() || !root["view"]) return v;
  const YAML::Node view = root["view"];
  if (!view.IsMap()) failAt(path, view, "expected a mapping of camera settings");
  for (const auto& kv : view) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& value = kv.second;
    if (key == "projection") {
      const std::string p = value.IsScalar() ? value.Scalar() : "";
      if (p == "top")
        v.top = true;
      else if (p != "perspective")
        failAt(path, value, "projection: expected 'perspective' or 'top', got '" + p + "'");
    } else if (key == "azimuth") {
      v.azimuth = number(path, value, "azimuth (degrees)", -720, 720);
    } else if (key == "elevation") {
      v.elevation = number(path, value, "elevation (degrees)", -89, 89);
    } else if (key == "fov") {
      v.fov = number(path, value, "fov (degrees)", 5, 120);
    } else if (key == "eye") {
      v.eye = vector3(path, value, "eye");
    } else if (key == "target") {
      v.target = vector3(path, value, "target");
    } else if (key == "caption") {
      if (!value.IsScalar()) failAt(path, value, "caption: expected text");
      v.caption = value.Scalar();
    } else {
      failAt(path, kv.first,
             "unknown key '" + key + "' (expected one of: projection, azimuth, elevation, fov, eye, target, caption)");
    }
  }
  if (v.eye.has_value() != v.target.has_value())
    failAt(path, view, "eye and target go together (a look-at camera needs both)");
  return v;
}

CameraSpec cameraOf(const ViewSettings& view) {
  CameraSpec spec;
  spec.top = view.top;
  if (view.azimuth) spec.azimuth = *view.azimuth;
  if (view.elevation) spec.elevation = *view.elevation;
  if (view.fov) spec.fov = *view.fov;
  if (view.eye) {
    spec.eye = view.eye;
    spec.target = view.target;
  }
  return spec;
}

}  // namespace taskanim::render
