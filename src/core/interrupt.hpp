// Interruption of long runs by SIGINT or SIGTERM: the handler only raises a flag; the run loops
// check it between iterations, write what they have and stop with a diagnosis.
#pragma once

namespace bfsi::core {

/// Installs the SIGINT and SIGTERM handlers (idempotent).
void install_interrupt_handlers();
/// True once SIGINT or SIGTERM arrived after install_interrupt_handlers().
bool interrupt_requested();
/// The signal that arrived (0 if none).
int interrupt_signal();
/// Raises the flag as a signal would (tests).
void request_interrupt(int signal);
/// Lowers the flag.
void clear_interrupt();

}  // namespace bfsi::core
