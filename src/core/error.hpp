// Typed exceptions of bfsi: input errors (exit 2) and run-time failures (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace bfsi::core {

/// Bad input from a user: a case file, a CSV, a command-line value. The CLI exits with code 2.
/// The message names the file, line, key and value where known, and what is allowed.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A failure while running valid input: divergence, a solver that did not converge, I/O.
/// The CLI exits with code 1.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& message) : std::runtime_error(message) {}
};

/// Programmer error: a broken invariant inside bfsi.
class LogicError : public std::logic_error {
 public:
  explicit LogicError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace bfsi::core

/// Always-on check of input or run-time conditions (deal.II's AssertThrow).
#define BFSI_REQUIRE(condition, exception) \
  do {                                     \
    if (!(condition)) throw exception;     \
  } while (false)
