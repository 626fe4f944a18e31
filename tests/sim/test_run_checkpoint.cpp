// Unit tests of the restart check of `bfsi run`: a checkpoint written before an enumerated value was
// renamed (coupling.scheme = "implicit-serial") still continues the same case.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "io/checkpoint.hpp"
#include "sim/case_schema.hpp"
#include "sim/run_checkpoint.hpp"

namespace bfsi::sim {
namespace {

/// A checkpoint header (as RunCheckpoints::write writes it) for the fingerprint `case_text`.
std::filesystem::path write_checkpoint(const std::string& case_text, const std::string& name) {
  const auto file = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()) + ".bin");
  io::CheckpointWriter out(file, "bfsi-run-ckpt-2");
  out.tag("case");
  out.text(case_text);
  out.text("");
  out.integer(10);
  out.real(0.01);
  out.integer(0);
  out.tag("state");
  out.commit();
  return file;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

TEST(RunCheckpoint, OldSpellingsInACheckpointStandForTheNewOnes) {
  const io::Case config = case_schema().load_text(
      "[coupling]\nscheme = \"implicit_serial\"\nacceleration = \"iqn_ils\"\n[[coupling.convergence]]\ndata = "
      "\"x\"\nmeasure = \"residual_relative\"\n",
      "case.toml");
  std::string old_text = case_fingerprint(config);
  old_text = replaced(old_text, "\"implicit_serial\"", "\"implicit-serial\"");
  old_text = replaced(old_text, "\"iqn_ils\"", "\"iqn-ils\"");
  old_text = replaced(old_text, "\"residual_relative\"", "\"residual-relative\"");
  ASSERT_NE(old_text, case_fingerprint(config));
  const auto old_file = write_checkpoint(old_text, "old_spellings");
  EXPECT_EQ(checkpoint_mismatch(config, old_file), "");
  // Another value is still another case.
  const auto other = write_checkpoint(replaced(old_text, "\"implicit-serial\"", "\"explicit-serial\""), "other");
  EXPECT_NE(checkpoint_mismatch(config, other).find("coupling.scheme = \"explicit_serial\" in the checkpoint"),
            std::string::npos)
      << checkpoint_mismatch(config, other);
  std::filesystem::remove(old_file);
  std::filesystem::remove(other);
}

}  // namespace
}  // namespace bfsi::sim
