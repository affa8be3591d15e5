#pragma once
// Text on images through FreeType, with a font from Debian (fonts-dejavu-core), composited in
// linear light; and the figure overlays of the thesis's result rows: a panel label "(a)", the
// time, a caption.

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "anim/render/image.hpp"

namespace taskanim::render {

class Font {
 public:
  /// Opens a TrueType/OpenType file. Throws planner::Error naming the path.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// DejaVu Sans (or its bold) from the Debian package, or the file named by $TASKANIM_FONT
  /// (regular) / $TASKANIM_FONT_BOLD. Throws planner::Error listing where it looked.
  static std::string defaultPath(bool bold = false);
  const std::string& path() const { return path_; }

  struct Extent {
    int width = 0;    ///< advance width in pixels
    int ascent = 0;   ///< above the baseline
    int descent = 0;  ///< below it (positive)
  };
  Extent measure(const std::string& utf8, int pixel_size) const;
  /// Draws text with its baseline starting at (x, y); returns the advance width.
  int draw(Image& image, int x, int y, const std::string& utf8, int pixel_size, Rgba8 colour) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

/// What a frame or panel is labelled with.
struct Overlay {
  std::string panel_label;     ///< "(a)": top left, bold
  std::optional<double> time;  ///< seconds: top right, "t = 1.25 s"
  std::string caption;         ///< bottom centre on a translucent band
};

/// The fonts overlays use, opened once.
struct OverlayFonts {
  OverlayFonts();
  Font regular;
  Font bold;
};

/// A text that fits `width` pixels: its font shrunk down to 3/4 of `size`, then cut at the end
/// ("..."). The text and the size to draw it at.
std::pair<std::string, int> fitText(const Font& font, std::string text, int size, int width);

/// Draws the overlay with sizes relative to the image height; a panel label too long for the
/// space left of the time is shrunk, then cut (fitText).
void drawOverlay(Image& image, const Overlay& overlay, const OverlayFonts& fonts);

/// "(a)", "(b)", ... "(z)", "(aa)", ...
std::string panelLabel(int index);

}  // namespace taskanim::render
