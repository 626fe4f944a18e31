// Micro benchmarks of the strip models: one time step (solve + accept) of the linear modal strip
// (exact and generalized-alpha) and of the geometrically exact strip, and the FE mode computation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "structure/cantilever_modes.hpp"
#include "structure/strip_case.hpp"

namespace {

using namespace bfsi;

// The flap of the flap-behind-square benchmark (per metre of span).
structure::StripConfig flap(structure::StripModelKind model, int n_modes, int n_segments) {
  structure::StripConfig config;
  config.model = model;
  config.length = 0.04;
  const double h = 6e-4, E = 2.5e5;
  config.bending_stiffness = E * h * h * h / 12.0;
  config.mass_per_length = 100.0 * h;
  config.axial_stiffness = E * h;
  config.shear_stiffness = E * h * (5.0 / 6.0) / 2.7;
  config.n_modes = n_modes;
  config.n_segments = n_segments;
  config.damping_ratios = {0.01};
  return config;
}

// Steps a strip through a flapping load and a pitching root; each iteration is one solve + accept.
void run_steps(benchmark::State& state, structure::StripModel& strip, double dt) {
  const std::size_t n = strip.stations().size();
  structure::StripLoads loads{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  long step = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(++step) * dt;
    const double q = 2e-3 * std::sin(2.0 * M_PI * 3.0 * t);
    for (std::size_t j = 0; j < n; ++j) loads.normal[j] = q;
    structure::BaseMotion base;
    base.acceleration = bfsi::Vector2(0.0, 0.5 * std::sin(10.0 * t));
    base.angular_velocity = 0.3 * std::cos(5.0 * t);
    base.angular_acceleration = -1.5 * std::sin(5.0 * t);
    strip.solve(dt, loads, base);
    strip.accept();
    benchmark::DoNotOptimize(strip.root_reaction());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ModalStepExact(benchmark::State& state) {
  auto strip =
      structure::make_strip_model(flap(structure::StripModelKind::modal, static_cast<int>(state.range(0)), 40));
  run_steps(state, *strip, 1e-3);
}
BENCHMARK(BM_ModalStepExact)->Arg(1)->Arg(4)->Arg(10)->Arg(20);

void BM_ModalStepGeneralizedAlpha(benchmark::State& state) {
  auto config = flap(structure::StripModelKind::modal, static_cast<int>(state.range(0)), 40);
  config.integrator = structure::StripIntegrator::generalized_alpha;
  auto strip = structure::make_strip_model(config);
  run_steps(state, *strip, 1e-3);
}
BENCHMARK(BM_ModalStepGeneralizedAlpha)->Arg(10);

void BM_NonlinearStep(benchmark::State& state) {
  auto config = flap(structure::StripModelKind::nonlinear, 4, static_cast<int>(state.range(0)));
  config.integrator = structure::StripIntegrator::generalized_alpha;
  auto strip = structure::make_strip_model(config);
  run_steps(state, *strip, 1e-3);
}
BENCHMARK(BM_NonlinearStep)->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_FeModes(benchmark::State& state) {
  const auto config = flap(structure::StripModelKind::fe_modal, 10, static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(structure::fe_modes(config).omega);
}
BENCHMARK(BM_FeModes)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
