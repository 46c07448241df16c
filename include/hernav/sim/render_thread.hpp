// A thread that owns an OpenGL context on a display of its own and runs one job at a time on it.
// Mesa's llvmpipe gives each EGL display its own rasteriser threads, and one display leaves the
// cores partly idle, most likely at its sync points (a read waits for its frame; the rasteriser
// threads wait for each other and for the next frame's setup). A second display, drawing other
// frames at the same time, fills some of that (FrameSource::frames splits a batch between the
// two): on 2 cores 1.04-1.29x the frames at 256x256 through Python (experiments/simulator-speed/).
#pragma once
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "hernav/sim/gl_context.hpp"

namespace hernav::sim {

class RenderThread {
 public:
  // A thread with a context on Mesa's software device beside `context`, or nullptr unless
  // `context` is llvmpipe and the software device gives the same driver (GlContext::renderer):
  // a GPU gains nothing from it, and its frames must not be mixed with llvmpipe's.
  static std::unique_ptr<RenderThread> open_beside(const GlContext& context);
  ~RenderThread();  // waits for the job in progress, then ends the thread
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  // Runs `job` on the thread, its context current; returns at once. One job at a time.
  void start(std::function<void()> job);
  // Waits for the job started last; rethrows what it threw.
  void wait();
  // start, then wait.
  void run(std::function<void()> job);
  const GlContext& context() const { return *context_; }

 private:
  RenderThread();
  void loop();

  std::unique_ptr<GlContext> context_;  // made on the thread, current there only; null if that failed
  std::string open_error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> job_;
  bool busy_ = false;  // a job is started and not yet waited for
  bool opened_ = false;
  bool quit_ = false;
  std::exception_ptr failure_;
  std::thread thread_;  // last: started once the members it uses exist
};

}  // namespace hernav::sim
