#include "planner/grasp/grasp_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace planner::grasp {

namespace {

std::string numbered(const char* format, int a, int b) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

double turnOf(const Eigen::Vector3d& thumb, const Eigen::Vector3d& up) {
  return std::acos(std::clamp(thumb.dot(up), -1.0, 1.0));
}

// Offsets along an extent of `length` at `spacing`, centred, keeping `margin` from each end: 0
// alone when there is no room for two.
std::vector<double> offsets(double length, double spacing, double margin) {
  const int each_side = std::max(0, static_cast<int>(std::floor((0.5 * length - margin) / spacing + 1e-9)));
  std::vector<double> out;
  for (int k = -each_side; k <= each_side; ++k) out.push_back(k * spacing);
  return out;
}

// Round cylinder `index` (frame X, radius r, length L along its z): the power hand with its palm
// against the side, the fingers wrapping it, the thumb along the axis either way.
void cylinderPower(const Shape& c, const Eigen::Isometry3d& X, int index, const HandLayout& layout,
                   const Eigen::Vector3d& up, const CandidateOptions& o, std::vector<GraspCandidate>& out) {
  if (2 * c.radius > o.power_width) return;
  const Eigen::Vector3d axis = X.linear().col(2), e1 = X.linear().col(0), e2 = X.linear().col(1);
  const std::vector<double> heights = offsets(c.length, o.spacing, 0.035);
  for (std::size_t h = 0; h < heights.size(); ++h)
    for (int a = 0; a < o.angles; ++a) {
      const double theta = 2 * M_PI * a / o.angles;
      const Eigen::Vector3d radial = std::cos(theta) * e1 + std::sin(theta) * e2;
      const Eigen::Vector3d at = X.translation() + heights[h] * axis + (c.radius + o.standoff) * radial;
      for (const int sign : {1, -1}) {
        const Eigen::Vector3d thumb = sign * axis;
        out.push_back({"cylinder" + std::to_string(index) + numbered("_h%d_a%02d", static_cast<int>(h), a) +
                           (sign > 0 ? "_up" : "_down"),
                       "power", palmPose(layout, at, -radial, thumb), turnOf(thumb, up)});
      }
    }
}

// Round cylinder `index` from its top end (each end whose outward axis is within 60 deg of up):
// the palm over the end face, the fingers reaching down round the rim, turned every 30 deg.
void cylinderTop(const Shape& c, const Eigen::Isometry3d& X, int index, const HandLayout& layout, const Eigen::Vector3d& up,
                 const CandidateOptions& o, std::vector<GraspCandidate>& out) {
  if (2 * c.radius > o.power_width) return;
  for (const int end : {1, -1}) {
    const Eigen::Vector3d axis = end * X.linear().col(2);
    if (axis.dot(up) < 0.5) continue;
    const Eigen::Vector3d e1 = X.linear().col(0), e2 = end * X.linear().col(1);
    const Eigen::Vector3d at = X.translation() + (0.5 * c.length + o.standoff) * axis;
    for (int a = 0; a < o.angles; ++a) {
      const double theta = 2 * M_PI * a / o.angles;
      const Eigen::Vector3d thumb = std::cos(theta) * e1 + std::sin(theta) * e2;
      out.push_back({"cylinder" + std::to_string(index) + numbered("_top_a%02d", a, 0), "power",
                     palmPose(layout, at, -axis, thumb), turnOf(thumb, up)});
    }
  }
}

// The way the fingers point in the palm frame: across the palm from the thumb's side (the palm's
// z cross its thumb, turned towards the pinch point, which lies out along the fingers).
Eigen::Vector3d fingerDirection(const HandLayout& layout) {
  const Eigen::Vector3d f = Eigen::Vector3d::UnitZ().cross(layout.thumb).normalized();
  return layout.pinch.dot(f) >= 0 ? f : Eigen::Vector3d(-f);
}

// How far above an upright face's middle a flat palm lies (along the face's up): as low as keeps
// the fingertips `flat_reach` out along the fingers 1 cm above the face's lower edge, and
// 3 cm below its upper edge at most; `fingers_up` the fingers' upward slope (negative: down).
double flatPalmHeight(double face_height, double fingers_up, const CandidateOptions& o) {
  const double half = 0.5 * face_height;
  const double low = -half + 0.01 - o.flat_reach * fingers_up;
  return std::clamp(std::max(0.0, low), std::min(0.0, -half + 0.03), std::max(0.0, half - 0.03));
}

// Box `index` (frame X, edges size): the power hand on each face whose width across the fingers
// they can wrap and whose depth they can hold, the thumb along either in-face axis where the box
// is long enough for the hand to hold along it; the flat palm on each upright face, the thumb
// up and turned by each of the palm rolls about the face's normal.
void boxGrasps(const Shape& b, const Eigen::Isometry3d& X, int index, const HandLayout& layout, const Eigen::Vector3d& up,
               const CandidateOptions& o, std::vector<GraspCandidate>& out) {
  static const char* kFace[] = {"px", "nx", "py", "ny", "pz", "nz"};
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    const Eigen::Vector3d n = (f % 2 == 0 ? 1.0 : -1.0) * X.linear().col(axis);
    const Eigen::Vector3d face = X.translation() + (0.5 * b.size[axis] + o.standoff) * n;
    const std::string name = "box" + std::to_string(index) + "_" + kFace[f];
    for (int t = 0; t < 3; ++t) {
      if (t == axis) continue;
      const int fingers = 3 - axis - t;
      const Eigen::Vector3d along = X.linear().col(t);
      if (b.size[fingers] > o.power_width || b.size[axis] > o.power_depth || b.size[t] < o.power_length) continue;
      const std::vector<double> at = offsets(b.size[t], o.spacing, 0.035);
      for (std::size_t k = 0; k < at.size(); ++k)
        for (const int sign : {1, -1}) {
          const Eigen::Vector3d thumb = sign * along;
          out.push_back({name + numbered("_t%d_%d", t, static_cast<int>(k)) + (sign > 0 ? "p" : "n"), "power",
                         palmPose(layout, face + at[k] * along, -n, thumb), turnOf(thumb, up)});
        }
    }
    if (std::abs(n.dot(up)) > 0.1) continue;  // the flat palm only on upright faces
    const int vertical = std::abs(X.linear().col((axis + 1) % 3).dot(up)) > std::abs(X.linear().col((axis + 2) % 3).dot(up))
                             ? (axis + 1) % 3
                             : (axis + 2) % 3;
    const int across = 3 - axis - vertical;
    const Eigen::Vector3d thumb_up = (X.linear().col(vertical).dot(up) >= 0 ? 1.0 : -1.0) * X.linear().col(vertical);
    const std::vector<double> at = offsets(b.size[across], 1.5 * o.spacing, 0.05);
    for (std::size_t r = 0; r < o.palm_rolls.size(); ++r) {
      // The thumb turned about the face's normal from straight up; only the turns that leave the
      // fingers level or pointing down (a hand's fingers up a box's side hold nothing).
      const Eigen::Vector3d thumb = Eigen::AngleAxisd(o.palm_rolls[r], n) * thumb_up;
      const Eigen::Isometry3d X_centre = palmPose(layout, Eigen::Vector3d::Zero(), -n, thumb);
      const double fingers_up = (X_centre.linear() * fingerDirection(layout)).dot(up);
      if (fingers_up > 0.05) continue;
      const Eigen::Vector3d height = flatPalmHeight(b.size[vertical], fingers_up, o) * thumb_up;
      for (std::size_t k = 0; k < at.size(); ++k)
        out.push_back({name + "_flat" + std::to_string(k) + (r == 0 ? "" : numbered("_r%d", static_cast<int>(r), 0)),
                       "flat-palm", palmPose(layout, face + height + at[k] * X.linear().col(across), -n, thumb),
                       turnOf(thumb, up)});
    }
  }
}

}  // namespace

