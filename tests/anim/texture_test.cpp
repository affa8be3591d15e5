// Textured meshes: a diffuse texture named by a mesh file's material is read (PNG or JPEG) and
// drawn through the mesh's texture coordinates, the right way up.
#include <gtest/gtest.h>
#include <unistd.h>

// clang-format off
#include <cstdio>
#include <jpeglib.h>
// clang-format on

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "anim/render/image.hpp"
#include "anim/render/image_file.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/workcell_view.hpp"
#include "planner/model/mesh_file.hpp"
#include "planner/scene/workcell.hpp"
#include "support/robot_fixtures.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;
namespace render = taskanim::render;

namespace {

// Top half red, bottom half blue.
render::Image twoBands(int w, int h) {
  render::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.set(x, y, y < h / 2 ? render::Rgba8{220, 30, 30, 255} : render::Rgba8{30, 40, 220, 255});
  return image;
}

void writeJpeg(const render::Image& image, const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  jpeg_compress_struct info;
  jpeg_error_mgr error;
  info.err = jpeg_std_error(&error);
  jpeg_create_compress(&info);
  jpeg_stdio_dest(&info, file);
  info.image_width = JDIMENSION(image.width());
  info.image_height = JDIMENSION(image.height());
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 95, TRUE);
  jpeg_start_compress(&info, TRUE);
  std::vector<unsigned char> line(std::size_t(image.width()) * 3);
  while (info.next_scanline < info.image_height) {
    const std::uint8_t* row = image.row(int(info.next_scanline));
    for (int x = 0; x < image.width(); ++x)
      for (int c = 0; c < 3; ++c) line[std::size_t(3 * x + c)] = row[4 * x + c];
    unsigned char* rows[1] = {line.data()};
    jpeg_write_scanlines(&info, rows, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  std::fclose(file);
}

// A 0.4 m square standing in the x-z plane facing -y, textured with v up (z up).
fs::path texturedScene(const std::string& image_file) {
  const fs::path dir = fs::temp_directory_path() / ("taskanim_texture_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  testutil::writeText(dir / "card.mtl", "newmtl card\nKd 1 1 1\nmap_Kd " + image_file + "\n");
  testutil::writeText(
      dir / "card.obj",
      "mtllib card.mtl\nv -0.2 0 0\nv 0.2 0 0\nv 0.2 0 0.4\nv -0.2 0 0.4\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 -1 0\nusemtl card\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
  testutil::writeText(
      dir / "card.urdf",
      "<robot name=\"card\"><link name=\"base\"/><link name=\"card\"><visual><geometry><mesh "
      "filename=\"card.obj\"/></geometry></visual></link><joint name=\"turn\" type=\"revolute\"><parent "
      "link=\"base\"/><child link=\"card\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" "
      "effort=\"1\" velocity=\"1\"/></joint></robot>");
  testutil::writeText(
      dir / "scene.yaml",
      "name: card\narms:\n  - name: card\n    urdf: card.urdf\n    end_effector: card\n    ik: numeric\n"
      "    home: [0]\nobject:\n  name: dot\n  mass: 0.1\n  shapes:\n    - {sphere: 0.005}\n"
      "obstacles: []\ninitial:\n  object: {xyz: [0, 3, 0]}\ngoal:\n  object: {xyz: [0, 3, 0]}\n");
  return dir;
}

render::Image renderCard(const fs::path& dir, std::vector<std::string>* warnings = nullptr) {
  const auto cell = planner::loadScene((dir / "scene.yaml").string());
  render::RenderOptions o;
  o.width = 200;
  o.height = 200;
  o.shadows = false;
  o.ground = false;
  render::Renderer renderer(o);
  render::WorkcellView view(*cell, renderer);
  if (warnings) *warnings = view.warnings();
  render::Camera camera;
  camera.eye = Eigen::Vector3d(0, -1.5, 0.2);
  camera.target = Eigen::Vector3d(0, 0, 0.2);
  render::Image image;
  renderer.render(view.frame(cell->initial.config), camera, image);
  return image;
}

bool reddish(render::Rgba8 p) {
  return p[0] > p[2] + 60;
}
bool bluish(render::Rgba8 p) {
  return p[2] > p[0] + 60;
}

// The same card as a GLB (glTF binary: Y up, texture coordinates with v down) whose PNG texture
// is embedded in the file.
void writeGlbCard(const fs::path& path, const std::vector<std::uint8_t>& png) {
  const float pos[12] = {-0.2f, 0, 0, 0.2f, 0, 0, 0.2f, 0.4f, 0, -0.2f, 0.4f, 0};
  const float uv[8] = {0, 1, 1, 1, 1, 0, 0, 0};
  const std::uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
  std::vector<std::uint8_t> bin(92);
  std::memcpy(bin.data(), pos, 48);
  std::memcpy(bin.data() + 48, uv, 32);
  std::memcpy(bin.data() + 80, idx, 12);
  bin.insert(bin.end(), png.begin(), png.end());
  while (bin.size() % 4) bin.push_back(0);
  std::string json =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"material":0}]}],)"
      R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
      R"("textures":[{"source":0}],"images":[{"bufferView":3,"mimeType":"image/png"}],)"
      R"("buffers":[{"byteLength":)" +
      std::to_string(bin.size()) +
      R"(}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},)"
      R"({"buffer":0,"byteOffset":48,"byteLength":32},{"buffer":0,"byteOffset":80,"byteLength":12},)"
      R"({"buffer":0,"byteOffset":92,"byteLength":)" +
      std::to_string(png.size()) +
      R"(}],"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-0.2,0,0],)"
      R"("max":[0.2,0.4,0]},{"bufferView":1,"componentType":5126,"count":4,"type":"VEC2"},)"
      R"({"bufferView":2,"componentType":5123,"count":6,"type":"SCALAR"}]})";
  while (json.size() % 4) json += ' ';
  std::ofstream out(path, std::ios::binary);
  auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
  u32(0x46546C67);
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534A);
  out.write(json.data(), static_cast<std::streamsize>(json.size()));
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942);
  out.write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
}

}  // namespace

