#include "anim/video/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

#include <algorithm>
#include <cstring>
#include <mutex>

#include "anim/render/atomic_file.hpp"
#include "planner/core/error.hpp"

namespace taskanim::video {
namespace {

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof text);
  return text;
}

// libav* print to stderr by default; a library does not. Errors reach the caller through the
// return codes, which every call here checks.
void silenceLibav() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_level(AV_LOG_QUIET); });
}

// sRGB RGBA to BT.709 limited-range Y'CbCr 4:2:0 (chroma from the mean of each 2x2 block), in
// 8.8 fixed point: Y' = 16 + 219 (0.2126 R' + 0.7152 G' + 0.0722 B'), Cb and Cr likewise.
void rgbaToYuv420(const render::Image& image, std::uint8_t* const planes[], const int strides[]) {
  const int w = image.width(), h = image.height();
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* p = image.row(y);
    std::uint8_t* out = planes[0] + std::size_t(y) * strides[0];
    for (int x = 0; x < w; ++x, p += 4) out[x] = std::uint8_t(((47 * p[0] + 157 * p[1] + 16 * p[2] + 128) >> 8) + 16);
  }
  for (int y = 0; y < h / 2; ++y) {
    const std::uint8_t* a = image.row(2 * y);
    const std::uint8_t* b = image.row(2 * y + 1);
    std::uint8_t* cb = planes[1] + std::size_t(y) * strides[1];
    std::uint8_t* cr = planes[2] + std::size_t(y) * strides[2];
    for (int x = 0; x < w / 2; ++x, a += 8, b += 8) {
      const int r = a[0] + a[4] + b[0] + b[4], g = a[1] + a[5] + b[1] + b[5], bl = a[2] + a[6] + b[2] + b[6];
      cb[x] = std::uint8_t(((-26 * r - 86 * g + 112 * bl + 512) >> 10) + 128);
      cr[x] = std::uint8_t(((112 * r - 102 * g - 10 * bl + 512) >> 10) + 128);
    }
  }
}

const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "faster",   "fast",
                                "medium",    "slow",      "slower",   "veryslow", "placebo"};

}  // namespace

void validate(const VideoOptions& o) {
  if (o.width < 16 || o.height < 16 || o.width % 2 || o.height % 2 || o.width > 8192 || o.height > 8192)
    planner::fail("video: size ", o.width, "x", o.height, " must be even and within 16x16 .. 8192x8192 (yuv420p)");
  if (o.fps < 1 || o.fps > 240) planner::fail("video: fps ", o.fps, " is not within 1 .. 240");
  if (o.crf < 0 || o.crf > 51) planner::fail("video: crf ", o.crf, " is not within 0 .. 51");
  if (std::find(std::begin(kPresets), std::end(kPresets), o.preset) == std::end(kPresets)) {
    std::string list;
    for (const char* p : kPresets) list += std::string(list.empty() ? "" : ", ") + p;
    planner::fail("video: unknown x264 preset '", o.preset, "' (expected one of: ", list, ")");
  }
  if (o.threads < 0 || o.threads > 64) planner::fail("video: threads ", o.threads, " is not within 0 .. 64");
}

struct VideoWriter::Impl {
  VideoOptions options;
  std::string path;
  std::unique_ptr<render::AtomicFile> file;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int frames = 0;
  bool header_written = false, finished = false;

