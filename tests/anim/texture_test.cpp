// Textured meshes: a diffuse texture named by a mesh file's material is read (PNG or JPEG) and
// drawn through the mesh's texture coordinates, the right way up.
#include <gtest/gtest.h>
#include <unistd.h>

// clang-format off
#include <cstdio>
#include <jpeglib.h>
// clang-format on

#include <filesystem>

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

}  // namespace

TEST(Texture, PngAndJpegTexturesAreDrawnTheRightWayUp) {
  for (const std::string format : {"png", "jpg"}) {
    const fs::path dir = texturedScene("bands." + format);
    const render::Image bands = twoBands(64, 64);
    if (format == "png")
      render::writePng(bands, (dir / "bands.png").string());
    else
      writeJpeg(bands, (dir / "bands.jpg").string());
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
