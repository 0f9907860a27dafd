#include "fleet/views/frame_recorder.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "fleet/core/tolerances.hpp"

namespace fleet {
namespace {

constexpr std::size_t kMaxQueuedFrames = 8;  // bounds memory when encoding lags
constexpr std::size_t kMaxQueuedScenes = 2;  // the simulation runs this far ahead of drawing

}  // namespace

FrameRecorder::FrameRecorder(const Simulation& sim, const FrameOptions& options)
    : sim_(sim),
      options_(options),
      builder_(sim, options.view, options.width, options.height),
      renderer_(options.width, options.height) {
  std::error_code ec;
  std::filesystem::create_directories(options_.dir, ec);
  if (ec) throw std::runtime_error(options_.dir + ": cannot create directory: " + ec.message());
  for (int i = 0; i < std::max(1, options_.encodeThreads); ++i) {
    painters_.push_back(std::make_unique<TextPainter>());  // throws here if the font is missing
    encoders_.push_back(std::make_unique<FramePngEncoder>());
  }
  for (std::size_t i = 0; i < painters_.size(); ++i)
    workers_.emplace_back(
        [this, text = painters_[i].get(), png = encoders_[i].get()] { work(*text, *png); });
  renderThread_ = std::thread([this] { renderScenes(); });
}

FrameRecorder::~FrameRecorder() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  // the rendering thread first: it may wait for room in the workers' queue
  if (renderThread_.joinable()) renderThread_.join();
  for (std::thread& t : workers_)
    if (t.joinable()) t.join();
}

void FrameRecorder::capture(bool last) {
  const double now = sim_.time();
  const double from = options_.from;
  // frame i is due at from + i / fps (with a little slack for the fixed step's rounding)
  while ((!options_.single || nextFrame_ == 0) &&
         static_cast<double>(nextFrame_) <= (now - from) * options_.fps + 1e-6 &&
         from + static_cast<double>(nextFrame_) / options_.fps <= options_.to + kTimeEpsilon)
    renderFrame();
  if (!last || lastFrameTime_ >= now) return;
  if (options_.single ? nextFrame_ == 0
                      : now >= from - kTimeEpsilon && now <= options_.to + kTimeEpsilon)
    renderFrame();
}

void FrameRecorder::renderFrame() {
  Scene scene = builder_.build();  // reads the simulation: on the caller's thread
  lastFrameTime_ = sim_.time();
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return scenes_.size() < kMaxQueuedScenes || !error_.empty(); });
  if (!error_.empty()) throw std::runtime_error(error_);
  scenes_.push_back({nextFrame_++, std::move(scene)});
  changed_.notify_all();
}

// The rendering thread: scenes in capture order to images, handed to the PNG workers.
void FrameRecorder::renderScenes() {
  for (;;) {
    Pending pending;
    Image image;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !scenes_.empty() || stopping_; });
      // stopping without finish() (an error elsewhere): scenes not yet drawn are dropped,
      // so the workers, which leave once their queue is empty, cannot be waited for
      if (stopping_) return;
      pending = std::move(scenes_.front());
      scenes_.pop_front();
      if (!spareImages_.empty()) {
        image = std::move(spareImages_.back());
        spareImages_.pop_back();
      }
    }
    changed_.notify_all();  // room for another scene
    bool rendered = true;
    try {
      renderer_.render(pending.scene, image);
    } catch (const std::exception& e) {
      rendered = false;
      std::lock_guard lock(mutex_);
      if (error_.empty()) error_ = e.what();
    }
    std::unique_lock lock(mutex_);
    if (rendered) {
      changed_.wait(lock, [this] { return queue_.size() < kMaxQueuedFrames || !error_.empty(); });
      if (error_.empty())
        queue_.push_back({pending.index, std::move(image), std::move(pending.scene.hud)});
    }
    changed_.notify_all();
  }
}

void FrameRecorder::work(const TextPainter& text, FramePngEncoder& png) {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", job.index);
    try {
      drawHud(job.image, job.hud, text);  // off the rendering thread
      // bands of rows the worker's previous frame had too keep their compressed bytes
      png.write(job.image, options_.dir + name);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      if (error_.empty()) error_ = e.what();
    }
    {
      std::lock_guard lock(mutex_);
      ++written_;
      spareImages_.push_back(std::move(job.image));  // its storage serves a later frame
    }
    changed_.notify_all();
  }
}

int FrameRecorder::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return written_ == nextFrame_ || !error_.empty(); });
  if (!error_.empty()) throw std::runtime_error(error_);
  return written_;
}

}  // namespace fleet
