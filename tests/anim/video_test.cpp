// The MP4 writer and the render/encode pipeline, checked by decoding what they wrote with
// libavformat/libavcodec.
#include <gtest/gtest.h>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "anim/render/camera.hpp"
#include "anim/render/image.hpp"
#include "anim/video/pipeline.hpp"
#include "anim/video/video_writer.hpp"
#include "test_util.hpp"

namespace video = taskanim::video;
namespace render = taskanim::render;

namespace {

struct Decoded {
  std::string codec;
  int width = 0, height = 0, frames = 0;
  double duration = 0;              // seconds, from the container
  std::array<int, 3> centre_yuv{};  // Y, Cb, Cr at the centre of the first frame
};

Decoded decode(const std::string& path) {
  Decoded d;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(format, nullptr);
  const int s = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) {
    avformat_close_input(&format);
    return d;
  }
  AVStream* stream = format->streams[s];
  d.codec = avcodec_get_name(stream->codecpar->codec_id);
  d.width = stream->codecpar->width;
  d.height = stream->codecpar->height;
  d.duration = format->duration / double(AV_TIME_BASE);
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(ctx, stream->codecpar);
  avcodec_open2(ctx, decoder, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      if (d.frames == 0) {
        const int x = frame->width / 2, y = frame->height / 2;
        d.centre_yuv = {frame->data[0][y * frame->linesize[0] + x],
                        frame->data[1][(y / 2) * frame->linesize[1] + x / 2],
                        frame->data[2][(y / 2) * frame->linesize[2] + x / 2]};
      }
      ++d.frames;
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == s) {
      avcodec_send_packet(ctx, packet);
      receive();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&ctx);
  avformat_close_input(&format);
  return d;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("taskanim_video_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

// A frame that changes with its index: a moving bar over a flat colour.
void testFrame(int i, render::Image& image, int w, int h) {
  image.resize(w, h);
  image.fill({200, 60, 40, 255});
  image.fillRect((i * 7) % w, 0, 12, h / 3, {20, 220, 90, 255});
}

}  // namespace

TEST_F(VideoTest, WritesH264WithTheFramesSizeAndDurationAskedFor) {
  video::VideoOptions o;
  o.width = 320;
  o.height = 240;
  o.fps = 30;
  video::VideoWriter writer(path("a.mp4"), o);
  render::Image image;
  for (int i = 0; i < 45; ++i) {
    testFrame(i, image, 320, 240);
    writer.write(image);
  }
  EXPECT_FALSE(std::filesystem::exists(path("a.mp4"))) << "the file appears only when finished";
  writer.finish();
  const Decoded d = decode(path("a.mp4"));
  EXPECT_EQ(d.codec, "h264");
  EXPECT_EQ(d.width, 320);
  EXPECT_EQ(d.height, 240);
  EXPECT_EQ(d.frames, 45);
  EXPECT_NEAR(d.duration, 1.5, 1.0 / 30 + 1e-6);
  // The centre (200, 60, 40) in BT.709 limited range, from the standard's definition.
  const double r = 200, g = 60, b = 40;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;  // 0 .. 255
  EXPECT_NEAR(d.centre_yuv[0], 16 + 219.0 / 255 * y, 1.5);
  EXPECT_NEAR(d.centre_yuv[1], 128 + 224.0 / 255 * (b - y) / 1.8556, 1.5);
  EXPECT_NEAR(d.centre_yuv[2], 128 + 224.0 / 255 * (r - y) / 1.5748, 1.5);
}

TEST_F(VideoTest, DeterministicModeGivesIdenticalBytes) {
  video::VideoOptions o;
  o.width = 160;
  o.height = 120;
  o.deterministic = true;
  o.preset = "veryfast";
  for (const char* name : {"1.mp4", "2.mp4"}) {
    video::VideoWriter writer(path(name), o);
    video::renderVideo(
        40, [](int i, render::Image& image) { testFrame(i, image, 160, 120); }, writer);
  }
  const std::string a = bytesOf(path("1.mp4")), b = bytesOf(path("2.mp4"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "sizes " << a.size() << " and " << b.size();
}

TEST_F(VideoTest, PipelineStreamsEveryFrameInOrderAndReportsProgress) {
  video::VideoOptions o;
  o.width = 160;
  o.height = 120;
  video::VideoWriter writer(path("p.mp4"), o);
  std::vector<int> finished;
  int last_done = -1, calls = 0;
  const auto times = video::renderVideo(
      60, [](int i, render::Image& image) { testFrame(i, image, 160, 120); }, writer,
      [&](const video::FrameProgress& p) {
        EXPECT_GE(p.done, last_done);
        EXPECT_EQ(p.total, 60);
        last_done = p.done;
        ++calls;
      },
      [&](int i, render::Image&) { finished.push_back(i); }, 2);
  EXPECT_EQ(last_done, 60);
  EXPECT_GE(calls, 1);
  ASSERT_EQ(finished.size(), 60u);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(finished[i], i);
  EXPECT_GT(times.total, 0);
  EXPECT_EQ(decode(path("p.mp4")).frames, 60);
}

TEST_F(VideoTest, ErrorsStopThePipelineAndLeaveNoFile) {
  video::VideoOptions o;
  o.width = 160;
  o.height = 120;
  {
    video::VideoWriter writer(path("e.mp4"), o);
    EXPECT_ERROR_CONTAINS(video::renderVideo(
                              30,
                              [](int i, render::Image& image) {
                                if (i == 7) planner::fail("frame 7 cannot be drawn");
                                testFrame(i, image, 160, 120);
                              },
                              writer),
                          "frame 7 cannot be drawn");
  }
  {
    video::VideoWriter writer(path("e.mp4"), o);
    // The encoder side fails: a frame of the wrong size.
    EXPECT_ERROR_CONTAINS(
        video::renderVideo(
            30, [](int i, render::Image& image) { testFrame(i, image, i == 3 ? 100 : 160, 120); }, writer),
        "frame 3 is 100x120, the video is 160x120");
  }
  EXPECT_FALSE(std::filesystem::exists(path("e.mp4")));
  for (const auto& e : std::filesystem::directory_iterator(dir_)) ADD_FAILURE() << "left behind: " << e.path();
}

TEST_F(VideoTest, BadOptionsAreRejectedWithTheValue) {
  video::VideoOptions o;
  o.width = 161;
  EXPECT_ERROR_CONTAINS(video::validate(o), "size 161x720 must be even");
  o = {};
  o.preset = "warp";
  EXPECT_ERROR_CONTAINS(video::validate(o), "unknown x264 preset 'warp'");
  o = {};
  o.crf = 60;
  EXPECT_ERROR_CONTAINS(video::validate(o), "crf 60 is not within 0 .. 51");
  o = {};
  o.fps = 0;
  EXPECT_ERROR_CONTAINS(video::validate(o), "fps 0");
  EXPECT_ERROR_CONTAINS(video::VideoWriter(path("no/such/dir/x.mp4"), video::VideoOptions{}), "no/such/dir/x.mp4");
}

// The command line: stills, orbit videos (Done-when 1-3 of the renderer issue, at small sizes),
// contact sheets, and its errors.
TEST_F(VideoTest, RenderCommandWritesStillsOrbitsAndSheets) {
  const std::string scene = testutil::sourcePath("assets/scenes/three_puma_box.yaml");
  const auto still = testutil::run("render " + scene + " -o " + path("s.png") + " --size 320x200 --label '(a)'");
  ASSERT_EQ(still.status, 0) << still.out;
  EXPECT_NE(still.out.find("llvmpipe"), std::string::npos) << still.out;
  const render::Image image = render::readPng(path("s.png"));
  EXPECT_EQ(image.width(), 320);
  EXPECT_EQ(image.height(), 200);

  const std::string orbit = "render " + scene + " --orbit 1 --fps 30 --size 160x120 --deterministic -o ";
  const auto a = testutil::run(orbit + path("a.mp4"));
  ASSERT_EQ(a.status, 0) << a.out;
  EXPECT_NE(a.out.find("frame 30/30"), std::string::npos) << "progress on stderr: " << a.out;
  ASSERT_EQ(testutil::run(orbit + path("b.mp4")).status, 0);
  const Decoded d = decode(path("a.mp4"));
  EXPECT_EQ(d.codec, "h264");
  EXPECT_EQ(d.width, 160);
  EXPECT_EQ(d.height, 120);
  EXPECT_EQ(d.frames, 30);
  EXPECT_TRUE(bytesOf(path("a.mp4")) == bytesOf(path("b.mp4"))) << "deterministic mode: identical bytes";

  const auto sheet =
      testutil::run("render " + scene + " --orbit 4 --sheet 4 --columns 2 --size 200x120 -o " + path("sheet.png"));
  ASSERT_EQ(sheet.status, 0) << sheet.out;
  EXPECT_EQ(render::readPng(path("sheet.png")).width(), 10 + 2 * (200 + 10));
}

TEST_F(VideoTest, RenderCommandRejectsBadUsageAndBadScenes) {
  const std::string scene = testutil::sourcePath("assets/scenes/three_puma_box.yaml");
  const struct {
    std::string args, message;
  } usage[] = {
      {"-o " + path("x.png") + " --size 12x", "--size '12x': expected WIDTHxHEIGHT"},
      {"-o " + path("x.gif"), "must end in .png or .mp4"},
      {"-o " + path("x.mp4"), "an .mp4 needs a motion: give --orbit SECONDS"},
      {"-o " + path("x.png") + " --frobnicate", "unknown option '--frobnicate'"},
      {"-o " + path("x.png") + " --samples 3", "--samples '3': expected 1, 2 or 4"},
      {"-o " + path("x.mp4") + " --orbit 1 --size 161x120", "needs an even width and height"},
      {"-o " + path("x.png") + " --eye 1,2,3", "--eye and --target go together"},
  };
  for (const auto& u : usage) {
    const auto r = testutil::run("render " + scene + " " + u.args);
    EXPECT_EQ(r.status, 2) << u.args << "\n" << r.out;
    EXPECT_NE(r.out.find(u.message), std::string::npos) << u.args << "\n" << r.out;
  }
  const auto bad_preset = testutil::run("render " + scene + " --orbit 1 --preset warp -o " + path("x.mp4"));
  EXPECT_EQ(bad_preset.status, 1);
  EXPECT_NE(bad_preset.out.find("unknown x264 preset 'warp'"), std::string::npos) << bad_preset.out;
  const auto broken = testutil::run("render " + testutil::sourcePath("tests/data/scenes/misspelled_urdf.yaml") +
                                    " -o " + path("x.png"));
  EXPECT_EQ(broken.status, 1);
  EXPECT_NE(broken.out.find("misspelled_urdf.yaml:14:11: error:"), std::string::npos) << broken.out;
  EXPECT_NE(broken.out.find("nothing rendered"), std::string::npos) << broken.out;
  EXPECT_ERROR_CONTAINS(render::CameraSpec::parse("1,2,3"), "camera '1,2,3'");
  for (const auto& e : std::filesystem::directory_iterator(dir_)) ADD_FAILURE() << "left behind: " << e.path();
}
