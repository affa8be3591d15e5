#include "anim/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>

#include "anim/render/atomic_file.hpp"
#include "planner/core/error.hpp"

namespace taskanim::render {

Image::Image(int width, int height, Rgba8 fill_colour) {
  resize(width, height);
  fill(fill_colour);
}

void Image::resize(int width, int height) {
  if (width < 0 || height < 0) planner::fail("image size ", width, "x", height, " is negative");
  width_ = width;
  height_ = height;
  pixels_.resize(std::size_t(width) * height * 4);
}

Rgba8 Image::at(int x, int y) const {
  const std::uint8_t* p = row(y) + x * 4;
  return {p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba8 c) {
  std::memcpy(row(y) + x * 4, c.data(), 4);
}

void Image::fill(Rgba8 c) {
  for (std::size_t i = 0; i < pixels_.size(); i += 4) std::memcpy(&pixels_[i], c.data(), 4);
}

namespace {
struct SrgbTables {
  float to_linear[256];
  std::uint8_t to_srgb[4097];
  SrgbTables() {
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      to_linear[i] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    for (int i = 0; i <= 4096; ++i) {
      const double l = i / 4096.0;
      const double c = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
      to_srgb[i] = std::uint8_t(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
    }
  }
};
const SrgbTables& tables() {
  static const SrgbTables t;
  return t;
}
}  // namespace

float srgbToLinear(std::uint8_t v) {
  return tables().to_linear[v];
}
std::uint8_t linearToSrgb(float v) {
  return tables().to_srgb[int(std::lround(std::clamp(v, 0.0f, 1.0f) * 4096.0f))];
}

void Image::blend(int x, int y, Rgba8 c, float alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0.0f) return;
  alpha = std::min(alpha, 1.0f);
  std::uint8_t* p = row(y) + x * 4;
  for (int k = 0; k < 3; ++k) {
    const float dst = srgbToLinear(p[k]), src = srgbToLinear(c[k]);
    p[k] = linearToSrgb(dst + (src - dst) * alpha);
  }
}

void Image::fillRect(int x, int y, int w, int h, Rgba8 c) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width_, x + w), y1 = std::min(height_, y + h);
  const float alpha = c[3] / 255.0f;
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) blend(xx, yy, c, alpha);
}

void Image::paste(const Image& src, int x, int y) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width_, x + src.width()), y1 = std::min(height_, y + src.height());
  if (x1 <= x0) return;
  for (int yy = y0; yy < y1; ++yy)
    std::memcpy(row(yy) + x0 * 4, src.row(yy - y) + (x0 - x) * 4, std::size_t(x1 - x0) * 4);
}

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void pngError(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text) *text = message;
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}
}  // namespace

void writePng(const Image& image, const std::string& path) {
  if (image.empty()) planner::fail(path, ": cannot write an empty image");
  AtomicFile out(path);
  FilePtr file(std::fopen(out.tempPath().c_str(), "wb"));
  if (!file) planner::fail(path, ": cannot write: ", std::strerror(errno));
  std::string message;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    planner::fail(path, ": libpng could not start");
  }
  std::vector<std::uint8_t> rgb(std::size_t(image.width()) * 3);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    planner::fail(path, ": PNG write failed: ", message);
  }
  png_init_io(png, file.get());
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, image.width(), image.height(), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int y = 0; y < image.height(); ++y) {
    const std::uint8_t* src = image.row(y);
    for (int x = 0; x < image.width(); ++x) std::memcpy(&rgb[x * 3], src + x * 4, 3);
    png_write_row(png, rgb.data());
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
    planner::fail(path, ": write failed: ", std::strerror(errno));
  file.reset();
  out.commit();
}

namespace {

// libpng's read of an image whose 8 signature bytes are already taken; `attach` sets the
// source (a file, memory). `what` names it in errors.
Image readPngStream(const std::string& what, const std::function<void(png_structp)>& attach) {
  std::string message;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    planner::fail(what, ": libpng could not start");
  }
  Image image;
  std::vector<png_bytep> rows;  // before setjmp: a longjmp skips destructors
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    planner::fail(what, ": PNG read failed: ", message);
  }
  attach(png);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image.resize(int(png_get_image_width(png, info)), int(png_get_image_height(png, info)));
  rows.resize(std::size_t(image.height()));
  for (int y = 0; y < image.height(); ++y) rows[std::size_t(y)] = image.row(y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

struct MemoryCursor {
  const std::uint8_t* data;
  std::size_t size, at;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t n) {
  auto* c = static_cast<MemoryCursor*>(png_get_io_ptr(png));
  if (n > c->size - c->at) png_error(png, "the data ends early");
  std::memcpy(out, c->data + c->at, n);
  c->at += n;
}

}  // namespace

Image readPng(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) planner::fail(path, ": cannot open: ", std::strerror(errno));
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    planner::fail(path, ": not a PNG file");
  return readPngStream(path, [&](png_structp png) { png_init_io(png, file.get()); });
}

Image decodePng(const std::uint8_t* data, std::size_t size, const std::string& what) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) planner::fail(what, ": not a PNG file");
  MemoryCursor cursor{data, size, 8};
  return readPngStream(what, [&](png_structp png) { png_set_read_fn(png, &cursor, readFromMemory); });
}

}  // namespace taskanim::render
