#include "anim/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "planner/core/error.hpp"

namespace taskanim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) {
  return deg * kPi / 180.0;
}

Eigen::Vector3d direction(double azimuth_deg, double elevation_deg) {
  const double az = rad(azimuth_deg), el = rad(elevation_deg);
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

// Camera axes (right, up, back) for looking along `forward` with world up z (or y when looking
// straight down or up).
void basis(const Eigen::Vector3d& forward, const Eigen::Vector3d& up_hint, Eigen::Vector3d& right,
           Eigen::Vector3d& up) {
  Eigen::Vector3d hint = up_hint;
  if (forward.cross(hint).norm() < 1e-9) hint = Eigen::Vector3d::UnitY();
  right = forward.cross(hint).normalized();
  up = right.cross(forward);
}

void setClipPlanes(Camera& c, const Eigen::AlignedBox3d& bounds) {
  const double radius = 0.5 * bounds.diagonal().norm();
  const double dist = (c.eye - bounds.center()).norm();
  // The ground plane reaches a few radii beyond the bounds; keep it inside the far plane.
  c.near_clip = std::max(0.01, dist - 2.0 * radius) * 0.5;
  c.far_clip = dist + 6.0 * radius + 1.0;
}

void checkBounds(const Eigen::AlignedBox3d& bounds) {
  if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite())
    planner::fail("camera framing: the scene has no finite bounds (nothing to show)");
}

}  // namespace

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d f = forward();
  Eigen::Vector3d r, u;
  basis(f, up, r, u);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = r.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -r.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = f.dot(eye);
  return V;
}

Eigen::Matrix4d Camera::projectionMatrix(double aspect) const {
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  const double n = near_clip, f = far_clip;
  if (projection == Projection::Perspective) {
    const double t = 1.0 / std::tan(rad(fov_deg) / 2.0);
    P(0, 0) = t / aspect;
    P(1, 1) = t;
    P(2, 2) = (f + n) / (n - f);
    P(2, 3) = 2.0 * f * n / (n - f);
    P(3, 2) = -1.0;
  } else {
    const double h = ortho_height / 2.0, w = h * aspect;
    P(0, 0) = 1.0 / w;
    P(1, 1) = 1.0 / h;
    P(2, 2) = -2.0 / (f - n);
    P(2, 3) = -(f + n) / (f - n);
    P(3, 3) = 1.0;
  }
  return P;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& p_W, int width, int height) const {
  const Eigen::Vector4d c = view() * p_W.homogeneous();
  const Eigen::Vector4d clip = projectionMatrix(double(width) / height) * c;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1.0) * 0.5 * width, (1.0 - ndc.y()) * 0.5 * height, -c.z()};
}

Camera Camera::lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_deg) {
  if ((eye - target).norm() < 1e-9) planner::fail("camera: eye and target are the same point");
  if (!(fov_deg > 1.0 && fov_deg < 170.0)) planner::fail("camera: field of view ", fov_deg, " deg is not in (1, 170)");
  Camera c;
  c.eye = eye;
  c.target = target;
  c.fov_deg = fov_deg;
  const double d = (eye - target).norm();
  c.near_clip = std::max(0.01, d * 0.02);
  c.far_clip = d * 20.0 + 10.0;
  return c;
}

double framingDistance(const Eigen::AlignedBox3d& bounds, double azimuth_deg, double elevation_deg, double aspect,
                       double fov_deg, double margin) {
  checkBounds(bounds);
  const Eigen::Vector3d back = direction(azimuth_deg, elevation_deg);
  Eigen::Vector3d r, u;
  basis(-back, Eigen::Vector3d::UnitZ(), r, u);
  const double ty = std::tan(rad(fov_deg) / 2.0) / margin, tx = ty * aspect;
  const Eigen::Vector3d centre = bounds.center();
  double d = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = bounds.corner(Eigen::AlignedBox3d::CornerType(i)) - centre;
    // With the eye at centre + d * back, the corner is at depth d - p.back and must satisfy
    // |p.r| <= tx * depth and |p.u| <= ty * depth.
    const double along = p.dot(back);
    d = std::max({d, along + std::abs(p.dot(r)) / tx, along + std::abs(p.dot(u)) / ty});
  }
  return std::max(d, 1e-3);
}

