#include "anim/render/renderer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "anim/render/gl.hpp"
#include "anim/render/shaders.hpp"
#include "planner/core/error.hpp"

namespace taskanim::render {

Material Material::named(const std::string& name, const Eigen::Vector4f& rgba) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  auto has = [&](const char* word) { return lower.find(word) != std::string::npos; };
  Material m;
  m.rgba = rgba;
  if (has("metal") || has("steel") || has("alumin") || has("chrome")) {
    m.specular = 0.7f;
    m.shininess = 80.0f;
  } else if (has("rubber") || has("matte") || has("wood") || has("cloth") || has("skin")) {
    m.specular = 0.06f;
    m.shininess = 12.0f;
  }
  return m;
}

namespace {

Eigen::Vector3f toLinear(const Eigen::Vector3f& srgb) {
  Eigen::Vector3f out;
  for (int k = 0; k < 3; ++k) {
    const float c = std::clamp(srgb[k], 0.0f, 1.0f);
    out[k] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  }
  return out;
}

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    planner::fail("renderer: shader does not compile: ", log);
  }
  return shader;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    planner::fail("renderer: shader program does not link: ", log);
  }
  return program;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
  Eigen::AlignedBox3d bounds;
  bool closed = false;  ///< back faces can be culled
  bool has_uv = false;  ///< carries texture coordinates (attribute 2)
};

void upload(GpuMesh& g, const MeshData& mesh, GLenum usage) {
  const bool uv = !mesh.uvs.empty() && mesh.uvs.size() == mesh.positions.size();
  const std::size_t stride = uv ? 8 : 6;
  std::vector<float> interleaved(mesh.positions.size() * stride);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    std::memcpy(&interleaved[i * stride], mesh.positions[i].data(), 3 * sizeof(float));
    std::memcpy(&interleaved[i * stride + 3], mesh.normals[i].data(), 3 * sizeof(float));
    if (uv) std::memcpy(&interleaved[i * stride + 6], mesh.uvs[i].data(), 2 * sizeof(float));
  }
  if (!g.vao) {
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vbo);
    glGenBuffers(1, &g.ebo);
  }
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), usage);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
               usage);
  const GLsizei bytes = GLsizei(stride * sizeof(float));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, bytes, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, bytes, reinterpret_cast<void*>(3 * sizeof(float)));
  if (uv) {
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, bytes, reinterpret_cast<void*>(6 * sizeof(float)));
  } else {
    glDisableVertexAttribArray(2);
  }
  glBindVertexArray(0);
  g.has_uv = uv;
  g.index_count = GLsizei(mesh.indices.size());
  g.bounds = mesh.bounds();
  g.closed = usage == GL_STATIC_DRAW && mesh.isClosed() && mesh.signedVolume() > 0.0;
}

Eigen::Matrix4f toGl(const Eigen::Matrix4d& m) {
  return m.cast<float>();
}

// A tube along a polyline: `sides` around, with a frame carried along the curve.
MeshData tube(const Trace& trace, int sides = 8) {
  MeshData m;
  const auto& p = trace.points;
  if (p.size() < 2) return m;
  Eigen::Vector3d prev_normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Tangent: the sum of the neighbouring segments (one segment at the ends).
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    if (i + 1 < p.size()) t += p[i + 1] - p[i];
    if (i > 0) t += p[i] - p[i - 1];
    const Eigen::Vector3d dir = t.norm() > 1e-12 ? t.normalized() : Eigen::Vector3d::UnitX();
    Eigen::Vector3d n = prev_normal - prev_normal.dot(dir) * dir;
    if (n.norm() < 1e-6) {
      n = dir.cross(Eigen::Vector3d::UnitZ());
      if (n.norm() < 1e-6) n = dir.cross(Eigen::Vector3d::UnitX());
    }
    n.normalize();
    prev_normal = n;
    const Eigen::Vector3d b = dir.cross(n);
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * k / sides;
      const Eigen::Vector3d radial = std::cos(a) * n + std::sin(a) * b;
      m.positions.push_back((p[i] + trace.radius * radial).cast<float>());
      m.normals.push_back(radial.cast<float>());
    }
  }
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    for (int k = 0; k < sides; ++k) {
      const auto a = std::uint32_t(i * sides + k), b = std::uint32_t(i * sides + (k + 1) % sides);
      m.indices.insert(m.indices.end(), {a, b, a + sides, b, b + sides, a + sides});
    }
  return m;
}

