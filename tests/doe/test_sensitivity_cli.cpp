// The sensitivity and uncertainty commands as a user meets them: a Saltelli design written by `doe design`,
// indices of its runs, a surrogate's analytic and sampled indices, propagation with an exceedance probability,
// bad input with exit code 2; and the capsule's sensitivity and uncertainty campaigns of cases/capsule, shortened.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/bfsi_process.hpp"
#include "io/files.hpp"

namespace {

using Result = bfsi::testing::ProcessResult;
namespace fs = std::filesystem;

fs::path scratch() {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_sensitivity_cli_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

Result run(const std::string& arguments) {
  return bfsi::testing::run_process(
      BFSI_EXECUTABLE, arguments,
      scratch() / ("stderr_" + std::to_string(std::hash<std::string>{}(arguments)) + ".txt"));
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

const std::string kSource = BFSI_SOURCE_DIR;

TEST(SensitivityCli, IndicesOfTheRunsOfASaltelliDesign) {
  const auto csv = scratch() / "saltelli.csv";
  Result r = run("-q doe design -t sensitivity -f A=0:1 B=0:1 C=0:1 --runs 1024 --csv " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // y = 2 A + B (C inert): S_A = S_TA = 4/5, S_B = S_TB = 1/5, S_C = 0.
  const auto table = bfsi::io::CsvTable::read(csv);
  ASSERT_EQ(table.n_rows(), 1024u * 5u);
  auto header = table.header();
  header.push_back("y");
  std::vector<std::vector<std::string>> rows;
  const auto a = table.numbers("A"), b = table.numbers("B");
  for (std::size_t i = 0; i < table.n_rows(); ++i) {
    std::vector<std::string> row;
    for (std::size_t c = 0; c < table.n_columns(); ++c) row.push_back(table.cell(i, c));
    row.push_back(std::to_string(2.0 * a[i] + b[i]));
    rows.push_back(row);
  }
  std::ofstream(scratch() / "runs.csv") << bfsi::io::CsvTable(header, rows).to_csv();
  const auto json = scratch() / "indices.json";
  r = run("doe sensitivity " + (scratch() / "runs.csv").string() + " -r y --bootstrap 200 --json " + json.string() +
          " --plots " + (scratch() / "plots").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Sobol' indices"), std::string::npos) << r.out;
  const auto doc = read_json(json)["results"][0]["sobol"]["indices"];
  const double expected[3] = {0.8, 0.2, 0.0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(doc[i]["S1"].get<double>(), expected[i], 0.01);
    EXPECT_NEAR(doc[i]["ST"].get<double>(), expected[i], 0.01);
  }
  EXPECT_TRUE(fs::exists(scratch() / "plots" / "y" / "sobol.png"));
  EXPECT_TRUE(fs::exists(scratch() / "plots" / "y" / "histogram.png"));
}

TEST(SensitivityCli, MorrisDesignIsScreened) {
  const auto csv = scratch() / "morris.csv";
  ASSERT_EQ(run("-q doe design -t morris -f A=0:1 B=0:2 --runs 10 --csv " + csv.string()).code, 0);
  const auto table = bfsi::io::CsvTable::read(csv);
  auto header = table.header();
  header.push_back("y");
  std::vector<std::vector<std::string>> rows;
  const auto a = table.numbers("A"), b = table.numbers("B");
  for (std::size_t i = 0; i < table.n_rows(); ++i) {
    std::vector<std::string> row;
    for (std::size_t c = 0; c < table.n_columns(); ++c) row.push_back(table.cell(i, c));
    row.push_back(std::to_string(3.0 * a[i] - b[i]));  // per range: EE_A = 3, EE_B = -2
    rows.push_back(row);
  }
  std::ofstream(scratch() / "morris_runs.csv") << bfsi::io::CsvTable(header, rows).to_csv();
  const auto json = scratch() / "morris.json";
  const Result r = run("doe sensitivity " + (scratch() / "morris_runs.csv").string() + " -r y --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto effects = read_json(json)["results"][0]["morris"]["effects"];
  EXPECT_NEAR(effects[0]["mu_star"].get<double>(), 3.0, 1e-4);
  EXPECT_NEAR(effects[1]["mu"].get<double>(), -2.0, 1e-4);
}

TEST(SensitivityCli, SurrogateIndicesAnalyticAndSampledAndUncertainty) {
  const std::string eq27 = kSource + "/cases/doe/paper_strip/eq27.toml";
  const auto json = scratch() / "eq27.json";
  Result r = run("doe sensitivity --surrogate " + eq27 + " --samples 4096 --second-order --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto diff = read_json(json)["results"][0]["comparison"]["difference"];
  for (const auto& d : diff) {
    EXPECT_TRUE(d["S1_in_interval"].get<bool>()) << d;
    EXPECT_TRUE(d["ST_in_interval"].get<bool>()) << d;
  }
  // A multilinear polynomial in uniform coded factors: V = sum over terms beta^2 / 3^order. For Eq. 27,
  // V_L = 3.24^2 / 3 over V = (3.24^2 + 1.7^2 + 2.8^2)/3 + (1.48^2 + 0.48^2 + 0.76^2)/9 + 0.6^2/27.
  const double v =
      (3.24 * 3.24 + 1.7 * 1.7 + 2.8 * 2.8) / 3 + (1.48 * 1.48 + 0.48 * 0.48 + 0.76 * 0.76) / 9 + 0.36 / 27;
  const auto analytic = read_json(json)["results"][0]["comparison"]["analytic"]["indices"];
  EXPECT_NEAR(analytic[0]["S1"].get<double>(), 3.24 * 3.24 / 3 / v, 1e-12);

  const auto ujson = scratch() / "uncertainty.json";
  r = run("doe uncertainty --surrogate " + eq27 +
          " --dist L=normal:0.45:0.01 --dist W=uniform:0.018:0.022 --samples 20000 "
          "--limit \"theta_max_deg>8\" --json " +
          ujson.string() + " --plots " + (scratch() / "uplots").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto u = read_json(ujson)["results"][0];
  ASSERT_EQ(u["exceedances"].size(), 1u);
  const double p = u["exceedances"][0]["probability"].get<double>();
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1.0);
  EXPECT_TRUE(fs::exists(scratch() / "uplots" / "theta_max_deg" / "ecdf.png"));
}

TEST(SensitivityCli, BadInputExitsWithTwoAndOneLine) {
  const std::string eq27 = kSource + "/cases/doe/paper_strip/eq27.toml";
  const std::vector<std::string> bad = {
      "doe uncertainty --surrogate " + eq27 + " --dist L=gamma:1:2",
      "doe uncertainty --surrogate " + eq27 + " --dist X=normal:1:2",
      "doe uncertainty --surrogate " + eq27 + " --dist L=normal:0.45:-1",
      "doe uncertainty --surrogate " + eq27 + " --limit theta_max_deg",
      "doe uncertainty --surrogate " + eq27 + " --sampling lhs",
      "doe sensitivity --surrogate " + eq27 + " --method sobol " + eq27,
      "doe sensitivity " + kSource + "/cases/doe/paper_strip/table5.csv -r theta_max_deg --method sobol",
      "doe sensitivity " + kSource + "/cases/doe/paper_strip/table5.csv -r nope",
      "doe design -t sensitivity -k 2",
      "doe design -t morris -k 2 --runs 4 --randomize",
  };
  for (const auto& arguments : bad) {
    const Result r = run(arguments);
    EXPECT_EQ(r.code, 2) << arguments << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << arguments << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << arguments << "\n" << r.err;
  }
  // A campaign file: a limit on a response it does not record, a distribution with a Morris design.
  const std::string base = kSource + "/cases/capsule/with_strip.toml";
  const std::string factor = "[[campaign.factor]]\nname = \"L\"\nkey = \"strip.length\"\nlow = 0.36\nhigh = 0.54\n";
  std::ofstream(scratch() / "limit.toml")
      << "[campaign]\nbase = \"" << base << "\"\ndesign = \"monte_carlo\"\nruns = 4\n"
      << "limits = [\"frequency_hz>3\"]\n"
      << factor;
  std::ofstream(scratch() / "morris.toml") << "[campaign]\nbase = \"" << base << "\"\ndesign = \"morris\"\nruns = 4\n"
                                           << factor << "distribution = \"normal\"\nmean = 0.45\nsd = 0.01\n";
  std::ofstream(scratch() / "nosd.toml") << "[campaign]\nbase = \"" << base
                                         << "\"\ndesign = \"monte_carlo\"\nruns = 4\n"
                                         << factor << "distribution = \"normal\"\nmean = 0.45\n";
  for (const char* name : {"limit.toml", "morris.toml", "nosd.toml"}) {
    const Result r = run("doe run " + (scratch() / name).string() + " --out " + (scratch() / "never").string());
    EXPECT_EQ(r.code, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(scratch() / "never" / "runs"));
}

// The application campaigns of cases/capsule, shortened: few base points, short simulations.
TEST(SensitivityCli, CapsuleSensitivityCampaignShortened) {
  const auto out = scratch() / "sensitivity_strip";
  const Result r = run("-q doe run " + kSource + "/cases/capsule/sensitivity_strip.toml --out " + out.string() +
                       " --set campaign.runs=2 --set campaign.bootstrap=50 --set campaign.second_order=false"
                       " --set 'campaign.set=[\"simulation.end_time=0.5\", \"simulation.analysis_start=0.1\"]' -j 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = read_json(out / "sensitivity" / "max_angular_acceleration_rad_s2" / "sensitivity.json");
  ASSERT_FALSE(doc["sobol"].is_null());
  EXPECT_EQ(doc["sobol"]["n_runs"].get<int>(), 2 * 6);
  EXPECT_EQ(doc["sobol"]["indices"].size(), 4u);
  EXPECT_TRUE(fs::exists(out / "sensitivity" / "theta_max_deg" / "sobol.png"));
  std::ifstream report(out / "report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Sensitivity and uncertainty (sensitivity design)"), std::string::npos);
  // The results table holds the nominal run too: the command takes the design runs only.
  const Result again = run("doe sensitivity " + (out / "results.csv").string() + " -r frequency_hz --bootstrap 10");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("Sobol' indices: N = 2"), std::string::npos) << again.out;
}

TEST(SensitivityCli, CapsuleUncertaintyCampaignShortened) {
  const auto out = scratch() / "uncertainty_strip";
  const Result r = run("-q doe run " + kSource + "/cases/capsule/uncertainty_strip.toml --out " + out.string() +
                       " --set campaign.runs=8 --set campaign.nominal=false"
                       " --set 'campaign.set=[\"simulation.end_time=0.5\", \"simulation.analysis_start=0.1\"]' -j 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = read_json(out / "sensitivity" / "max_angular_acceleration_rad_s2" / "sensitivity.json");
  ASSERT_FALSE(doc["uncertainty"].is_null());
  EXPECT_EQ(doc["uncertainty"]["n"].get<int>(), 8);
  EXPECT_EQ(doc["uncertainty"]["exceedances"].size(), 1u);
  EXPECT_TRUE(fs::exists(out / "sensitivity" / "max_angular_acceleration_rad_s2" / "ecdf.png"));
}

TEST(SensitivityCli, CapsuleMorrisCampaignShortened) {
  const auto out = scratch() / "morris_strip";
  const Result r = run("-q doe run " + kSource + "/cases/capsule/morris_strip.toml --out " + out.string() +
                       " --set campaign.runs=2 --set campaign.bootstrap=20"
                       " --set 'campaign.set=[\"simulation.end_time=0.3\", \"simulation.analysis_start=0.05\"]' -j 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = read_json(out / "sensitivity" / "frequency_hz" / "sensitivity.json");
  ASSERT_FALSE(doc["morris"].is_null());
  EXPECT_EQ(doc["morris"]["n_runs"].get<int>(), 2 * 9);
  EXPECT_EQ(doc["morris"]["effects"].size(), 8u);
  EXPECT_TRUE(fs::exists(out / "sensitivity" / "frequency_hz" / "morris.png"));
}

}  // namespace
