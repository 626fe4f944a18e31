// Unit tests of the enum registries and the schema's use of them: one list per enumerated value,
// old spellings read with a warning, a schema shared (not copied) by the cases it loads.
#include <gtest/gtest.h>

#include <spdlog/sinks/ostream_sink.h>

#include <algorithm>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/enum_registry.hpp"
#include "io/schema.hpp"

namespace bfsi::io {
namespace {

enum class Scheme { explicit_serial, implicit_serial };

const EnumRegistry<Scheme>& schemes() {
  static const EnumRegistry<Scheme> registry(
      "coupling scheme",
      {{Scheme::explicit_serial, "explicit_serial", "one exchange per step"},
       {Scheme::implicit_serial, "implicit_serial", "iterate to convergence"}},
      {{"explicit-serial", Scheme::explicit_serial}, {"implicit-serial", Scheme::implicit_serial}});
  return registry;
}

/// The warnings of the "io" logger while it lives.
class CapturedWarnings {
 public:
  CapturedWarnings() : sink_(std::make_shared<spdlog::sinks::ostream_sink_mt>(text_)) {
    core::logger("io")->sinks().push_back(sink_);
  }
  ~CapturedWarnings() {
    auto& sinks = core::logger("io")->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
  }
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink_;
};

Schema coupling_schema() {
  Schema schema;
  schema.add_string("coupling.scheme", schemes().name(Scheme::implicit_serial)).choices(schemes()).doc("Scheme");
  Schema measure;
  measure.add_string("scheme", schemes().name(Scheme::explicit_serial)).choices(schemes()).doc("Per datum");
  schema.add_table_array("coupling.convergence", measure).doc("Measures");
  return schema;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EnumRegistry, ParsesAndNamesEachValue) {
  EXPECT_EQ(schemes().parse("implicit_serial"), Scheme::implicit_serial);
  EXPECT_EQ(schemes().name(Scheme::explicit_serial), "explicit_serial");
  EXPECT_EQ(schemes().choices().names(), (std::vector<std::string>{"explicit_serial", "implicit_serial"}));
  EXPECT_EQ(schemes().find("implicit-serial"), nullptr);  // find: current spellings only
}

TEST(EnumRegistry, UnknownSpellingNamesTheValueTheChoicesAndTheClosest) {
  const std::string e = error_of([] { schemes().parse("implict_serial"); });
  EXPECT_NE(e.find("coupling scheme 'implict_serial'"), std::string::npos) << e;
  EXPECT_NE(e.find("explicit_serial, implicit_serial"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'implicit_serial'"), std::string::npos) << e;
}

TEST(EnumRegistry, OldSpellingGivesTheValueWithAWarningNamingTheNewOne) {
  const CapturedWarnings warnings;
  EXPECT_EQ(schemes().parse("implicit-serial"), Scheme::implicit_serial);
  EXPECT_NE(warnings.text().find("'implicit-serial' is the old spelling of 'implicit_serial'"), std::string::npos)
      << warnings.text();
}

TEST(EnumRegistry, OldSpellingInACaseLoadsAsTheNewOneWithAWarning) {
  const CapturedWarnings warnings;
  const Schema schema = coupling_schema();
  const Case old_case = schema.load_text(
      "[coupling]\nscheme = \"explicit-serial\"\n[[coupling.convergence]]\nscheme = \"implicit-serial\"\n", "old.toml");
  const Case new_case = schema.load_text(
      "[coupling]\nscheme = \"explicit_serial\"\n[[coupling.convergence]]\nscheme = \"implicit_serial\"\n", "new.toml");
  EXPECT_EQ(old_case.string("coupling.scheme"), "explicit_serial");
  EXPECT_EQ(schemes().parse(old_case, "coupling.scheme"), Scheme::explicit_serial);
  EXPECT_EQ(schemes().parse(old_case.tables("coupling.convergence")[0], "scheme"), Scheme::implicit_serial);
  EXPECT_EQ(old_case.values(), new_case.values());
  // The resolved case writes the new spelling.
  const std::string resolved = old_case.to_toml();
  EXPECT_EQ(resolved.find("-serial"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.substr(resolved.find('\n')), new_case.to_toml().substr(new_case.to_toml().find('\n')));
  // One line per old spelling, with the file, line and key.
  const std::string text = warnings.text();
  EXPECT_NE(text.find("old.toml:2: coupling.scheme: 'explicit-serial' is the old spelling of 'explicit_serial'"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("old.toml:4: scheme: 'implicit-serial'"), std::string::npos) << text;
}

TEST(EnumRegistry, OldSpellingInAnOverrideLoadsAsTheNewOne) {
  const CapturedWarnings warnings;
  const Case c = coupling_schema().load_text("[coupling]\nscheme = \"implicit_serial\"\n", "case.toml",
                                             std::vector<std::string>{"coupling.scheme=explicit-serial"});
  EXPECT_EQ(c.string("coupling.scheme"), "explicit_serial");
  EXPECT_NE(warnings.text().find("--set coupling.scheme=explicit-serial"), std::string::npos) << warnings.text();
}

TEST(EnumRegistry, UnknownChoiceInACaseNamesFileLineKeyAndSuggestion) {
  const std::string e =
      error_of([] { coupling_schema().load_text("[coupling]\nscheme = \"implicit-seral\"\n", "c.toml"); });
  EXPECT_NE(
      e.find("c.toml:2: coupling.scheme = 'implicit-seral': not a known choice (did you mean 'implicit_serial'?)"),
      std::string::npos)
      << e;
  EXPECT_NE(e.find("allowed: one of explicit_serial, implicit_serial"), std::string::npos) << e;
}

TEST(EnumRegistry, ReferenceGivesTheDocOfEachChoice) {
  const std::string text = coupling_schema().reference_markdown();
  EXPECT_NE(text.find("| `scheme` | string | `\"implicit_serial\"` | one of explicit_serial, implicit_serial |  | "
                      "Scheme. `explicit_serial`: one exchange per step; `implicit_serial`: iterate to convergence |"),
            std::string::npos)
      << text;
}

TEST(EnumRegistry, ParseOfACaseValueOutsideTheChoicesNamesTheKey) {
  Schema schema;
  schema.add_string("coupling.scheme", "weak").doc("No choices declared");
  const Case c = schema.load_text("[coupling]\nscheme = \"weak\"\n", "w.toml");
  const std::string e = error_of([&] { schemes().parse(c, "coupling.scheme"); });
  EXPECT_NE(e.find("w.toml:2: coupling.scheme = \"weak\": not a known choice"), std::string::npos) << e;
}

TEST(SchemaSharing, LoadedCasesShareTheSchemaInsteadOfCopyingIt) {
  const Schema schema = coupling_schema();
  const Case c = schema.load_text("[coupling]\nscheme = \"explicit_serial\"\n[[coupling.convergence]]\n", "s.toml");
  EXPECT_TRUE(c.schema().shares_with(schema));
  EXPECT_TRUE(c.tables("coupling.convergence")[0].schema().shares_with(*schema.find("coupling.convergence")->element));
  // A copy shares too, until it is changed.
  Schema copy = schema;
  EXPECT_TRUE(copy.shares_with(schema));
  copy.add_bool("coupling.statistics", true);
  EXPECT_FALSE(copy.shares_with(schema));
  EXPECT_EQ(schema.find("coupling.statistics"), nullptr);
  EXPECT_NE(copy.find("coupling.statistics"), nullptr);
}

TEST(SchemaReference, EachTableArrayIsPrintedOnce) {
  Schema schema;
  schema.section("factor", "Factors");
  Schema element;
  element.add_string("name", "").required().doc("Factor name");
  schema.add_table_array("factor", element).doc("One factor");
  const std::string text = schema.reference_markdown();
  std::size_t headings = 0;
  for (auto at = text.find("## [[factor]]"); at != std::string::npos; at = text.find("## [[factor]]", at + 1))
    ++headings;
  EXPECT_EQ(headings, 1u) << text;
  EXPECT_EQ(text.find("## [factor]"), std::string::npos) << text;  // not again as a table
  EXPECT_NE(text.find("| `name` | string | `required` |"), std::string::npos) << text;
}

}  // namespace
}  // namespace bfsi::io
