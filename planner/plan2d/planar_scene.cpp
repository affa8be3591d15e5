#include "planner/plan2d/planar_scene.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/error.hpp"
#include "planner/core/paths.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/detail/yaml_reader.hpp"

namespace planner::plan2d {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double yawOf(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

// Distance from a point to a rectangle (centre c, rotation angle, half extents h); 0 inside.
double pointRectDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double angle, const Eigen::Vector2d& h) {
  const Eigen::Vector2d d = Eigen::Rotation2Dd(-angle) * (p - c);
  const double dx = std::max(std::abs(d.x()) - h.x(), 0.0), dy = std::max(std::abs(d.y()) - h.y(), 0.0);
  return std::hypot(dx, dy);
}

}  // namespace

double pointSegmentDistance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

double segmentDistance2(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                        const Eigen::Vector2d& b1) {
  // Crossing segments are at distance 0; otherwise the nearest pair has an endpoint.
  const Eigen::Vector2d da = a1 - a0, db = b1 - b0;
  const double s1 = cross(da, b0 - a0), s2 = cross(da, b1 - a0);
  const double s3 = cross(db, a0 - b0), s4 = cross(db, a1 - b0);
  if (((s1 > 0 && s2 < 0) || (s1 < 0 && s2 > 0)) && ((s3 > 0 && s4 < 0) || (s3 < 0 && s4 > 0))) return 0.0;
  return std::min(std::min(pointSegmentDistance2(a0, b0, b1), pointSegmentDistance2(a1, b0, b1)),
                  std::min(pointSegmentDistance2(b0, a0, a1), pointSegmentDistance2(b1, a0, a1)));
}

// ---------------------------------------------------------------------------------------------
// PlanarArm

Eigen::Vector2d PlanarArm::elbow(double q1) const {
  const double a = base_angle + q1;
  return shoulder + l1 * Eigen::Vector2d(std::cos(a), std::sin(a));
}

Eigen::Vector2d PlanarArm::wrist(double q1, double q2) const {
  return wrist(elbow(q1), q1, q2);
}

Eigen::Vector2d PlanarArm::wrist(const Eigen::Vector2d& e, double q1, double q2) const {
  const double a = base_angle + q1 + elbow_angle + q2;
  return e + l2 * Eigen::Vector2d(std::cos(a), std::sin(a));
}

bool PlanarArm::elbowFor(const Eigen::Vector2d& p, int elbow_sign, Eigen::Vector2d& e) const {
  // The elbow is where the circles about the shoulder (radius l1) and the wrist (l2) meet; a
  // bend with sin > 0 puts it to the right of the shoulder-wrist line.
  const Eigen::Vector2d d = p - shoulder;
  const double r2 = d.squaredNorm();
  const double c = (r2 - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c > 1.0 || c < -1.0 || r2 <= 0) return false;
  const double dist = std::sqrt(r2);
  const Eigen::Vector2d u = d / dist;
  const double a = (l1 * l1 - l2 * l2 + r2) / (2 * dist);
  const double h = std::sqrt(std::max(0.0, l1 * l1 - a * a));
  e = shoulder + a * u - elbow_sign * h * Eigen::Vector2d(-u.y(), u.x());
  return true;
}

void PlanarArm::anglesFor(const Eigen::Vector2d& e, const Eigen::Vector2d& p, double& q1, double& q2) const {
  const Eigen::Vector2d e1 = e - shoulder, e2 = p - e;
  q1 = std::atan2(e1.y(), e1.x()) - base_angle;
  q2 = std::atan2(cross(e1, e2), e1.dot(e2)) - elbow_angle;
  // The 2-pi equivalents inside the limits, where there are any.
  for (int j = 0; j < 2; ++j) {
    double& q = j == 0 ? q1 : q2;
    while (q > upper[j] && q - 2 * M_PI >= lower[j] - 1e-12) q -= 2 * M_PI;
    while (q < lower[j] && q + 2 * M_PI <= upper[j] + 1e-12) q += 2 * M_PI;
    while (q > M_PI && q - 2 * M_PI >= lower[j]) q -= 2 * M_PI;
  }
}

