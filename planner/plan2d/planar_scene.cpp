#include "planner/plan2d/planar_scene.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/error.hpp"

namespace planner::plan2d {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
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
    out += (a ? ", " : "") + arms[a].name + ": " + points[static_cast<std::size_t>(g.working[a].location)].name +
           " (elbow " + branch(elbowSign(g.working[a])) + ")";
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

}  // namespace planner::plan2d
