// Pixel-level facts about the renderer (not byte-golden images, which change with every Mesa):
// silhouette areas against an independent pinhole projection, background and object colours,
// depth order, shadows, traces, overlays, PNG files.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "anim/render/camera.hpp"
#include "anim/render/contact_sheet.hpp"
#include "anim/render/image.hpp"
#include "anim/render/mesh.hpp"
#include "anim/render/renderer.hpp"
#include "anim/render/text.hpp"
#include "anim/render/view_settings.hpp"
#include "anim/render/workcell_view.hpp"
#include "planner/scene/workcell.hpp"
#include "test_util.hpp"

namespace render = taskanim::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A pinhole camera written out here, independent of render::Camera.
Eigen::Vector2d pinhole(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_deg, int w, int h,
                        const Eigen::Vector3d& p) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d r = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = r.cross(f);
  const Eigen::Vector3d d = p - eye;
  const double focal = 0.5 * h / std::tan(fov_deg * kPi / 360.0);
  return {0.5 * w + focal * d.dot(r) / d.dot(f), 0.5 * h - focal * d.dot(u) / d.dot(f)};
}

// Area of the convex hull of points (monotone chain + shoelace).
double hullArea(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  double area = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(area) / 2;
}

render::RenderOptions plainOptions(int w, int h) {
  render::RenderOptions o;
  o.width = w;
  o.height = h;
  o.shadows = false;
  o.ground = false;
  o.background_top = o.background_bottom = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  return o;
}

render::DrawItem flat(int mesh, const Eigen::Vector3d& at, const Eigen::Vector3f& rgb) {
  render::DrawItem d;
  d.mesh = mesh;
  d.X_WM.translation() = at;
  d.material.rgba << rgb, 1.0f;
  d.material.emissive = 1.0f;
  return d;
}

int brightness(const render::Rgba8& c) {
  return c[0] + c[1] + c[2];
}

}  // namespace

TEST(Render, UnitCubeCoversItsProjectedAreaWithinTwoPercent) {
  const int w = 640, h = 480;
  render::Renderer renderer(plainOptions(w, h));
  const int cube = renderer.addMesh(render::boxMesh(Eigen::Vector3d::Ones()));
  render::FrameContent frame;
  frame.items.push_back(flat(cube, Eigen::Vector3d::Zero(), {1.0f, 0.0f, 0.0f}));
  const Eigen::Vector3d eye(3.0, 2.2, 1.8), target(0.1, -0.05, 0.0);
  const double fov = 35.0;
  render::Image image;
  renderer.render(frame, render::Camera::lookAt(eye, target, fov), image);
  ASSERT_EQ(image.width(), w);
  ASSERT_EQ(image.height(), h);

  // Coverage per pixel from the green channel, blended in linear light between the grey
  // background (as drawn in a corner) and the red cube (G = 0).
  const float bg = render::srgbToLinear(image.at(0, 0)[1]);
  EXPECT_NEAR(image.at(0, 0)[1], 128, 1);
  double covered = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) covered += std::clamp(1.0 - render::srgbToLinear(image.at(x, y)[1]) / bg, 0.0, 1.0);
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(
        pinhole(eye, target, fov, w, h, Eigen::Vector3d(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5)));
  const double expected = hullArea(corners);
  EXPECT_GT(expected, 0.05 * w * h);  // the test means something: a large part of the image
  EXPECT_NEAR(covered, expected, 0.02 * expected) << "covered " << covered << " px, projected " << expected << " px";

  // And render::Camera::project agrees with the pinhole model.
  const auto c = render::Camera::lookAt(eye, target, fov);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    EXPECT_LT((c.project(p, w, h).head<2>() - pinhole(eye, target, fov, w, h, p)).norm(), 1e-9);
  }
}

