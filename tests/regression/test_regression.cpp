// Regression tests: every shipped quasi-steady, vacuum, coupling and strip case (tests/regression/
// cases.txt) runs through the bfsi command and every number of its summary.json matches the stored
// reference (reference/NAME.json, written only by scripts/update-regression.sh) within
// |value - reference| <= 1e-6 |reference| + 1e-10: far above the round-off of a change of compiler
// or flags, far below any change of a model.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/bfsi_process.hpp"

namespace {

constexpr double kRelative = 1e-6;
constexpr double kAbsolute = 1e-10;

struct RegressionCase {
  std::string name, command, file, options;
};

void PrintTo(const RegressionCase& c, std::ostream* out) {
  *out << c.command << " " << c.file << c.options;
}

std::vector<RegressionCase> regression_cases() {
  std::ifstream in(std::string(BFSI_SOURCE_DIR) + "/tests/regression/cases.txt");
  std::vector<RegressionCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream words(line);
    RegressionCase c;
    words >> c.name >> c.command >> c.file;
    std::getline(words, c.options);
    cases.push_back(c);
  }
  return cases;
}

/// Compares every number of `actual` with `reference` at the same place; `path` names the place.
void compare(const nlohmann::json& actual, const nlohmann::json& reference, const std::string& path) {
  if (reference.is_object()) {
    ASSERT_TRUE(actual.is_object()) << path;
    for (const auto& [key, value] : reference.items()) {
      ASSERT_TRUE(actual.contains(key)) << path << "." << key << " is missing";
      compare(actual[key], value, path + "." + key);
    }
  } else if (reference.is_array()) {
    ASSERT_TRUE(actual.is_array() && actual.size() == reference.size()) << path;
    for (std::size_t i = 0; i < reference.size(); ++i)
      compare(actual[i], reference[i], path + "[" + std::to_string(i) + "]");
  } else if (reference.is_number()) {
    ASSERT_TRUE(actual.is_number()) << path;
    const double a = actual.get<double>(), r = reference.get<double>();
    EXPECT_LE(std::abs(a - r), kRelative * std::abs(r) + kAbsolute) << path << ": " << a << " against " << r;
  } else {
    EXPECT_EQ(actual, reference) << path;
  }
}

class Regression : public ::testing::TestWithParam<RegressionCase> {};

TEST_P(Regression, SummaryMatchesTheReference) {
  const RegressionCase& c = GetParam();
  const auto out = std::filesystem::temp_directory_path() / ("bfsi_regression_" + std::to_string(getpid())) / c.name;
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out.parent_path());
  const auto result =
      bfsi::testing::run_process(std::string("cd ") + BFSI_SOURCE_DIR + " && " + BFSI_EXECUTABLE,
                                 "-q " + c.command + " " + c.file + " " + c.options + " --out " + out.string(),
                                 out.parent_path() / (c.name + ".err"));
  ASSERT_EQ(result.code, 0) << result.err;
  std::ifstream summary_file(out / "summary.json");
  std::ifstream reference_file(std::string(BFSI_SOURCE_DIR) + "/tests/regression/reference/" + c.name + ".json");
  ASSERT_TRUE(reference_file.good()) << "no reference for " << c.name << ": run scripts/update-regression.sh";
  const auto summary = nlohmann::json::parse(summary_file);
  auto reference = nlohmann::json::parse(reference_file);
  reference.erase("command");
  compare(summary, reference, c.name);
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(ShippedCases, Regression, ::testing::ValuesIn(regression_cases()),
                         [](const ::testing::TestParamInfo<RegressionCase>& param) { return param.param.name; });

TEST(RegressionSelf, ComparisonDetectsAChange) {
  // The comparison must be able to fail: a relative change of 1e-5 is caught, 1e-8 is not.
  const nlohmann::json reference = {{"responses", {{"theta_max_deg", 8.3}, {"n", {1.0, 2.0}}}}};
  nlohmann::json changed = reference;
  changed["responses"]["theta_max_deg"] = 8.3 * (1.0 + 1e-8);
  compare(changed, reference, "same");
  EXPECT_FALSE(::testing::Test::HasFailure());
  changed["responses"]["theta_max_deg"] = 8.3 * (1.0 + 1e-5);
  EXPECT_NONFATAL_FAILURE({ compare(changed, reference, "changed"); }, "against");
}

}  // namespace
