// A graceful stop on SIGINT or SIGTERM for the long commands (collect, train-ae, train,
// experiment; docs/reliability.md). While a StopOnSignal lives, the first signal only sets a flag
// that their loops read between steps: they finish the step, write a checkpoint and throw
// Stopped, which the command line turns into the command that resumes and exit code 128 + the
// signal (130, 143). A second signal ends the process at once, as the signal would have.
// Commands without a StopOnSignal keep the default: a signal ends them at once.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>

namespace hernav {

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handlers and clears the flag
  ~StopOnSignal();  // restores the handlers that were there before
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
};

// Whether a first signal has come since the StopOnSignal was made.
bool stop_requested();
// The signal that asked (SIGINT or SIGTERM); 0 when none did.
int stop_signal();

// Thrown by a loop that stopped on request after saving what it had; `what()` says where it
// stopped and what was written, `resume_args` what the command line must add to resume (a run
// whose config turned resuming off). Not an Error: nothing was wrong.
class Stopped : public std::runtime_error {
 public:
  Stopped(const std::string& message, int signal, std::string resume_args)
      : std::runtime_error(message), signal_(signal), resume_args_(std::move(resume_args)) {}
  int signal() const { return signal_; }
  const std::string& resume_args() const { return resume_args_; }

 private:
  int signal_;
  std::string resume_args_;
};

// Throws Stopped with `message`, the signal that asked (`signal`, 0: this process's) and
// `resume_args`.
[[noreturn]] void throw_stopped(const std::string& message, int signal = 0, const std::string& resume_args = "");

}  // namespace hernav