TEST(Render, BackgroundGradientAndObjectColoursLandWhereExpected) {
  render::RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.shadows = false;
  o.ground = false;
  o.background_top = {0.2f, 0.3f, 0.6f};
  o.background_bottom = {0.9f, 0.8f, 0.7f};
  render::Renderer renderer(o);
  const int cube = renderer.addMesh(render::boxMesh(Eigen::Vector3d::Constant(0.4)));
  render::FrameContent frame;
  frame.items.push_back(flat(cube, Eigen::Vector3d(0, -0.6, 0), {0.0f, 0.8f, 0.1f}));
  frame.items.push_back(flat(cube, Eigen::Vector3d(0, 0.6, 0), {0.9f, 0.1f, 0.7f}));
  const auto camera = render::Camera::lookAt({4, 0, 0}, {0, 0, 0}, 35);
  render::Image image;
  renderer.render(frame, camera, image);
  // sRGB-correct: the stored bytes are the sRGB colours asked for (top row ~ top colour).
  auto near = [](render::Rgba8 c, Eigen::Vector3f srgb, int tolerance) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(int(c[k]) - int(std::lround(srgb[k] * 255))) > tolerance) return false;
    return true;
  };
  EXPECT_TRUE(near(image.at(5, 0), o.background_top, 2));
  EXPECT_TRUE(near(image.at(5, o.height - 1), o.background_bottom, 2));
  // Flat (emissive) colours come out as given, at the projections of the cubes' centres; the
  // camera looks along -x with z up, so +y is on the right of the image.
  const Eigen::Vector3d left = camera.project({0, -0.6, 0}, o.width, o.height);
  const Eigen::Vector3d right = camera.project({0, 0.6, 0}, o.width, o.height);
  EXPECT_LT(left.x(), right.x());
  EXPECT_TRUE(near(image.at(int(left.x()), int(left.y())), {0.0f, 0.8f, 0.1f}, 2));
  EXPECT_TRUE(near(image.at(int(right.x()), int(right.y())), {0.9f, 0.1f, 0.7f}, 2));
}

TEST(Render, LitObjectsKeepTheirHueAndFacesDiffer) {
  render::RenderOptions o = plainOptions(320, 240);
  render::Renderer renderer(o);
  const int cube = renderer.addMesh(render::boxMesh(Eigen::Vector3d::Ones()));
  render::FrameContent frame;
  render::DrawItem d;
  d.mesh = cube;
  d.material.rgba << 0.85f, 0.2f, 0.1f, 1.0f;
  frame.items.push_back(d);
  const Eigen::Vector3d eye(3, -2.5, 2.2);
  const auto camera = render::Camera::lookAt(eye, Eigen::Vector3d::Zero(), 35);
  render::Image image;
  renderer.render(frame, camera, image);
  // The centres of the three visible faces: top (+z), front (-y) and side (+x).
  std::vector<render::Rgba8> faces;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0, -0.5, 0), Eigen::Vector3d(0.5, 0, 0)}) {
    const auto px = camera.project(p, o.width, o.height);
    faces.push_back(image.at(int(px.x()), int(px.y())));
  }
  for (const auto& c : faces) {
    EXPECT_GT(c[0], c[1] + 20) << "red stays dominant";
    EXPECT_GT(c[0], c[2] + 20);
  }
  // The key light comes from -x, -y, above: the +x face, turned away from it, is the darkest.
  EXPECT_LT(brightness(faces[2]), brightness(faces[1]));
  EXPECT_LT(brightness(faces[2]), brightness(faces[0]));
}

TEST(Render, NearerObjectsHideFartherOnes) {
  render::Renderer renderer(plainOptions(320, 240));
  const int cube = renderer.addMesh(render::boxMesh(Eigen::Vector3d::Constant(0.5)));
  render::FrameContent frame;
  frame.items.push_back(flat(cube, {0.5, 0, 0}, {1, 0, 0}));   // red at +x
  frame.items.push_back(flat(cube, {-0.5, 0, 0}, {0, 0, 1}));  // blue at -x
  render::Image image;
  for (const double side : {1.0, -1.0}) {
    const auto camera = render::Camera::lookAt({4 * side, 0.3, 0.2}, Eigen::Vector3d::Zero(), 30);
    renderer.render(frame, camera, image);
    const auto c = camera.project(Eigen::Vector3d::Zero(), 320, 240);
    const render::Rgba8 p = image.at(int(c.x()), int(c.y()));
    if (side > 0) {
      EXPECT_GT(p[0], 240);
      EXPECT_LT(p[2], 15);
    } else {
      EXPECT_GT(p[2], 240);
      EXPECT_LT(p[0], 15);
    }
  }
}

