#include "planner/core/format.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace planner {

std::string formatNumber(double v, int significant) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", significant, v);
  return text;
}

std::string formatVector(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out.precision(10);
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double x = std::abs(v[i]) < 1e-12 ? 0.0 : v[i];
    out << (i ? ", " : "") << x;
  }
  out << "]";
  return out.str();
}

std::string formatPose(const Eigen::Isometry3d& X) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): Eigen's eulerAngles(2, 1, 0) returns (yaw, pitch, roll).
  const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0) * (180.0 / M_PI);
  return "{xyz: " + formatVector(X.translation()) + ", rpy: " + formatVector(Eigen::Vector3d(ypr[2], ypr[1], ypr[0])) +
         "}";
}

}  // namespace planner
