#include "planner/scene/places.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/format.hpp"
#include "planner/core/spelling.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

namespace {

std::optional<NamedPlace> armFrame(const Workcell& cell, const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) return std::nullopt;
  const int a = cell.findArm(name.substr(0, dot));
  if (a < 0) return std::nullopt;
  const KinematicModel& model = *cell.arms[static_cast<std::size_t>(a)].model;
  const std::string link = name.substr(dot + 1);
  for (int l = 0; l < model.numLinks(); ++l)
    if (model.link(l).name == link) {
      NamedPlace p;
      p.name = name;
      p.kind = NamedPlace::Kind::kFrame;
      p.arm = a;
      p.link = l;
      return p;
    }
  return std::nullopt;
}

// Whether `offset` (from the area's centre along its sides) lies in area `place`.
bool inArea(const NamedPlace& place, const Eigen::Vector2d& offset) {
  return std::abs(offset.x()) <= place.half.x() + 1e-12 && std::abs(offset.y()) <= place.half.y() + 1e-12;
}

}  // namespace

std::optional<Gaze> gazeAt(const Workcell& cell, const std::string& name, std::string* why) {
  Gaze g;
  g.name = name;
  if (name == "object" || name == cell.object.name) return g;
  const std::string prefix = cell.object.name + ".";
  if (name.rfind(prefix, 0) == 0) {
    const auto f = cell.object.frames.find(name.substr(prefix.size()));
    if (f != cell.object.frames.end()) {
      g.kind = Gaze::Kind::kOnObject;
      g.point = f->second.translation();
      return g;
    }
  }
  if (const auto place = findPlace(cell, name)) {
    if (place->kind == NamedPlace::Kind::kFrame) {
      if (why) *why = "'" + name + "' is a frame of an arm, which moves with it; look at a point, a place on an obstacle or the object";
      return std::nullopt;
    }
    g.kind = Gaze::Kind::kWorld;
    g.point = place->X_WA.translation();
    return g;
  }
  std::vector<std::string> names = placeNames(cell);
  names.push_back(cell.object.name);
  for (const auto& [f, X] : cell.object.frames) names.push_back(prefix + f);
  if (why) *why = "no object, object frame or place '" + name + "'" + didYouMean(name, names);
  return std::nullopt;
}

std::optional<SupportSurface> boxTopFace(const Shape& box, const Eigen::Isometry3d& X) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = X.linear().col(k);
    if (std::abs(std::abs(axis.z()) - 1.0) > 1e-9) continue;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    SupportSurface f;
    f.X_WF.translation() = X.translation() + Eigen::Vector3d(0, 0, 0.5 * box.size[k]);
    f.X_WF.linear().col(0) = X.linear().col(i);
    f.X_WF.linear().col(2) = Eigen::Vector3d::UnitZ();
    f.X_WF.linear().col(1) = f.X_WF.linear().col(2).cross(f.X_WF.linear().col(0));
    f.half = Eigen::Vector2d(0.5 * box.size[i], 0.5 * box.size[j]);
    return f;
  }
  return std::nullopt;
}

std::optional<NamedPlace> topOf(const Workcell& cell, int obstacle) {
  const Obstacle& o = cell.obstacles[static_cast<std::size_t>(obstacle)];
  std::optional<NamedPlace> best;
  for (const PlacedShape& s : o.shapes) {
    if (s.shape.type != ShapeType::Box) continue;
    const auto top = boxTopFace(s.shape, o.X_WO * s.X_BS);
    if (!top || (best && top->X_WF.translation().z() <= best->X_WA.translation().z())) continue;
    best = NamedPlace{};
    best->name = o.name + ".top";
    best->obstacle = obstacle;
    best->X_WA = top->X_WF;
    best->half = top->half;
  }
  return best;
}

std::optional<NamedPlace> findPlace(const Workcell& cell, const std::string& name) {
  for (const NamedPlace& p : cell.places)
    if (p.name == name) return p;
  const std::string top = ".top";
  if (name.size() > top.size() && name.compare(name.size() - top.size(), top.size(), top) == 0)
    if (const int o = cell.findObstacle(name.substr(0, name.size() - top.size())); o >= 0) return topOf(cell, o);
  return armFrame(cell, name);
}

std::vector<std::string> placeNames(const Workcell& cell) {
  std::vector<std::string> out;
  for (const NamedPlace& p : cell.places) out.push_back(p.name);
  for (int o = 0; o < static_cast<int>(cell.obstacles.size()); ++o)
    if (topOf(cell, o)) out.push_back(cell.obstacles[static_cast<std::size_t>(o)].name + ".top");
  for (const WorkcellArm& arm : cell.arms)
    for (int l = 0; l < arm.model->numLinks(); ++l) out.push_back(arm.name + "." + arm.model->link(l).name);
  return out;
}

Eigen::Isometry3d placeFrame(const Workcell& cell, const NamedPlace& place, const SystemConfig& q) {
  if (place.kind == NamedPlace::Kind::kArea) return place.X_WA;
  const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(place.arm)];
  KinematicData data(*arm.model);
  return arm.X_WB * linkPose(*arm.model, data, q.arms[static_cast<std::size_t>(place.arm)], place.link) * place.X_LF;
}

std::optional<Eigen::Isometry3d> restingPose(const MovableObject& o, const NamedPlace& place, const Eigen::Vector2d& offset,
                                             std::optional<double> yaw, const std::string& placement) {
  if (place.kind != NamedPlace::Kind::kArea || o.placements.empty() || !inArea(place, offset)) return std::nullopt;
  const Placement* chosen = nullptr;
  for (const Placement& p : o.placements) {
    const bool allowed = place.placements.empty() ||
                         std::find(place.placements.begin(), place.placements.end(), p.name) != place.placements.end();
    if (allowed && (placement.empty() || p.name == placement)) {
      chosen = &p;
      break;
    }
  }
  if (!chosen) return std::nullopt;
  const double turn = place.yaw ? *place.yaw : yaw.value_or(0.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * chosen->R_WO;
  X.translation() = place.X_WA * Eigen::Vector3d(offset.x(), offset.y(), 0.0);
  X.translation().z() += place.X_WA.translation().z() - lowestPoint(o.shapes, X);
  return X;
}

std::string restOn(const Workcell& cell, const NamedPlace& place, std::optional<Eigen::Vector2d> offset, TaskState& state) {
  if (place.kind != NamedPlace::Kind::kArea) return "place '" + place.name + "' is a frame, not an area of a top face";
  if (offset && !inArea(place, *offset))
    return "the offset [" + formatNumber(offset->x(), 6) + ", " + formatNumber(offset->y(), 6) + "] lies outside place '" +
           place.name + "' (" + formatNumber(2 * place.half.x(), 6) + " x " + formatNumber(2 * place.half.y(), 6) + " m)";
  const auto X = restingPose(cell.object, place, offset.value_or(Eigen::Vector2d::Zero()), std::nullopt);
  if (!X) return "object '" + cell.object.name + "' has no placement that place '" + place.name + "' allows";
  state.config.object = *X;
  state.resting_on = cell.obstacles.at(static_cast<std::size_t>(place.obstacle)).name;
  state.grasps.clear();
  state.worn.reset();
  state.area.reset();
  state.free_yaw.reset();
  if (offset) return "";
  state.area = GoalArea{place.name, place.X_WA, place.half};
  if (!place.yaw) state.free_yaw = freeYawSymmetry(cell.object, *X);
  return "";
}

}  // namespace planner