bool PlanarArm::inverse(const Eigen::Vector2d& p, int elbow_sign, double& q1, double& q2,
                        Eigen::Vector2d* elbow_point) const {
  Eigen::Vector2d e;
  if (!elbowFor(p, elbow_sign, e)) return false;
  if (elbow_point) *elbow_point = e;
  anglesFor(e, p, q1, q2);
  return true;
}

bool PlanarArm::withinLimits(double q1, double q2) const {
  return q1 >= lower[0] && q1 <= upper[0] && q2 >= lower[1] && q2 <= upper[1];
}

bool PlanarArm::wristClear(const Eigen::Vector2d& e, const Eigen::Vector2d& w, double grow) const {
  if (wrist_radius <= 0) return true;
  const double r = r1 + wrist_radius + grow;
  return pointSegmentDistance2(w, shoulder, e) >= r * r;
}

double PlanarArm::displacement(double dq1, double dq2) const {
  return std::abs(dq1) * (l1 + l2) + std::abs(dq2) * l2;
}

// ---------------------------------------------------------------------------------------------
// PlanarScene

void PlanarScene::setArmSteps(int steps) {
  arm_steps = steps;
  margin = 0.5 * (2 * M_PI / steps) * std::max(arms[0].l1 + arms[0].l2, arms[1].l1 + arms[1].l2);
}

double PlanarScene::angleOf(int ir) const {
  return 2 * M_PI * ir / rotations;
}

Eigen::Vector2d PlanarScene::positionOf(int ix, int iy) const {
  return origin + spacing * Eigen::Vector2d(ix, iy);
}

Eigen::Isometry3d PlanarScene::objectPose(const Eigen::Vector3d& c) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(c.x(), c.y(), object_z);
  X.linear() = Eigen::AngleAxisd(c.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

Eigen::Isometry3d PlanarScene::objectPose(const ObjectCell& c) const {
  const Eigen::Vector2d p = positionOf(c.ix, c.iy);
  return objectPose(Eigen::Vector3d(p.x(), p.y(), angleOf(c.ir)));
}

Eigen::Vector2d PlanarScene::graspPosition(int point, const Eigen::Vector3d& c) const {
  return c.head<2>() + Eigen::Rotation2Dd(c.z()) * points[static_cast<std::size_t>(point)].p;
}

std::string PlanarScene::describe(const GraspAssignment& g) const {
  auto branch = [](int e) { return e > 0 ? "+" : "-"; };
  std::string out;
  for (int a = 0; a < 2; ++a)
    out += (a ? ", " : "") + arms[a].name + ": " + points[static_cast<std::size_t>(g.point[a])].name + " (elbow " +
           branch(g.elbow[a]) + ")";
  return out;
}

std::string PlanarScene::describe(const ObjectCell& c) const {
  const Eigen::Vector2d p = positionOf(c.ix, c.iy);
  char text[160];
  std::snprintf(text, sizeof text, "(x %.3f m, y %.3f m, theta %.2f deg) = node (%d, %d), rotation %d", p.x(), p.y(),
                angleOf(c.ir) * 180 / M_PI, c.ix, c.iy, c.ir);
  return text;
}

bool PlanarScene::objectFree(const Eigen::Vector3d& c, double grow) const {
  const Eigen::Rotation2Dd R(c.z());
  auto clear = [&](const Circle& o) {
    for (const auto& piece : object) {
      const Eigen::Vector2d centre = c.head<2>() + R * piece.centre;
      const double d = piece.disc ? (o.centre - centre).norm() - piece.radius
                                  : pointRectDistance(o.centre, centre, c.z() + piece.angle, piece.half);
      if (d < o.radius + grow) return false;
    }
    return true;
  };
  for (const auto& o : obstacles)
    if (!clear(o)) return false;
  for (const auto& o : object_only)
    if (!clear(o)) return false;
  for (const auto& o : low)
    if (!clear(o)) return false;
  return true;
}

bool PlanarScene::armFree(int arm, double q1, double q2, double grow) const {
  const PlanarArm& A = arms[static_cast<std::size_t>(arm)];
  if (!A.withinLimits(q1, q2)) return false;
  const Eigen::Vector2d E = A.elbow(q1);
  return linksFree(arm, E, A.wrist(E, q1, q2), grow);
}

bool PlanarScene::toolClear(const PlanarArm& A, const Eigen::Vector2d& W, double grow) const {
  if (A.wrist_radius <= 0) return true;
  for (const auto& b : object_only) {
    const double r = b.radius + A.wrist_radius + grow;
    if ((W - b.centre).squaredNorm() < r * r) return false;
  }
  return true;
}

bool PlanarScene::linksFree(int arm, const Eigen::Vector2d& E, const Eigen::Vector2d& W, double grow) const {
  const PlanarArm& A = arms[static_cast<std::size_t>(arm)];
  if (!A.wristClear(E, W, grow)) return false;
  if (!toolClear(A, W, grow)) return false;
  for (const auto& o : obstacles) {
    const double r1 = A.r1 + grow + o.radius, r2 = A.r2 + grow + o.radius;
    if (pointSegmentDistance2(o.centre, A.shoulder, E) < r1 * r1) return false;
    if (pointSegmentDistance2(o.centre, E, W) < r2 * r2) return false;
  }
  return true;
}

bool PlanarScene::linksApart(const Eigen::Vector2d& Ea, const Eigen::Vector2d& Wa, const Eigen::Vector2d& Eb,
                             const Eigen::Vector2d& Wb, double grow) const {
  const PlanarArm& A = arms[0];
  const PlanarArm& B = arms[1];
  const Eigen::Vector2d* a[2][2] = {{&A.shoulder, &Ea}, {&Ea, &Wa}};
  const Eigen::Vector2d* b[2][2] = {{&B.shoulder, &Eb}, {&Eb, &Wb}};
  const double ra[2] = {A.r1, A.r2}, rb[2] = {B.r1, B.r2};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double r = ra[i] + rb[j] + grow;
      if (segmentDistance2(*a[i][0], *a[i][1], *b[j][0], *b[j][1]) < r * r) return false;
    }
  return true;
}

