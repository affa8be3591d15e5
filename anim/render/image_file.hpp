#pragma once
// Reading texture images: PNG (libpng) and JPEG (libjpeg), chosen by the file's first bytes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "anim/render/image.hpp"

namespace taskanim::render {

/// Reads a JPEG (baseline or progressive; grey, RGB or CMYK) into RGBA. Throws planner::Error
/// naming the path.
Image readJpeg(const std::string& path);
/// Decodes a PNG or a JPEG held in memory (a texture embedded in a mesh file); `what` names it
/// in errors.
Image decodeImage(const std::uint8_t* data, std::size_t size, const std::string& what);
/// Reads a PNG or a JPEG, whichever the file holds. Throws planner::Error naming the path and
/// saying what it found for other formats.
Image readImage(const std::string& path);

}  // namespace taskanim::render
