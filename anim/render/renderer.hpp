#pragma once
// The offscreen renderer: OpenGL 3.3 core through OSMesa (llvmpipe), no display needed.
// Blinn-Phong shading with a key light (shadow-mapped), a fill and a rim light and a sky/ground
// ambient; MSAA; an sRGB framebuffer, so lighting is computed in linear light and the output
// bytes are sRGB; a background gradient and a ground plane that fades into it.
//
// A Renderer owns its GL context and must be used from the thread that created it.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "anim/render/camera.hpp"
#include "anim/render/image.hpp"
#include "anim/render/mesh.hpp"

namespace taskanim::render {

/// Surface appearance. Colours are sRGB in [0, 1] (as in URDF and scene files).
struct Material {
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
  float specular = 0.25f;   ///< strength of the Blinn-Phong highlight
  float shininess = 40.0f;  ///< its exponent
  float emissive = 0.0f;    ///< 1 = drawn in its flat colour, unlit (traces, markers)
  /// A texture from Renderer::addTexture that multiplies the colour (meshes with texture
  /// coordinates), or -1.
  int texture = -1;
  /// A preset by name: "metal"/"steel"/"aluminium" shine, "rubber"/"matte"/"wood" do not,
  /// anything else is a satin plastic. The colour is `rgba`.
  static Material named(const std::string& name, const Eigen::Vector4f& rgba);
};

/// One mesh instance: which mesh (from Renderer::addMesh), where, and how it looks.
struct DrawItem {
  int mesh = -1;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  Material material;
  bool casts_shadow = true;
  bool framed = true;  ///< counts for automatic camera framing (floors and backdrops do not)
};

/// A polyline drawn as a thin unlit tube (the path of an object, say).
struct Trace {
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector4f rgba{0.95f, 0.45f, 0.1f, 1.0f};
  double radius = 0.005;  ///< metres
};

/// Everything in one frame.
struct FrameContent {
  std::vector<DrawItem> items;
  std::vector<Trace> traces;
  /// Where the scene has its own floor (x-y, world): the ground plane is left out there, which
  /// saves shading it under the floor.
  Eigen::AlignedBox2d ground_hole;
};

struct RenderOptions {
  int width = 1280;
  int height = 720;
  int samples = 4;  ///< MSAA samples: 1, 2 or 4
  bool shadows = true;
  int shadow_map_size = 2048;
  bool ground = true;  ///< a ground plane under the scene's lowest point, fading into the background
  Eigen::Vector3f background_top{0.78f, 0.81f, 0.85f};  ///< sRGB
  Eigen::Vector3f background_bottom{0.97f, 0.97f, 0.96f};
  Eigen::Vector3f ground_colour{0.88f, 0.87f, 0.85f};
  /// llvmpipe rasteriser threads, for the whole process, taken when the first Renderer is made:
  /// 0 = twice the CPU cores (measured faster than one per core when an encoder shares the
  /// machine; docs/benchmarks.md). An LP_NUM_THREADS set by the user always wins.
  int raster_threads = 0;
  /// Direction *towards* the key light in the world (z up); it casts the shadows.
  Eigen::Vector3d key_direction{-0.45, -0.55, 1.0};
};

class Renderer {
 public:
  /// Creates the GL context and framebuffers. Throws planner::Error when OSMesa cannot give
  /// an OpenGL 3.3 core context or the options are out of range.
  explicit Renderer(const RenderOptions& options = RenderOptions());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const RenderOptions& options() const;
  /// "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string glInfo() const;

  /// Uploads a mesh once; returns its id for DrawItem::mesh.
  int addMesh(const MeshData& mesh);
  /// Uploads an sRGB image as a texture (mipmapped, repeating) for Material::texture; returns
  /// its index. Throws planner::Error for an empty or oversized image.
  int addTexture(const Image& image);
  std::size_t meshCount() const;
  std::size_t triangleCount(int mesh) const;
  /// Bounds of a mesh in its own frame.
  Eigen::AlignedBox3d meshBounds(int mesh) const;
  /// World bounds of a frame's items (and traces); with `framed_only`, of the items that count
  /// for camera framing.
  Eigen::AlignedBox3d bounds(const FrameContent& frame, bool framed_only = false) const;

  /// Draws one frame into `out` (resized to the options' size).
  void render(const FrameContent& frame, const Camera& camera, Image& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taskanim::render
