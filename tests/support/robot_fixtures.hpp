#pragma once
// Test data made on the spot (no other project's meshes): a small asymmetric solid written as
// COLLADA in centimetres with Z_UP, a node transform and two materials, the same solid as a
// binary STL in metres, and URDFs that use them.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace testutil {

struct Triangle {
  Eigen::Vector3d a, b, c;
};

/// A wedge with a tab: tall along z, offset in x, so that any quarter turn or unit slip shows.
/// Two groups (the wedge and the tab) for two materials. Metres, in the link frame.
inline std::vector<std::vector<Triangle>> fixtureSolid() {
  auto box = [](Eigen::Vector3d lo, Eigen::Vector3d hi) {
    std::vector<Triangle> t;
    const Eigen::Vector3d c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                                  {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                                  {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
    const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (const auto& q : f) {
      t.push_back({c[q[0]], c[q[1]], c[q[2]]});
      t.push_back({c[q[0]], c[q[2]], c[q[3]]});
    }
    return t;
  };
  return {box({0.02, -0.03, 0.0}, {0.08, 0.03, 0.30}), box({0.08, -0.01, 0.22}, {0.16, 0.01, 0.28})};
}

/// COLLADA of the solid in centimetres (<unit meter="0.01"/>), Z_UP, vertices shifted down by
/// 5 cm and lifted back by their node's <translate>.
inline std::string fixtureCollada() {
  const auto groups = fixtureSolid();
  const char* colours[2] = {"0.9 0.1 0.1 1", "0.1 0.8 0.2 1"};
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
       "version=\"1.4.1\">\n<asset><unit name=\"centimeter\" meter=\"0.01\"/><up_axis>Z_UP</up_axis></asset>\n"
       "<library_effects>";
  for (int i = 0; i < 2; ++i)
    s << "<effect id=\"e" << i << "\"><profile_COMMON><technique sid=\"c\"><lambert><diffuse><color>" << colours[i]
      << "</color></diffuse></lambert></technique></profile_COMMON></effect>";
  s << "</library_effects>\n<library_materials>";
  for (int i = 0; i < 2; ++i)
    s << "<material id=\"m" << i << "\" name=\"paint" << i << "\"><instance_effect url=\"#e" << i << "\"/></material>";
  s << "</library_materials>\n<library_geometries>";
  for (int i = 0; i < 2; ++i) {
    const auto& tris = groups[static_cast<std::size_t>(i)];
    s << "<geometry id=\"g" << i << "\"><mesh><source id=\"g" << i << "p\"><float_array id=\"g" << i << "a\" count=\""
      << 9 * tris.size() << "\">";
    for (const auto& t : tris)
      for (const auto* p : {&t.a, &t.b, &t.c})
        s << 100 * p->x() << " " << 100 * p->y() << " " << 100 * p->z() - 5 << " ";
    s << "</float_array><technique_common><accessor source=\"#g" << i << "a\" count=\"" << 3 * tris.size()
      << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" "
         "type=\"float\"/></accessor></technique_common></source><vertices id=\"g"
      << i << "v\"><input semantic=\"POSITION\" source=\"#g" << i << "p\"/></vertices><triangles material=\"s" << i
      << "\" count=\"" << tris.size() << "\"><input semantic=\"VERTEX\" source=\"#g" << i << "v\" offset=\"0\"/><p>";
    for (std::size_t k = 0; k < 3 * tris.size(); ++k) s << k << " ";
    s << "</p></triangles></mesh></geometry>";
  }
  s << "</library_geometries>\n<library_visual_scenes><visual_scene id=\"v\"><node id=\"n\"><translate>0 0 "
       "5</translate>";
  for (int i = 0; i < 2; ++i)
    s << "<instance_geometry url=\"#g" << i << "\"><bind_material><technique_common><instance_material symbol=\"s" << i
      << "\" target=\"#m" << i << "\"/></technique_common></bind_material></instance_geometry>";
  s << "</node></visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#v\"/></scene></COLLADA>\n";
  return s.str();
}

/// Binary STL of the solid, metres.
inline void writeFixtureStl(const std::string& path) {
  std::vector<Triangle> all;
  for (const auto& g : fixtureSolid()) all.insert(all.end(), g.begin(), g.end());
  std::ofstream out(path, std::ios::binary);
  char header[80] = "taskanim test solid";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(all.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : all) {
    const Eigen::Vector3f normal = ((t.b - t.a).cross(t.c - t.a)).normalized().cast<float>();
    out.write(reinterpret_cast<const char*>(normal.data()), 12);
    for (const auto* p : {&t.a, &t.b, &t.c}) {
      const Eigen::Vector3f v = p->cast<float>();
      out.write(reinterpret_cast<const char*>(v.data()), 12);
    }
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

/// A one-joint robot: a base and a link turning about z whose visual is `visual` and whose
/// collision is `collision` (mesh file names as the URDF should give them).
inline std::string fixtureUrdf(const std::string& visual, const std::string& collision,
                               const std::string& material = "") {
  return "<robot name=\"fixture\"><link name=\"base\"/><link name=\"body\"><visual><geometry><mesh filename=\"" +
         visual + "\"/></geometry>" + material + "</visual><collision><geometry><mesh filename=\"" + collision +
         "\"/></geometry></collision></link><joint name=\"turn\" type=\"revolute\"><parent link=\"base\"/><child "
         "link=\"body\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>"
         "</robot>";
}

}  // namespace testutil
