// The bfsi executable does not load Gmsh until a mesh is generated or read (issue #15): it links no
// Gmsh, a run without a mesh needs no Gmsh module, and a mesh command without one fails in one line.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "../support/bfsi_process.hpp"

namespace {

using Result = bfsi::testing::ProcessResult;

const std::string kCases = std::string(BFSI_SOURCE_DIR) + "/cases/";
const std::string kMissingModule = "/nonexistent/libbfsi_gmsh.so";

std::filesystem::path scratch() {
  const auto dir = std::filesystem::temp_directory_path() / "bfsi_test_startup";
  std::filesystem::create_directories(dir);
  return dir;
}

/// `prefix` goes before the executable on the shell's command line (environment assignments).
Result run(const std::string& prefix, const std::string& arguments) {
  return bfsi::testing::run_process(prefix + " " + BFSI_EXECUTABLE, arguments,
                                    scratch() / ("stderr_" + std::to_string(getpid()) + ".txt"));
}

TEST(Startup, ExecutableLinksNoGmsh) {
  const Result ldd = bfsi::testing::run_process("ldd", BFSI_EXECUTABLE, scratch() / "ldd_stderr.txt");
  ASSERT_EQ(ldd.code, 0) << ldd.err;
  EXPECT_NE(ldd.out.find("libc.so"), std::string::npos) << ldd.out;  // the check can see a library
  EXPECT_EQ(ldd.out.find("libgmsh"), std::string::npos) << ldd.out;
  EXPECT_EQ(ldd.out.find("libTKernel"), std::string::npos) << ldd.out;  // OpenCASCADE
}

TEST(Startup, VersionLoadsNoGmsh) {
  // The dynamic loader lists every file it opens, dlopen included.
  const Result version = run("LD_DEBUG=files", "--version");
  ASSERT_EQ(version.code, 0) << version.err;
  EXPECT_NE(version.err.find("libc.so"), std::string::npos) << version.err.substr(0, 2000);
  EXPECT_EQ(version.err.find("libgmsh"), std::string::npos);
  EXPECT_EQ(version.err.find("libbfsi_gmsh"), std::string::npos);
}

TEST(Startup, QuasiSteadyRunNeedsNoGmshModule) {
  const auto folder = scratch() / "body_alone";
  const std::string arguments =
      "-q run " + kCases +
      "capsule/body_alone.toml --set simulation.end_time=0.2 --set simulation.analysis_start=0.1"
      " --out " +
      folder.string() + " --force";
  const Result r = run("BFSI_GMSH_MODULE=" + kMissingModule, arguments);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(folder / "summary.json"));
}

TEST(Startup, MeshWithoutGmshModuleFailsInOneLine) {
  const Result r = run("BFSI_GMSH_MODULE=" + kMissingModule, "-q mesh " + kCases + "fv/box_quality.toml");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: cannot load the Gmsh module", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(kMissingModule), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("BFSI_GMSH_MODULE"), std::string::npos) << r.err;
}

TEST(Startup, MeshFindsTheModuleBesideTheExecutable) {
  const Result r = run("env -u BFSI_GMSH_MODULE", "-q mesh " + kCases + "fv/box_quality.toml");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("cells"), std::string::npos) << r.out;
}

}  // namespace
