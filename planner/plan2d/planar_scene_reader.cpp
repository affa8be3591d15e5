// Reads a scene's `plan2d:` section (docs/formats.md) into the planar model, step by step:
// arms, grids, posts and low obstacles, the object's footprint, grasp points, start and goal.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/core/error.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan2d/planar_scene.hpp"
#include "planner/scene/detail/yaml_reader.hpp"

namespace planner::plan2d {
namespace {

bool vertical(const Eigen::Vector3d& axis) {
  return std::abs(axis.z()) > 1.0 - 1e-9;
}

class SectionReader {
 public:
  SectionReader(const SceneDocument& doc, PlanarScene& s)
      : r_(doc.file, doc.base_dir), root_(doc.root), p_(doc.section("plan2d")), s_(s), cell_(*s.cell) {}

  void read();

 private:
  // Throws with every problem found so far, if any.
  void finish() { throwIfAny(r_.problems); }
  void readHeader();
  void readArmSettings();
  void readArm(int a);
  void classifyJoints(const WorkcellArm& wa, const std::string& what, PlanarArm& A, std::vector<int>& revolute);
  bool chooseShoulderAndElbow(const KinematicModel& m, const std::string& what, const std::vector<int>& revolute,
                              PlanarArm& A);
  void measureArm(const WorkcellArm& wa, const std::string& what, PlanarArm& A);
  int count(const char* key, int fallback, int low, int high);
  void readGrids();
  void readWorkspace();
  std::vector<Circle> readCylinders(const YAML::Node& list, const std::string& what, bool low);
  void readBaseColumns();
  void readFootprint();
  void readGraspPoints();
  void makeGraspSet();
  void placeOnGrid(const TaskState& st, const char* which, ObjectCell& out);
  void readStartAndGoal();
  void checkToolHeights();

