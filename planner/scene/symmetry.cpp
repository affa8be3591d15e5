#include "planner/scene/symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "planner/core/system_config.hpp"

namespace planner {

namespace {

constexpr double kSameElement = 1e-6;

bool contains(const std::vector<Eigen::Isometry3d>& set, const Eigen::Isometry3d& X) {
  for (const auto& Y : set)
    if (samePose(X, Y, kSameElement)) return true;
  return false;
}

// Whether R permutes the coordinate axes with signs (a turn by quarter turns about them).
bool quarterTurns(const Eigen::Matrix3d& R) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(R(i, j)) > 1e-9 && std::abs(std::abs(R(i, j)) - 1.0) > 1e-9) return false;
  return true;
}

// The bounds of `box` mapped by X.
Eigen::AlignedBox3d mapped(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& X) {
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) out.extend(X * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  return out;
}

bool sameBox(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b, double tolerance) {
  return (a.min() - b.min()).cwiseAbs().maxCoeff() <= tolerance && (a.max() - b.max()).cwiseAbs().maxCoeff() <= tolerance;
}

}  // namespace

Eigen::Isometry3d turnAbout(const Eigen::Vector3d& axis, const Eigen::Vector3d& through, double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = through - T.linear() * through;
  return T;
}

Symmetry::Symmetry() : elements_{Eigen::Isometry3d::Identity()} {}

std::optional<Symmetry> Symmetry::fromTurns(const std::vector<SymmetryTurn>& generators, std::string* why) {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return std::nullopt;
  };
  Symmetry s;
  s.generators_ = generators;
  std::vector<Eigen::Isometry3d> discrete;
  for (const SymmetryTurn& g : generators) {
    if (g.axis.norm() < 1e-9) return fail("a symmetry axis must not be zero");
    if (g.turns == 1 || g.turns < 0) return fail("a symmetry's turns must be 2 or more, or continuous");
    if (g.turns == 0) {
      if (s.continuous_) return fail("an object has at most one continuous symmetry");
      s.continuous_ = true;
      s.axis_ = g.axis.normalized();
      s.through_ = g.through;
    } else {
      discrete.push_back(turnAbout(g.axis, g.through, 2.0 * M_PI / g.turns));
    }
  }
  // The closure of the discrete generators: products until nothing new.
  for (std::size_t i = 0; i < s.elements_.size(); ++i)
    for (const auto& D : discrete) {
      const Eigen::Isometry3d X = s.elements_[i] * D;
      if (contains(s.elements_, X)) continue;
      if (s.elements_.size() >= kMaxElements)
        return fail("the symmetry's turns make more than " + std::to_string(kMaxElements) +
                    " distinct poses (are their axes at odd angles?)");
      s.elements_.push_back(X);
    }
  if (s.continuous_)
    for (const auto& D : s.elements_) {
      const Eigen::Vector3d a = D.linear() * s.axis_, p = D * s.through_;
      const Eigen::Vector3d off = (p - s.through_) - s.axis_.dot(p - s.through_) * s.axis_;
      if (std::abs(std::abs(a.dot(s.axis_)) - 1.0) > 1e-9 || off.norm() > 1e-9)
        return fail("a symmetry's discrete turn must keep the continuous turn's axis where it is");
    }
  return s;
}

Symmetry Symmetry::with(const SymmetryTurn& extra) const {
  // A continuous turn about the same line as the extra one already has it.
  if (extra.turns == 0 && continuous_ && std::abs(std::abs(axis_.dot(extra.axis.normalized())) - 1.0) < 1e-9 &&
      (extra.through - through_ - axis_.dot(extra.through - through_) * axis_).norm() < 1e-9)
    return *this;
  std::vector<SymmetryTurn> all = generators_;
  all.push_back(extra);
  if (auto s = fromTurns(all, nullptr)) return *s;
  return *fromTurns({extra}, nullptr);
}

Eigen::Isometry3d Symmetry::turn(double angle) const {
  return continuous_ ? turnAbout(axis_, through_, angle) : Eigen::Isometry3d::Identity();
}

Eigen::Isometry3d Symmetry::nearest(const Eigen::Isometry3d& goal, const Eigen::Isometry3d& X,
                                    std::size_t* element) const {
  Eigen::Isometry3d best = goal;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < elements_.size(); ++k) {
    Eigen::Isometry3d C = goal * elements_[k];
    if (continuous_) {
      // The twist about the axis of the rotation from C to X (swing-twist decomposition).
      const Eigen::Quaterniond q(C.linear().transpose() * X.linear());
      C = C * turn(2.0 * std::atan2(axis_.dot(q.vec()), q.w()));
    }
    const double score = Eigen::AngleAxisd(C.linear().transpose() * X.linear()).angle() +
                         1e-3 * (C.translation() - X.translation()).norm();
    if (score < best_score - 1e-12) {
      best_score = score;
      best = C;
      if (element) *element = k;
    }
  }
  return best;
}

std::vector<Eigen::Isometry3d> Symmetry::lookAlikes(const Eigen::Isometry3d& goal, int turns) const {
  std::vector<Eigen::Isometry3d> out;
  const int n = continuous_ ? std::max(1, turns) : 1;
  for (const auto& D : elements_)
    for (int k = 0; k < n; ++k) out.push_back(goal * D * turn(2.0 * M_PI * k / n));
  return out;
}

bool Symmetry::same(const Eigen::Isometry3d& goal, const Eigen::Isometry3d& X, double tolerance) const {
  return samePose(nearest(goal, X), X, tolerance);
}

std::vector<Eigen::Vector3d> Symmetry::followedPoints(const std::vector<Eigen::Vector3d>& points,
                                                      double extent) const {
  if (!continuous_) return points;
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points) {
    const Eigen::Vector3d on = through_ + axis_.dot(p - through_) * axis_;
    bool seen = false;
    for (const auto& q : out) seen = seen || (q - on).norm() < 1e-9;
    if (!seen) out.push_back(on);
  }
  if (out.size() == 1) out.push_back(out[0] + 0.5 * std::max(extent, 1e-3) * axis_);
  return out;
}

std::string describeSymmetry(const Symmetry& s) {
  if (s.none()) return "none";
  char text[120] = "";
  if (s.continuous())
    std::snprintf(text, sizeof text, "any turn about [%.3g, %.3g, %.3g]%s", s.axis().x(), s.axis().y(), s.axis().z(),
                  s.elements().size() > 1 ? ", " : "");
  std::string out = text;
  if (s.elements().size() > 1) out += std::to_string(s.elements().size()) + " look-alike poses";
  return out;
}

std::string symmetryMisfit(const Symmetry& s, const Eigen::AlignedBox3d& bounds, double tolerance) {
  std::vector<Eigen::Isometry3d> checked;
  for (const auto& D : s.elements())
    if (quarterTurns(D.linear())) checked.push_back(D);
  if (s.continuous() && quarterTurns(Eigen::AngleAxisd(M_PI / 2, s.axis()).toRotationMatrix()))
    checked.push_back(s.turn(M_PI / 2));
  for (const auto& D : checked)
    if (!sameBox(mapped(bounds, D), bounds, tolerance)) {
      const Eigen::AngleAxisd r(D.linear());
      char text[200];
      std::snprintf(text, sizeof text,
                    "its turn by %.0f deg about [%.3g, %.3g, %.3g] does not map the shapes' bounds onto themselves",
                    r.angle() * 180 / M_PI, r.axis().x(), r.axis().y(), r.axis().z());
      return text;
    }
  return {};
}

}  // namespace planner
