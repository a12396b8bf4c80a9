// SIGINT and SIGTERM ask the run to stop (it checks stop_signal() between steps); a second signal
// ends the process as if nothing caught it. In a child process, so the flag and the handlers do not
// reach the other tests.
#include <catch2/catch.hpp>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include "output/stop_signal.hpp"

using namespace gsdem;

namespace {
// The child's exit: 10 + what it saw after the first signal, or killed by the second.
int child_status(int signal) {
  const pid_t pid = fork();
  if (pid == 0) {
    catch_stop_signals();
    if (stop_signal() != 0) _exit(1);
    std::raise(signal);
    if (stop_signal() != signal) _exit(2);  // asked, not killed
    std::raise(signal);                     // the second one: the default action
    _exit(3);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}
}  // namespace

TEST_CASE("a first SIGINT or SIGTERM asks the run to stop; a second ends the process", "[stop_signal]") {
  for (int signal : {SIGINT, SIGTERM}) {
    INFO("signal " << signal);
    const int status = child_status(signal);
    CHECK_FALSE(WIFEXITED(status));  // exited 1-3: the flag was wrong or the second signal was caught
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == signal);
  }
}

namespace {
volatile std::sig_atomic_t g_host_saw = 0;
extern "C" void host_handler(int signal) { g_host_saw = signal; }
}  // namespace

TEST_CASE("a run inside a host program catches the signals for its span, then gives the host's back",
          "[stop_signal]") {
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGINT, host_handler);
    {
      const CaughtStopSignals caught;
      std::raise(SIGINT);
      if (stop_signal() != SIGINT || g_host_saw != 0) _exit(1);  // the run's, not the host's
    }
    if (stop_signal() != 0) _exit(2);  // nothing pending after
    std::raise(SIGINT);
    _exit(g_host_saw == SIGINT ? 0 : 3);  // the host's handler back
  }
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}