  ~Impl() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  void drain(bool flushing) {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return;
      if (r < 0) planner::fail(path, ": H.264 encoding failed: ", avError(r));
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(format, packet);
      if (w < 0) planner::fail(path, ": writing the video failed: ", avError(w));
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, const VideoOptions& options) : impl_(std::make_unique<Impl>()) {
  validate(options);
  silenceLibav();
  Impl& v = *impl_;
  v.options = options;
  v.path = path;
  v.file = std::make_unique<render::AtomicFile>(path);
  const std::string& temp = v.file->tempPath();
  int r = avformat_alloc_output_context2(&v.format, nullptr, "mp4", temp.c_str());
  if (r < 0 || !v.format) planner::fail(path, ": libavformat has no MP4 muxer: ", avError(r));
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (!encoder)
    planner::fail(path, ": libavcodec was built without libx264 (install Debian's libavcodec with x264 support)");
  v.codec = avcodec_alloc_context3(encoder);
  v.codec->width = options.width;
  v.codec->height = options.height;
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  v.codec->time_base = AVRational{1, options.fps};
  v.codec->framerate = AVRational{options.fps, 1};
  v.codec->gop_size = options.fps * 2;
  v.codec->color_range = AVCOL_RANGE_MPEG;
  v.codec->colorspace = AVCOL_SPC_BT709;
  v.codec->color_primaries = AVCOL_PRI_BT709;
  v.codec->color_trc = AVCOL_TRC_IEC61966_2_1;
  const bool light = options.preset == "ultrafast" || options.preset == "superfast";
  v.codec->thread_count = options.deterministic ? 1 : options.threads > 0 ? options.threads : light ? 1 : 0;
  if (options.deterministic) v.codec->flags |= AV_CODEC_FLAG_BITEXACT;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(v.codec->priv_data, "preset", options.preset.c_str(), 0);
  av_opt_set(v.codec->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
  if (options.deterministic) av_opt_set(v.codec->priv_data, "x264-params", "threads=1:sliced-threads=0", 0);
  r = avcodec_open2(v.codec, encoder, nullptr);
  if (r < 0) planner::fail(path, ": cannot open the H.264 encoder: ", avError(r));

  v.stream = avformat_new_stream(v.format, nullptr);
  v.stream->time_base = v.codec->time_base;
  v.stream->avg_frame_rate = v.codec->framerate;
  avcodec_parameters_from_context(v.stream->codecpar, v.codec);
  if (options.deterministic) v.format->flags |= AVFMT_FLAG_BITEXACT;
  r = avio_open(&v.format->pb, temp.c_str(), AVIO_FLAG_WRITE);
  if (r < 0) planner::fail(path, ": cannot write: ", avError(r));
  AVDictionary* mux = nullptr;
  av_dict_set(&mux, "movflags", "+faststart", 0);
  r = avformat_write_header(v.format, &mux);
  av_dict_free(&mux);
  if (r < 0) planner::fail(path, ": cannot write the MP4 header: ", avError(r));
  v.header_written = true;

  v.frame = av_frame_alloc();
  v.frame->format = AV_PIX_FMT_YUV420P;
  v.frame->width = options.width;
  v.frame->height = options.height;
  r = av_frame_get_buffer(v.frame, 0);
  if (r < 0) planner::fail(path, ": out of memory for a video frame: ", avError(r));
  v.packet = av_packet_alloc();
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const render::Image& image) {
  Impl& v = *impl_;
  if (v.finished) planner::fail(v.path, ": frame written after finish()");
  if (image.width() != v.options.width || image.height() != v.options.height)
    planner::fail(v.path, ": frame ", v.frames, " is ", image.width(), "x", image.height(), ", the video is ",
                  v.options.width, "x", v.options.height);
  int r = av_frame_make_writable(v.frame);
  if (r < 0) planner::fail(v.path, ": video frame not writable: ", avError(r));
  rgbaToYuv420(image, v.frame->data, v.frame->linesize);
  v.frame->pts = v.frames;
  r = avcodec_send_frame(v.codec, v.frame);
  if (r < 0) planner::fail(v.path, ": H.264 encoder refused frame ", v.frames, ": ", avError(r));
  ++v.frames;
  v.drain(false);
}

void VideoWriter::finish() {
  Impl& v = *impl_;
  if (v.finished) return;
  if (v.frames == 0) planner::fail(v.path, ": no frames to write");
  int r = avcodec_send_frame(v.codec, nullptr);
  if (r < 0) planner::fail(v.path, ": flushing the encoder failed: ", avError(r));
  v.drain(true);
  r = av_write_trailer(v.format);
  if (r < 0) planner::fail(v.path, ": writing the MP4 index failed: ", avError(r));
  avio_closep(&v.format->pb);
  v.finished = true;
  v.file->commit();
}

int VideoWriter::framesWritten() const {
  return impl_->frames;
}
const VideoOptions& VideoWriter::options() const {
  return impl_->options;
}

}  // namespace taskanim::video