// The ground: a square of half-size `radius` around `centre`, with a rectangular hole where
// the scene has a floor of its own. It is a grid of cells rather than two huge triangles:
// llvmpipe rasterises large triangles on a slow path, and cells off screen cost nothing.
MeshData groundMesh(const Eigen::Vector3d& centre, double radius, const Eigen::AlignedBox2d& hole, int cells = 4) {
  MeshData m;
  const Eigen::Vector2d lo = centre.head<2>().array() - radius, hi = centre.head<2>().array() + radius;
  Eigen::AlignedBox2d inner = hole;
  if (!inner.isEmpty()) inner = inner.intersection(Eigen::AlignedBox2d(lo, hi));
  std::vector<double> xs, ys;
  for (int k = 0; k <= cells; ++k) {
    xs.push_back(lo.x() + (hi.x() - lo.x()) * k / cells);
    ys.push_back(lo.y() + (hi.y() - lo.y()) * k / cells);
  }
  if (!inner.isEmpty()) {
    xs.insert(xs.end(), {inner.min().x(), inner.max().x()});
    ys.insert(ys.end(), {inner.min().y(), inner.max().y()});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  const std::size_t nx = xs.size(), ny = ys.size();
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      m.positions.emplace_back(float(xs[i]), float(ys[j]), float(centre.z()));
      m.normals.push_back(Eigen::Vector3f::UnitZ());
    }
  for (std::size_t j = 0; j + 1 < ny; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      const Eigen::Vector2d mid(0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]));
      if (!inner.isEmpty() && inner.contains(mid)) continue;
      const auto a = std::uint32_t(j * nx + i), b = a + 1, c = std::uint32_t(a + nx), d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  return m;
}

