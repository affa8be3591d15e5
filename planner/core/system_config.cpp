#include "planner/core/system_config.hpp"

#include <algorithm>

#include "planner/core/error.hpp"

namespace planner {
namespace {
void requireSameShape(const SystemConfig& a, const SystemConfig& b) {
  if (a.arms.size() != b.arms.size())
    fail("system configurations differ: ", a.arms.size(), " arms against ", b.arms.size());
  for (std::size_t i = 0; i < a.arms.size(); ++i)
    if (a.arms[i].size() != b.arms[i].size())
      fail("system configurations differ: arm ", i, " has ", a.arms[i].size(), " joints against ", b.arms[i].size());
}
}  // namespace

SystemConfig interpolate(const SystemConfig& a, const SystemConfig& b, double t) {
  requireSameShape(a, b);
  SystemConfig c;
  c.arms.resize(a.arms.size());
  for (std::size_t i = 0; i < a.arms.size(); ++i) c.arms[i] = a.arms[i] + t * (b.arms[i] - a.arms[i]);
  c.object = interpolatePose(a.object, b.object, t);
  return c;
}

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = qa.slerp(t, qb).toRotationMatrix();
  X.translation() = a.translation() + t * (b.translation() - a.translation());
  return X;
}

double poseDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(),
                  Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
}

double maxStep(const SystemConfig& a, const SystemConfig& b) {
  requireSameShape(a, b);
  double m = 0.0;
  for (std::size_t i = 0; i < a.arms.size(); ++i)
    if (a.arms[i].size() > 0) m = std::max(m, (b.arms[i] - a.arms[i]).cwiseAbs().maxCoeff());
  return std::max(m, poseDifference(a.object, b.object));
}

}  // namespace planner
