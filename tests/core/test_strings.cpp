// Unit tests of the string utilities: edit distance, typo suggestions, splitting, number format.
#include <gtest/gtest.h>

#include <cmath>

#include "core/strings.hpp"

namespace bfsi::core {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("length", "length"), 0u);
  EXPECT_EQ(edit_distance("lenght", "length"), 2u);  // a transposition is two edits
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
}

TEST(ClosestMatch, SuggestsOnlyLikelyTypos) {
  const std::vector<std::string> keys = {"strip.length", "strip.width", "body.mass"};
  EXPECT_EQ(closest_match("strip.lenght", keys), "strip.length");
  EXPECT_EQ(closest_match("strip.widht", keys), "strip.width");
  EXPECT_FALSE(closest_match("completely.different", keys).has_value());
  EXPECT_FALSE(closest_match("x", std::vector<std::string>{}).has_value());
}

TEST(Split, KeepsEmptyFields) {
  EXPECT_EQ(split("a,,b", ','), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(split("", ','), (std::vector<std::string>{""}));
}

TEST(FormatNumber, ReadsBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -2.5}) EXPECT_EQ(std::stod(format_number(v)), v);
  EXPECT_EQ(format_number(NAN), "nan");
  EXPECT_EQ(format_number(-INFINITY), "-inf");
  EXPECT_EQ(trim("  a b \n"), "a b");
}

}  // namespace
}  // namespace bfsi::core
