// Fuzzes the surrogate files of bfsi doe predict / solve / optimize --surrogate (doe::surrogate_schema,
// surrogate_from_case, Model::parse of the terms) and the --at points evaluated on them, taken from
// the input's lines "#at L=0.4,W=0.02" (comments to TOML).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "doe/surrogate.hpp"
#include "harness.hpp"

using namespace bfsi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const io::Schema schema = doe::surrogate_schema();
  const std::string text = fuzz::as_text(data, size);
  std::vector<std::string> points;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#at ", 0) == 0) points.push_back(line.substr(4));
  }
  return fuzz::run_one([&] {
    const doe::Surrogate s = doe::surrogate_from_case(schema.load_text(text, "fuzz.toml"), "fuzz.toml");
    double sum = s.value(Vector::Zero(static_cast<Eigen::Index>(s.factors.size())));
    for (const auto& point : points) {
      const Vector x = doe::parse_point(point, s.factors, false);
      if (x.allFinite()) sum += s.value(x);
    }
    volatile double sink = sum;
    (void)sink;
  });
}
