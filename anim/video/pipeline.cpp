#include "anim/video/pipeline.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <tuple>
#include <vector>

#include "planner/core/error.hpp"

namespace taskanim::video {
namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}
}  // namespace

PipelineTimes renderVideo(int total, const RenderFn& render, VideoWriter& writer, const ProgressFn& progress,
                          const FinishFn& finish, int queue_depth) {
  if (total < 1) planner::fail("video: nothing to render (", total, " frames)");
  if (queue_depth < 1) planner::fail("video: queue depth ", queue_depth, " must be at least 1");
  const auto start = Clock::now();
  std::vector<render::Image> pool(std::size_t(queue_depth) + 1);
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::pair<int, render::Image*>> full_images;
  std::deque<render::Image*> free_images;
  for (auto& image : pool) free_images.push_back(&image);
  bool stop = false, producer_done = false;
  int encoded = 0;
  double encode_time = 0;
  std::exception_ptr encoder_error;

  std::thread encoder([&] {
    for (;;) {
      render::Image* image = nullptr;
      int index = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return stop || !full_images.empty() || producer_done; });
        if (stop || (full_images.empty() && producer_done)) return;
        std::tie(index, image) = full_images.front();
        full_images.pop_front();
      }
      try {
        if (finish) finish(index, *image);
        const auto t0 = Clock::now();
        writer.write(*image);
        encode_time += seconds(Clock::now() - t0);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        encoder_error = std::current_exception();
        stop = true;
        changed.notify_all();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      free_images.push_back(image);
      ++encoded;
      changed.notify_all();
    }
  });

  PipelineTimes times;
  auto report = [&] {
    if (!progress) return;
    FrameProgress p;
    {
      std::lock_guard<std::mutex> lock(mutex);
      p.done = encoded;
    }
    p.total = total;
    p.elapsed = seconds(Clock::now() - start);
    p.fps = p.elapsed > 0 ? p.done / p.elapsed : 0;
    p.remaining = p.fps > 0 ? (total - p.done) / p.fps : 0;
    progress(p);
  };
  std::exception_ptr render_error;
  auto last_report = Clock::now();
  for (int i = 0; i < total; ++i) {
    render::Image* image = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return stop || !free_images.empty(); });
      if (stop) break;
      image = free_images.front();
      free_images.pop_front();
    }
    try {
      const auto t0 = Clock::now();
      render(i, *image);
      times.render += seconds(Clock::now() - t0);
    } catch (...) {
      render_error = std::current_exception();
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
      changed.notify_all();
      break;
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      full_images.emplace_back(i, image);
      changed.notify_all();
    }
    if (Clock::now() - last_report > std::chrono::milliseconds(100)) {
      report();
      last_report = Clock::now();
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    producer_done = true;
    changed.notify_all();
  }
  encoder.join();
  if (render_error) std::rethrow_exception(render_error);
  if (encoder_error) std::rethrow_exception(encoder_error);
  const auto t0 = Clock::now();
  writer.finish();
  encode_time += seconds(Clock::now() - t0);
  times.encode = encode_time;
  times.total = seconds(Clock::now() - start);
  report();
  return times;
}

}  // namespace taskanim::video