TEST(Render, AShadowDarkensTheFloorUnderTheCasterOnly) {
  render::RenderOptions o;
  o.width = 480;
  o.height = 360;
  o.key_direction = {0, 0, 1};  // straight down: the shadow falls directly below the cube
  render::Image lit, shadowed;
  const Eigen::Vector3d eye(3, 0.4, 1.6), target(0, 0, 0.4);
  for (const bool shadows : {false, true}) {
    o.shadows = shadows;
    render::Renderer renderer(o);
    const int floor = renderer.addMesh(render::boxMesh({3, 3, 0.02}));
    const int cube = renderer.addMesh(render::boxMesh(Eigen::Vector3d::Constant(0.4)));
    render::FrameContent frame;
    render::DrawItem f;
    f.mesh = floor;
    f.X_WM.translation() = Eigen::Vector3d(0, 0, -0.01);
    f.material.rgba << 0.8f, 0.8f, 0.8f, 1.0f;
    frame.items.push_back(f);
    render::DrawItem c = f;
    c.mesh = cube;
    c.X_WM.translation() = Eigen::Vector3d(0, 0, 1.0);
    frame.items.push_back(c);
    renderer.render(frame, render::Camera::lookAt(eye, target, 40), shadows ? shadowed : lit);
  }
  const auto camera = render::Camera::lookAt(eye, target, 40);
  const auto under = camera.project({0, 0, 0}, o.width, o.height);
  const auto away = camera.project({0.9, 0.9, 0}, o.width, o.height);
  const int in_lit = brightness(lit.at(int(under.x()), int(under.y())));
  const int in_shadow = brightness(shadowed.at(int(under.x()), int(under.y())));
  EXPECT_LT(in_shadow, 0.7 * in_lit) << "under the cube: " << in_shadow << " with shadows, " << in_lit << " without";
  EXPECT_NEAR(brightness(shadowed.at(int(away.x()), int(away.y()))), brightness(lit.at(int(away.x()), int(away.y()))),
              6);
}

TEST(Render, TracesAreDrawnAlongTheirPoints) {
  render::Renderer renderer(plainOptions(320, 240));
  render::FrameContent frame;
  render::Trace t;
  for (int i = 0; i <= 20; ++i) t.points.emplace_back(-0.8 + 0.08 * i, 0.2 * std::sin(0.3 * i), 0);
  t.radius = 0.02;
  t.rgba << 1.0f, 0.5f, 0.0f, 1.0f;
  frame.traces.push_back(t);
  const auto camera = render::Camera::lookAt({0, -3, 0.5}, {0, 0, 0}, 35);
  render::Image image;
  renderer.render(frame, camera, image);
  int on = 0;
  for (std::size_t i = 0; i + 1 < t.points.size(); ++i) {
    const auto px = camera.project(0.5 * (t.points[i] + t.points[i + 1]), 320, 240);
    const auto c = image.at(int(px.x()), int(px.y()));
    on += c[0] > 200 && c[1] > 80 && c[1] < 170 && c[2] < 60;
  }
  EXPECT_GE(on, 18);
}

