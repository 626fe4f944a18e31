// bfsi modes CASE: the strip's natural frequencies (printed, and against the closed form for a
// uniform strip) and its mode shapes (mode_shapes.csv, plots/mode_shapes.png|svg) in the run folder.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "cli/commands.hpp"
#include "cli/file_kind.hpp"
#include "cli/schemas.hpp"
#include "core/log.hpp"
#include "io/files.hpp"
#include "io/run_folder.hpp"
#include "report/plot.hpp"
#include "structure/cantilever_modes.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::cli {

namespace {

int run_modes(const std::string& file, const std::vector<std::string>& overrides, const std::string& out) {
  require_case_sections(file, overrides, {"strip"}, "bfsi modes");
  const io::Case config = load_any_case(file, overrides);
  const structure::StripConfig strip = structure::strip_config_from_case(config);
  const auto root = io::default_run_folder(file, out);
  io::check_run_folder(root);
  const structure::ModeSet modes = structure::compute_modes(strip);
  const io::RunFolder folder(root, config);
  auto log = core::logger("strip");
  log->info("{}: {} modes of the strip ({}, model {}) -> {}", file, modes.n_modes(), modes.source,
            structure::to_string(strip.model), folder.root().string());
  if (strip.model == structure::StripModelKind::nonlinear) {
    log->info("model = nonlinear: these are the small-amplitude (Hermite FE) modes of the undeformed strip");
  }

  std::printf("strip: L = %g m, EI = %g N m^2, rhoA = %g kg/m, mass %g kg; %s\n", strip.length, strip.bending_stiffness,
              strip.mass_per_length, modes.mass, modes.source.c_str());
  std::printf("%4s  %14s  %14s  %16s  %12s\n", "mode", "f (Hz)", "omega (rad/s)", "uniform f (Hz)", "difference");
  io::CsvWriter table(folder.file("frequencies.csv"),
                      {"mode", "frequency_hz", "omega_rad_s", "uniform_closed_form_hz", "relative_difference"});
  nlohmann::json frequencies = nlohmann::json::array();
  for (int i = 0; i < modes.n_modes(); ++i) {
    const double omega = modes.omega[i];
    const double uniform =
        structure::cantilever_omega(i + 1, strip.length, strip.bending_stiffness, strip.mass_per_length);
    const double difference = omega / uniform - 1.0;
    std::printf("%4d  %14.6g  %14.6g  %16.6g  %+12.3e\n", i + 1, omega / (2.0 * std::numbers::pi), omega,
                uniform / (2.0 * std::numbers::pi), difference);
    table.row({static_cast<double>(i + 1), omega / (2.0 * std::numbers::pi), omega, uniform / (2.0 * std::numbers::pi),
               difference});
    frequencies.push_back(omega / (2.0 * std::numbers::pi));
  }
  if (!strip.uniform()) std::printf("(the uniform closed form uses the root section; the strip is tapered)\n");

  // Shapes on 201 points: unit modal mass (1/sqrt(kg)) in the CSV, tip value 1 in the plot.
  std::vector<std::string> columns = {"s"};
  for (int i = 0; i < modes.n_modes(); ++i) columns.push_back(fmt::format("mode_{}", i + 1));
  io::CsvWriter shapes(folder.file("mode_shapes.csv"), columns);
  const int n_points = 201;
  std::vector<double> s(n_points);
  std::vector<std::vector<double>> normalised(static_cast<std::size_t>(modes.n_modes()), std::vector<double>(n_points));
  for (int k = 0; k < n_points; ++k) {
    s[static_cast<std::size_t>(k)] = strip.length * k / (n_points - 1);
    const Vector values = modes.evaluate(s[static_cast<std::size_t>(k)]);
    std::vector<double> row = {s[static_cast<std::size_t>(k)]};
    for (int i = 0; i < modes.n_modes(); ++i) {
      row.push_back(values[i]);
      normalised[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = values[i] / modes.tip_shape[i];
    }
    shapes.row(row);
  }
  report::Figure figure;
  figure.title(fmt::format("Strip mode shapes ({})", modes.source)).xlabel("s (m)").ylabel("W(s) / W(L)");
  for (int i = 0; i < modes.n_modes(); ++i) {
    figure.add_line(fmt::format("mode {}: {:.4g} Hz", i + 1, modes.omega[i] / (2.0 * std::numbers::pi)), s,
                    normalised[static_cast<std::size_t>(i)]);
  }
  figure.add_hline(0.0);
  figure.ylim(-1.2, 2.0);  // room for the legend above the shapes
  figure.save_png_svg(folder.plots() / "mode_shapes");

  nlohmann::json summary;
  summary["strip_model"] = structure::to_string(strip.model);
  summary["modes_source"] = modes.source;
  summary["frequencies_hz"] = frequencies;
  summary["mass_kg"] = modes.mass;
  io::write_json(folder.file("summary.json"), summary);
  log->info("wrote frequencies.csv, mode_shapes.csv, plots/mode_shapes.png|svg");
  return 0;
}

}  // namespace

void add_modes_command(CLI::App& app, Globals& globals, Action& action) {
  add_case_command(app, globals, action, "modes",
                   "Print the strip's natural frequencies; write its mode shapes (CSV, plot)",
                   "Case file (TOML) with a [strip] section", "strip.modes=6", &run_modes);
}

}  // namespace bfsi::cli