  yaml::Reader r_;
  const YAML::Node root_;
  const YAML::Node p_;
  PlanarScene& s_;
  const Workcell& cell_;
  std::array<std::string, 2> arm_names_;
  std::array<std::string, 2> joint_names_{"", ""};
  std::array<double, 2> radius_{0, 0};
  double wrist_radius_ = 0.0;
  double lowest_top_ = -1e300;  ///< the highest top of a low obstacle, and whose
  std::string lowest_name_;
};

void SectionReader::readHeader() {
  if (!p_) {
    r_.error(root_, "scene '" + cell_.name +
                        "': no plan2d: section (the 2D planner's grids and planar model; docs/formats.md)");
    finish();
  }
  if (!r_.map(p_, "plan2d",
              {"arms", "joints", "link_radius", "wrist_radius", "obstacles", "low_obstacles", "grasps", "workspace",
               "rotations", "arm_steps", "control_point", "rotation_weight"},
              {"link_radius", "obstacles", "grasps", "workspace"}))
    finish();
}

// The two arms that plan (default: the scene's two), their joints and link radii.
void SectionReader::readArmSettings() {
  if (p_["arms"]) {
    if (!p_["arms"].IsSequence() || p_["arms"].size() != 2)
      r_.error(p_["arms"], "plan2d arms: expected the names of two arms");
    else
      for (int a = 0; a < 2; ++a)
        if (auto t = r_.text(p_["arms"][a], "plan2d arms")) arm_names_[a] = *t;
  } else if (cell_.arms.size() == 2) {
    arm_names_ = {cell_.arms[0].name, cell_.arms[1].name};
  } else {
    r_.error(p_, "plan2d: the scene has " + std::to_string(cell_.arms.size()) +
                     " arms; name the two that plan with 'arms: [A, B]'");
  }
  if (p_["joints"]) {
    if (!p_["joints"].IsSequence() || p_["joints"].size() != 2)
      r_.error(p_["joints"], "plan2d joints: expected the shoulder and elbow joint names");
    else
      for (int j = 0; j < 2; ++j)
        if (auto t = r_.text(p_["joints"][j], "plan2d joints")) joint_names_[j] = *t;
  }
  if (auto v = r_.numbers(p_["link_radius"], "plan2d link_radius", 2)) {
    if ((v->array() <= 0).any())
      r_.error(p_["link_radius"], "plan2d link_radius: both radii must be positive");
    else
      radius_ = {(*v)[0], (*v)[1]};
  }
  if (p_["wrist_radius"])
    if (auto v = r_.number(p_["wrist_radius"], "plan2d wrist_radius")) {
      if (*v < 0)
        r_.error(p_["wrist_radius"], "plan2d wrist_radius: must be >= 0, got " + yaml::formatNumber(*v));
      else
        wrist_radius_ = *v;
    }
  finish();
}

// Shoulder and elbow (revolute about z), a wrist (revolute about z) and a quill (prismatic
// along z); anything else is not a SCARA-type arm.
void SectionReader::classifyJoints(const WorkcellArm& wa, const std::string& what, PlanarArm& A,
                                   std::vector<int>& revolute) {
  const KinematicModel& m = *wa.model;
  for (int qi = 0; qi < m.nq(); ++qi) {
    const Joint& j = m.jointOfQ(qi);
    const Eigen::Vector3d axis_W = wa.X_WB.linear() * (j.X_PJ.linear() * j.axis);
    if (j.type == JointType::Prismatic) {
      if (!vertical(axis_W) || A.q_quill >= 0) {
        r_.error(p_, what + ": joint '" + j.name + "' is a prismatic joint that does not move the tool vertically");
        continue;
      }
      A.q_quill = qi;
    } else {
      if (axis_W.z() < 1.0 - 1e-9) {
        r_.error(p_, what + ": joint '" + j.name + "' does not turn about the vertical +z axis; not a planar arm");
        continue;
      }
      revolute.push_back(qi);
    }
  }
}

bool SectionReader::chooseShoulderAndElbow(const KinematicModel& m, const std::string& what,
                                           const std::vector<int>& revolute, PlanarArm& A) {
  if (!joint_names_[0].empty()) {
    for (int j = 0; j < 2; ++j) {
      const auto ji = m.findJoint(joint_names_[j]);
      if (!ji || m.joint(*ji).q_index < 0) {
        r_.error(p_["joints"][j], what + ": no movable joint '" + joint_names_[j] + "'");
        continue;
      }
      (j == 0 ? A.q_shoulder : A.q_elbow) = m.joint(*ji).q_index;
    }
  } else if (revolute.size() >= 2) {
    A.q_shoulder = revolute[0];
    A.q_elbow = revolute[1];
  }
  if (A.q_shoulder < 0 || A.q_elbow < 0) {
    r_.error(p_, what + ": needs a shoulder and an elbow joint turning about +z");
    return false;
  }
  for (int qi : revolute)
    if (qi != A.q_shoulder && qi != A.q_elbow) {
      if (A.q_wrist >= 0) {
        r_.error(p_, what + ": more than one revolute joint besides the shoulder and elbow; not a SCARA-type arm");
        break;
      }
      A.q_wrist = qi;
    }
  return true;
}

// Lengths and zero angles from forward kinematics at q = 0; the quill's rate.
void SectionReader::measureArm(const WorkcellArm& wa, const std::string& what, PlanarArm& A) {
  const KinematicModel& m = *wa.model;
  const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
  A.lower = {std::max(lo[A.q_shoulder], -2 * M_PI), std::max(lo[A.q_elbow], -2 * M_PI)};
  A.upper = {std::min(hi[A.q_shoulder], 2 * M_PI), std::min(hi[A.q_elbow], 2 * M_PI)};
  KinematicData data(m);
  forwardKinematics(m, data, Eigen::VectorXd::Zero(m.nq()), wa.X_WB);
  const int joint_s = m.link(m.jointOfQ(A.q_shoulder).child_link).parent_joint;
  const int joint_e = m.link(m.jointOfQ(A.q_elbow).child_link).parent_joint;
  const Eigen::Vector2d S = data.origin_W[joint_s].head<2>(), E = data.origin_W[joint_e].head<2>();
  const Eigen::Isometry3d& X_WT = data.X_WL[static_cast<std::size_t>(wa.end_effector_link)];
  const Eigen::Vector2d T = X_WT.translation().head<2>();
  A.shoulder = S;
  A.l1 = (E - S).norm();
  A.l2 = (T - E).norm();
  if (A.l1 < 1e-6 || A.l2 < 1e-6) {
    r_.error(p_, what + ": the shoulder, elbow and tool axes must be apart in the plane (link lengths " +
                     yaml::formatNumber(A.l1) + ", " + yaml::formatNumber(A.l2) + " m)");
    return;
  }
  A.base_angle = std::atan2((E - S).y(), (E - S).x());
  A.elbow_angle = std::atan2((T - E).y(), (T - E).x()) - A.base_angle;
  if (!vertical(X_WT.linear().col(2))) r_.error(p_, what + ": the tool frame's z axis is not vertical");
  A.tool_yaw0 = yawOf(X_WT.linear());
  A.tool_z0 = X_WT.translation().z();
  if (A.q_quill >= 0) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
    q[A.q_quill] = 1.0;
    KinematicData d2(m);
    forwardKinematics(m, d2, q, wa.X_WB);
    A.quill_rate = d2.X_WL[static_cast<std::size_t>(wa.end_effector_link)].translation().z() - A.tool_z0;
    A.quill_raised = A.quill_rate < 0 ? lo[A.q_quill] : hi[A.q_quill];
  }
}

void SectionReader::readArm(int a) {
  const int ai = cell_.findArm(arm_names_[a]);
  if (ai < 0) {
    r_.error(p_["arms"] ? p_["arms"][a] : p_, "plan2d arms: no arm '" + arm_names_[a] + "' in the scene");
    return;
  }
  const WorkcellArm& wa = cell_.arms[static_cast<std::size_t>(ai)];
  PlanarArm& A = s_.arms[a];
  A.name = wa.name;
  A.arm = ai;
  A.nq = wa.model->nq();
  A.r1 = radius_[0];
  A.r2 = radius_[1];
  A.wrist_radius = wrist_radius_;
  const std::string what = "plan2d: arm '" + A.name + "' (" + wa.urdf_path + ")";
  std::vector<int> revolute;
  classifyJoints(wa, what, A, revolute);
  if (!chooseShoulderAndElbow(*wa.model, what, revolute, A)) return;
  measureArm(wa, what, A);
}

int SectionReader::count(const char* key, int fallback, int low, int high) {
  if (!p_[key]) return fallback;
  auto v = r_.number(p_[key], std::string("plan2d ") + key);
  if (!v) return fallback;
  if (*v != std::floor(*v) || *v < low || *v > high) {
    r_.error(p_[key], std::string("plan2d ") + key + ": expected a whole number within " + std::to_string(low) +
                          " .. " + std::to_string(high) + ", got " + yaml::formatNumber(*v));
    return fallback;
  }
  return static_cast<int>(*v);
}

void SectionReader::readGrids() {
  s_.rotations = count("rotations", 128, 4, 4096);
  s_.arm_steps = count("arm_steps", 128, 8, 256);
  if (p_["rotation_weight"])
    if (auto v = r_.number(p_["rotation_weight"], "plan2d rotation_weight")) {
      if (*v < 0)
        r_.error(p_["rotation_weight"], "plan2d rotation_weight: must be >= 0, got " + yaml::formatNumber(*v));
      else
        s_.rotation_weight = *v;
    }
  if (p_["control_point"])
    if (auto v = r_.numbers(p_["control_point"], "plan2d control_point", 2)) s_.control_point = *v;
  readWorkspace();
}

void SectionReader::readWorkspace() {
  const YAML::Node ws = p_["workspace"];
  if (!r_.map(ws, "plan2d workspace", {"origin", "spacing", "cells"}, {"origin", "spacing", "cells"})) return;
  if (auto v = r_.numbers(ws["origin"], "plan2d workspace origin", 2)) s_.origin = *v;
  if (auto v = r_.positive(ws["spacing"], "plan2d workspace spacing")) s_.spacing = *v;
  if (auto v = r_.numbers(ws["cells"], "plan2d workspace cells", 2)) {
    if ((*v)[0] < 8 || (*v)[1] < 8 || (*v)[0] > 4096 || (*v)[1] > 4096 || (*v)[0] != std::floor((*v)[0]) ||
        (*v)[1] != std::floor((*v)[1])) {
      r_.error(ws["cells"], "plan2d workspace cells: expected two whole numbers within 8 .. 4096");
    } else {
      s_.nx = static_cast<int>((*v)[0]);
      s_.ny = static_cast<int>((*v)[1]);
    }
  }
}

// Obstacles named in `list`, each a set of vertical cylinders. Low obstacles (in the object's
// way only) also record the highest top among them.
std::vector<Circle> SectionReader::readCylinders(const YAML::Node& list, const std::string& what, bool low) {
  std::vector<Circle> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    auto name = r_.text(list[i], what);
    if (!name) continue;
    const int oi = cell_.findObstacle(*name);
    if (oi < 0) {
      r_.error(list[i], what + ": no obstacle '" + *name + "' in the scene");
      continue;
    }
    const Obstacle& o = cell_.obstacles[static_cast<std::size_t>(oi)];
    for (const auto& shape : o.shapes) {
      const Eigen::Isometry3d X = o.X_WO * shape.X_BS;
      if (shape.shape.type != ShapeType::Cylinder || !vertical(X.linear().col(2))) {
        r_.error(list[i], what + ": obstacle '" + *name + "' has a " + toString(shape.shape.type) +
                              (low ? " that is not a vertical cylinder"
                                   : " that is not a vertical cylinder (the planar model takes cylinders of "
                                     "unbounded height)"));
        continue;
      }
      out.push_back({X.translation().head<2>(), shape.shape.radius});
      const double top = X.translation().z() + shape.shape.length / 2;
      if (low && top > lowest_top_) {
        lowest_top_ = top;
        lowest_name_ = *name;
      }
    }
    if (!low) s_.obstacle_names.push_back(*name);
  }
  return out;
}