TEST(Render, WorkcellViewDrawsEveryShapeAndFramesTheCell) {
  const auto cell = planner::loadScene(testutil::sourcePath("assets/scenes/three_puma_box.yaml"));
  render::RenderOptions o;
  o.width = 400;
  o.height = 300;
  render::Renderer renderer(o);
  render::WorkcellView view(*cell, renderer);
  const render::FrameContent frame = view.frame(cell->initial.config);
  std::size_t shapes = cell->object.shapes.size();
  for (const auto& ob : cell->obstacles) shapes += ob.shapes.size();
  for (const auto& arm : cell->arms)
    for (int l = 0; l < arm.model->numLinks(); ++l) shapes += arm.model->link(l).visuals.size();
  EXPECT_EQ(frame.items.size(), shapes);
  // The floor slab does not count for framing; every arm base and the box do.
  const auto framed = renderer.bounds(frame, true), all = renderer.bounds(frame, false);
  EXPECT_LT(framed.sizes().x(), all.sizes().x());
  EXPECT_TRUE(framed.contains(cell->initial.config.object.translation()));
  for (const auto& arm : cell->arms) EXPECT_TRUE(framed.contains(arm.X_WB.translation())) << arm.name;
  EXPECT_FALSE(frame.ground_hole.isEmpty());
  // Framing keeps the whole cell inside the image.
  const auto camera = render::CameraSpec().resolve(framed, 400.0 / 300.0);
  for (int i = 0; i < 8; ++i) {
    const auto p = camera.project(framed.corner(Eigen::AlignedBox3d::CornerType(i)), 400, 300);
    EXPECT_GE(p.x(), 0);
    EXPECT_LE(p.x(), 400);
    EXPECT_GE(p.y(), 0);
    EXPECT_LE(p.y(), 300);
  }
  render::Image image;
  renderer.render(frame, camera, image);
  // The orange box is visible at its projected centre.
  const auto c = camera.project(cell->initial.config.object.translation(), 400, 300);
  const auto px = image.at(int(c.x()), int(c.y()));
  EXPECT_GT(px[0], px[2] + 60) << int(px[0]) << "," << int(px[1]) << "," << int(px[2]);
  EXPECT_THROW(view.frame(planner::SystemConfig{}), planner::Error);
}

TEST(Render, OptionsOutOfRangeAreRejected) {
  render::RenderOptions o;
  o.samples = 3;
  EXPECT_ERROR_CONTAINS(render::Renderer{o}, "MSAA samples must be 1, 2 or 4, not 3");
  o = {};
  o.width = 8;
  EXPECT_ERROR_CONTAINS(render::Renderer{o}, "image size 8x720");
  render::Renderer r(plainOptions(64, 64));
  render::FrameContent frame;
  frame.items.push_back(render::DrawItem{});
  render::Image image;
  EXPECT_ERROR_CONTAINS(r.render(frame, render::Camera(), image), "refers to mesh -1");
}

TEST(Camera, FramingShowsEveryCornerAndTopViewIsOrthographic) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -0.5, 0), Eigen::Vector3d(2, 0.7, 1.2));
  for (const double az : {0.0, 37.0, 90.0, 200.0})
    for (const double el : {5.0, 30.0, 70.0}) {
      const auto c = render::Camera::framing(box, az, el, 16.0 / 9.0, 35.0, 1.0);
      double extreme = 0;
      for (int i = 0; i < 8; ++i) {
        const auto p = c.project(box.corner(Eigen::AlignedBox3d::CornerType(i)), 1600, 900);
        EXPECT_GE(p.x(), -1e-6);
        EXPECT_LE(p.x(), 1600 + 1e-6);
        EXPECT_GE(p.y(), -1e-6);
        EXPECT_LE(p.y(), 900 + 1e-6);
        extreme = std::max({extreme, std::abs(p.x() - 800) / 800, std::abs(p.y() - 450) / 450});
      }
      EXPECT_NEAR(extreme, 1.0, 1e-6) << "tight: some corner touches the border (az " << az << ", el " << el << ")";
    }
  const auto top = render::Camera::topView(box, 2.0);
  EXPECT_EQ(top.projection, render::Camera::Projection::Orthographic);
  const auto a = top.project({-1, -0.5, 0}, 200, 100), b = top.project({2, 0.7, 1.2}, 200, 100);
  EXPECT_LT(a.x(), b.x());  // +x right
  EXPECT_GT(a.y(), b.y());  // +y up
  EXPECT_ERROR_CONTAINS(render::Camera::lookAt({1, 1, 1}, {1, 1, 1}), "eye and target are the same point");
  EXPECT_ERROR_CONTAINS(render::CameraSpec::parse("sideways"), "camera 'sideways'");
  EXPECT_ERROR_CONTAINS(render::CameraSpec::parse("10,95"), "elevation 95");
  const auto spec = render::CameraSpec::parse("-30,20");
  EXPECT_DOUBLE_EQ(spec.azimuth, -30);
  EXPECT_DOUBLE_EQ(spec.elevation, 20);
  // An orbit keeps its distance and comes back to where it started.
  const auto o0 = spec.orbit(box, 1.5, 0.0), o1 = spec.orbit(box, 1.5, 0.37), o2 = spec.orbit(box, 1.5, 1.0);
  EXPECT_NEAR((o0.eye - o0.target).norm(), (o1.eye - o1.target).norm(), 1e-9);
  EXPECT_LT((o0.eye - o2.eye).norm(), 1e-9);
}

