// A polite interruption of a long run: SIGINT / SIGTERM set a flag that time loops test between
// steps, so that a run finishes its current step and leaves a consistent, marked summary behind.
#pragma once

namespace bfsi::core {

/// Installs the handlers of SIGINT and SIGTERM that set the flag (idempotent). A second signal of
/// the same kind after the first ends the process at once with the default action.
void install_interrupt_handlers();

/// The signal that asked the process to stop (SIGINT or SIGTERM), or 0.
int interrupt_signal();

/// True once a handled signal arrived: a time loop finishes its step and stops.
inline bool interrupt_requested() {
  return interrupt_signal() != 0;
}

}  // namespace bfsi::core
