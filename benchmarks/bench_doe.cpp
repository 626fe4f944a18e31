// Benchmarks of the DOE library: building a 2^15 design and analysing a 4096-run, 12-factor design with the 2FI model.
#include <benchmark/benchmark.h>

#include <random>

#include "doe/analysis.hpp"
#include "doe/factorial.hpp"
#include "doe/optimizer.hpp"

namespace {

using namespace bfsi;

std::vector<doe::Factor> coded_factors(std::size_t k) {
  std::vector<doe::Factor> factors;
  for (std::size_t j = 0; j < k; ++j) factors.push_back(doe::coded_factor(doe::factor_letter(j)));
  return factors;
}

void full_factorial_2_15(benchmark::State& state) {
  for (auto _ : state) {
    doe::DesignOptions options;
    options.randomize = true;
    const doe::Design design = doe::full_factorial(coded_factors(15), options);
    benchmark::DoNotOptimize(design.coded.data());
  }
}
BENCHMARK(full_factorial_2_15)->Unit(benchmark::kMillisecond);

void full_factorial_2_15_to_csv(benchmark::State& state) {
  const doe::Design design = doe::full_factorial(coded_factors(15));
  for (auto _ : state) {
    const std::string csv = design.to_table().to_csv();
    benchmark::DoNotOptimize(csv.data());
  }
}
BENCHMARK(full_factorial_2_15_to_csv)->Unit(benchmark::kMillisecond);

// A 2^12 full factorial (4096 runs) with a response of main effects, interactions and noise.
struct Data {
  doe::Design design;
  Vector y;
};

Data make_data() {
  Data d{doe::full_factorial(coded_factors(12)), Vector()};
  std::mt19937_64 engine(1);
  std::normal_distribution<double> noise(0.0, 0.5);
  d.y.resize(d.design.coded.rows());
  for (Eigen::Index i = 0; i < d.y.size(); ++i) {
    const auto x = d.design.coded.row(i);
    d.y(i) = 10 + 3 * x(0) - 2 * x(1) + x(2) * x(3) + 0.5 * x(0) * x(11) + noise(engine);
  }
  return d;
}

void fit_2fi_4096x12(benchmark::State& state) {
  const Data d = make_data();
  std::vector<std::string> names;
  for (const auto& f : d.design.factors) names.push_back(f.name);
  const doe::Model model = doe::Model::parse("2fi", names);
  for (auto _ : state) {
    const doe::FitResult fit = doe::fit_model(model, d.design.coded, d.y, d.design.factors);
    benchmark::DoNotOptimize(fit.beta.data());
  }
}
BENCHMARK(fit_2fi_4096x12)->Unit(benchmark::kMillisecond);

// The whole analysis as `bfsi doe analyze` runs it, from a CSV table in memory (with and without
// the fit summary, which also fits the quadratic and cubic models).
void analyze_2fi_4096x12(benchmark::State& state) {
  const Data d = make_data();
  io::CsvTable design_table = d.design.to_table();
  std::vector<std::string> header = design_table.header();
  header.push_back("y");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < design_table.n_rows(); ++i) {
    std::vector<std::string> row;
    for (std::size_t c = 0; c < design_table.n_columns(); ++c) row.push_back(design_table.cell(i, c));
    row.push_back(std::to_string(d.y(static_cast<Eigen::Index>(i))));
    rows.push_back(std::move(row));
  }
  const io::CsvTable table(header, rows, "bench.csv");
  doe::AnalysisOptions options;
  options.response = "y";
  options.model = "2fi";
  options.fit_summary = state.range(0) != 0;
  for (auto _ : state) {
    const doe::Analysis a = doe::analyze(table, options);
    const std::string text = doe::to_text(a);
    benchmark::DoNotOptimize(text.data());
  }
}
BENCHMARK(analyze_2fi_4096x12)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void optimize_quadratic_5(benchmark::State& state) {
  std::vector<std::string> names;
  for (std::size_t j = 0; j < 5; ++j) names.push_back(doe::factor_letter(j));
  doe::Surrogate s;
  s.factors = coded_factors(5);
  s.model = doe::Model::parse("quadratic", names);
  s.beta = Vector::LinSpaced(static_cast<Eigen::Index>(s.model.n_terms()), -1.0, 1.0);
  for (auto _ : state) {
    doe::Objective objective;
    objective.surrogate = s;
    objective.goal = doe::Goal::maximize;
    const auto r = doe::optimize({objective}, {});
    benchmark::DoNotOptimize(r.coded.data());
  }
}
BENCHMARK(optimize_quadratic_5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