TEST(Mesh, PrimitivesAreClosedOutwardAndHaveTheirVolume) {
  const auto box = render::boxMesh({1, 2, 3});
  EXPECT_TRUE(box.isClosed());
  EXPECT_NEAR(box.signedVolume(), 6.0, 1e-9);
  const auto cyl = render::cylinderMesh(0.5, 2.0, 64);
  EXPECT_TRUE(cyl.isClosed());
  EXPECT_NEAR(cyl.signedVolume(), kPi * 0.25 * 2.0, 0.01 * kPi * 0.5);
  const auto sphere = render::sphereMesh(1.0, 64);
  EXPECT_TRUE(sphere.isClosed());
  EXPECT_NEAR(sphere.signedVolume(), 4.0 / 3.0 * kPi, 0.01 * 4.0);
  // Normals point away from the centre.
  for (std::size_t i = 0; i < sphere.positions.size(); ++i)
    EXPECT_GT(sphere.normals[i].dot(sphere.positions[i]), 0.99f);
  auto flipped = box;
  flipped.flip();
  EXPECT_NEAR(flipped.signedVolume(), -6.0, 1e-9);
  EXPECT_NEAR(box.bounds().sizes().z(), 3.0, 1e-9);
}

TEST(Mesh, SmoothNormalsStaySharpAtCreases) {
  // A cube as a shared-vertex triangle mesh: 8 vertices, 12 triangles. Its 90-degree edges are
  // creases, so every corner splits into three vertices with the faces' normals.
  planner::TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    cube.triangles.emplace_back(f[0], f[1], f[2]);
    cube.triangles.emplace_back(f[0], f[2], f[3]);
  }
  const auto sharp = render::smoothMesh(cube, 40.0);
  EXPECT_EQ(sharp.positions.size(), 24u);
  EXPECT_TRUE(sharp.isClosed());
  for (const auto& n : sharp.normals) EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0f, 1e-6f);
  // With a crease angle above 90 degrees the corners are shared and normals are diagonal.
  const auto smooth = render::smoothMesh(cube, 100.0);
  EXPECT_EQ(smooth.positions.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(smooth.normals[i].dot(smooth.positions[i].normalized()), 1.0f, 1e-5f);
}

TEST(Image, PngRoundTripsAndFailedWritesLeaveNothing) {
  render::Image image(37, 21, {10, 20, 30, 255});
  for (int x = 0; x < 37; ++x) image.set(x, 5, {250, uint8_t(x * 6), 3, 255});
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.png").string();
  render::writePng(image, path);
  const render::Image back = render::readPng(path);
  ASSERT_EQ(back.width(), 37);
  ASSERT_EQ(back.height(), 21);
  EXPECT_EQ(std::vector<uint8_t>(back.data(), back.data() + back.bytes()),
            std::vector<uint8_t>(image.data(), image.data() + image.bytes()));
  EXPECT_ERROR_CONTAINS(render::writePng(image, (dir / "missing" / "b.png").string()), "missing/b.png: cannot write");
  EXPECT_ERROR_CONTAINS(render::readPng((dir / "none.png").string()), "none.png: cannot open");
  std::FILE* f = std::fopen((dir / "text.png").c_str(), "w");
  std::fputs("not a png", f);
  std::fclose(f);
  EXPECT_ERROR_CONTAINS(render::readPng((dir / "text.png").string()), "text.png: not a PNG file");
  // Only the files written on purpose are there: no temporaries.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2u);
  std::filesystem::remove_all(dir);
}

