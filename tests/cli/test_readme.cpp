// Every `bfsi` command shown in README.md runs as written (shortened with --set where a full run
// would take long), so that the README cannot drift from the command line again (MFEM's sample runs).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "../support/bfsi_process.hpp"

namespace {

/// The lines of README.md's code blocks that start with "bfsi ", without their trailing comment.
std::vector<std::string> readme_commands() {
  std::ifstream in(std::string(BFSI_SOURCE_DIR) + "/README.md");
  std::vector<std::string> commands;
  std::string line;
  bool in_code = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      in_code = !in_code;
      continue;
    }
    if (!in_code || line.rfind("bfsi ", 0) != 0) continue;
    const auto comment = line.find(" #");
    if (comment != std::string::npos) line.erase(comment);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    commands.push_back(line);
  }
  return commands;
}

/// Extra options that keep a README command short: the subcommand they apply to, and the options.
const std::vector<std::pair<std::string, std::string>>& shortenings() {
  static const std::vector<std::pair<std::string, std::string>> table = {
      {"bfsi run ", " --set simulation.end_time=1.0"},
      {"bfsi study ", " --set 'study.set=[\"simulation.end_time=1.0\"]'"},
      {"bfsi doe run ", " --set 'campaign.set=[\"simulation.end_time=1.0\"]'"},
      {"bfsi flow ",
       " --set fluid.fv.time.max_iterations=3 --set mesh.naca0012.surface_size=0.2"
       " --set mesh.naca0012.edge_size=0.05 --set mesh.naca0012.refinement=0"},
      {"bfsi mesh ",
       " --set mesh.naca0012.surface_size=0.2 --set mesh.naca0012.edge_size=0.05 --set mesh.naca0012.refinement=0"},
  };
  return table;
}

TEST(Readme, EveryCommandShownRunsAsWritten) {
  const auto commands = readme_commands();
  ASSERT_GE(commands.size(), 10u) << "README.md lost its command list";
  // The README's relative paths (cases/..., out/...) are taken from a scratch folder holding a link
  // to the source's cases/.
  const auto dir = std::filesystem::temp_directory_path() / ("bfsi_test_readme_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::create_directory_symlink(std::string(BFSI_SOURCE_DIR) + "/cases", dir / "cases");
  for (const auto& command : commands) {
    SCOPED_TRACE(command);
    // Placeholders and alternatives are not commands: each line must be runnable as it stands.
    EXPECT_EQ(command.find_first_of("[]|<>"), std::string::npos) << "not a runnable command";
    EXPECT_EQ(command.find("..."), std::string::npos) << "not a runnable command";
    std::string arguments = command.substr(5);
    for (const auto& [prefix, extra] : shortenings()) {
      if (command.rfind(prefix, 0) == 0) arguments += extra;
    }
    // A continued run goes beyond the shortened run it continues.
    if (command.rfind("bfsi run ", 0) == 0 && command.find(" --restart ") != std::string::npos) {
      arguments += " --set simulation.end_time=1.5";
    }
    const auto result = bfsi::testing::run_process("cd " + dir.string() + " && " + BFSI_EXECUTABLE, "-q " + arguments,
                                                   dir / "stderr.txt");
    EXPECT_EQ(result.code, 0) << arguments << "\n" << result.err << result.out;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