Eigen::Isometry3d palmPose(const HandLayout& layout, const Eigen::Vector3d& at, const Eigen::Vector3d& into,
                           const Eigen::Vector3d& thumb) {
  Eigen::Matrix3d local, object;
  local << layout.thumb, Eigen::Vector3d::UnitZ(), layout.thumb.cross(Eigen::Vector3d::UnitZ());
  object << thumb, into, thumb.cross(into);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = object * local.transpose();
  X.translation() = at;
  return X;
}

namespace {

// Whether the face a candidate's palm faces is covered by another of the object's primitives:
// the point halfway between palm and face lies in one (2 mm grown). A wall's foot on the box's
// bottom, or a handle's end on the mug, is no place for a hand.
bool faceCovered(const MovableObject& o, const GraspCandidate& c, double standoff) {
  const Eigen::Vector3d p = c.X_OG.translation() + 0.5 * standoff * c.X_OG.linear().col(2);
  for (const PlacedShape& s : o.shapes)
    if (s.shape.type != ShapeType::Mesh && distanceToShape(s.shape, s.X_BS.inverse() * p) < 0.002) return true;
  return false;
}

}  // namespace

std::vector<GraspCandidate> primitiveCandidates(const MovableObject& o, const HandLayout& layout, const Eigen::Vector3d& up,
                                                const CandidateOptions& options) {
  std::vector<GraspCandidate> all, out;
  int cylinders = 0, boxes = 0;
  for (const PlacedShape& s : o.shapes) {
    if (s.shape.type == ShapeType::Cylinder) {
      cylinderPower(s.shape, s.X_BS, cylinders, layout, up, options, all);
      cylinderTop(s.shape, s.X_BS, cylinders++, layout, up, options, all);
    }
    if (s.shape.type == ShapeType::Box) boxGrasps(s.shape, s.X_BS, boxes++, layout, up, options, all);
  }
  // Not from beneath the object as it stands (its palm below the object's lowest point along
  // `up`): it rests on that side.
  double lowest = std::numeric_limits<double>::infinity();
  const Eigen::AlignedBox3d b = shapesBounds(o.shapes);
  for (int k = 0; k < 8; ++k) lowest = std::min(lowest, up.dot(b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k))));
  for (GraspCandidate& c : all)
    if (!faceCovered(o, c, options.standoff) && up.dot(c.X_OG.translation()) >= lowest - 1e-9) out.push_back(std::move(c));
  return out;
}

}  // namespace planner::grasp
