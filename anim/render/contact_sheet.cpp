#include "anim/render/contact_sheet.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "planner/core/error.hpp"

namespace taskanim::render {

Image composeSheet(const std::vector<Image>& panels, const std::vector<std::string>& captions,
                   const SheetOptions& options, const OverlayFonts& fonts) {
  if (panels.empty()) planner::fail("contact sheet: no panels");
  if (options.columns < 1) planner::fail("contact sheet: ", options.columns, " columns");
  if (!captions.empty() && captions.size() != panels.size())
    planner::fail("contact sheet: ", panels.size(), " panels but ", captions.size(), " captions");
  const int pw = panels[0].width(), ph = panels[0].height();
  for (std::size_t i = 0; i < panels.size(); ++i)
    if (panels[i].width() != pw || panels[i].height() != ph)
      planner::fail("contact sheet: panel ", i, " is ", panels[i].width(), "x", panels[i].height(), ", panel 0 is ", pw,
                    "x", ph);
  const int columns = std::min<int>(options.columns, int(panels.size()));
  const int rows = int((panels.size() + columns - 1) / columns);
  const int gap = std::max(0, options.gap);
  const int text = std::max(11, ph / 14);
  const bool have_captions = std::any_of(captions.begin(), captions.end(), [](const auto& c) { return !c.empty(); });
  const int caption_h = have_captions ? text * 3 / 2 + gap / 2 : 0;
  const int title_size = std::max(13, ph / 10);
  const int title_h = options.title.empty() ? 0 : title_size * 3 / 2 + gap;
  const int width = gap + columns * (pw + gap);
  const int height = gap + title_h + rows * (ph + caption_h + gap);
  Image sheet(width, height, options.paper);
  const Rgba8 ink{30, 32, 38, 255};
  if (!options.title.empty()) {
    const auto e = fonts.bold.measure(options.title, title_size);
    fonts.bold.draw(sheet, std::max(gap, (width - e.width) / 2), gap + e.ascent, options.title, title_size, ink);
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int c = int(i) % columns, r = int(i) / columns;
    const int x = gap + c * (pw + gap), y = gap + title_h + r * (ph + caption_h + gap);
    sheet.fillRect(x - 1, y - 1, pw + 2, ph + 2, {160, 164, 170, 255});
    sheet.paste(panels[i], x, y);
    if (have_captions && !captions[i].empty()) {
      const auto [caption, size] = fitText(fonts.regular, captions[i], text, pw);
      const auto e = fonts.regular.measure(caption, size);
      fonts.regular.draw(sheet, x + std::max(0, (pw - e.width) / 2), y + ph + gap / 2 + e.ascent, caption, size, ink);
    }
  }
  return sheet;
}

}  // namespace taskanim::render
