#pragma once
// An 8-bit sRGB RGBA image, rows top to bottom, and PNG files.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace taskanim::render {

using Rgba8 = std::array<std::uint8_t, 4>;

class Image {
 public:
  Image() = default;
  Image(int width, int height, Rgba8 fill = {0, 0, 0, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  /// Resizes (contents unspecified unless the size is unchanged).
  void resize(int width, int height);

  std::uint8_t* data() { return pixels_.data(); }
  const std::uint8_t* data() const { return pixels_.data(); }
  std::size_t bytes() const { return pixels_.size(); }
  std::uint8_t* row(int y) { return pixels_.data() + std::size_t(y) * width_ * 4; }
  const std::uint8_t* row(int y) const { return pixels_.data() + std::size_t(y) * width_ * 4; }

  Rgba8 at(int x, int y) const;
  void set(int x, int y, Rgba8 c);
  void fill(Rgba8 c);
  /// Composites `c` over the pixel with coverage `alpha` in [0, 1], blending in linear light.
  void blend(int x, int y, Rgba8 c, float alpha);
  /// Fills a rectangle (clipped to the image), blended with `alpha` of the colour's own alpha.
  void fillRect(int x, int y, int w, int h, Rgba8 c);
  /// Copies `src` with its top-left corner at (x, y), clipped.
  void paste(const Image& src, int x, int y);

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

/// sRGB <-> linear light conversions (IEC 61966-2-1), for blending and for tests.
float srgbToLinear(std::uint8_t v);
std::uint8_t linearToSrgb(float v);

/// Writes an RGB PNG (alpha dropped) through a temporary file that is renamed into place, so a
/// failed write never leaves a partial file. Throws planner::Error naming the path.
void writePng(const Image& image, const std::string& path);
/// Reads an 8-bit RGB or RGBA PNG. Throws planner::Error naming the path.
Image readPng(const std::string& path);
/// The same from a PNG file's bytes in memory; `what` names them in errors.
Image decodePng(const std::uint8_t* data, std::size_t size, const std::string& what);

}  // namespace taskanim::render