bool PlanarScene::systemFree(const Eigen::Vector4d& q, double grow) const {
  if (!arms[0].withinLimits(q[0], q[1]) || !arms[1].withinLimits(q[2], q[3])) return false;
  const Eigen::Vector2d Ea = arms[0].elbow(q[0]), Wa = arms[0].wrist(Ea, q[0], q[1]);
  const Eigen::Vector2d Eb = arms[1].elbow(q[2]), Wb = arms[1].wrist(Eb, q[2], q[3]);
  return linksFree(0, Ea, Wa, grow) && linksFree(1, Eb, Wb, grow) && linksApart(Ea, Wa, Eb, Wb, grow);
}

std::array<Eigen::VectorXd, 2> PlanarScene::jointVectors(const Eigen::Vector4d& q, const std::array<double, 2>& wrist,
                                                         const std::array<double, 2>& quill) const {
  std::array<Eigen::VectorXd, 2> out;
  for (int a = 0; a < 2; ++a) {
    const PlanarArm& A = arms[static_cast<std::size_t>(a)];
    out[a] = Eigen::VectorXd::Zero(A.nq);
    out[a][A.q_shoulder] = q[2 * a];
    out[a][A.q_elbow] = q[2 * a + 1];
    if (A.q_wrist >= 0) out[a][A.q_wrist] = wrist[a];
    if (A.q_quill >= 0) out[a][A.q_quill] = quill[a];
  }
  return out;
}

Eigen::Vector4d PlanarScene::planarAngles(const std::array<Eigen::VectorXd, 2>& q) const {
  return Eigen::Vector4d(q[0][arms[0].q_shoulder], q[0][arms[0].q_elbow], q[1][arms[1].q_shoulder],
                         q[1][arms[1].q_elbow]);
}

// ---------------------------------------------------------------------------------------------
// Loading

namespace {

bool vertical(const Eigen::Vector3d& axis) {
  return std::abs(axis.z()) > 1.0 - 1e-9;
}

}  // namespace

