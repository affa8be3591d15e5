#include "anim/render/mesh.hpp"

#include <array>
#include <cmath>
#include <map>

#include "planner/core/error.hpp"

namespace taskanim::render {
namespace {
constexpr double kPi = 3.14159265358979323846;

void addVertex(MeshData& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  m.positions.push_back(p.cast<float>());
  m.normals.push_back(n.normalized().cast<float>());
}
void addTriangle(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}
}  // namespace

Eigen::AlignedBox3d MeshData::bounds() const {
  Eigen::AlignedBox3d b;
  for (const auto& p : positions) b.extend(p.cast<double>());
  return b;
}

bool MeshData::isClosed() const {
  if (indices.empty()) return false;
  std::map<std::array<float, 3>, std::uint32_t> weld;
  std::vector<std::uint32_t> id(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto& p = positions[i];
    id[i] = weld.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, std::uint32_t(weld.size())).first->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = id[indices[t + k]], b = id[indices[t + (k + 1) % 3]];
      if (a == b) continue;  // degenerate (a pole of a sphere)
      if (++directed[{a, b}] > 1) return false;
    }
  for (const auto& [edge, count] : directed)
    if (directed.find({edge.second, edge.first}) == directed.end()) return false;
  return true;
}

double MeshData::signedVolume() const {
  double v = 0.0;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Eigen::Vector3d a = positions[indices[t]].cast<double>(), b = positions[indices[t + 1]].cast<double>(),
                          c = positions[indices[t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

void MeshData::flip() {
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) std::swap(indices[t + 1], indices[t + 2]);
  for (auto& n : normals) n = -n;
}

void MeshData::append(const MeshData& other, const Eigen::Isometry3d& X) {
  const auto base = std::uint32_t(positions.size());
  const Eigen::Matrix3f R = X.linear().cast<float>();
  const Eigen::Vector3f t = X.translation().cast<float>();
  for (std::size_t i = 0; i < other.positions.size(); ++i) {
    positions.push_back(R * other.positions[i] + t);
    normals.push_back(R * other.normals[i]);
  }
  for (auto i : other.indices) indices.push_back(base + i);
  if (!other.uvs.empty() || !uvs.empty()) {
    uvs.resize(base, Eigen::Vector2f::Zero());
    if (other.uvs.size() == other.positions.size())
      uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
    else
      uvs.resize(positions.size(), Eigen::Vector2f::Zero());
  }
}

MeshData boxMesh(const Eigen::Vector3d& size) {
  MeshData m;
  const Eigen::Vector3d h = size / 2.0;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = std::uint32_t(m.positions.size());
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[u] = su[k] * h[u];
        p[v] = sv[k] * h[v];
        addVertex(m, p, n);
      }
      // (u, v, n) is right-handed, so u -> v is counter-clockwise seen from +n.
      if (sign > 0) {
        addTriangle(m, base, base + 1, base + 2);
        addTriangle(m, base, base + 2, base + 3);
      } else {
        addTriangle(m, base, base + 2, base + 1);
        addTriangle(m, base, base + 3, base + 2);
      }
    }
  }
  return m;
}

MeshData sphereMesh(double radius, int segments) {
  MeshData m;
  const int rings = std::max(2, segments / 2), sectors = std::max(3, segments);
  for (int i = 0; i <= rings; ++i) {
    // Poles and seam exact, so that the surface closes (and its back faces can be culled).
    const double theta = kPi * i / rings;
    const double st = (i == 0 || i == rings) ? 0.0 : std::sin(theta);
    const double ct = i == 0 ? 1.0 : i == rings ? -1.0 : std::cos(theta);
    for (int j = 0; j <= sectors; ++j) {
      const double phi = 2 * kPi * (j % sectors) / sectors;
      const Eigen::Vector3d n(st * std::cos(phi), st * std::sin(phi), ct);
      addVertex(m, radius * n, n);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const auto a = std::uint32_t(i * (sectors + 1) + j), b = a + sectors + 1;
      if (i != 0) addTriangle(m, a, b, a + 1);
      if (i != rings - 1) addTriangle(m, a + 1, b, b + 1);
    }
  return m;
}

MeshData cylinderMesh(double radius, double length, int segments) {
  MeshData m;
  const int n = std::max(3, segments);
  const double h = length / 2.0;
  for (int j = 0; j <= n; ++j) {
    const double phi = 2 * kPi * (j % n) / n;
    const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0);
    addVertex(m, radius * radial + Eigen::Vector3d(0, 0, -h), radial);
    addVertex(m, radius * radial + Eigen::Vector3d(0, 0, h), radial);
  }
  for (int j = 0; j < n; ++j) {
    const auto a = std::uint32_t(2 * j);
    addTriangle(m, a, a + 2, a + 1);
    addTriangle(m, a + 1, a + 2, a + 3);
  }
  for (int sign = -1; sign <= 1; sign += 2) {
    const auto centre = std::uint32_t(m.positions.size());
    addVertex(m, Eigen::Vector3d(0, 0, sign * h), Eigen::Vector3d(0, 0, sign));
    for (int j = 0; j <= n; ++j) {
      const double phi = 2 * kPi * (j % n) / n;
      addVertex(m, Eigen::Vector3d(radius * std::cos(phi), radius * std::sin(phi), sign * h),
                Eigen::Vector3d(0, 0, sign));
    }
    for (int j = 0; j < n; ++j) {
      const auto a = centre + 1 + j;
      if (sign > 0)
        addTriangle(m, centre, a, a + 1);
      else
        addTriangle(m, centre, a + 1, a);
    }
  }
  return m;
}