TEST(Text, FreeTypeDrawsWhereItMeasuresAndOverlaysLabelTheFrame) {
  const render::OverlayFonts fonts;
  EXPECT_NE(fonts.regular.path().find("DejaVuSans"), std::string::npos);
  render::Image image(400, 120, {255, 255, 255, 255});
  const auto e = fonts.regular.measure("Koga 1994", 30);
  EXPECT_GT(e.width, 100);
  EXPECT_GT(e.ascent, 15);
  const int advance = fonts.regular.draw(image, 10, 60, "Koga 1994", 30, {0, 0, 0, 255});
  EXPECT_EQ(advance, e.width);
  int inked = 0, outside = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 400; ++x) {
      const bool dark = image.at(x, y)[0] < 128;
      const bool inside = x >= 10 && x <= 10 + e.width + 2 && y >= 60 - e.ascent && y <= 60 + e.descent;
      inked += dark && inside;
      outside += dark && !inside;
    }
  EXPECT_GT(inked, 200);
  EXPECT_EQ(outside, 0);

  render::Image frame(320, 240, {200, 200, 200, 255});
  render::drawOverlay(frame, {"(b)", 1.25, "a caption"}, fonts);
  auto darkIn = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += frame.at(x, y)[0] < 100;
    return n;
  };
  EXPECT_GT(darkIn(0, 0, 60, 30), 20);     // "(b)" top left
  EXPECT_GT(darkIn(220, 0, 320, 30), 20);  // "t = 1.25 s" top right
  EXPECT_LT(frame.at(160, 235)[0], 150);   // the caption band darkens the bottom
  EXPECT_EQ(frame.at(160, 120)[0], 200);   // the middle untouched
  EXPECT_EQ(render::panelLabel(0), "(a)");
  EXPECT_EQ(render::panelLabel(25), "(z)");
  EXPECT_EQ(render::panelLabel(26), "(aa)");
  EXPECT_ERROR_CONTAINS(render::Font("/nonexistent/font.ttf"), "/nonexistent/font.ttf: font file not found");
}

// A text fits its width: whole when it can, shrunk down to 3/4 size, then cut with "...". A
// video frame's long segment label stays left of its time.
TEST(Overlay, LongTextsAreShrunkThenCutToFit) {
  const render::OverlayFonts fonts;
  const auto [whole, size] = render::fitText(fonts.regular, "grasp", 20, 400);
  EXPECT_EQ(whole, "grasp");
  EXPECT_EQ(size, 20);
  const std::string long_text = "person.right right_palm_right_0, person.left left_palm_left_0, robot robot_top_0";
  const auto [cut, small] = render::fitText(fonts.regular, long_text, 20, 200);
  EXPECT_EQ(small, 15);
  ASSERT_GE(cut.size(), 4u);
  EXPECT_EQ(cut.substr(cut.size() - 3), "...");
  EXPECT_LE(fonts.regular.measure(cut, small).width, 200);
  // Drawn on a frame with a time, the label leaves the time's corner as it was without it.
  render::Image with(640, 360), without(640, 360);
  for (auto* image : {&with, &without})
    for (int y = 0; y < 360; ++y)
      for (int x = 0; x < 640; ++x) image->set(x, y, {255, 255, 255, 255});
  render::drawOverlay(with, {long_text, 1.25, ""}, fonts);
  render::drawOverlay(without, {"", 1.25, ""}, fonts);
  for (int y = 0; y < 40; ++y)
    for (int x = 520; x < 640; ++x) ASSERT_EQ(with.at(x, y), without.at(x, y)) << x << "," << y;
}

