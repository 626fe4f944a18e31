// The bfsi doe commands as a user meets them: every design type, the paper case end to end, and a
// corpus of malformed inputs that must each give exit code 2 and one error line, never a crash.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/bfsi_process.hpp"
#include "io/files.hpp"

namespace {

using Result = bfsi::testing::ProcessResult;

std::filesystem::path scratch() {
  // One folder per process: ctest runs these tests in parallel, and other build trees may run them too.
  const auto dir = std::filesystem::temp_directory_path() / ("bfsi_test_doe_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

Result run(const std::string& arguments) {
  return bfsi::testing::run_process(BFSI_EXECUTABLE, arguments, scratch() / "stderr.txt");
}

std::string write(const std::string& name, const std::string& content) {
  return bfsi::testing::write_file(scratch(), name, content);
}

const std::string kCase = std::string(BFSI_SOURCE_DIR) + "/cases/doe/paper_strip/";

TEST(DoeCli, EveryDesignTypeRunsAndWritesItsCsv) {
  const std::vector<std::string> commands{
      "-t full_factorial -f L=0.36:0.54 W=0.016:0.024 CG=0.08:0.12 --replicates 2 --center 3 --randomize --seed 5",
      "-t general_factorial -f A=1,2,3 B=0:1",
      "-t fractional_factorial -k 7 -p 3",
      "-t fractional_factorial -k 5 --generators D=AB E=-AC",
      "-t plackett_burman -k 11",
      "-t taguchi --array L9 -f A=1,2,3 B=1,2,3 C=1,2,3 --columns 1,2,4",
      "-t taguchi --array L8 -k 4 --columns 1,2,4,7",
      "-t ccd -k 3 --center 4 --ccd face",
      "-t box_behnken -k 4",
      "-t lhs_maximin -k 3 --runs 10 --seed 3",
      "-t sobol -k 2 --runs 16",
      "-t halton -k 2 --runs 16"};
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const std::string csv = (scratch() / ("design" + std::to_string(i) + ".csv")).string();
    const Result r = run("-q doe design " + commands[i] + " --csv " + csv);
    EXPECT_EQ(r.code, 0) << commands[i] << "\n" << r.err;
    const auto table = bfsi::io::CsvTable::read(csv);
    EXPECT_GT(table.n_rows(), 0u) << commands[i];
    EXPECT_TRUE(table.has_column("std_order"));
  }
  const Result fraction = run("doe design -t fractional_factorial -k 4 -p 1");
  EXPECT_NE(fraction.out.find("I = ABCD"), std::string::npos) << fraction.out;
  EXPECT_NE(fraction.out.find("resolution: 4"), std::string::npos);
}

TEST(DoeCli, PaperCaseEndToEnd) {
  const auto json = (scratch() / "analysis.json").string();
  const auto plots = scratch() / "plots";
  std::filesystem::remove_all(plots);
  const Result a = run("-q doe analyze " + kCase + "table5.csv -r theta_max_deg -m full --factors-file " + kCase +
                       "factors.toml --json " + json + " --plots " + plots.string());
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("Lenth: PSE = 4.4512"), std::string::npos) << a.out;
  const auto doc = bfsi::io::read_json(json);
  for (const char* key :
       {"coefficients", "effects", "anova", "r2", "adj_r2", "pred_r2", "contributions", "lenth", "fit_summary"}) {
    EXPECT_TRUE(doc.contains(key)) << key;
  }
  EXPECT_NEAR(doc["lenth"]["pse"].get<double>(), 4.45125, 1e-9);
  for (const char* stem : {"pareto", "half_normal", "main_effects", "contributions", "interaction_L_W"}) {
    EXPECT_TRUE(std::filesystem::exists(plots / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(std::filesystem::exists(plots / (std::string(stem) + ".svg"))) << stem;
  }
  const Result solve =
      run("-q doe solve --surrogate " + kCase + "eq27.toml --for L --target 0 --at W=0.02,CG=0.14 --extrapolate 3");
  ASSERT_EQ(solve.code, 0) << solve.err;
  EXPECT_NE(solve.out.find("0.63"), std::string::npos) << solve.out;
  const Result predict =
      run("-q doe predict " + kCase + "table5_nominal.csv -r theta_max_deg -m linear --factors-file " + kCase +
          "factors.toml --at L=0.4,W=0.022,CG=0.1");
  EXPECT_EQ(predict.code, 0) << predict.err;
  const Result optimize = run("-q doe optimize " + kCase + "table5.csv -r theta_max_deg -m full --factors-file " +
                              kCase + "factors.toml --goal min");
  ASSERT_EQ(optimize.code, 0) << optimize.err;
  EXPECT_NE(optimize.out.find("5.92"), std::string::npos) << "the smallest run is the corner optimum\n" << optimize.out;
}

TEST(DoeCli, MalformedInputsExitTwoWithOneLine) {
  const std::string data = write("data.csv", "A,B,y\n-1,-1,1\n1,-1,2\n-1,1,3\n1,1,5\n");
  const std::string text_cell = write("text.csv", "A,B,y\n-1,-1,1\n1,-1,two\n-1,1,3\n1,1,5\n");
  const std::string constant = write("constant.csv", "A,B,y\n1,-1,1\n1,-1,2\n1,1,3\n1,1,5\n");
  const std::string empty = write("empty.csv", "");
  const std::string header_only = write("header.csv", "A,B,y\n");
  const std::string ragged = write("ragged.csv", "A,B,y\n1,2\n");
  const std::string bad_toml = write("bad.toml", "[[factor]]\nname = \"L\"\nlow = 'x'\n");
  const std::string bad_surrogate =
      write("bad_surrogate.toml",
            "[[factor]]\nname=\"L\"\nlow=0\nhigh=1\n[surrogate]\nterms=[\"1\",\"Q\"]\ncoefficients=[1,2]\n");
  const std::string short_surrogate =
      write("short_surrogate.toml",
            "[[factor]]\nname=\"L\"\nlow=0\nhigh=1\n[surrogate]\nterms=[\"1\",\"L\"]\ncoefficients=[1]\n");
  const std::vector<std::string> bad{
      "doe",
      "doe design",
      "doe design -t full_factorial",
      "doe design -t full-factorail -k 2",
      "doe design -t full_factorial -k 16",
      "doe design -t full_factorial -f L=1:1",
      "doe design -t full_factorial -f L=a:b",
      "doe design -t full_factorial -f L",
      "doe design -t fractional_factorial -k 4 --generators D=A",
      "doe design -t fractional_factorial -k 4 -p 3",
      "doe design -t fractional_factorial -k 12 -p 2",
      "doe design -t taguchi --array L7 -k 2",
      "doe design -t taguchi --array L9 -k 2",
      "doe design -t taguchi --array L8 -k 2 --columns 1,9",
      "doe design -t plackett_burman -k 30",
      "doe design -t ccd -k 1",
      "doe design -t box_behnken -k 9",
      "doe design -t lhs -k 2",
      "doe design -t lhs -k 2 --runs 1",
      "doe design -t full_factorial -k 2 --replicates 0",
      "doe design -t full_factorial --factors-file " + bad_toml,
      "doe design -t full_factorial --factors-file /no/such.toml",
      "doe analyze",
      "doe analyze /no/such.csv -r y",
      "doe analyze " + data,
      "doe analyze " + data + " -r y",
      "doe analyze " + data + " -r yy -f A B",
      "doe analyze " + data + " -r y -f A C",
      "doe analyze " + data + " -r y -f A B -m A+Q",
      "doe analyze " + data + " -r y -f A B -m ''",
      "doe analyze " + data + " -r y -f A B --alpha 2",
      "doe analyze " + data + " -r y -f A B -m full --backward",
      "doe analyze " + data + " -r y -f A B --sn nominal",
      "doe analyze " + data + " -r y -f A B --sn nominal-target",
      "doe analyze " + data + " -r y -f A B --sn best",
      "doe analyze " + text_cell + " -r y -f A B",
      "doe analyze " + constant + " -r y -f A B",
      "doe analyze " + empty + " -r y -f A B",
      "doe analyze " + header_only + " -r y -f A B",
      "doe analyze " + ragged + " -r y -f A B",
      "doe predict " + data + " -r y -f A B",
      "doe predict " + data + " -r y -f A B --at A=1",
      "doe predict " + data + " -r y -f A B --at A=1,Q=2",
      "doe predict " + data + " -r y -f A B --at A=x,B=1",
      "doe predict " + data + " -r y -f A B --at A=1,B=1 --confidence 1.5",
      "doe predict --at A=1",
      "doe predict " + data + " -r y -f A B --surrogate " + kCase + "eq27.toml --at L=1",
      "doe predict --surrogate " + bad_surrogate + " --at L=1",
      "doe predict --surrogate " + short_surrogate + " --at L=1",
      "doe solve " + data + " -r y -f A B --target 1",
      "doe solve " + data + " -r y -f A B --for Q --target 1 --at B=0",
      "doe solve " + data + " -r y -f A B --for A --target 1",
      "doe solve " + data + " -r y -f A B --for A --target 1 --at A=0,B=0",
      "doe solve " + data + " -r y -f A B --for A --target 1 --at B=0 --range 1",
      "doe solve " + data + " -r y -f A B --for A --target 1 --at B=0 --range 2:1x",
      "doe solve " + data + " -r y -f A B --for A --target 1 --at B=0 --extrapolate -1",
      "doe optimize " + data + " -r y -f A B",
      "doe optimize " + data + " -r y -f A B --goal best",
      "doe optimize " + data + " -r y -f A B --goal target",
      "doe optimize " + data + " -r y -f A B --goal q:max",
      "doe optimize " + data + " -r y -f A B --goal y:max:1",
      "doe optimize " + data + " -r y -f A B --goal y:max:2:1",
      "doe optimize " + data + " -r y -f A B --goal max --bounds A=1:1",
      "doe optimize " + data + " -r y -f A B --goal max --bounds Q=0:1",
      "doe optimize " + data + " -r y -f A B --goal max --fix A=z",
  };
  for (const auto& arguments : bad) {
    const Result r = run(arguments);
    EXPECT_EQ(r.code, 2) << arguments << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << arguments << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << arguments << ": one line expected: " << r.err;
  }
}

}  // namespace
