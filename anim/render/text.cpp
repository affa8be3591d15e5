#include "anim/render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "planner/core/error.hpp"

namespace taskanim::render {
namespace {

std::vector<char32_t> decodeUtf8(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + extra >= s.size()) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    bool bad = false;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) bad = true;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(bad ? U'\uFFFD' : cp);
    i += bad ? 1 : extra + 1;
  }
  return out;
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  mutable std::mutex mutex;  // FreeType faces are not thread-safe
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path) {
  if (FT_Init_FreeType(&impl_->library) != 0) planner::fail("FreeType could not start");
  if (!exists(path)) {
    FT_Done_FreeType(impl_->library);
    planner::fail(path, ": font file not found");
  }
  if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    planner::fail(path, ": not a font FreeType can read");
  }
}

Font::~Font() {
  if (impl_->face) FT_Done_Face(impl_->face);
  if (impl_->library) FT_Done_FreeType(impl_->library);
}

std::string Font::defaultPath(bool bold) {
  if (const char* env = std::getenv(bold ? "TASKANIM_FONT_BOLD" : "TASKANIM_FONT")) return env;
  const char* const dirs[] = {"/usr/share/fonts/truetype/dejavu/", "/usr/share/fonts/dejavu/",
                              "/usr/local/share/fonts/"};
  const std::string name = bold ? "DejaVuSans-Bold.ttf" : "DejaVuSans.ttf";
  std::string looked;
  for (const char* d : dirs) {
    const std::string p = d + name;
    if (exists(p)) return p;
    looked += looked.empty() ? p : ", " + p;
  }
  planner::fail("font ", name, " not found (looked at ", looked,
                "); install the Debian package fonts-dejavu-core or set TASKANIM_FONT");
}

Font::Extent Font::measure(const std::string& utf8, int pixel_size) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  FT_Face face = impl_->face;
  FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixel_size));
  Extent e;
  e.ascent = int(face->size->metrics.ascender >> 6);
  e.descent = int(-face->size->metrics.descender >> 6);
  FT_UInt previous = 0;
  for (char32_t cp : decodeUtf8(utf8)) {
    const FT_UInt glyph = FT_Get_Char_Index(face, cp);
    if (previous && glyph && FT_HAS_KERNING(face)) {
      FT_Vector k;
      FT_Get_Kerning(face, previous, glyph, FT_KERNING_DEFAULT, &k);
      e.width += int(k.x >> 6);
    }
    if (FT_Load_Glyph(face, glyph, FT_LOAD_DEFAULT) == 0) e.width += int(face->glyph->advance.x >> 6);
    previous = glyph;
  }
  return e;
}

int Font::draw(Image& image, int x, int y, const std::string& utf8, int pixel_size, Rgba8 colour) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  FT_Face face = impl_->face;
  FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixel_size));
  int pen = x;
  FT_UInt previous = 0;
  for (char32_t cp : decodeUtf8(utf8)) {
    const FT_UInt glyph = FT_Get_Char_Index(face, cp);
    if (previous && glyph && FT_HAS_KERNING(face)) {
      FT_Vector k;
      FT_Get_Kerning(face, previous, glyph, FT_KERNING_DEFAULT, &k);
      pen += int(k.x >> 6);
    }
    previous = glyph;
    if (FT_Load_Glyph(face, glyph, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    const float alpha = colour[3] / 255.0f;
    for (unsigned r = 0; r < bm.rows; ++r)
      for (unsigned c = 0; c < bm.width; ++c) {
        const unsigned char cov = bm.buffer[r * bm.pitch + c];
        if (cov) image.blend(pen + g->bitmap_left + int(c), y - g->bitmap_top + int(r), colour, alpha * cov / 255.0f);
      }
    pen += int(g->advance.x >> 6);
  }
  return pen - x;
}

std::pair<std::string, int> fitText(const Font& font, std::string text, int size, int width) {
  for (int s = size; s >= size * 3 / 4; --s)
    if (font.measure(text, s).width <= width) return {text, s};
  const int s = size * 3 / 4;
  while (text.size() > 1 && font.measure(text + "...", s).width > width) text.pop_back();
  return {text + "...", s};
}

OverlayFonts::OverlayFonts() : regular(Font::defaultPath(false)), bold(Font::defaultPath(true)) {}

std::string panelLabel(int index) {
  std::string letters;
  for (int i = index; i >= 0; i = i / 26 - 1) letters.insert(letters.begin(), char('a' + i % 26));
  return "(" + letters + ")";
}

void drawOverlay(Image& image, const Overlay& overlay, const OverlayFonts& fonts) {
  const int h = image.height(), w = image.width();
  const int size = std::max(10, h / 24);
  const int pad = std::max(4, h / 48);
  const Rgba8 ink{30, 32, 38, 255};
  int time_width = 0;
  if (overlay.time) {
    char text[64];
    std::snprintf(text, sizeof text, "t = %.2f s", *overlay.time);
    const auto e = fonts.regular.measure(text, size);
    time_width = e.width;
    fonts.regular.draw(image, w - pad - e.width, pad + e.ascent, text, size, ink);
  }
  if (!overlay.panel_label.empty()) {
    const int room = w - 2 * pad - (time_width > 0 ? time_width + 2 * pad : 0);
    const auto [label, lsize] = fitText(fonts.bold, overlay.panel_label, size, std::max(room, 1));
    const auto e = fonts.bold.measure(label, size);  // the first line's place as at full size
    fonts.bold.draw(image, pad, pad + e.ascent, label, lsize, ink);
  }
  if (!overlay.caption.empty()) {
    const int csize = std::max(10, h / 28);
    const auto e = fonts.regular.measure(overlay.caption, csize);
    const int band = e.ascent + e.descent + 2 * pad;
    image.fillRect(0, h - band, w, band, {20, 22, 28, 150});
    fonts.regular.draw(image, std::max(pad, (w - e.width) / 2), h - pad - e.descent, overlay.caption, csize,
                       {245, 245, 245, 255});
  }
}

}  // namespace taskanim::render
