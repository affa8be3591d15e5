#include "anim/render/workcell_view.hpp"

#include <algorithm>

#include "anim/render/image_file.hpp"
#include "planner/core/error.hpp"

namespace taskanim::render {
namespace {

Material materialOf(const planner::PlacedShape& s) {
  return Material::named(s.material, s.rgba.cast<float>());
}

// Tessellation detail: enough segments for smooth silhouettes at 1280x720 without spending
// triangles on small parts.
int segmentsFor(const planner::Shape& shape) {
  const double r = shape.radius;
  return r > 0.08 ? 48 : r > 0.02 ? 32 : 16;
}

// Collision geometry in the collision view: a flat, matte orange, opaque or translucent.
Material collisionMaterial(bool translucent) {
  Material m = Material::named("matte", Eigen::Vector4f(0.95f, 0.45f, 0.12f, translucent ? 0.45f : 1.0f));
  m.specular = 0.1f;
  return m;
}

}  // namespace

std::optional<GeometryShown> geometryShownFromString(const std::string& text) {
  if (text == "visual") return GeometryShown::Visual;
  if (text == "collision") return GeometryShown::Collision;
  if (text == "both") return GeometryShown::Both;
  return std::nullopt;
}

namespace {

// An embedded texture as an image: decoded from its file bytes, or its raw texels copied.
Image embeddedImage(const planner::EmbeddedTexture& t, const std::string& what) {
  if (t.height == 0) return decodeImage(t.data.data(), t.data.size(), what);
  if (t.data.size() != std::size_t(t.width) * std::size_t(t.height) * 4)
    planner::fail(what, ": texel data of the wrong size");
  Image image(t.width, t.height);
  std::copy(t.data.begin(), t.data.end(), image.data());
  return image;
}

}  // namespace

int WorkcellView::textureOf(const planner::PlacedShape& s, Renderer& renderer) {
  // Files by name; embedded textures by their mesh file and index.
  const std::string key = s.embedded || s.texture[0] == '*' ? s.shape.mesh_path + s.texture : s.texture;
  const auto known = textures_.find(key);
  if (known != textures_.end()) return known->second;
  int id = -1;
  try {
    if (s.embedded)
      id = renderer.addTexture(embeddedImage(*s.embedded, s.shape.mesh_path + " texture " + s.texture));
    else if (s.texture[0] == '*')
      planner::fail(s.shape.mesh_path, ": embedded texture ", s.texture, " is not in the file");
    else
      id = renderer.addTexture(readImage(s.texture));
  } catch (const planner::Error& e) {
    warnings_.push_back(std::string("texture: ") + e.what() + ": drawn in the material's colour");
  }
  textures_[key] = id;
  return id;
}

WorkcellView::WorkcellView(const planner::Workcell& cell, Renderer& renderer, GeometryShown shown) : cell_(cell) {
  auto add = [&](const planner::PlacedShape& s) {
    const MeshData mesh = tessellate(s.shape, segmentsFor(s.shape));
    triangles_ += mesh.triangleCount();
    Material material = materialOf(s);
    if (!s.texture.empty() && !mesh.uvs.empty()) material.texture = textureOf(s, renderer);
    return Piece{renderer.addMesh(mesh), s.X_BS, material};
  };
  for (const auto& arm : cell.arms) {
    const auto& model = *arm.model;
    bool any_visual = false;
    for (int l = 0; l < model.numLinks(); ++l) any_visual = any_visual || !model.link(l).visuals.empty();
    auto& links = arm_links_.emplace_back(model.numLinks());
    for (int l = 0; l < model.numLinks(); ++l) {
      const auto& link = model.link(l);
      if (shown != GeometryShown::Collision)
        for (const auto& s : any_visual ? link.visuals : link.collisions) links[l].push_back(add(s));
      if (shown == GeometryShown::Visual) continue;
      for (const auto& s : link.collisions) {
        Piece p = add(s);
        p.material = collisionMaterial(shown == GeometryShown::Both);
        p.casts_shadow = shown != GeometryShown::Both;
        links[l].push_back(p);
      }
    }
    kinematics_.emplace_back(model);
  }
  for (int k = 0; k < cell.objectCount(); ++k) {
    auto& pieces = objects_.emplace_back();
    for (const auto& s : cell.movable(k).shapes) pieces.push_back(add(s));
  }
  for (const auto& o : cell.obstacles)
    for (const auto& s : o.shapes) {
      const Piece p = add(s);
      obstacles_.push_back(DrawItem{p.mesh, o.X_WO * p.X_BS, p.material, true, true});
    }
  // A floor slab (flat, wide, at the bottom of the cell) would make automatic framing show
  // mostly floor: it is drawn and casts shadows but does not count for framing.
  Eigen::AlignedBox3d all;
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& item : obstacles_) {
    Eigen::AlignedBox3d b;
    const Eigen::AlignedBox3d local = renderer.meshBounds(item.mesh);
    for (int i = 0; i < 8; ++i) b.extend(item.X_WM * local.corner(Eigen::AlignedBox3d::CornerType(i)));
    boxes.push_back(b);
    all.extend(b);
  }
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Eigen::Vector3d size = boxes[i].sizes();
    const bool flat = size.z() < 0.05 * std::max(size.x(), size.y());
    const bool at_bottom = boxes[i].max().z() <= all.min().z() + 0.05 * all.sizes().z() + 1e-6;
    if (flat && at_bottom) {
      obstacles_[i].framed = false;
      // Only a slab lying flat covers its bounding box from above.
      const Eigen::Matrix3d R = obstacles_[i].X_WM.linear();
      if (std::abs(std::abs(R(2, 2)) - 1.0) < 1e-9 && std::abs(R(0, 1)) < 1e-9 && std::abs(R(1, 0)) < 1e-9) {
        // Shrunk by a millimetre so that no crack opens at the slab's edge.
        const Eigen::Vector2d lo = boxes[i].min().head<2>().array() + 1e-3;
        const Eigen::Vector2d hi = boxes[i].max().head<2>().array() - 1e-3;
        if ((hi.array() > lo.array()).all()) floor_.extend(Eigen::AlignedBox2d(lo, hi));
      }
    }
  }
}