TEST(Texture, AGlbsEmbeddedTextureIsDrawnTheRightWayUp) {
  const fs::path dir = texturedScene("unused.png");
  render::writePng(twoBands(64, 64), (dir / "bands.png").string());
  std::ifstream in(dir / "bands.png", std::ios::binary);
  const std::vector<std::uint8_t> png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  writeGlbCard(dir / "card.glb", png);
  const auto parts = planner::loadMeshParts((dir / "card.glb").string());
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].texture, "*0");
  ASSERT_NE(parts[0].embedded, nullptr);
  EXPECT_EQ(parts[0].embedded->height, 0);  // a PNG file's bytes
  // The card in the URDF is now the GLB.
  std::ifstream urdf_in(dir / "card.urdf");
  std::string urdf((std::istreambuf_iterator<char>(urdf_in)), std::istreambuf_iterator<char>());
  urdf.replace(urdf.find("card.obj"), 8, "card.glb");
  testutil::writeText(dir / "card.urdf", urdf);
  std::vector<std::string> warnings;
  const render::Image image = renderCard(dir, &warnings);
  EXPECT_TRUE(warnings.empty()) << (warnings.empty() ? "" : warnings[0]);
  EXPECT_TRUE(reddish(image.at(100, 70)));
  EXPECT_TRUE(bluish(image.at(100, 130)));
  // Broken embedded bytes fall back to the colour, with a warning naming the mesh file.
  EXPECT_ERROR_CONTAINS(render::decodeImage(png.data(), 3, "x.glb texture *0"), "x.glb texture *0");
  fs::remove_all(dir);
}

TEST(Texture, PngAndJpegTexturesAreDrawnTheRightWayUp) {
  for (const std::string format : {"png", "jpg"}) {
    const fs::path dir = texturedScene("bands." + format);
    const render::Image bands = twoBands(64, 64);
    if (format == "png")
      render::writePng(bands, (dir / "bands.png").string());
    else
      writeJpeg(bands, (dir / "bands.jpg").string());
    {  // the same image decoded from memory (an embedded texture) as from its file
      std::ifstream in(dir / ("bands." + format), std::ios::binary);
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const render::Image a = render::decodeImage(bytes.data(), bytes.size(), "bands");
      const render::Image b = render::readImage((dir / ("bands." + format)).string());
      ASSERT_EQ(a.width(), b.width());
      EXPECT_EQ(a.at(10, 5), b.at(10, 5));
      EXPECT_EQ(a.at(10, 60), b.at(10, 60));
    }
    const auto parts = planner::loadMeshParts((dir / "card.obj").string());
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].texture, (dir / ("bands." + format)).string());
    EXPECT_EQ(parts[0].mesh->uvs.size(), parts[0].mesh->vertices.size());
    std::vector<std::string> warnings;
    const render::Image image = renderCard(dir, &warnings);
    EXPECT_TRUE(warnings.empty());
    // The card spans the image's middle; its upper half shows the texture's top band.
    EXPECT_TRUE(reddish(image.at(100, 70))) << format;
    EXPECT_TRUE(bluish(image.at(100, 130))) << format;
    fs::remove_all(dir);
  }
}

TEST(Texture, UnreadableTexturesFallBackToTheColourWithAWarning) {
  const fs::path dir = texturedScene("missing.png");
  std::vector<std::string> warnings;
  const render::Image image = renderCard(dir, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("missing.png: cannot open"), std::string::npos) << warnings[0];
  EXPECT_FALSE(reddish(image.at(100, 70)));
  testutil::writeText(dir / "missing.png", "GIF89a not an image we read");
  EXPECT_ERROR_CONTAINS(render::readImage((dir / "missing.png").string()), "not a PNG or JPEG image");
  testutil::writeText(dir / "broken.jpg", std::string("\xFF\xD8\xFF\xE0", 4) + "truncated");
  EXPECT_ERROR_CONTAINS(render::readImage((dir / "broken.jpg").string()), "JPEG read failed");
  fs::remove_all(dir);
}