PlanarScene loadPlanarScene(const std::string& path) {
  PlanarScene s;
  s.cell = loadScene(path);
  const Workcell& cell = *s.cell;
  yaml::Reader r(path, directoryOf(path));
  const YAML::Node root = yaml::loadFile(path, "scene");
  const YAML::Node p = root["plan2d"];
  auto finish = [&]() {
    if (r.problems.empty()) return;
    std::string text;
    for (const auto& d : r.problems) text += (text.empty() ? "" : "\n") + d.toString();
    throw Error(text);
  };
  if (!p) {
    r.error(root,
            "scene '" + cell.name + "': no plan2d: section (the 2D planner's grids and planar model; docs/formats.md)");
    finish();
  }
  if (!r.map(p, "plan2d",
             {"arms", "joints", "link_radius", "wrist_radius", "obstacles", "low_obstacles", "grasps", "workspace",
              "rotations", "arm_steps", "control_point", "rotation_weight"},
             {"link_radius", "obstacles", "grasps", "workspace"})) {
    finish();
  }

  // Arms: the two named ones (default: the scene's two arms).
  std::vector<std::string> arm_names;
  if (p["arms"]) {
    if (!p["arms"].IsSequence() || p["arms"].size() != 2)
      r.error(p["arms"], "plan2d arms: expected the names of two arms");
    else
      for (const auto& n : p["arms"])
        if (auto t = r.text(n, "plan2d arms")) arm_names.push_back(*t);
  } else if (cell.arms.size() == 2) {
    arm_names = {cell.arms[0].name, cell.arms[1].name};
  } else {
    r.error(p, "plan2d: the scene has " + std::to_string(cell.arms.size()) +
                   " arms; name the two that plan with 'arms: [A, B]'");
  }
  std::array<std::string, 2> joint_names{"", ""};
  if (p["joints"]) {
    if (!p["joints"].IsSequence() || p["joints"].size() != 2)
      r.error(p["joints"], "plan2d joints: expected the shoulder and elbow joint names");
    else
      for (int j = 0; j < 2; ++j)
        if (auto t = r.text(p["joints"][j], "plan2d joints")) joint_names[j] = *t;
  }
  std::array<double, 2> radius{0, 0};
  if (auto v = r.numbers(p["link_radius"], "plan2d link_radius", 2)) {
    if ((v->array() <= 0).any())
      r.error(p["link_radius"], "plan2d link_radius: both radii must be positive");
    else
      radius = {(*v)[0], (*v)[1]};
  }
  double wrist_radius = 0.0;
  if (p["wrist_radius"])
    if (auto v = r.number(p["wrist_radius"], "plan2d wrist_radius")) {
      if (*v < 0)
        r.error(p["wrist_radius"], "plan2d wrist_radius: must be >= 0, got " + yaml::formatNumber(*v));
      else
        wrist_radius = *v;
    }
  finish();

  for (int a = 0; a < 2; ++a) {
    const int ai = cell.findArm(arm_names[a]);
    if (ai < 0) {
      r.error(p["arms"] ? p["arms"][a] : p, "plan2d arms: no arm '" + arm_names[a] + "' in the scene");
      continue;
    }
    const WorkcellArm& wa = cell.arms[static_cast<std::size_t>(ai)];
    const KinematicModel& m = *wa.model;
    PlanarArm& A = s.arms[a];
    A.name = wa.name;
    A.arm = ai;
    A.nq = m.nq();
    A.r1 = radius[0];
    A.r2 = radius[1];
    A.wrist_radius = wrist_radius;
    const std::string what = "plan2d: arm '" + A.name + "' (" + wa.urdf_path + ")";
    // Classify the movable joints: shoulder and elbow (revolute about z), a wrist (revolute about
    // z) and a quill (prismatic along z); anything else is not a SCARA-type arm.
    std::vector<int> revolute;
    for (int qi = 0; qi < m.nq(); ++qi) {
      const Joint& j = m.jointOfQ(qi);
      const Eigen::Vector3d axis_W = wa.X_WB.linear() * (j.X_PJ.linear() * j.axis);
      if (j.type == JointType::Prismatic) {
        if (!vertical(axis_W) || A.q_quill >= 0) {
          r.error(p, what + ": joint '" + j.name + "' is a prismatic joint that does not move the tool vertically");
          continue;
        }
        A.q_quill = qi;
      } else {
        if (axis_W.z() < 1.0 - 1e-9) {
          r.error(p, what + ": joint '" + j.name + "' does not turn about the vertical +z axis; not a planar arm");
          continue;
        }
        revolute.push_back(qi);
      }
    }
    if (!joint_names[0].empty()) {
      for (int j = 0; j < 2; ++j) {
        const auto ji = m.findJoint(joint_names[j]);
        if (!ji || m.joint(*ji).q_index < 0) {
          r.error(p["joints"][j], what + ": no movable joint '" + joint_names[j] + "'");
          continue;
        }
        (j == 0 ? A.q_shoulder : A.q_elbow) = m.joint(*ji).q_index;
      }
    } else if (revolute.size() >= 2) {
      A.q_shoulder = revolute[0];
      A.q_elbow = revolute[1];
    }
    if (A.q_shoulder < 0 || A.q_elbow < 0) {
      r.error(p, what + ": needs a shoulder and an elbow joint turning about +z");
      continue;
    }
    for (int qi : revolute)
      if (qi != A.q_shoulder && qi != A.q_elbow) {
        if (A.q_wrist >= 0) {
          r.error(p, what + ": more than one revolute joint besides the shoulder and elbow; not a SCARA-type arm");
          break;
        }
        A.q_wrist = qi;
      }
    const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
    A.lower = {std::max(lo[A.q_shoulder], -2 * M_PI), std::max(lo[A.q_elbow], -2 * M_PI)};
    A.upper = {std::min(hi[A.q_shoulder], 2 * M_PI), std::min(hi[A.q_elbow], 2 * M_PI)};
    // Lengths and zero angles from forward kinematics at q = 0.
    KinematicData data(m);
    forwardKinematics(m, data, Eigen::VectorXd::Zero(m.nq()), wa.X_WB);
    const Joint& js = m.jointOfQ(A.q_shoulder);
    const Joint& je = m.jointOfQ(A.q_elbow);
    int joint_s = -1, joint_e = -1;
    for (int ji = 0; ji < m.numJoints(); ++ji) {
      if (m.joint(ji).name == js.name) joint_s = ji;
      if (m.joint(ji).name == je.name) joint_e = ji;
    }
    const Eigen::Vector2d S = data.origin_W[joint_s].head<2>(), E = data.origin_W[joint_e].head<2>();
    const Eigen::Isometry3d& X_WT = data.X_WL[static_cast<std::size_t>(wa.end_effector_link)];
    const Eigen::Vector2d T = X_WT.translation().head<2>();
    A.shoulder = S;
    A.l1 = (E - S).norm();
    A.l2 = (T - E).norm();
    if (A.l1 < 1e-6 || A.l2 < 1e-6) {
      r.error(p, what + ": the shoulder, elbow and tool axes must be apart in the plane (link lengths " +
                     yaml::formatNumber(A.l1) + ", " + yaml::formatNumber(A.l2) + " m)");
      continue;
    }
    A.base_angle = std::atan2((E - S).y(), (E - S).x());
    A.elbow_angle = std::atan2((T - E).y(), (T - E).x()) - A.base_angle;
    if (!vertical(X_WT.linear().col(2))) r.error(p, what + ": the tool frame's z axis is not vertical");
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
  finish();

  // Grid sizes.
  auto count = [&](const char* key, int fallback, int low, int high) {
    if (!p[key]) return fallback;
    auto v = r.number(p[key], std::string("plan2d ") + key);
    if (!v) return fallback;
    if (*v != std::floor(*v) || *v < low || *v > high) {
      r.error(p[key], std::string("plan2d ") + key + ": expected a whole number within " + std::to_string(low) +
                          " .. " + std::to_string(high) + ", got " + yaml::formatNumber(*v));
      return fallback;
    }
    return static_cast<int>(*v);
  };
  s.rotations = count("rotations", 128, 4, 4096);
  s.arm_steps = count("arm_steps", 128, 8, 256);
  if (p["rotation_weight"])
    if (auto v = r.number(p["rotation_weight"], "plan2d rotation_weight")) {
      if (*v < 0)
        r.error(p["rotation_weight"], "plan2d rotation_weight: must be >= 0, got " + yaml::formatNumber(*v));
      else
        s.rotation_weight = *v;
    }
  if (p["control_point"])
    if (auto v = r.numbers(p["control_point"], "plan2d control_point", 2)) s.control_point = *v;
  const YAML::Node ws = p["workspace"];
  if (r.map(ws, "plan2d workspace", {"origin", "spacing", "cells"}, {"origin", "spacing", "cells"})) {
    if (auto v = r.numbers(ws["origin"], "plan2d workspace origin", 2)) s.origin = *v;
    if (auto v = r.positive(ws["spacing"], "plan2d workspace spacing")) s.spacing = *v;
    if (auto v = r.numbers(ws["cells"], "plan2d workspace cells", 2)) {
      if ((*v)[0] < 8 || (*v)[1] < 8 || (*v)[0] > 4096 || (*v)[1] > 4096 || (*v)[0] != std::floor((*v)[0]) ||
          (*v)[1] != std::floor((*v)[1]))
        r.error(ws["cells"], "plan2d workspace cells: expected two whole numbers within 8 .. 4096");
      else {
        s.nx = static_cast<int>((*v)[0]);
        s.ny = static_cast<int>((*v)[1]);
      }
    }
  }

  // Obstacles: vertical cylinders.
  const YAML::Node obs = p["obstacles"];
  if (!obs.IsSequence()) {
    r.error(obs, "plan2d obstacles: expected a list of obstacle names");
  } else {
    for (const auto& n : obs) {
      auto name = r.text(n, "plan2d obstacles");
      if (!name) continue;
      const int oi = cell.findObstacle(*name);
      if (oi < 0) {
        r.error(n, "plan2d obstacles: no obstacle '" + *name + "' in the scene");
        continue;
      }
      const Obstacle& o = cell.obstacles[static_cast<std::size_t>(oi)];
      for (const auto& shape : o.shapes) {
        const Eigen::Isometry3d X = o.X_WO * shape.X_BS;
        if (shape.shape.type != ShapeType::Cylinder || !vertical(X.linear().col(2))) {
          r.error(n, "plan2d obstacles: obstacle '" + *name + "' has a " + toString(shape.shape.type) +
                         " that is not a vertical cylinder (the planar model takes cylinders of unbounded height)");
          continue;
        }
        s.obstacles.push_back({X.translation().head<2>(), shape.shape.radius});
      }
      s.obstacle_names.push_back(*name);
    }
  }
  // Low obstacles: vertical cylinders below the tools, in the object's way only.
  double lowest_top = -1e300;
  std::string lowest_name;
  if (p["low_obstacles"]) {
    const YAML::Node low = p["low_obstacles"];
    if (!low.IsSequence()) r.error(low, "plan2d low_obstacles: expected a list of obstacle names");
    for (std::size_t i = 0; low.IsSequence() && i < low.size(); ++i) {
      auto name = r.text(low[i], "plan2d low_obstacles");
      if (!name) continue;
      const int oi = cell.findObstacle(*name);
      if (oi < 0) {
        r.error(low[i], "plan2d low_obstacles: no obstacle '" + *name + "' in the scene");
        continue;
      }
      const Obstacle& o = cell.obstacles[static_cast<std::size_t>(oi)];
      for (const auto& shape : o.shapes) {
        const Eigen::Isometry3d X = o.X_WO * shape.X_BS;
        if (shape.shape.type != ShapeType::Cylinder || !vertical(X.linear().col(2))) {
          r.error(low[i], "plan2d low_obstacles: obstacle '" + *name + "' has a " + toString(shape.shape.type) +
                              " that is not a vertical cylinder");
          continue;
        }
        s.low.push_back({X.translation().head<2>(), shape.shape.radius});
        const double top = X.translation().z() + shape.shape.length / 2;
        if (top > lowest_top) {
          lowest_top = top;
          lowest_name = *name;
        }
      }
    }
  }
  // The arms' base columns are in the object's way (the links pass above them).
  for (const auto& A : s.arms) {
    const WorkcellArm& wa = cell.arms[static_cast<std::size_t>(A.arm)];
    const Link& root_link = wa.model->link(0);
    for (const auto& shape : root_link.collisions) {
      const Eigen::Isometry3d X = wa.X_WB * shape.X_BS;
      if (shape.shape.type == ShapeType::Cylinder && vertical(X.linear().col(2)))
        s.object_only.push_back({X.translation().head<2>(), shape.shape.radius});
    }
  }

  // Object footprint: boxes and cylinders standing upright in the object frame.
  for (const auto& shape : cell.object.shapes) {
    ObjectPiece piece;
    piece.centre = shape.X_BS.translation().head<2>();
    const bool upright = vertical(shape.X_BS.linear().col(2));
    if (shape.shape.type == ShapeType::Box && upright) {
      piece.angle = yawOf(shape.X_BS.linear());
      piece.half = shape.shape.size.head<2>() / 2;
      s.object_radius = std::max(s.object_radius, piece.centre.norm() + piece.half.norm());
    } else if ((shape.shape.type == ShapeType::Cylinder && upright) || shape.shape.type == ShapeType::Sphere) {
      piece.disc = true;
      piece.radius = shape.shape.radius;
      s.object_radius = std::max(s.object_radius, piece.centre.norm() + piece.radius);
    } else {
      r.error(p, "plan2d: object '" + cell.object.name + "' has a " + toString(shape.shape.type) +
                     " that is not an upright box or cylinder; its footprint is not known");
      continue;
    }
    s.object.push_back(piece);
  }

  // Grasp points and the grasp set: an ordered pair of distinct points x an elbow branch per arm.
  const YAML::Node gs = p["grasps"];
  if (!gs.IsSequence() || gs.size() < 1 || gs.size() > 5) {
    r.error(gs, "plan2d grasps: expected a list of 1 to 5 grasp location names of the object");
  } else {
    for (const auto& n : gs) {
      auto name = r.text(n, "plan2d grasps");
      if (!name) continue;
      const int gi = cell.object.findGrasp(*name);
      if (gi < 0) {
        std::vector<std::string> names;
        for (const auto& g : cell.object.grasps) names.push_back(g.name);
        r.error(n, "plan2d grasps: object '" + cell.object.name + "' has no grasp location '" + *name +
                       "' (it has: " + yaml::join(names) + ")");
        continue;
      }
      const Eigen::Isometry3d& X_OG = cell.object.grasps[static_cast<std::size_t>(gi)].X_OG;
      if (!vertical(X_OG.linear().col(2)) || X_OG.linear()(2, 2) < 0) {
        r.error(n, "plan2d grasps: grasp '" + *name +
                       "' must keep the tool frame upright (rpy [0, 0, yaw]): the arm's tool turns only about z");
        continue;
      }
      s.points.push_back({*name, gi, X_OG.translation().head<2>(), yawOf(X_OG.linear()), X_OG.translation().z()});
    }
  }
  finish();
  for (int i = 0; i < static_cast<int>(s.points.size()); ++i)
    for (int j = 0; j < static_cast<int>(s.points.size()); ++j) {
      if (s.points.size() > 1 && i == j) continue;
      for (int ea : {1, -1})
        for (int eb : {1, -1}) s.grasps.push_back({{i, j}, {ea, eb}});
    }

  // Clearances that make the grids sound: between neighbouring arm cells no point of a link
  // moves by more than twice `margin`; between neighbouring object cells no point of the object
  // by more than twice `object_margin`.
  s.setArmSteps(s.arm_steps);
  s.object_margin = 0.5 * std::max(s.spacing, 2 * M_PI / s.rotations * s.object_radius);

  // Initial and goal states: object on a grid node, upright; arms free (not holding it).
  auto onGrid = [&](const TaskState& st, const char* which, ObjectCell& out) {
    const Eigen::Isometry3d& X = st.config.object;
    const std::string w = std::string(which) + " object";
    if (!vertical(X.linear().col(2)) || X.linear()(2, 2) < 0) {
      r.error(root[which], w + ": the 2D planner moves the object upright; its pose must be a rotation about z only");
      return;
    }
    const Eigen::Vector2d g = (X.translation().head<2>() - s.origin) / s.spacing;
    const double th = yawOf(X.linear()) / (2 * M_PI) * s.rotations;
    const long ix = std::lround(g.x()), iy = std::lround(g.y()), ir = std::lround(th);
    if (std::abs(g.x() - ix) > 1e-6 || std::abs(g.y() - iy) > 1e-6 || std::abs(th - ir) > 1e-6) {
      const Eigen::Vector2d n = s.positionOf(static_cast<int>(ix), static_cast<int>(iy));
      char text[240];
      std::snprintf(text, sizeof text,
                    "%s: (%.6g, %.6g, %.6g deg) is not on the planning grid; the nearest grid configuration is "
                    "(%.6g, %.6g, %.6g deg)",
                    w.c_str(), X.translation().x(), X.translation().y(), yawOf(X.linear()) * 180 / M_PI, n.x(), n.y(),
                    360.0 * ir / s.rotations);
      r.error(root[which]["object"], text);
      return;
    }
    if (ix < 0 || iy < 0 || ix >= s.nx || iy >= s.ny) {
      r.error(root[which]["object"], w + ": outside the workspace grid");
      return;
    }
    out = {static_cast<int>(ix), static_cast<int>(iy),
           static_cast<int>(((ir % s.rotations) + s.rotations) % s.rotations)};
    if (!st.grasps.empty())
      r.error(root[which], std::string(which) + ": the 2D planner starts and ends with the arms free (no grasps:)");
  };
  onGrid(cell.initial, "initial", s.initial_object);
  onGrid(cell.goal, "goal", s.goal_object);
  if (std::abs(cell.initial.config.object.translation().z() - cell.goal.config.object.translation().z()) > 1e-9)
    r.error(root["goal"]["object"], "goal object: must be at the initial height (the object slides on its support)");
  s.object_z = cell.initial.config.object.translation().z();
  for (int a = 0; a < 2; ++a) {
    s.initial_arms[a] = cell.initial.config.arms[static_cast<std::size_t>(s.arms[a].arm)];
    s.goal_arms[a] = cell.goal.config.arms[static_cast<std::size_t>(s.arms[a].arm)];
  }
  // Low obstacles must stay below the tools where they hold the object (the quills' lowest).
  for (const auto& gp : s.points)
    if (lowest_top > s.object_z + gp.z)
      r.error(p["low_obstacles"], "plan2d low_obstacles: '" + lowest_name + "' reaches " +
                                      yaml::formatNumber(lowest_top) + " m, above the tool at grasp '" + gp.name +
                                      "' (" + yaml::formatNumber(s.object_z + gp.z) +
                                      " m): the arms would not pass above it");
  // Every grasp point must be within the quill's stroke.
  for (const auto& gp : s.points)
    for (const auto& A : s.arms) {
      if (A.q_quill < 0) continue;
      const WorkcellArm& wa = cell.arms[static_cast<std::size_t>(A.arm)];
      const double q = (s.object_z + gp.z - A.tool_z0) / A.quill_rate;
      const Eigen::VectorXd lo = wa.model->lowerLimits(), hi = wa.model->upperLimits();
      if (q < lo[A.q_quill] - 1e-9 || q > hi[A.q_quill] + 1e-9)
        r.error(gs, "plan2d grasps: arm '" + A.name + "' cannot reach grasp '" + gp.name + "' at height " +
                        yaml::formatNumber(s.object_z + gp.z) + " m (quill " + yaml::formatNumber(q) +
                        " outside its stroke)");
    }
  finish();
  return s;
}

}  // namespace planner::plan2d