TEST(ContactSheet, LaysPanelsOutInAGridWithCaptions) {
  const render::OverlayFonts fonts;
  std::vector<render::Image> panels;
  for (int i = 0; i < 5; ++i) panels.emplace_back(100, 60, render::Rgba8{uint8_t(40 * i), 0, 0, 255});
  render::SheetOptions o;
  o.columns = 3;
  o.gap = 10;
  const auto sheet = render::composeSheet(panels, {"a", "b", "c", "d", "e"}, o, fonts);
  EXPECT_EQ(sheet.width(), 10 + 3 * 110);
  // Two rows; panel 4 is the second of the second row.
  const int row_h = (sheet.height() - 10) / 2;
  EXPECT_EQ(sheet.at(10 + 110 + 50, 10 + row_h + 30)[0], 160);
  EXPECT_EQ(sheet.at(10 + 50, 10 + 30)[0], 0);
  // A caption longer than its panel is wide stays within the panel's column (smaller, then cut):
  // the gap between the first two columns stays paper-white under the captions.
  const std::string long_caption(80, 'W');
  const auto wide = render::composeSheet(panels, {long_caption, "b", "c", "d", "e"}, o, fonts);
  const render::Rgba8 paper = o.paper;
  for (int y = 10 + 60 + 2; y < row_h; ++y)
    for (int x = 10 + 100 + 2; x < 10 + 110 - 2; ++x)
      ASSERT_EQ(wide.at(x, y)[0], paper[0]) << "ink in the gap at " << x << "," << y;
  EXPECT_ERROR_CONTAINS(render::composeSheet({}, {}, o, fonts), "no panels");
  panels[2] = render::Image(50, 60);
  EXPECT_ERROR_CONTAINS(render::composeSheet(panels, {}, o, fonts), "panel 2 is 50x60, panel 0 is 100x60");
}

TEST(ViewSettings, SceneViewSectionIsReadWithLocatedErrors) {
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_view_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    const auto p = (dir / name).string();
    std::FILE* f = std::fopen(p.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return p;
  };
  const auto good = render::readViewSettings(
      write("good.yaml", "name: x\nview:\n  azimuth: 40\n  elevation: 20\n  fov: 50\n  caption: Figure 4.3\n"));
  EXPECT_DOUBLE_EQ(*good.azimuth, 40);
  EXPECT_DOUBLE_EQ(*good.fov, 50);
  EXPECT_EQ(good.caption, "Figure 4.3");
  EXPECT_FALSE(render::readViewSettings(write("none.yaml", "name: x\n")).azimuth);
  EXPECT_TRUE(render::readViewSettings(write("top.yaml", "view: {projection: top}\n")).top);
  EXPECT_ERROR_CONTAINS(render::readViewSettings(write("bad1.yaml", "name: x\nview:\n  elevation: 95\n")),
                        "bad1.yaml:3:14: error: view: elevation (degrees): 95 is not within");
  EXPECT_ERROR_CONTAINS(render::readViewSettings(write("bad2.yaml", "view:\n  zoom: 2\n")),
                        "bad2.yaml:2:3: error: view: unknown key 'zoom'");
  EXPECT_ERROR_CONTAINS(render::readViewSettings(write("bad3.yaml", "view:\n  eye: [1, 2]\n")),
                        "bad3.yaml:2:8: error: view: eye: expected [x, y, z]");
  EXPECT_ERROR_CONTAINS(render::readViewSettings(write("bad4.yaml", "view:\n  eye: [1, 2, 3]\n")),
                        "eye and target go together");
  EXPECT_ERROR_CONTAINS(render::readViewSettings(write("bad5.yaml", "view:\n  fov: wide\n")),
                        "fov (degrees): expected a number, got 'wide'");
  std::filesystem::remove_all(dir);
}