// The arms' base columns are in the object's way (the links pass above them).
void SectionReader::readBaseColumns() {
  for (const auto& A : s_.arms) {
    const WorkcellArm& wa = cell_.arms[static_cast<std::size_t>(A.arm)];
    for (const auto& shape : wa.model->link(0).collisions) {
      const Eigen::Isometry3d X = wa.X_WB * shape.X_BS;
      if (shape.shape.type == ShapeType::Cylinder && vertical(X.linear().col(2)))
        s_.object_only.push_back({X.translation().head<2>(), shape.shape.radius});
    }
  }
}

// Object footprint: boxes and cylinders standing upright in the object frame.
void SectionReader::readFootprint() {
  for (const auto& shape : cell_.object.shapes) {
    ObjectPiece piece;
    piece.centre = shape.X_BS.translation().head<2>();
    const bool upright = vertical(shape.X_BS.linear().col(2));
    if (shape.shape.type == ShapeType::Box && upright) {
      piece.angle = yawOf(shape.X_BS.linear());
      piece.half = shape.shape.size.head<2>() / 2;
      s_.object_radius = std::max(s_.object_radius, piece.centre.norm() + piece.half.norm());
    } else if ((shape.shape.type == ShapeType::Cylinder && upright) || shape.shape.type == ShapeType::Sphere) {
      piece.disc = true;
      piece.radius = shape.shape.radius;
      s_.object_radius = std::max(s_.object_radius, piece.centre.norm() + piece.radius);
    } else {
      r_.error(p_, "plan2d: object '" + cell_.object.name + "' has a " + toString(shape.shape.type) +
                       " that is not an upright box or cylinder; its footprint is not known");
      continue;
    }
    s_.object.push_back(piece);
  }
}

