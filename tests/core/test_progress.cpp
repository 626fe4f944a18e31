// Unit tests of the progress display text and its plain-line mode.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/progress.hpp"

namespace bfsi::core {
namespace {

TEST(Progress, RendersFractionElapsedAndEta) {
  const std::string text = Progress::render("steps", 25, 100, 10.0, "it 3", 20);
  EXPECT_NE(text.find("[#####...............]"), std::string::npos) << text;
  EXPECT_NE(text.find(" 25% 25/100"), std::string::npos) << text;
  EXPECT_NE(text.find("elapsed 10.0s"), std::string::npos) << text;
  EXPECT_NE(text.find("eta 30.0s"), std::string::npos) << text;
  EXPECT_NE(text.find("it 3"), std::string::npos) << text;
}

TEST(Progress, NoEtaBeforeAnyWork) {
  EXPECT_NE(Progress::render("x", 0, 10, 1.0, "", 0).find("eta --"), std::string::npos);
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(format_duration(5.25), "5.2s");
  EXPECT_EQ(format_duration(245.0), "4m05s");
  EXPECT_EQ(format_duration(3720.0), "1h02m");
}

TEST(Progress, WritesPlainLinesToAFileAtEachTenth) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    Progress progress("loop", 100, file);
    for (std::size_t i = 1; i <= 100; ++i) progress.update(i);
  }
  std::rewind(file);
  int lines = 0;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) lines += c == '\n' ? 1 : 0;
  std::fclose(file);
  EXPECT_EQ(lines, 10);
}

}  // namespace
}  // namespace bfsi::core
