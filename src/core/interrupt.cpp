// SIGINT / SIGTERM handlers that raise a flag.
#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace bfsi::core {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int signal) { g_signal = signal; }

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return g_signal != 0; }
int interrupt_signal() { return static_cast<int>(g_signal); }
void request_interrupt(int signal) { g_signal = signal; }
void clear_interrupt() { g_signal = 0; }

}  // namespace bfsi::core
