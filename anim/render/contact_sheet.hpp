#pragma once
// Contact sheets: a grid of labelled snapshots of a motion, like the thesis's figure 4.3.

#include <string>
#include <vector>

#include "anim/render/image.hpp"
#include "anim/render/text.hpp"

namespace taskanim::render {

struct SheetOptions {
  int columns = 4;
  int gap = 10;       ///< pixels between panels and around the sheet
  std::string title;  ///< above the grid (optional)
  Rgba8 paper{255, 255, 255, 255};
};

/// Lays the panels (all the same size) out row by row, each with its caption below it. The
/// panels already carry their own overlays ("(a)", the time). Throws planner::Error when the
/// panels differ in size or there are none.
Image composeSheet(const std::vector<Image>& panels, const std::vector<std::string>& captions,
                   const SheetOptions& options, const OverlayFonts& fonts);

}  // namespace taskanim::render
