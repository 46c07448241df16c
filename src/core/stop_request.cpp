#include "hernav/core/stop_request.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace hernav {

namespace {

std::atomic<int> requested{0};  // the first signal's number; lock-free, so safe in a handler
static_assert(std::atomic<int>::is_always_lock_free);
struct sigaction previous_int, previous_term;

extern "C" void on_stop_signal(int signal) {
  int none = 0;
  if (requested.compare_exchange_strong(none, signal)) {
    constexpr char note[] = "\nhernav: stopping after this step, with a checkpoint (send it again to stop at once)\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, note, sizeof note - 1);
    return;
  }
  // The second signal: the default action, as if no handler had been there.
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

StopOnSignal::StopOnSignal() {
  requested = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes in progress carry on
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
  // A signal the process was started ignoring stays ignored (a non-interactive shell starts its
  // background jobs with SIGINT ignored).
  if (previous_int.sa_handler == SIG_IGN) sigaction(SIGINT, &previous_int, nullptr);
  if (previous_term.sa_handler == SIG_IGN) sigaction(SIGTERM, &previous_term, nullptr);
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

bool stop_requested() { return requested.load() != 0; }

int stop_signal() { return requested.load(); }

void throw_stopped(const std::string& message, int signal, const std::string& resume_args) {
  throw Stopped(message, signal != 0 ? signal : stop_signal(), resume_args);
}

}  // namespace hernav
