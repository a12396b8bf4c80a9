#include "output/stop_signal.hpp"

#include <csignal>

namespace gsdem {

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void ask_to_stop(int signal) {
  g_stop_signal = signal;
  std::signal(signal, SIG_DFL);  // the next one of the same kind ends the process
}
}  // namespace

void catch_stop_signals() {
  std::signal(SIGINT, ask_to_stop);
  std::signal(SIGTERM, ask_to_stop);
}

int stop_signal() { return g_stop_signal; }

CaughtStopSignals::CaughtStopSignals() {
  g_stop_signal = 0;
  interrupt_ = std::signal(SIGINT, ask_to_stop);
  terminate_ = std::signal(SIGTERM, ask_to_stop);
}

CaughtStopSignals::~CaughtStopSignals() {
  std::signal(SIGINT, interrupt_);
  std::signal(SIGTERM, terminate_);
  g_stop_signal = 0;
}

}  // namespace gsdem