void SectionReader::readGraspPoints() {
  const YAML::Node gs = p_["grasps"];
  if (!gs.IsSequence() || gs.size() < 1 || gs.size() > 5) {
    r_.error(gs, "plan2d grasps: expected a list of 1 to 5 grasp location names of the object");
    return;
  }
  for (const auto& n : gs) {
    auto name = r_.text(n, "plan2d grasps");
    if (!name) continue;
    const int gi = cell_.object.findGrasp(*name);
    if (gi < 0) {
      std::vector<std::string> names;
      for (const auto& g : cell_.object.grasps) names.push_back(g.name);
      r_.error(n, "plan2d grasps: object '" + cell_.object.name + "' has no grasp location '" + *name +
                      "' (it has: " + yaml::join(names) + ")");
      continue;
    }
    const Eigen::Isometry3d& X_OG = cell_.object.grasps[static_cast<std::size_t>(gi)].X_OG;
    if (!vertical(X_OG.linear().col(2)) || X_OG.linear()(2, 2) < 0) {
      r_.error(n, "plan2d grasps: grasp '" + *name +
                      "' must keep the tool frame upright (rpy [0, 0, yaw]): the arm's tool turns only about z");
      continue;
    }
    s_.points.push_back({*name, gi, X_OG.translation().head<2>(), yawOf(X_OG.linear()), X_OG.translation().z()});
  }
}