MeshData smoothMesh(const planner::TriangleMesh& mesh, double crease_deg) {
  const std::size_t nt = mesh.triangles.size();
  std::vector<Eigen::Vector3d> face_normal(nt);   // unit (zero for a degenerate face)
  std::vector<Eigen::Vector3d> corner_angle(nt);  // the triangle's angle at each corner
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d p[3] = {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    face_normal[t] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      corner_angle[t][k] = a.norm() > 0 && b.norm() > 0 ? std::atan2(a.cross(b).norm(), a.dot(b)) : 0.0;
    }
  }
  // Faces around each vertex (positions welded by value so split OBJ vertices still smooth;
  // with texture coordinates, only corners that also share them, so texture seams stay).
  const bool textured = mesh.uvs.size() == mesh.vertices.size() && !mesh.uvs.empty();
  std::map<std::array<double, 5>, std::vector<std::pair<std::size_t, int>>> around;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[t][k];
      const Eigen::Vector3d& p = mesh.vertices[v];
      const Eigen::Vector2f uv = textured ? mesh.uvs[v] : Eigen::Vector2f::Zero();
      around[{p.x(), p.y(), p.z(), uv.x(), uv.y()}].emplace_back(t, k);
    }
  const double cos_crease = std::cos(crease_deg * kPi / 180.0);
  MeshData out;
  out.indices.assign(nt * 3, 0);
  for (const auto& [key, corners] : around) {
    // Group this vertex's corners: a corner joins a group whose first face is within the crease.
    std::vector<std::pair<Eigen::Vector3d, std::vector<std::size_t>>> groups;  // (reference unit normal, corners)
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const Eigen::Vector3d u = face_normal[corners[c].first];
      if (u.squaredNorm() == 0.0) continue;  // degenerate face: gets the first group's normal
      bool placed = false;
      for (auto& g : groups)
        if (g.first.dot(u) >= cos_crease) {
          g.second.push_back(c);
          placed = true;
          break;
        }
      if (!placed) groups.push_back({u, {c}});
    }
    if (groups.empty()) groups.push_back({Eigen::Vector3d::UnitZ(), {}});
    std::vector<bool> done(corners.size(), false);
    for (auto& g : groups) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      // Angle-weighted (Thuermer and Wuethrich 1998): independent of how faces are split into triangles.
      for (auto c : g.second) n += corner_angle[corners[c].first][corners[c].second] * face_normal[corners[c].first];
      if (n.squaredNorm() == 0.0) n = g.first;
      const auto index = std::uint32_t(out.positions.size());
      addVertex(out, Eigen::Vector3d(key[0], key[1], key[2]), n);
      if (textured) out.uvs.emplace_back(float(key[3]), float(key[4]));
      for (auto c : g.second) {
        out.indices[corners[c].first * 3 + corners[c].second] = index;
        done[c] = true;
      }
    }
    for (std::size_t c = 0; c < corners.size(); ++c)
      if (!done[c]) out.indices[corners[c].first * 3 + corners[c].second] = std::uint32_t(out.positions.size() - 1);
  }
  return out;
}

MeshData tessellate(const planner::Shape& shape, int segments) {
  switch (shape.type) {
    case planner::ShapeType::Box:
      return boxMesh(shape.size);
    case planner::ShapeType::Sphere:
      return sphereMesh(shape.radius, segments);
    case planner::ShapeType::Cylinder:
      return cylinderMesh(shape.radius, shape.length, segments);
    case planner::ShapeType::Mesh: {
      if (!shape.mesh) planner::fail("mesh shape '", shape.mesh_path, "' has no triangles loaded");
      MeshData m = smoothMesh(*shape.mesh);
      // Files wound clockwise come out inside-out; a closed one can be turned right way out.
      if (m.isClosed() && m.signedVolume() < 0.0) m.flip();
      return m;
    }
  }
  planner::fail("unknown shape type");
}

}  // namespace taskanim::render
