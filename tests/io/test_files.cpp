// Unit tests of result files: atomic writes, streamed CSV, CSV parsing with errors, JSON.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/files.hpp"

namespace bfsi::io {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "bfsi_test_files";
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(WriteAtomic, ReplacesWholeFileAndLeavesNoTemporary) {
  const auto path = scratch("atomic/summary.json");
  write_atomic(path, "first");
  write_atomic(path, "second");
  EXPECT_EQ(slurp(path), "second");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(CsvWriter, StreamsRowsThatReadBack) {
  const auto path = scratch("history.csv");
  {
    CsvWriter writer(path, {"t", "theta"});
    writer.row({0.0, 0.1});
    writer.row({0.5, 1.0 / 3.0});
    EXPECT_THROW(writer.row({1.0}), core::LogicError);
  }
  const CsvTable table = CsvTable::read(path);
  EXPECT_EQ(table.n_rows(), 2u);
  EXPECT_DOUBLE_EQ(table.numbers("theta")[1], 1.0 / 3.0);
}

TEST(CsvTable, ParsesQuotesCommentsAndReportsBadCells) {
  const CsvTable table = CsvTable::parse("# comment\nname,x\n\"a, b\",1.5\nc,2\n", "data.csv");
  EXPECT_EQ(table.cell(0, 0), "a, b");
  EXPECT_EQ(table.numbers("x"), (std::vector<double>{1.5, 2.0}));
  try {
    CsvTable::parse("x,y\n1,2\n3,oops\n", "data.csv").numbers("y");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("data.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CsvTable::parse("x,y\n1\n", "d.csv"), core::InputError);
  EXPECT_THROW(CsvTable::parse("", "d.csv"), core::InputError);
  EXPECT_THROW(CsvTable::parse("x\n\"open\n", "d.csv"), core::InputError);
  try {
    table.column("xx");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'x'"), std::string::npos);
  }
  EXPECT_EQ(CsvTable::parse(table.to_csv(), "again").cell(0, 0), "a, b");
}

TEST(CsvTable, RejectsTextThatIsNotUtf8) {
  // Found by fuzz/fuzz_csv: a column name with byte 0xFF made `bfsi doe analyze --json` die in the JSON
  // writer (nlohmann::json type_error 316) instead of naming the line.
  try {
    (void)CsvTable::parse("# \xff in a comment is ignored\nx,y,\xff\xffz\n1,2,3\n", "runs.csv");
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "runs.csv:2: not UTF-8 text");
  }
  EXPECT_EQ(CsvTable::parse("x,\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\n1,2\n", "runs.csv").header().back(),
            "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80");  // e acute, euro sign, an emoji
  for (const char* bad : {"caf\xe9", "\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    // Latin-1, cut short, overlong '/', a surrogate, above U+10FFFF
    EXPECT_THROW((void)CsvTable::parse(std::string("x,") + bad + "\n", "runs.csv"), core::InputError) << bad;
  }
}

TEST(Json, WritesAndReadsBack) {
  const auto path = scratch("doc.json");
  write_json(path, {{"a", 1.5}, {"b", "text"}});
  EXPECT_DOUBLE_EQ(read_json(path)["a"].get<double>(), 1.5);
  write_atomic(path, "{broken");
  EXPECT_THROW(read_json(path), core::InputError);
}

}  // namespace
}  // namespace bfsi::io
