// Micro benchmarks of the body and coupling layers: the flying body's implicit step, a strong
// coupling step of the added-mass problem, the IQN-ILS update and the surface mapping.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "body/flying_body.hpp"
#include "coupling/acceleration.hpp"
#include "coupling/added_mass.hpp"
#include "coupling/coupling_scheme.hpp"
#include "coupling/mapping.hpp"
#include "structure/strip_case.hpp"

namespace {

using namespace bfsi;

body::FlyingBody make_flyer(body::BodyMotion motion, structure::StripModelKind model) {
  structure::StripConfig strip;
  strip.model = model;
  strip.length = 0.45;
  strip.bending_stiffness = 25e9 * 0.02 * 1e-9 / 12.0;
  strip.mass_per_length = 1900.0 * 0.02 * 1e-3;
  strip.axial_stiffness = 25e9 * 0.02 * 1e-3;
  strip.shear_stiffness = 5.0 / 6.0 * 25e9 / 2.7 * 0.02 * 1e-3;
  strip.n_segments = 40;
  if (model == structure::StripModelKind::nonlinear) strip.integrator = structure::StripIntegrator::newmark;
  body::BodyState initial;
  initial.angular_velocity.z() = 2.0;
  std::vector<std::unique_ptr<structure::StripModel>> strips;
  strips.push_back(structure::make_strip_model(strip));
  return body::FlyingBody(body::RigidBody(motion, body::MassProperties{3.5, Matrix3::Identity() * 0.05}, initial),
                          {body::Clamp{Vector2(-0.4, 0.002), 3.05}}, std::move(strips));
}

void BM_FlyingBodyStep(benchmark::State& state) {
  const auto motion = state.range(0) == 0 ? body::BodyMotion::pitch : body::BodyMotion::planar;
  const auto model = state.range(1) == 0 ? structure::StripModelKind::modal : structure::StripModelKind::nonlinear;
  body::FlyingBody flyer = make_flyer(motion, model);
  for (auto _ : state) {
    flyer.solve(1e-3, body::FlyingBodyLoads{});
    flyer.accept();
  }
  state.counters["newton"] = flyer.last_iterations();
  state.SetLabel(body::to_string(motion) + (model == structure::StripModelKind::modal ? " + modal" : " + nonlinear"));
}
BENCHMARK(BM_FlyingBodyStep)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMicrosecond);

void BM_AddedMassStrongStep(benchmark::State& state) {
  coupling::AddedMassProblem problem;
  problem.n_panels = static_cast<int>(state.range(0));
  problem.mass_ratio = 10.0;
  coupling::IncompressibleFluid fluid(problem);
  coupling::PanelStructure structure(problem);
  coupling::CouplingSettings settings;
  settings.acceleration.kind = coupling::AccelerationKind::iqn_ils;
  settings.convergence = {{"acceleration", coupling::MeasureKind::relative, 1e-10}};
  settings.max_iterations = 200;
  coupling::CouplingScheme scheme(settings, fluid, structure);
  scheme.initialize();
  for (auto _ : state) benchmark::DoNotOptimize(scheme.advance(1e-3));
  state.counters["iterations"] = scheme.totals()["iterations_mean"].get<double>();
}
BENCHMARK(BM_AddedMassStrongStep)->Arg(1)->Arg(16)->Arg(128)->Unit(benchmark::kMicrosecond);

void BM_IqnIlsUpdate(benchmark::State& state) {
  // One IQN-ILS update with m columns on an interface of n values.
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const int m = static_cast<int>(state.range(1));
  coupling::AccelerationSettings settings;
  settings.reuse = 0;
  coupling::IqnIls iqn(settings);
  Vector x = Vector::Zero(n);
  for (int k = 0; k < m; ++k) {
    const Vector g = Vector::Random(n);
    x = iqn.next(x, g, k);
  }
  const Vector g = Vector::Random(n);
  for (auto _ : state) {
    coupling::IqnIls copy = iqn;
    benchmark::DoNotOptimize(copy.next(x, g, m));
  }
}
BENCHMARK(BM_IqnIlsUpdate)->Args({1000, 10})->Args({10000, 10})->Args({10000, 40})->Unit(benchmark::kMicrosecond);

void BM_MappingForces(benchmark::State& state) {
  const auto n_surface = static_cast<std::size_t>(state.range(0));
  std::vector<Vector2> stations, surface, forces;
  for (int i = 0; i <= 40; ++i) stations.emplace_back(0.45 * i / 40.0, 0.0);
  for (std::size_t k = 0; k < n_surface; ++k) {
    const double s = 0.45 * (static_cast<double>(k) + 0.5) / static_cast<double>(n_surface);
    surface.emplace_back(s, k % 2 == 0 ? 5e-4 : -5e-4);
    forces.emplace_back(0.01, std::sin(s));
  }
  const coupling::StripSurfaceMapping mapping(surface, stations);
  for (auto _ : state) benchmark::DoNotOptimize(mapping.forces(stations, forces));
}
BENCHMARK(BM_MappingForces)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