// The grasp set: an ordered pair of distinct points x an elbow branch per arm.
void SectionReader::makeGraspSet() {
  for (int i = 0; i < static_cast<int>(s_.points.size()); ++i)
    for (int j = 0; j < static_cast<int>(s_.points.size()); ++j) {
      if (s_.points.size() > 1 && i == j) continue;
      for (int ea : {1, -1})
        for (int eb : {1, -1}) s_.grasps.push_back(planarGrasp(i, ea, j, eb));
    }
}

// Initial and goal states: object on a grid node, upright; arms free (not holding it).
void SectionReader::placeOnGrid(const TaskState& st, const char* which, ObjectCell& out) {
  const Eigen::Isometry3d& X = st.config.object;
  const std::string w = std::string(which) + " object";
  if (!vertical(X.linear().col(2)) || X.linear()(2, 2) < 0) {
    r_.error(root_[which], w + ": the 2D planner moves the object upright; its pose must be a rotation about z only");
    return;
  }
  const Eigen::Vector2d g = (X.translation().head<2>() - s_.origin) / s_.spacing;
  const double th = yawOf(X.linear()) / (2 * M_PI) * s_.rotations;
  const long ix = std::lround(g.x()), iy = std::lround(g.y()), ir = std::lround(th);
  if (std::abs(g.x() - ix) > 1e-6 || std::abs(g.y() - iy) > 1e-6 || std::abs(th - ir) > 1e-6) {
    const Eigen::Vector2d n = s_.positionOf(static_cast<int>(ix), static_cast<int>(iy));
    char text[240];
    std::snprintf(text, sizeof text,
                  "%s: (%.6g, %.6g, %.6g deg) is not on the planning grid; the nearest grid configuration is "
                  "(%.6g, %.6g, %.6g deg)",
                  w.c_str(), X.translation().x(), X.translation().y(), yawOf(X.linear()) * 180 / M_PI, n.x(), n.y(),
                  360.0 * ir / s_.rotations);
    r_.error(root_[which]["object"], text);
    return;
  }
  if (ix < 0 || iy < 0 || ix >= s_.nx || iy >= s_.ny) {
    r_.error(root_[which]["object"], w + ": outside the workspace grid");
    return;
  }
  out = {static_cast<int>(ix), static_cast<int>(iy),
         static_cast<int>(((ir % s_.rotations) + s_.rotations) % s_.rotations)};
  if (!st.grasps.empty())
    r_.error(root_[which], std::string(which) + ": the 2D planner starts and ends with the arms free (no grasps:)");
}

