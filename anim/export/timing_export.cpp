#include "anim/export/timing_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "anim/render/atomic_file.hpp"

namespace taskanim::exporting {

using namespace planner::timing;
using render::writeAtomically;

// Writes a text file under a temporary name and renames it once complete: a failure leaves
// nothing behind.
void writeTrajectoryCsv(const std::string& path, const PathDynamics& d, const std::vector<TrajectorySample>& rows) {
  writeAtomically(path, "trajectory", [&](std::ostream& out) {
    out << "t,s,sd,sdd";
    for (const char* prefix : {"q_", "qd_", "qdd_", "tau_"})
      for (const auto& j : d.jointNames()) out << ',' << prefix << j;
    for (const auto& c : d.contacts())
      for (const char* q : {"f_x_", "f_y_", "f_z_", "m_x_", "m_y_", "m_z_", "shear_limit_", "torsion_limit_"})
        out << ',' << q << c.name;
    out << '\n';
    char buf[40];
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.17g", v);
      out << buf;
    };
    for (const auto& r : rows) {
      std::snprintf(buf, sizeof buf, "%.17g", r.t);
      out << buf;
      put(r.s);
      put(r.sd);
      put(r.sdd);
      for (const Eigen::VectorXd* v : {&r.q, &r.qd, &r.qdd, &r.tau})
        for (int j = 0; j < v->size(); ++j) put((*v)[j]);
      for (int c = 0; c < d.numContacts(); ++c) {
        for (int k = 0; k < 6; ++k) put(r.wrench[6 * c + k]);
        put(r.shear_limit[c]);
        put(r.torsion_limit[c]);
      }
      out << '\n';
    }
  });
}

void writeProfileCsv(const std::string& path, const Profile& p) {
  writeAtomically(path, "profile", [&](std::ostream& out) {
    out << "s,sd,sd_limit,sdd,max_accel,switching\n";
    std::size_t next_switch = 0;
    char buf[160];
    for (std::size_t i = 0; i < p.s.size(); ++i) {
      const bool sw = next_switch < p.switching.size() && static_cast<std::size_t>(p.switching[next_switch]) == i;
      if (sw) ++next_switch;
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%d,%d\n", p.s[i], std::sqrt(p.x[i]), std::sqrt(p.mvc[i]),
                    p.u[i], p.saturated[i] ? 1 : 0, sw ? 1 : 0);
      out << buf;
    }
  });
}

FrictionUse frictionUse(const std::vector<TrajectorySample>& rows, int c) {
  FrictionUse out;
  for (const auto& r : rows) {
    const double use =
        std::max({std::abs(r.wrench[6 * c]), std::abs(r.wrench[6 * c + 1])}) / std::max(1e-12, r.shear_limit[c]);
    const double tuse =
        std::isfinite(r.torsion_limit[c]) ? std::abs(r.wrench[6 * c + 5]) / std::max(1e-12, r.torsion_limit[c]) : 0.0;
    const double u = r.shear_limit[c] <= 0.0 ? 1e9 : std::max(use, tuse);
    if (u > out.worst) {
      out.worst = u;
      out.at = r.t;
    }
  }
  return out;
}

}  // namespace taskanim::exporting