Camera Camera::framing(const Eigen::AlignedBox3d& bounds, double azimuth_deg, double elevation_deg, double aspect,
                       double fov_deg, double margin) {
  if (!(elevation_deg > -89.9 && elevation_deg < 89.9))
    planner::fail("camera: elevation ", elevation_deg, " deg is not in (-90, 90); use the top view to look down");
  const double d = framingDistance(bounds, azimuth_deg, elevation_deg, aspect, fov_deg, margin);
  Camera c = lookAt(bounds.center() + d * direction(azimuth_deg, elevation_deg), bounds.center(), fov_deg);
  setClipPlanes(c, bounds);
  return c;
}

Camera Camera::topView(const Eigen::AlignedBox3d& bounds, double aspect, double margin) {
  checkBounds(bounds);
  Camera c;
  c.projection = Projection::Orthographic;
  const Eigen::Vector3d centre = bounds.center();
  const double height = std::max(bounds.sizes().y(), bounds.sizes().x() / aspect) * margin;
  c.ortho_height = std::max(height, 1e-3);
  c.target = centre;
  c.eye = centre + Eigen::Vector3d(0, 0, bounds.sizes().z() + 1.0);
  c.up = Eigen::Vector3d::UnitY();
  c.near_clip = 0.01;
  c.far_clip = bounds.sizes().z() * 2.0 + 2.0;
  return c;
}

Camera Camera::orbit(const Eigen::AlignedBox3d& bounds, double fraction, double azimuth_deg, double elevation_deg,
                     double aspect, double fov_deg, double margin) {
  double d = 0.0;
  for (int k = 0; k < 72; ++k)
    d = std::max(d, framingDistance(bounds, azimuth_deg + 5.0 * k, elevation_deg, aspect, fov_deg, margin));
  // Between the sampled azimuths the needed distance can rise a little; 2% covers 5-degree steps.
  d *= 1.02;
  const double az = azimuth_deg + 360.0 * fraction;
  Camera c = lookAt(bounds.center() + d * direction(az, elevation_deg), bounds.center(), fov_deg);
  setClipPlanes(c, bounds);
  return c;
}

CameraSpec CameraSpec::parse(const std::string& text) {
  CameraSpec c;
  if (text == "iso") return c;
  if (text == "front") {
    c.azimuth = 0;
    c.elevation = 12;
  } else if (text == "side") {
    c.azimuth = 90;
    c.elevation = 12;
  } else if (text == "back") {
    c.azimuth = 180;
    c.elevation = 20;
  } else if (text == "top") {
    c.top = true;
  } else {
    const auto comma = text.find(',');
    char* end = nullptr;
    const double az = comma == std::string::npos ? 0 : std::strtod(text.c_str(), &end);
    const bool az_ok = comma != std::string::npos && end == text.c_str() + comma;
    const std::string rest = comma == std::string::npos ? "" : text.substr(comma + 1);
    const double el = rest.empty() ? 0 : std::strtod(rest.c_str(), &end);
    const bool el_ok = !rest.empty() && end == rest.c_str() + rest.size();
    if (!az_ok || !el_ok || !std::isfinite(az) || !std::isfinite(el))
      planner::fail("camera '", text, "': expected iso, front, side, back, top or AZIMUTH,ELEVATION in degrees");
    if (!(el > -89.0 && el < 89.0)) planner::fail("camera '", text, "': elevation ", el, " is not within (-89, 89)");
    c.azimuth = az;
    c.elevation = el;
  }
  return c;
}

Camera CameraSpec::resolve(const Eigen::AlignedBox3d& bounds, double aspect) const {
  if (eye && target) {
    Camera c = Camera::lookAt(*eye, *target, fov);
    return c;
  }
  if (top) return Camera::topView(bounds, aspect);
  return Camera::framing(bounds, azimuth, elevation, aspect, fov);
}

Camera CameraSpec::orbit(const Eigen::AlignedBox3d& bounds, double aspect, double fraction) const {
  if (top) planner::fail("camera: an orbit needs a perspective camera, not the top view");
  if (eye && target) {
    const Eigen::Vector3d d = *eye - *target;
    const double horizontal = std::hypot(d.x(), d.y());
    const double az = std::atan2(d.y(), d.x()) + 2.0 * kPi * fraction;
    const Eigen::Vector3d e = *target + Eigen::Vector3d(horizontal * std::cos(az), horizontal * std::sin(az), d.z());
    return Camera::lookAt(e, *target, fov);
  }
  return Camera::orbit(bounds, fraction, azimuth, elevation, aspect, fov);
}

}  // namespace taskanim::render
