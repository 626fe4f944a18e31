// Fuzzes the factor files of the DOE commands (--factors-file: [[factor]] tables, doe::factors_schema
// and factors_from_case) and the --factor specs of the command line, taken from the input's lines
// "#factor SPEC" (comments to TOML).
#include <sstream>
#include <string>
#include <vector>

#include "doe/factor.hpp"
#include "harness.hpp"

using namespace bfsi;

namespace {

/// Uses every level and the coding of each factor, as a design would.
void use(const std::vector<doe::Factor>& factors) {
  double sum = 0.0;
  for (const auto& f : factors) {
    for (std::size_t i = 0; i < f.n_levels(); ++i) sum += f.level(i);
    if (f.has_range()) sum += f.to_natural(f.to_coded(f.low)) + f.to_coded(f.high);
  }
  volatile double sink = sum;
  (void)sink;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const io::Schema schema = doe::factors_schema();
  const std::string text = fuzz::as_text(data, size);
  std::vector<std::string> specs;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#factor ", 0) == 0) specs.push_back(line.substr(8));
  }
  fuzz::run_one([&] { use(doe::parse_factors(specs)); });
  return fuzz::run_one([&] { use(doe::factors_from_case(schema.load_text(text, "fuzz.toml"))); });
}