FrameContent WorkcellView::frame(const planner::SystemConfig& config) {
  std::vector<Eigen::Isometry3d> poses{config.object};
  for (const auto& o : cell_.others) poses.push_back(o.initial.X_WO);
  return frame(config, poses);
}

FrameContent WorkcellView::frame(const planner::SystemConfig& config, const std::vector<Eigen::Isometry3d>& poses) {
  if (poses.size() != objects_.size())
    planner::fail("render: ", poses.size(), " object poses, the workcell '", cell_.name, "' has ", objects_.size(),
                  " movable objects");
  if (config.arms.size() != cell_.arms.size())
    planner::fail("render: configuration has ", config.arms.size(), " arms, the workcell '", cell_.name, "' has ",
                  cell_.arms.size());
  FrameContent f;
  f.items = obstacles_;
  f.ground_hole = floor_;
  for (std::size_t a = 0; a < cell_.arms.size(); ++a) {
    const auto& arm = cell_.arms[a];
    if (config.arms[a].size() != arm.model->nq())
      planner::fail("render: arm '", arm.name, "' has ", arm.model->nq(), " joints, the configuration gives ",
                    config.arms[a].size());
    planner::forwardKinematics(*arm.model, kinematics_[a], config.arms[a], arm.X_WB);
    for (std::size_t l = 0; l < arm_links_[a].size(); ++l)
      for (const auto& p : arm_links_[a][l])
        f.items.push_back(DrawItem{p.mesh, kinematics_[a].X_WL[l] * p.X_BS, p.material, p.casts_shadow, true});
  }
  for (std::size_t k = 0; k < objects_.size(); ++k)
    for (const auto& p : objects_[k]) f.items.push_back(DrawItem{p.mesh, poses[k] * p.X_BS, p.material, true, true});
  return f;
}

}  // namespace taskanim::render
