#include "anim/export/reach_export.hpp"

#include <cstdio>

#include "anim/render/atomic_file.hpp"

namespace taskanim::exporting {

void writeReachCells(const std::string& path, const humanik::ReachEnvelope& env) {
  render::writeAtomically(path, "reach cells", [&](std::ostream& out) {
    out << "x,y,z\n";
    char row[96];
    for (int k = 0; k < env.dims.z(); ++k)
      for (int j = 0; j < env.dims.y(); ++j)
        for (int i = 0; i < env.dims.x(); ++i)
          if (env.at(i, j, k)) {
            const Eigen::Vector3d c = env.centre(i, j, k);
            std::snprintf(row, sizeof row, "%.4f,%.4f,%.4f\n", c.x(), c.y(), c.z());
            out << row;
          }
  });
}

}  // namespace taskanim::exporting
