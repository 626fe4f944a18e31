// bfsi check CASE: validates a case file against the schema and reports what it sets.
#include <fmt/format.h>

#include <cstdio>

#include "cli/commands.hpp"
#include "cli/schemas.hpp"

namespace bfsi::cli {

void add_check_command(CLI::App& app, Globals& globals, Action& action) {
  auto* command = app.add_subcommand("check", "Validate a case file: keys, types, ranges; print what it sets");
  auto file = std::make_shared<std::string>();
  command->add_option("CASE", *file, "Case file (TOML)")->required();
  command->add_option("--set", globals.overrides, "Override a key: --set strip.length=0.5 (repeatable)");
  command->callback([&globals, &action, file] {
    action = [&globals, file] {
      const io::Case resolved = load_any_case(*file, globals.overrides);
      std::size_t set = 0;
      for (const auto& key : resolved.schema().keys()) set += resolved.is_set(key.path) ? 1 : 0;
      std::printf("ok: %s (%s; %zu keys set, %zu from defaults)\n", file->c_str(), resolved_kind(resolved).c_str(), set,
                  resolved.schema().keys().size() - set);
      return 0;
    };
  });
}

}  // namespace bfsi::cli
