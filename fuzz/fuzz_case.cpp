// Fuzzes the case-file reader (io::Schema::load_text with the simulation-case schema) and its --set
// overrides: the input is TOML, then optionally a line "--set" and one override key=value per line
// (any bytes, as a shell passes them). A case that loads must load again from its resolved TOML to
// the same values: case.resolved.toml repeats the run.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "harness.hpp"
#include "io/schema.hpp"
#include "sim/case_schema.hpp"

using namespace bfsi;

namespace {

/// The resolved TOML without its first line (a comment naming the source).
std::string body_of(const std::string& resolved) {
  return resolved.substr(resolved.find('\n') + 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const io::Schema schema = sim::case_schema();
  std::string text = fuzz::as_text(data, size);
  std::vector<std::string> overrides;
  const auto marker = text.find("\n--set\n");
  if (marker != std::string::npos) {
    std::istringstream lines(text.substr(marker + 7));
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
    text.resize(marker + 1);
  }
  return fuzz::run_one([&] {
    const io::Case loaded = schema.load_text(text, "fuzz.toml", overrides);
    const std::string resolved = loaded.to_toml();
    try {
      const io::Case again = schema.load_text(resolved, "resolved.toml");
      if (body_of(again.to_toml()) == body_of(resolved)) return;
      std::fprintf(stderr, "the resolved case loads to other values:\n%s\n---\n%s\n", resolved.c_str(),
                   again.to_toml().c_str());
    } catch (const core::InputError& e) {
      std::fprintf(stderr, "the resolved case does not load: %s\n%s\n", e.what(), resolved.c_str());
    }
    std::abort();
  });
}
