#include "hernav/sim/render_thread.hpp"

#include <utility>

#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"

namespace hernav::sim {

RenderThread::RenderThread() : thread_([this] { loop(); }) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return opened_; });
}

std::unique_ptr<RenderThread> RenderThread::open_beside(const GlContext& context) {
  if (!context.llvmpipe()) return nullptr;  // a GPU: nothing to gain, other pixels
  std::unique_ptr<RenderThread> thread(new RenderThread());
  if (!thread->context_) {
    log::debug("no second display for rendering: ", thread->open_error_);
    return nullptr;
  }
  if (thread->context_->renderer() != context.renderer()) {
    log::debug("no second display for rendering: its driver (", thread->context_->renderer(), ") is not ",
               context.renderer());
    return nullptr;
  }
  return thread;
}

RenderThread::~RenderThread() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !job_; });
    quit_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void RenderThread::loop() {
  try {
    context_ = std::make_unique<GlContext>(GlContext::SoftwareDevice{});
  } catch (const std::exception& e) {
    open_error_ = e.what();
  }
  {
    std::lock_guard lock(mutex_);
    opened_ = true;
  }
  changed_.notify_all();
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return quit_ || job_; });
      if (quit_) break;
      job = job_;
    }
    std::exception_ptr failure;
    try {
      context_->make_current();
      job();
    } catch (...) {
      failure = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      failure_ = failure;
      job_ = nullptr;
    }
    changed_.notify_all();
  }
  context_.reset();  // its GL objects' owners are gone by now (the jobs that made them freed them)
}

void RenderThread::start(std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    if (busy_) fail("RenderThread: a job was started before the last one was waited for");
    busy_ = true;
    job_ = std::move(job);
  }
  changed_.notify_all();
}

void RenderThread::wait() {
  std::exception_ptr failure;
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !job_; });
    busy_ = false;
    failure = std::exchange(failure_, nullptr);
  }
  if (failure) std::rethrow_exception(failure);
}

void RenderThread::run(std::function<void()> job) {
  start(std::move(job));
  wait();
}

}  // namespace hernav::sim
