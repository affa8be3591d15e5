#include "anim/render/image_file.hpp"

// clang-format off
#include <cstdio>
#include <jpeglib.h>
// clang-format on

#include <csetjmp>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>

#include "planner/core/error.hpp"

namespace taskanim::render {
namespace {

struct JpegError {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onJpegError(j_common_ptr info) {
  auto* error = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, error->message);
  std::longjmp(error->jump, 1);
}

// libjpeg's warnings (a truncated file, corrupt data it decoded around) are kept, not printed:
// the image is refused with the first one.
void onJpegMessage(j_common_ptr info, int level) {
  auto* error = reinterpret_cast<JpegError*>(info->err);
  if (level < 0 && error->message[0] == '\0') (*info->err->format_message)(info, error->message);
  if (level < 0) ++info->err->num_warnings;
}

struct CloseFile {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

}  // namespace

// Decodes a JPEG from the source that `setSource` installs; `path` names it in errors.
Image decodeJpeg(const std::string& path, const std::function<void(jpeg_decompress_struct&)>& setSource) {
  jpeg_decompress_struct info;
  JpegError error;
  info.err = jpeg_std_error(&error.base);
  error.base.error_exit = onJpegError;
  error.base.emit_message = onJpegMessage;
  error.message[0] = '\0';
  // Everything that owns memory is made before setjmp: a longjmp skips destructors.
  Image image;
  std::vector<unsigned char> line;
  if (setjmp(error.jump)) {
    jpeg_destroy_decompress(&info);
    planner::fail(path, ": JPEG read failed: ", error.message);
  }
  jpeg_create_decompress(&info);
  setSource(info);
  jpeg_read_header(&info, TRUE);
  info.out_color_space = info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK ? JCS_CMYK : JCS_RGB;
  jpeg_start_decompress(&info);
  image.resize(int(info.output_width), int(info.output_height));
  line.resize(std::size_t(info.output_width) * std::size_t(info.output_components));
  while (info.output_scanline < info.output_height) {
    const int y = int(info.output_scanline);
    unsigned char* rows[1] = {line.data()};
    jpeg_read_scanlines(&info, rows, 1);
    std::uint8_t* out = image.row(y);
    for (unsigned x = 0; x < info.output_width; ++x) {
      const unsigned char* p = &line[std::size_t(x) * std::size_t(info.output_components)];
      if (info.out_color_space == JCS_CMYK) {  // Adobe's inverted CMYK
        for (int c = 0; c < 3; ++c) out[4 * x + c] = std::uint8_t(p[c] * p[3] / 255);
      } else {
        for (int c = 0; c < 3; ++c) out[4 * x + c] = p[c];
      }
      out[4 * x + 3] = 255;
    }
  }
  jpeg_finish_decompress(&info);
  const long warnings = error.base.num_warnings;
  jpeg_destroy_decompress(&info);
  if (warnings > 0) planner::fail(path, ": JPEG read failed: ", error.message);
  return image;
}

Image readJpeg(const std::string& path) {
  std::unique_ptr<std::FILE, CloseFile> file(std::fopen(path.c_str(), "rb"));
  if (!file) planner::fail(path, ": cannot open: ", std::strerror(errno));
  return decodeJpeg(path, [&](jpeg_decompress_struct& info) { jpeg_stdio_src(&info, file.get()); });
}

Image decodeImage(const std::uint8_t* data, std::size_t size, const std::string& what) {
  if (size >= 8 && data[0] == 0x89 && data[1] == 'P' && data[2] == 'N' && data[3] == 'G')
    return decodePng(data, size, what);
  if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF)
    return decodeJpeg(what, [&](jpeg_decompress_struct& info) {
      jpeg_mem_src(&info, const_cast<unsigned char*>(data), static_cast<unsigned long>(size));
    });
  planner::fail(what, ": not a PNG or JPEG image (textures are read in those two formats)");
}

Image readImage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) planner::fail(path, ": cannot open: ", std::strerror(errno));
  unsigned char head[8] = {0};
  in.read(reinterpret_cast<char*>(head), 8);
  if (in.gcount() >= 8 && head[0] == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') return readPng(path);
  if (in.gcount() >= 3 && head[0] == 0xFF && head[1] == 0xD8 && head[2] == 0xFF) return readJpeg(path);
  planner::fail(path, ": not a PNG or JPEG image (textures are read in those two formats)");
}

}  // namespace taskanim::render