// llvmpipe reads LP_NUM_THREADS once, when OSMesa makes its screen (the first context of the
// process). Set it then, unless the user has.
void chooseRasterThreads(int requested) {
  static std::once_flag once;
  std::call_once(once, [requested] {
    if (std::getenv("LP_NUM_THREADS")) return;
    const long cores = std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN));
    const long threads = requested > 0 ? requested : std::min(16L, 2 * cores);
    ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
  });
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> default_buffer;
  std::string info;

  GLuint depth_program = 0, resolve_program = 0;
  GLuint empty_vao = 0;
  // The scene is drawn into `scene_fbo` (colour texture, multisampled when samples > 1), then
  // resolved with the background into `output_fbo`, which is read back.
  GLuint scene_fbo = 0, scene_colour = 0, scene_depth = 0;
  GLuint output_fbo = 0, output_colour = 0;
  GLuint shadow_fbo = 0, shadow_texture = 0;
  std::vector<GpuMesh> meshes;
  GpuMesh ground, traces;

  // The shadow map is redrawn only when the shadow casters move.
  std::vector<float> shadow_key;
  Eigen::Matrix4f light_matrix = Eigen::Matrix4f::Identity();

  struct SceneProgram {
    GLuint id = 0;
    GLint model = -1, normal_matrix = -1, view_projection = -1, light_matrix = -1, eye = -1, colour = -1, material = -1,
          fill_direction = -1, ground = -1, shadow_map = -1, two_sided = -1, texture = -1;
  };
  SceneProgram scene, ground_pass, textured;  ///< textured: scene with a diffuse texture
  std::vector<GLuint> textures;
  GLint depth_light_model = -1, resolve_scene = -1;

  void makeCurrent() {
    if (!OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 8, 8))
      planner::fail("renderer: OSMesaMakeCurrent failed");
  }

  void createTargets() {
    const int w = options.width, h = options.height;
    const bool ms = options.samples > 1;
    const GLenum target = ms ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    glGenTextures(1, &scene_colour);
    glBindTexture(target, scene_colour);
    if (ms) {
      glTexImage2DMultisample(target, options.samples, GL_RGBA8, w, h, GL_TRUE);
    } else {
      glTexImage2D(target, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glGenRenderbuffers(1, &scene_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, scene_depth);
    if (ms)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.samples, GL_DEPTH_COMPONENT24, w, h);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glGenFramebuffers(1, &scene_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, target, scene_colour, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, scene_depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      planner::fail("renderer: the ", w, "x", h, " framebuffer with ", options.samples, "x MSAA is incomplete");
    glGenRenderbuffers(1, &output_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, output_colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &output_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, output_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, output_colour);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      planner::fail("renderer: the ", w, "x", h, " output framebuffer is incomplete");
    if (options.shadows) {
      const int n = options.shadow_map_size;
      glGenTextures(1, &shadow_texture);
      glBindTexture(GL_TEXTURE_2D, shadow_texture);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      glGenFramebuffers(1, &shadow_fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
      glDrawBuffer(GL_NONE);
      glReadBuffer(GL_NONE);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        planner::fail("renderer: the ", n, "x", n, " shadow map framebuffer is incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  // The constants the fragment shaders are compiled with (see shaders.hpp).
  std::string prelude(bool ground, bool texture = false) const {
    auto vec3 = [](const Eigen::Vector3f& v) {
      char text[96];
      std::snprintf(text, sizeof text, "vec3(%.6f, %.6f, %.6f)", v.x(), v.y(), v.z());
      return std::string(text);
    };
    const Eigen::Vector3f key = options.key_direction.normalized().cast<float>();
    std::string p = "#version 330 core\n";
    p += "#define SHADOWS " + std::string(options.shadows ? "1" : "0") + "\n";
    p += "#define GROUND " + std::string(ground ? "1" : "0") + "\n";
    p += "#define TEXTURED " + std::string(texture ? "1" : "0") + "\n";
    p += "#define SHADOW_TEXEL " + std::to_string(1.0 / options.shadow_map_size) + "\n";
    p += "#define KEY_DIRECTION " + vec3(key) + "\n";
    p += "#define KEY_COLOUR " + vec3({0.95f, 0.90f, 0.82f}) + "\n";
    p += "#define FILL_COLOUR " + vec3({0.20f, 0.24f, 0.30f}) + "\n";
    p += "#define RIM_COLOUR " + vec3({0.22f, 0.22f, 0.24f}) + "\n";
    p += "#define SKY " + vec3({0.26f, 0.28f, 0.32f}) + "\n";
    p += "#define GROUND_AMBIENT " + vec3({0.12f, 0.11f, 0.10f}) + "\n";
    p += "#define SAMPLES " + std::to_string(options.samples) + "\n";
    p += "#define BACKGROUND_TOP " + vec3(toLinear(options.background_top)) + "\n";
    p += "#define BACKGROUND_BOTTOM " + vec3(toLinear(options.background_bottom)) + "\n";
    p += "#define VIEWPORT_HEIGHT " + std::to_string(options.height) + ".0\n";
    return p;
  }

  SceneProgram sceneProgram(bool ground, bool texture = false) {
    SceneProgram sp;
    const std::string head = prelude(ground, texture);
    sp.id = link((head + shaders::kSceneVertex).c_str(), (head + shaders::kSceneFragment).c_str());
    auto loc = [&](const char* name) { return glGetUniformLocation(sp.id, name); };
    sp.model = loc("u_model");
    sp.normal_matrix = loc("u_normal_matrix");
    sp.view_projection = loc("u_view_projection");
    sp.light_matrix = loc("u_light_matrix");
    sp.eye = loc("u_eye");
    sp.colour = loc("u_colour");
    sp.material = loc("u_material");
    sp.fill_direction = loc("u_fill_direction");
    sp.ground = loc("u_ground");
    sp.shadow_map = loc("u_shadow_map");
    sp.two_sided = loc("u_two_sided");
    sp.texture = loc("u_texture");
    return sp;
  }

  void createPrograms() {
    scene = sceneProgram(false);
    ground_pass = sceneProgram(true);
    textured = sceneProgram(false, true);
    depth_program = link(shaders::kDepthVertex, shaders::kDepthFragment);
    resolve_program = link(shaders::kFullscreenVertex, (prelude(false) + shaders::kResolveFragment).c_str());
    depth_light_model = glGetUniformLocation(depth_program, "u_light_model");
    resolve_scene = glGetUniformLocation(resolve_program, "u_scene");
    glGenVertexArrays(1, &empty_vao);
  }

  Eigen::AlignedBox3d bounds(const FrameContent& frame, bool framed_only = false) const {
    Eigen::AlignedBox3d b;
    for (const auto& item : frame.items) {
      if (framed_only && !item.framed) continue;
      const auto& local = meshes.at(item.mesh).bounds;
      if (local.isEmpty()) continue;
      for (int i = 0; i < 8; ++i) b.extend(item.X_WM * local.corner(Eigen::AlignedBox3d::CornerType(i)));
    }
    for (const auto& t : frame.traces)
      for (const auto& p : t.points) b.extend(p);
    return b;
  }

  void drawShadowMap(const FrameContent& frame, const Eigen::AlignedBox3d& b) {
    std::vector<float> key;
    key.reserve(frame.items.size() * 17 + 6);
    for (const auto& item : frame.items) {
      if (!item.casts_shadow) continue;
      key.push_back(float(item.mesh));
      const Eigen::Matrix4f m = item.X_WM.matrix().cast<float>();
      key.insert(key.end(), m.data(), m.data() + 16);
    }
    for (int k = 0; k < 3; ++k) key.insert(key.end(), {float(b.min()[k]), float(b.max()[k])});
    if (key == shadow_key) return;
    shadow_key = std::move(key);

    const Eigen::Vector3d L = options.key_direction.normalized();
    const double radius = std::max(0.5 * b.diagonal().norm(), 1e-3);
    Camera light;
    light.projection = Camera::Projection::Orthographic;
    light.target = b.center();
    light.eye = b.center() + L * (radius * 2.0);
    light.ortho_height = 2.0 * radius;
    light.near_clip = radius * 0.5;
    light.far_clip = radius * 3.5;
    const Eigen::Matrix4d light_vp = light.projectionMatrix(1.0) * light.view();
    light_matrix = toGl(light_vp);

    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    glViewport(0, 0, options.shadow_map_size, options.shadow_map_size);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    glUseProgram(depth_program);
    for (const auto& item : frame.items) {
      if (!item.casts_shadow) continue;
      const GpuMesh& g = meshes[item.mesh];
      const Eigen::Matrix4f m = toGl(light_vp * item.X_WM.matrix());
      glUniformMatrix4fv(depth_light_model, 1, GL_FALSE, m.data());
      glBindVertexArray(g.vao);
      glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  static void setMaterial(const SceneProgram& sp, const Material& m) {
    const Eigen::Vector3f c = toLinear(m.rgba.head<3>());
    glUniform4f(sp.colour, c.x(), c.y(), c.z(), m.rgba.w());
    glUniform3f(sp.material, m.specular, std::max(1.0f, m.shininess), m.emissive);
  }

  static void drawMesh(const SceneProgram& sp, const GpuMesh& g, const Eigen::Isometry3d& X) {
    const Eigen::Matrix4f model = X.matrix().cast<float>();
    const Eigen::Matrix3f normal = X.linear().inverse().transpose().cast<float>();
    glUniformMatrix4fv(sp.model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(sp.normal_matrix, 1, GL_FALSE, normal.data());
    // Culling back faces matters: with MSAA llvmpipe shades every fragment before its depth test.
    const bool cull = g.closed && X.linear().determinant() > 0;
    if (cull)
      glEnable(GL_CULL_FACE);
    else
      glDisable(GL_CULL_FACE);
    glUniform1f(sp.two_sided, cull ? 0.0f : 1.0f);
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
  }

  // Per-frame uniforms of a scene program.
  void setFrame(const SceneProgram& sp, const Eigen::Matrix4f& vp, const Camera& camera,
                const Eigen::Vector3f& fill) const {
    glUseProgram(sp.id);
    glUniformMatrix4fv(sp.view_projection, 1, GL_FALSE, vp.data());
    glUniformMatrix4fv(sp.light_matrix, 1, GL_FALSE, light_matrix.data());
    const Eigen::Vector3f eye = camera.eye.cast<float>();
    glUniform3fv(sp.eye, 1, eye.data());
    glUniform3fv(sp.fill_direction, 1, fill.data());
    glUniform3f(sp.ground, 0.0f, 0.0f, 1.0f);
    if (sp.shadow_map >= 0) glUniform1i(sp.shadow_map, 0);
    if (sp.texture >= 0) glUniform1i(sp.texture, 2);
  }

  bool isTextured(const DrawItem& item) const { return item.material.texture >= 0 && meshes[item.mesh].has_uv; }

  void bindTexture(int texture) const {
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, textures[std::size_t(texture)]);
    glActiveTexture(GL_TEXTURE0);
  }

  // Opaque textured items, with the program that samples their texture.
  void drawTextured(const FrameContent& frame, const Camera& camera, const Eigen::Matrix4f& vp,
                    const Eigen::Vector3f& fill) {
    bool any = false;
    for (const auto& item : frame.items) {
      if (item.material.rgba.w() < 1.0f || !isTextured(item)) continue;
      if (!any) setFrame(textured, vp, camera, fill);
      any = true;
      bindTexture(item.material.texture);
      setMaterial(textured, item.material);
      drawMesh(textured, meshes[item.mesh], item.X_WM);
    }
    if (any) setFrame(scene, vp, camera, fill);
  }

  // Translucent items (opacity < 1) over everything else: farthest first, blended
  // (premultiplied), testing depth without writing it.
  void drawTranslucent(const FrameContent& frame, const Camera& camera, const Eigen::Matrix4f& vp,
                       const Eigen::Vector3f& fill) {
    std::vector<std::pair<double, const DrawItem*>> order;
    for (const auto& item : frame.items)
      if (item.material.rgba.w() < 1.0f)
        order.emplace_back(-(item.X_WM * meshes[item.mesh].bounds.center() - camera.eye).squaredNorm(), &item);
    if (order.empty()) return;
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    setFrame(scene, vp, camera, fill);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    // An overlay that coincides with an opaque surface (collision over visual geometry) wins
    // the depth test instead of fighting it.
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
    for (const auto& [key, item] : order) {
      const bool tex = isTextured(*item);
      const SceneProgram& sp = tex ? textured : scene;
      if (tex) {
        setFrame(textured, vp, camera, fill);
        bindTexture(item->material.texture);
      } else {
        setFrame(scene, vp, camera, fill);
      }
      setMaterial(sp, item->material);
      drawMesh(sp, meshes[item->mesh], item->X_WM);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  void render(const FrameContent& frame, const Camera& camera, Image& out) {
    for (const auto& item : frame.items) {
      if (item.mesh < 0 || std::size_t(item.mesh) >= meshes.size())
        planner::fail("renderer: draw item refers to mesh ", item.mesh, " of ", meshes.size());
      if (item.material.texture >= int(textures.size()))
        planner::fail("renderer: draw item refers to texture ", item.material.texture, " of ", textures.size());
    }
    const int w = options.width, h = options.height;
    const Eigen::AlignedBox3d b = bounds(frame);
    const bool have_scene = !b.isEmpty();
    if (options.shadows && have_scene) drawShadowMap(frame, b);

    glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const double aspect = double(w) / h;
    // The image is drawn upside down (clip y negated) so that GL's bottom-up rows read back
    // top-down with no copy; that mirror turns counter-clockwise triangles clockwise.
    Eigen::Matrix4d flip_y = Eigen::Matrix4d::Identity();
    flip_y(1, 1) = -1.0;
    const Eigen::Matrix4f vp = toGl(flip_y * camera.projectionMatrix(aspect) * camera.view());
    glFrontFace(GL_CW);
    // Fill from the camera's left and a little below the key.
    const Eigen::Vector3d f = camera.forward();
    Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitZ());
    if (right.norm() < 1e-6) right = Eigen::Vector3d::UnitX();
    right.normalize();
    const Eigen::Vector3f fill = (-0.8 * right - 0.5 * f + 0.35 * Eigen::Vector3d::UnitZ()).normalized().cast<float>();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadow_texture);
    setFrame(scene, vp, camera, fill);
    for (const auto& item : frame.items) {
      if (item.material.rgba.w() < 1.0f || isTextured(item)) continue;  // translucent: drawn last
      setMaterial(scene, item.material);
      drawMesh(scene, meshes[item.mesh], item.X_WM);
    }
    drawTextured(frame, camera, vp, fill);
    // Traces: one batch (one upload, one draw) per colour, in the order the colours appear.
    std::vector<Eigen::Vector4f> colours;
    for (const auto& t : frame.traces)
      if (std::find(colours.begin(), colours.end(), t.rgba) == colours.end()) colours.push_back(t.rgba);
    for (const auto& rgba : colours) {
      MeshData all;
      for (const auto& t : frame.traces)
        if (t.rgba == rgba) all.append(tube(t));
      if (all.indices.empty()) continue;
      upload(traces, all, GL_STREAM_DRAW);
      Material m;
      m.rgba = rgba;
      m.emissive = 0.85f;
      setMaterial(scene, m);
      drawMesh(scene, traces, Eigen::Isometry3d::Identity());
    }
    // The ground last: where the scene covers it the depth test rejects it early.
    if (options.ground && have_scene) {
      const double radius = std::max(0.5 * b.diagonal().norm(), 0.05) * 4.0;
      const Eigen::Vector3d centre(b.center().x(), b.center().y(), b.min().z() - 1e-3);
      upload(ground, groundMesh(centre, radius, frame.ground_hole), GL_STREAM_DRAW);
      const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      Material m;
      m.rgba << options.ground_colour, 1.0f;
      m.specular = 0.05f;
      m.shininess = 8.0f;
      setFrame(ground_pass, vp, camera, fill);
      glUniform3f(ground_pass.ground, float(centre.x()), float(centre.y()), float(radius));
      setMaterial(ground_pass, m);
      drawMesh(ground_pass, ground, X);
    }

    drawTranslucent(frame, camera, vp, fill);

    // Resolve with the background into the output target, then read it back.
    glBindFramebuffer(GL_FRAMEBUFFER, output_fbo);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glUseProgram(resolve_program);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(options.samples > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, scene_colour);
    glUniform1i(resolve_scene, 1);
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, output_fbo);
    out.resize(w, h);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) planner::fail("renderer: OpenGL error 0x", std::hex, error, " while drawing");
  }
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.options = options;
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    planner::fail("renderer: image size ", options.width, "x", options.height, " is not within 16x16 .. 8192x8192");
  if (options.samples != 1 && options.samples != 2 && options.samples != 4)
    planner::fail("renderer: MSAA samples must be 1, 2 or 4, not ", options.samples);
  if (options.shadows && (options.shadow_map_size < 64 || options.shadow_map_size > 8192))
    planner::fail("renderer: shadow map size ", options.shadow_map_size, " is not within 64 .. 8192");
  if (options.key_direction.norm() < 1e-9) planner::fail("renderer: the key light direction is zero");
  if (options.raster_threads < 0 || options.raster_threads > 64)
    planner::fail("renderer: raster threads ", options.raster_threads, " is not within 0 .. 64");
  chooseRasterThreads(options.raster_threads);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  r.context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!r.context) planner::fail("renderer: OSMesa could not create an OpenGL 3.3 core context");
  r.default_buffer.assign(8 * 8 * 4, 0);
  r.makeCurrent();
  const char* threads = std::getenv("LP_NUM_THREADS");
  r.info = std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + ", " +
           reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ", " + (threads ? threads : "?") +
           " raster threads";
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (options.samples > max_samples)
    planner::fail("renderer: ", options.samples, "x MSAA asked for, this OpenGL (", r.info, ") gives at most ",
                  max_samples);
  r.createPrograms();
  r.createTargets();
}

Renderer::~Renderer() {
  if (impl_ && impl_->context) {
    impl_->makeCurrent();
    OSMesaDestroyContext(impl_->context);
  }
}

const RenderOptions& Renderer::options() const {
  return impl_->options;
}
std::string Renderer::glInfo() const {
  return impl_->info;
}

int Renderer::addMesh(const MeshData& mesh) {
  if (mesh.positions.size() != mesh.normals.size())
    planner::fail("renderer: mesh has ", mesh.positions.size(), " positions but ", mesh.normals.size(), " normals");
  for (auto i : mesh.indices)
    if (i >= mesh.positions.size())
      planner::fail("renderer: mesh index ", i, " is out of range (", mesh.positions.size(), " vertices)");
  impl_->makeCurrent();
  GpuMesh g;
  upload(g, mesh, GL_STATIC_DRAW);
  impl_->meshes.push_back(g);
  return int(impl_->meshes.size() - 1);
}

int Renderer::addTexture(const Image& image) {
  if (image.empty() || image.width() > 16384 || image.height() > 16384)
    planner::fail("renderer: a texture of ", image.width(), "x", image.height(), " pixels cannot be used");
  impl_->makeCurrent();
  // GL's first row is the bottom one (v = 0): upload the image bottom row first.
  std::vector<std::uint8_t> rows(image.bytes());
  const std::size_t stride = std::size_t(image.width()) * 4;
  for (int y = 0; y < image.height(); ++y)
    std::memcpy(&rows[std::size_t(image.height() - 1 - y) * stride], image.row(y), stride);
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image.width(), image.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rows.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  impl_->textures.push_back(id);
  return int(impl_->textures.size() - 1);
}

Eigen::AlignedBox3d Renderer::meshBounds(int mesh) const {
  return impl_->meshes.at(mesh).bounds;
}
std::size_t Renderer::meshCount() const {
  return impl_->meshes.size();
}
std::size_t Renderer::triangleCount(int mesh) const {
  return std::size_t(impl_->meshes.at(mesh).index_count) / 3;
}
Eigen::AlignedBox3d Renderer::bounds(const FrameContent& frame, bool framed_only) const {
  const Eigen::AlignedBox3d b = impl_->bounds(frame, framed_only);
  return b.isEmpty() && framed_only ? impl_->bounds(frame, false) : b;
}

void Renderer::render(const FrameContent& frame, const Camera& camera, Image& out) {
  impl_->makeCurrent();
  impl_->render(frame, camera, out);
}

}  // namespace taskanim::render
