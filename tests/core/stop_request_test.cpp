// Graceful stop: the first SIGINT or SIGTERM only sets the flag the long loops read; a second
// ends the process as the signal would; without a StopOnSignal a signal ends it at once. Each
// case runs in a child process, since its signals are real.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <functional>

#include "hernav/core/stop_request.hpp"

namespace hernav {
namespace {

// Runs `body` in a child; returns its wait status.
int in_child(const std::function<int()>& body) {
  const pid_t child = ::fork();
  if (child == 0) _exit(body());
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

TEST(StopRequest, FirstSignalSetsTheFlagAndTheProcessCarriesOn) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const int status = in_child([signal] {
      const StopOnSignal stop;
      if (stop_requested()) return 10;
      std::raise(signal);
      if (!stop_requested()) return 11;
      return stop_signal() == signal ? 0 : 12;
    });
    ASSERT_TRUE(WIFEXITED(status)) << "signal " << signal << " ended the process";
    EXPECT_EQ(WEXITSTATUS(status), 0) << "signal " << signal;
  }
}

TEST(StopRequest, SecondSignalEndsTheProcessAtOnce) {
  const int status = in_child([] {
    const StopOnSignal stop;
    std::raise(SIGINT);
    std::raise(SIGINT);
    return 0;  // not reached
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGINT);
}

TEST(StopRequest, HandlersAreRestoredWhenTheCommandEnds) {
  const int status = in_child([] {
    { const StopOnSignal stop; }
    std::raise(SIGTERM);
    return 0;  // not reached: the default action is back
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
}

TEST(StopRequest, StoppedCarriesTheSignalThatAsked) {
  const int status = in_child([] {
    const StopOnSignal stop;
    std::raise(SIGTERM);
    try {
      throw_stopped("train: stopped");
    } catch (const Stopped& e) {
      return e.signal() == SIGTERM ? 0 : 1;
    }
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace hernav
