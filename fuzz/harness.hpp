// What every harness shares: bad input must end in one of bfsi's input or run-time errors, anything
// else (another exception, a crash, a sanitizer report, a leak, a hang) is a bug the fuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/log.hpp"

namespace bfsi::fuzz {

/// The fuzzer's bytes as text.
inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `body` on one input: core::InputError and core::RuntimeError are the documented answers to
/// bad input; any other exception escapes and aborts the run, which libFuzzer reports with the input.
template <class F>
int run_one(F&& body) {
  // Warnings about accepted input (patches, dropped rows) would cost more than the parsing: off.
  static const bool quiet = [] {
    for (const char* module : {"mesh", "doe", "io", "fv", "strip", "capsule", "coupling"}) {
      core::logger(module)->set_level(spdlog::level::off);
    }
    return true;
  }();
  (void)quiet;
  try {
    body();
  } catch (const core::InputError&) {
  } catch (const core::RuntimeError&) {
  }
  return 0;
}

}  // namespace bfsi::fuzz
