// A polite interruption of a long run: SIGINT / SIGTERM set a flag that time loops test between steps.
#include "core/interrupt.hpp"

#include <csignal>

namespace bfsi::core {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_interrupt(int signal) {
  g_signal = signal;
  // The next signal of this kind takes the default action: a user who presses Ctrl-C twice means it.
  std::signal(signal, SIG_DFL);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

int interrupt_signal() {
  return g_signal;
}

}  // namespace bfsi::core
