// Benchmarks of the quasi-steady BFSI pipeline: one capsule run (2 s of physical time, with and
// without strip) and one fluid evaluation of the quasi-steady model.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numbers>

#include "fluid/quasi_steady/quasi_steady.hpp"
#include "io/run_folder.hpp"
#include "sim/case_schema.hpp"
#include "sim/scenario.hpp"

namespace {

using namespace bfsi;

void run_case(benchmark::State& state, const char* name) {
  const std::string file = std::string(BFSI_SOURCE_DIR) + "/cases/capsule/" + name;
  const io::Case config = sim::case_schema().load_file(file, {});
  const auto folder_path = std::filesystem::temp_directory_path() / "bfsi_bench_capsule";
  for (auto _ : state) {
    const io::RunFolder folder(folder_path, config);
    benchmark::DoNotOptimize(sim::find_scenario("capsule").run(config, folder));
  }
  state.counters["physical_s"] = config.real("simulation.end_time");
}

void BM_CapsuleWithStrip2s(benchmark::State& state) {
  run_case(state, "with_strip.toml");
}
void BM_CapsuleBodyAlone2s(benchmark::State& state) {
  run_case(state, "body_alone.toml");
}

void BM_QuasiSteadyStripLoads(benchmark::State& state) {
  const io::Case config = sim::case_schema().load_text("[case]\nname = \"b\"\n", "bench");
  const fluid::quasi_steady::QuasiSteady model(fluid::quasi_steady::config_from_case(config, 0.1));
  fluid::StripState strip;
  strip.width = 0.02;
  const auto n = static_cast<int>(state.range(0));
  for (int i = 0; i <= n; ++i) {
    const double s = 0.45 * i / n;
    strip.stations.push_back(s);
    strip.positions.emplace_back(-s, 0.01 * s * s);
    strip.velocities.emplace_back(0.0, 0.5 * s);
  }
  for (auto _ : state) benchmark::DoNotOptimize(model.strip_loads(strip));
  state.SetItemsProcessed(state.iterations() * (n + 1));
}

}  // namespace

BENCHMARK(BM_CapsuleWithStrip2s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CapsuleBodyAlone2s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QuasiSteadyStripLoads)->Arg(40)->Arg(400);
BENCHMARK_MAIN();
