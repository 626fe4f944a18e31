// Fuzzes the CSV reader and the analysis of bfsi doe analyze (io::CsvTable::parse, doe::analyze,
// its text and JSON). The options come from the input's comment lines: "#response NAME" (default:
// the last column), "#model SPEC", "#factor SPEC", "#sn KIND", "#repeats A,B", "#pool A", "#categorical A,B", "#coded",
// "#backward", "#summary" (the fit summary of mean to cubic models).
#include <sstream>
#include <string>
#include <vector>

#include "core/strings.hpp"
#include "doe/analysis.hpp"
#include "harness.hpp"
#include "io/files.hpp"

using namespace bfsi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::as_text(data, size);
  return fuzz::run_one([&] {
    const io::CsvTable table = io::CsvTable::parse(text, "fuzz.csv");
    doe::AnalysisOptions options;
    options.response = table.header().back();
    options.fit_summary = false;
    std::vector<std::string> factors;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      const auto space = line.find(' ');
      const std::string key = line.substr(0, space);
      const std::string value = space == std::string::npos ? "" : core::trim(line.substr(space + 1));
      if (key == "#response") options.response = value;
      if (key == "#model") options.model = value;
      if (key == "#factor") factors.push_back(value);
      if (key == "#sn") options.sn = doe::parse_sn_kind(value);
      if (key == "#categorical") options.categorical = core::split(value, ',');
      if (key == "#repeats") options.repeats = core::split(value, ',');
      if (key == "#pool") options.pool = core::split(value, ',');
      if (key == "#coded") options.coded_input = true;
      if (key == "#backward") options.backward = true;
      if (key == "#summary") options.fit_summary = true;
    }
    options.factors = doe::parse_factors(factors);
    const doe::Analysis analysis = doe::analyze(table, options);
    volatile std::size_t sink = doe::to_text(analysis).size() + doe::to_json(analysis).dump().size();
    (void)sink;
  });
}
