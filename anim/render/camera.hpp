#pragma once
// Cameras: look-at perspective, orthographic top view, automatic framing of a scene's bounds and
// orbits around it. World is z-up; image x grows right and y grows down.

#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace taskanim::render {

struct Camera {
  enum class Projection { Perspective, Orthographic };
  Projection projection = Projection::Perspective;
  Eigen::Vector3d eye{3.0, -3.0, 2.0};
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_deg = 35.0;      ///< vertical field of view (perspective)
  double ortho_height = 2.0;  ///< height of the view in metres (orthographic)
  double near_clip = 0.05;
  double far_clip = 100.0;

  /// World to camera (OpenGL convention: the camera looks down its -z).
  Eigen::Matrix4d view() const;
  /// Camera to clip space for an image of this width / height.
  Eigen::Matrix4d projectionMatrix(double aspect) const;
  /// Pixel coordinates (x right, y down, pixel centres at +0.5) of a world point, and its depth
  /// along the view direction.
  Eigen::Vector3d project(const Eigen::Vector3d& p_W, int width, int height) const;
  Eigen::Vector3d forward() const { return (target - eye).normalized(); }

  /// A perspective camera at `eye` looking at `target`.
  static Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_deg = 35.0);
  /// A perspective camera looking at the centre of `bounds` from the direction given by
  /// azimuth (about +z from +x) and elevation (above the horizontal), at the smallest distance
  /// that shows every corner of the bounds with `margin` (1.1 = 10% border).
  static Camera framing(const Eigen::AlignedBox3d& bounds, double azimuth_deg, double elevation_deg, double aspect,
                        double fov_deg = 35.0, double margin = 1.08);
  /// An orthographic view straight down (+x right, +y up in the image) showing all of `bounds`.
  static Camera topView(const Eigen::AlignedBox3d& bounds, double aspect, double margin = 1.05);
  /// A camera on an orbit around `bounds`: `fraction` in [0, 1) of a full turn from
  /// `azimuth_deg`, at one distance that frames the bounds from every azimuth (no zooming).
  static Camera orbit(const Eigen::AlignedBox3d& bounds, double fraction, double azimuth_deg, double elevation_deg,
                      double aspect, double fov_deg = 35.0, double margin = 1.05);
};

/// What a user asks for (CLI, scene `view:`): a direction and field of view, framed on the
/// scene automatically; or an explicit eye and target; or the top view.
struct CameraSpec {
  bool top = false;
  double azimuth = 30.0;    ///< degrees about +z from +x
  double elevation = 28.0;  ///< degrees above the horizontal
  double fov = 35.0;        ///< vertical, degrees
  std::optional<Eigen::Vector3d> eye, target;

  /// Parses a preset name or "AZ,EL": iso (30, 28), front (0, 12), side (90, 12), back (180, 20),
  /// top. Throws planner::Error naming the text.
  static CameraSpec parse(const std::string& text);
  /// The camera for a scene with these bounds and this image aspect.
  Camera resolve(const Eigen::AlignedBox3d& bounds, double aspect) const;
  /// The camera `fraction` of a turn around the scene (about the target, or the bounds' centre),
  /// starting where resolve() would put it. Throws planner::Error for the top view.
  Camera orbit(const Eigen::AlignedBox3d& bounds, double aspect, double fraction) const;
};

/// Distance at which a camera looking from direction (azimuth, elevation) at the centre of
/// `bounds` just shows every corner (times `margin`).
double framingDistance(const Eigen::AlignedBox3d& bounds, double azimuth_deg, double elevation_deg, double aspect,
                       double fov_deg, double margin);

}  // namespace taskanim::render
