// Unit tests of case-file schemas: defaults, types, ranges, unknown keys, overrides, resolved output.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "io/schema.hpp"

namespace bfsi::io {
namespace {

enum class StripModel { modal, nonlinear };

const EnumRegistry<StripModel>& strip_models() {
  static const EnumRegistry<StripModel> registry(
      "strip.model", {{StripModel::modal, "modal", ""}, {StripModel::nonlinear, "nonlinear", ""}});
  return registry;
}

Schema test_schema() {
  Schema schema;
  schema.section("strip", "The strip");
  schema.add_real("strip.length", 0.45).range(0.01, 10.0).unit("m").doc("Length");
  schema.add_integer("strip.modes", 4).range(1, 50).doc("Number of modes");
  schema.add_bool("strip.enabled", true).doc("Has a strip");
  schema.add_string("strip.model", "modal").choices(strip_models()).doc("Model");
  schema.add_reals("strip.damping", {0.01}).non_negative().min_size(1).doc("Damping ratios");
  schema.add_real("body.mass", 1.0).positive().unit("kg").doc("Mass");
  Schema factor;
  factor.add_string("name", "").required().doc("Factor name");
  factor.add_real("low", 0.0).doc("Low level");
  schema.add_table_array("factor", factor).doc("Factors");
  return schema;
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    test_schema().load_text(text, "case.toml", overrides);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Schema, FillsDefaultsAndReadsValues) {
  const Case c = test_schema().load_text("[strip]\nlength = 0.5\nmodes = 6\n", "case.toml");
  EXPECT_DOUBLE_EQ(c.real("strip.length"), 0.5);
  EXPECT_EQ(c.integer("strip.modes"), 6);
  EXPECT_TRUE(c.boolean("strip.enabled"));
  EXPECT_EQ(c.string("strip.model"), "modal");
  EXPECT_DOUBLE_EQ(c.real("body.mass"), 1.0);
  EXPECT_TRUE(c.is_set("strip.length"));
  EXPECT_FALSE(c.is_set("body.mass"));
  EXPECT_EQ(c.line("strip.modes"), 3);
}

TEST(Schema, IntegerIsAcceptedForReal) {
  const Case c = test_schema().load_text("body.mass = 2\n", "case.toml");
  EXPECT_DOUBLE_EQ(c.real("body.mass"), 2.0);
}

TEST(Schema, UnknownKeyNamesLineAndSuggestion) {
  const std::string e = error_of("[strip]\nlenght = 0.5\n");
  EXPECT_NE(e.find("case.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'strip.lenght'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'strip.length'"), std::string::npos) << e;
}

TEST(Schema, MisspelledSectionSuggestsTheKey) {
  const std::string e = error_of("[stirp]\nlength = 0.5\n");
  EXPECT_NE(e.find("unknown section 'stirp'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'strip'"), std::string::npos) << e;
}

TEST(Schema, WrongTypeNamesValueAndAllowed) {
  const std::string e = error_of("[strip]\n\nlength = \"long\"\n");
  EXPECT_NE(e.find("case.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("strip.length = 'long'"), std::string::npos) << e;
  EXPECT_NE(e.find("real in [0.01, 10] (m)"), std::string::npos) << e;
}

TEST(Schema, OutOfRangeAndNonFiniteAreErrors) {
  EXPECT_NE(error_of("strip.length = 20.0\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("strip.length = nan\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of("strip.length = inf\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of("body.mass = 0\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("strip.modes = 2.5\n").find("not an integer"), std::string::npos);
  EXPECT_NE(error_of("strip.damping = [0.1, -1]\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("strip.damping = []\n").find("too few elements"), std::string::npos);
  EXPECT_NE(error_of("strip.model = \"modl\"\n").find("did you mean 'modal'"), std::string::npos);
}

TEST(Schema, SyntaxErrorsAndEmptyFiles) {
  EXPECT_NE(error_of("[strip\nlength = 1").find("TOML syntax error"), std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("   \n# only a comment\n").find("no keys"), std::string::npos);
  EXPECT_NE(error_of("x = 99999999999999999999999\n").find("syntax error"), std::string::npos);
}

TEST(Schema, OverridesAreTypedBySchema) {
  const std::vector<std::string> overrides = {"strip.length=0.54", "strip.model=nonlinear", "strip.enabled=false"};
  const Case c = test_schema().load_text("strip.modes = 3\n", "case.toml", overrides);
  EXPECT_DOUBLE_EQ(c.real("strip.length"), 0.54);
  EXPECT_EQ(c.string("strip.model"), "nonlinear");
  EXPECT_FALSE(c.boolean("strip.enabled"));
  EXPECT_NE(error_of("strip.modes = 3\n", {"strip.length=abc"}).find("--set strip.length=abc"), std::string::npos);
  EXPECT_NE(error_of("strip.modes = 3\n", {"strip.lenth=1"}).find("did you mean 'strip.length'"), std::string::npos);
  EXPECT_NE(error_of("strip.modes = 3\n", {"strip.length"}).find("expected key=value"), std::string::npos);
}

TEST(Schema, OverrideOfAStringMustBeUtf8) {
  // A bare word given to --set is taken as a string; a byte that is not UTF-8 made the resolved case
  // (case.resolved.toml) unreadable and would break the JSON of the run.
  Schema schema;
  schema.add_string("case.name", "").doc("Name");
  const std::vector<std::string> bad = {"case.name=caf\xe9"};
  try {
    (void)schema.load_text("case.name = \"a\"\n", "case.toml", bad);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not UTF-8 text"), std::string::npos) << e.what();
  }
  const std::vector<std::string> good = {"case.name=caf\xc3\xa9"};
  const Case c = schema.load_text("case.name = \"a\"\n", "case.toml", good);
  EXPECT_EQ(schema.load_text(c.to_toml(), "resolved.toml").string("case.name"), "caf\xc3\xa9");
}

TEST(Schema, TableArraysValidateEachTable) {
  const Case c = test_schema().load_text("[[factor]]\nname = \"L\"\nlow = 0.36\n[[factor]]\nname = \"W\"\n", "c.toml");
  ASSERT_EQ(c.tables("factor").size(), 2u);
  EXPECT_EQ(c.tables("factor")[1].string("name"), "W");
  EXPECT_DOUBLE_EQ(c.tables("factor")[0].real("low"), 0.36);
  EXPECT_NE(error_of("[[factor]]\nlow = 1\n").find("missing required key 'name'"), std::string::npos);
  EXPECT_NE(error_of("[[factor]]\nname = \"a\"\nhigh = 1\n").find("unknown key 'high'"), std::string::npos);
}

TEST(Schema, ResolvedCaseReadsBackIdentically) {
  const Schema schema = test_schema();
  const Case c = schema.load_text("[strip]\nlength = 0.5\n[[factor]]\nname = \"L\"\n", "case.toml");
  const Case again = schema.load_text(c.to_toml(), "resolved.toml");
  EXPECT_EQ(again.values(), c.values());
  EXPECT_EQ(again.tables("factor")[0].string("name"), "L");
  for (const auto& key : schema.keys()) {
    if (key.type != ValueType::table_array) {
      EXPECT_TRUE(again.is_set(key.path)) << key.path;
    }
  }
}

TEST(Schema, ResolvedCaseWithANotANumberDefaultReadsBack) {
  // A default of NaN ("not given", as a factor distribution's mean) cannot be written in a file: the
  // resolved text leaves it out, and reading it back gives the default again.
  Schema schema = test_schema();
  schema.add_real("strip.mean", std::nan("")).doc("Mean; NaN: the midpoint");
  const Case c = schema.load_text("[strip]\nlength = 0.5\n", "case.toml");
  const std::string text = c.to_toml();
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  const Case again = schema.load_text(text, "resolved.toml");
  EXPECT_TRUE(std::isnan(again.real("strip.mean")));
  EXPECT_DOUBLE_EQ(again.real("strip.length"), 0.5);
}

TEST(Schema, ReferenceListsEveryKey) {
  const std::string text = test_schema().reference_markdown();
  for (const char* key : {"`length`", "`modes`", "`enabled`", "`model`", "`damping`", "`mass`", "`name`"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  EXPECT_NE(text.find("| `length` | real | `0.45` | real in [0.01, 10] | m | Length |"), std::string::npos) << text;
  EXPECT_THROW(test_schema().reference_markdown("strp"), core::InputError);
}

}  // namespace
}  // namespace bfsi::io
