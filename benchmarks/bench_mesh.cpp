// Mesh motion cost: one RBF deformation (Wendland C2, full control-point set and greedy sets) of the
// flap-behind-square mesh of about 20k cells with the flap bent to a tip deflection of L/4, the greedy
// fit alone, the motion quality check, rigid motion, Mesh::set_nodes for comparison, and the
// conservative remap onto a second mesh of the same region (overlaps, then one transfer of 4 variables),
// and a re-meshing inside the same boundary with and without the second-order transfer.
//   build/release/benchmarks/bench_mesh --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "../tests/mesh/cantilever.hpp"
#include "mesh/motion_quality.hpp"
#include "mesh/plate_meshes.hpp"
#include "mesh/rbf_deformation.hpp"
#include "mesh/remap.hpp"
#include "mesh/remesh.hpp"

using namespace bfsi;
using namespace bfsi::mesh;

namespace {

const SquareFlapSpec& flap_spec() {
  static const SquareFlapSpec spec = [] {
    SquareFlapSpec s;
    s.mesh.size = 0.003;
    s.mesh.plate_size = 0.00025;
    s.mesh.body_size = 0.0004;
    s.mesh.growth = 0.08;
    return s;
  }();
  return spec;
}

const Mesh& flap_mesh() {
  static const Mesh mesh(generate_square_flap(flap_spec()));
  return mesh;
}

/// Greedy tolerance from the benchmark argument: 0 -> full set, k -> 10^-k.
double tolerance_of(std::int64_t arg) {
  return arg == 0 ? 0.0 : std::pow(10.0, -double(arg));
}

std::vector<Vector3> flap_displacements(const RbfMeshMotion& morph) {
  const SquareFlapSpec& s = flap_spec();
  const mesh::testing::Cantilever beam(s.square_x + s.side, s.centre_y, s.flap_length, s.flap_length / 4);
  return beam.displacements(flap_mesh().nodes(), morph.moving_nodes());
}

void BM_RbfDeform(benchmark::State& state) {
  const Mesh& m = flap_mesh();
  const RbfMeshMotion morph(
      m, {"flap"}, {.support_radius = 2 * flap_spec().flap_length, .greedy_tolerance = tolerance_of(state.range(0))});
  const std::vector<Vector3> d = flap_displacements(morph);
  RbfFitReport report;
  for (auto _ : state) {
    std::vector<Vector3> moved = morph.deform(d, &report);
    benchmark::DoNotOptimize(moved.data());
  }
  state.counters["cells"] = m.n_cells();
  state.counters["nodes"] = m.n_nodes();
  state.counters["control"] = report.n_control_points;
  state.counters["centres"] = report.n_centres;
  state.counters["rel_error"] = report.max_error / report.max_displacement;
  state.counters["min_sj"] = assess_motion(m, morph.deform(d)).min_scaled_jacobian;
}

void BM_RbfFitOnly(benchmark::State& state) {
  const Mesh& m = flap_mesh();
  const RbfOptions options{.support_radius = 2 * flap_spec().flap_length,
                           .greedy_tolerance = tolerance_of(state.range(0))};
  const RbfMeshMotion morph(m, {"flap"}, options);
  const std::vector<Vector3> d = flap_displacements(morph);
  std::vector<Vector3> points, values;
  for (std::size_t k = 0; k < d.size(); ++k) {
    points.push_back(m.nodes()[std::size_t(morph.moving_nodes()[k])]);
    values.push_back(d[k]);
  }
  for (Index v : morph.fixed_nodes()) {
    points.push_back(m.nodes()[std::size_t(v)]);
    values.push_back(Vector3::Zero());
  }
  RbfFitReport report;
  for (auto _ : state) {
    RbfInterpolant s = fit_rbf(2, points, values, options, &report);
    benchmark::DoNotOptimize(&s);
  }
  state.counters["centres"] = report.n_centres;
  state.counters["passes"] = report.iterations;
}

void BM_MotionQuality(benchmark::State& state) {
  const Mesh& m = flap_mesh();
  for (auto _ : state) {
    MotionQuality q = assess_motion(m, m.nodes());
    benchmark::DoNotOptimize(&q);
  }
  state.counters["cells"] = m.n_cells();
}

void BM_RigidMotion(benchmark::State& state) {
  const Mesh& m = flap_mesh();
  const RigidMotion motion = RigidMotion::planar(Vector3(0.05, 0.06, 0), 0.1);
  for (auto _ : state) {
    std::vector<Vector3> moved = move_rigidly(m.nodes(), motion);
    benchmark::DoNotOptimize(moved.data());
  }
}

void BM_SetNodes(benchmark::State& state) {
  Mesh m = flap_mesh();
  const std::vector<Vector3> nodes = m.nodes();
  for (auto _ : state) m.set_nodes(nodes);
  state.counters["cells"] = m.n_cells();
}

void BM_Remap(benchmark::State& state) {
  const Mesh& source = flap_mesh();
  SquareFlapSpec spec = flap_spec();
  spec.mesh.size = 0.004;
  spec.mesh.plate_size = 0.0003;
  spec.mesh.quadrilaterals = true;
  static const Mesh target(generate_square_flap(spec));
  const std::vector<double> values(4 * std::size_t(source.n_cells()), 1.0);
  CellOverlap overlap;
  for (auto _ : state) {
    overlap = intersect_meshes(source, target);
    std::vector<double> out = remap_conservative(source, target, overlap, values, 4);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["source"] = source.n_cells();
  state.counters["target"] = target.n_cells();
  state.counters["overlaps"] = double(overlap.source.size());
}

/// One re-meshing of the flap mesh inside its boundary (Gmsh, sizes from the mesh), then the second-order
/// conservative transfer of 5 variables onto it (limited gradients, overlaps, remap).
void BM_Remesh(benchmark::State& state) {
  const Mesh& source = flap_mesh();
  const std::vector<double> values(5 * std::size_t(source.n_cells()), 1.0);
  Index cells = 0;
  for (auto _ : state) {
    const Mesh target(remesh(source));
    const CellOverlap overlap = intersect_meshes(source, target);
    const std::vector<Vector3> g = limited_gradients(source, values, 5);
    std::vector<double> out = remap_conservative(source, target, overlap, values, 5, g);
    benchmark::DoNotOptimize(out.data());
    cells = target.n_cells();
  }
  state.counters["source"] = source.n_cells();
  state.counters["target"] = cells;
}

void BM_RemeshOnly(benchmark::State& state) {
  const Mesh& source = flap_mesh();
  for (auto _ : state) {
    MeshData data = remesh(source);
    benchmark::DoNotOptimize(data.nodes.data());
  }
  state.counters["source"] = source.n_cells();
}

}  // namespace

BENCHMARK(BM_RbfDeform)->Arg(0)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RbfFitOnly)->Arg(0)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotionQuality)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RigidMotion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetNodes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Remap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Remesh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RemeshOnly)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
