// Benchmarks of the case-file reader: a shipped case loaded with the simulation-case schema, with
// and without a full copy of the schema (what every load cost before the schema was shared), and
// a case with an unknown key (the "did you mean" over every key).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "io/schema.hpp"
#include "sim/case_schema.hpp"

namespace {

using namespace bfsi;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string& with_strip() {
  static const std::string text = read_text(std::string(BFSI_SOURCE_DIR) + "/cases/capsule/with_strip.toml");
  return text;
}

void load_case(benchmark::State& state) {
  const io::Schema& schema = sim::case_schema();
  for (auto _ : state) {
    const io::Case c = schema.load_text(with_strip(), "with_strip.toml");
    benchmark::DoNotOptimize(&c);
  }
}
BENCHMARK(load_case)->Unit(benchmark::kMicrosecond);

// The same load after a full copy of the schema's declarations (a copy that is then changed: its
// declarations are unshared), as Schema::load_text made on every load before they were shared.
void load_case_after_a_schema_copy(benchmark::State& state) {
  const io::Schema& schema = sim::case_schema();
  for (auto _ : state) {
    io::Schema copy = schema;
    copy.section("case", "What the case is: its name and a description for reports.");  // unshares: a full copy
    const io::Case c = copy.load_text(with_strip(), "with_strip.toml");
    benchmark::DoNotOptimize(&c);
  }
}
BENCHMARK(load_case_after_a_schema_copy)->Unit(benchmark::kMicrosecond);

void unknown_key(benchmark::State& state) {
  const io::Schema& schema = sim::case_schema();
  const std::string text = "[simulation]\ntime_stp = 1e-3\n";
  for (auto _ : state) {
    try {
      schema.load_text(text, "typo.toml");
    } catch (const core::InputError& e) {
      benchmark::DoNotOptimize(e.what());
    }
  }
}
BENCHMARK(unknown_key)->Unit(benchmark::kMicrosecond);

void long_unknown_key(benchmark::State& state) {
  const io::Schema& schema = sim::case_schema();
  const std::string text = "[simulation]\n" + std::string(4000, 'x') + " = 1\n";
  for (auto _ : state) {
    try {
      schema.load_text(text, "long.toml");
    } catch (const core::InputError& e) {
      benchmark::DoNotOptimize(e.what());
    }
  }
}
BENCHMARK(long_unknown_key)->Unit(benchmark::kMicrosecond);

// What fuzz/fuzz_case.cpp does with one input, over its seed corpus: load (with the overrides after
// a line "--set"), write the resolved case, load that again. One iteration is one input. Argument 1:
// each load after a full copy of the schema, as before the schema was shared.
void fuzz_case_corpus(benchmark::State& state) {
  const bool copy_schema = state.range(0) == 1;
  std::vector<std::pair<std::string, std::vector<std::string>>> inputs;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(BFSI_SOURCE_DIR) + "/fuzz/corpus/fuzz_case")) {
    std::string text = read_text(entry.path().string());
    std::vector<std::string> overrides;
    if (const auto marker = text.find("\n--set\n"); marker != std::string::npos) {
      std::istringstream lines(text.substr(marker + 7));
      for (std::string line; std::getline(lines, line);) overrides.push_back(line);
      text.resize(marker + 1);
    }
    inputs.emplace_back(std::move(text), std::move(overrides));
  }
  std::size_t next = 0;
  for (auto _ : state) {
    const auto& [text, overrides] = inputs[next++ % inputs.size()];
    const auto schema = [&] {
      io::Schema copy = sim::case_schema();
      if (copy_schema) copy.section("case", "What the case is: its name and a description for reports.");
      return copy;
    };
    try {
      const io::Case loaded = schema().load_text(text, "fuzz.toml", overrides);
      const io::Case again = schema().load_text(loaded.to_toml(), "resolved.toml");
      benchmark::DoNotOptimize(&again);
    } catch (const core::InputError& e) {
      benchmark::DoNotOptimize(e.what());
    }
  }
}
BENCHMARK(fuzz_case_corpus)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