void SectionReader::readStartAndGoal() {
  placeOnGrid(cell_.initial, "initial", s_.initial_object);
  placeOnGrid(cell_.goal, "goal", s_.goal_object);
  if (std::abs(cell_.initial.config.object.translation().z() - cell_.goal.config.object.translation().z()) > 1e-9)
    r_.error(root_["goal"]["object"], "goal object: must be at the initial height (the object slides on its support)");
  s_.object_z = cell_.initial.config.object.translation().z();
  for (int a = 0; a < 2; ++a) {
    s_.initial_arms[a] = cell_.initial.config.arms[static_cast<std::size_t>(s_.arms[a].arm)];
    s_.goal_arms[a] = cell_.goal.config.arms[static_cast<std::size_t>(s_.arms[a].arm)];
  }
}

// Low obstacles must stay below the tools where they hold the object (the quills' lowest), and
// every grasp point must be within the quill's stroke.
void SectionReader::checkToolHeights() {
  for (const auto& gp : s_.points)
    if (lowest_top_ > s_.object_z + gp.z)
      r_.error(p_["low_obstacles"], "plan2d low_obstacles: '" + lowest_name_ + "' reaches " +
                                        yaml::formatNumber(lowest_top_) + " m, above the tool at grasp '" + gp.name +
                                        "' (" + yaml::formatNumber(s_.object_z + gp.z) +
                                        " m): the arms would not pass above it");
  for (const auto& gp : s_.points)
    for (const auto& A : s_.arms) {
      if (A.q_quill < 0) continue;
      const WorkcellArm& wa = cell_.arms[static_cast<std::size_t>(A.arm)];
      const double q = (s_.object_z + gp.z - A.tool_z0) / A.quill_rate;
      const Eigen::VectorXd lo = wa.model->lowerLimits(), hi = wa.model->upperLimits();
      if (q < lo[A.q_quill] - 1e-9 || q > hi[A.q_quill] + 1e-9)
        r_.error(p_["grasps"], "plan2d grasps: arm '" + A.name + "' cannot reach grasp '" + gp.name + "' at height " +
                                   yaml::formatNumber(s_.object_z + gp.z) + " m (quill " + yaml::formatNumber(q) +
                                   " outside its stroke)");
    }
}

void SectionReader::read() {
  readHeader();
  readArmSettings();
  for (int a = 0; a < 2; ++a) readArm(a);
  finish();
  readGrids();
  const YAML::Node obs = p_["obstacles"];
  if (!obs.IsSequence())
    r_.error(obs, "plan2d obstacles: expected a list of obstacle names");
  else
    s_.obstacles = readCylinders(obs, "plan2d obstacles", false);
  if (p_["low_obstacles"]) {
    const YAML::Node low = p_["low_obstacles"];
    if (!low.IsSequence())
      r_.error(low, "plan2d low_obstacles: expected a list of obstacle names");
    else
      s_.low = readCylinders(low, "plan2d low_obstacles", true);
  }
  readBaseColumns();
  readFootprint();
  readGraspPoints();
  finish();
  makeGraspSet();
  // Clearances that make the grids sound: between neighbouring arm cells no point of a link
  // moves by more than twice `margin`; between neighbouring object cells no point of the
  // object by more than twice `object_margin`.
  s_.setArmSteps(s_.arm_steps);
  s_.object_margin = 0.5 * std::max(s_.spacing, 2 * M_PI / s_.rotations * s_.object_radius);
  readStartAndGoal();
  checkToolHeights();
  finish();
}

}  // namespace

PlanarScene loadPlanarScene(const SceneDocument& doc) {
  PlanarScene s;
  s.cell = loadSceneDocument(doc);
  SectionReader(doc, s).read();
  return s;
}

PlanarScene loadPlanarScene(const std::string& path) {
  return loadPlanarScene(readSceneDocument(path));
}

}  // namespace planner::plan2d
