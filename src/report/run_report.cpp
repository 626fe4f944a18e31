// The report of one run: plots of its history and a Markdown page with its responses.
#include "report/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/strings.hpp"
#include "io/files.hpp"
#include "report/plot.hpp"

namespace bfsi::report {
namespace {

struct PlotSpec {
  const char* file;
  const char* title;
  const char* ylabel;
  std::vector<std::pair<const char*, const char*>> columns;  // column, legend
};

const std::vector<PlotSpec>& history_plots() {
  static const std::vector<PlotSpec> specs = {
      {"pitch", "Pitch angle of the body", "pitch (deg)", {{"pitch_deg", ""}}},
      {"strip_forces",
       "Forces of the strip on the body (body axes)",
       "force (N)",
       {{"strip_axial", "axial (aft +)"}, {"strip_normal", "normal"}}},
      {"moments",
       "Moments about the CG",
       "moment (N m)",
       {{"body_moment", "fluid on body"}, {"strip_moment_cg", "strip (Eq. 19)"}}},
      {"strip_tip", "Strip tip deflection (root frame)", "deflection (m)", {{"strip_tip_deflection", ""}}},
      {"coefficients",
       "Body aerodynamic coefficients",
       "coefficient",
       {{"c_a", "C_A"}, {"c_n", "C_N"}, {"c_m", "C_m"}}},
      {"invariants", "Angular momentum of body + strips", "H (kg m^2/s)", {{"angular_momentum", ""}}},
  };
  return specs;
}

/// The rows of a Markdown table of the numbers in a JSON object, in its order.
std::string number_rows(const nlohmann::json& object) {
  std::string rows;
  for (const auto& [key, value] : object.items()) {
    if (value.is_number_integer()) {
      rows += fmt::format("| {} | {} |\n", key, value.get<long long>());
    } else if (value.is_number()) {
      rows += fmt::format("| {} | {} |\n", key, core::format_significant(value.get<double>(), 4));
    }
  }
  return rows;
}

}  // namespace

namespace {

/// Appends the plots drawn and the files line to `page` and writes it as report.md, atomically.
std::filesystem::path finish_report(const std::filesystem::path& run_folder, std::string page,
                                    const std::vector<std::string>& drawn, const std::string& files) {
  for (const auto& name : drawn) page += fmt::format("![{0}](plots/{0}.png)\n\n", name);
  page += files;
  const auto path = run_folder / "report.md";
  io::write_atomic(path, page);
  return path;
}

}  // namespace

std::filesystem::path write_run_report(const std::filesystem::path& run_folder) {
  const auto plots = run_folder / "plots";
  std::vector<std::string> drawn;
  const auto history_path = run_folder / "history.csv";
  if (std::filesystem::exists(history_path)) {
    const io::CsvTable history = io::CsvTable::read(history_path);
    if (history.has_column("t") && history.n_rows() > 1) {
      const auto t = history.numbers("t");
      for (const auto& spec : history_plots()) {
        Figure figure;
        figure.title(spec.title).xlabel("t (s)").ylabel(spec.ylabel);
        for (const auto& [column, legend] : spec.columns) {
          if (history.has_column(column)) figure.add_line(legend, t, history.numbers(column));
        }
        if (figure.series().empty()) continue;
        figure.save_png_svg(plots / spec.file);
        drawn.emplace_back(spec.file);
      }
    }
  }
  const auto shapes_path = run_folder / "strip_shapes.csv";
  if (std::filesystem::exists(shapes_path)) {
    const io::CsvTable shapes = io::CsvTable::read(shapes_path);
    if (shapes.n_rows() > 1) {
      const auto t = shapes.numbers("t"), x = shapes.numbers("x"), y = shapes.numbers("y");
      Figure figure;
      figure.title("Strip shapes (from the CG, inertial axes)").xlabel("x (m)").ylabel("y (m)");
      std::size_t start = 0;
      for (std::size_t i = 1; i <= t.size(); ++i) {
        if (i == t.size() || t[i] != t[start]) {
          figure.add_line("", {x.begin() + static_cast<long>(start), x.begin() + static_cast<long>(i)},
                          {y.begin() + static_cast<long>(start), y.begin() + static_cast<long>(i)});
          start = i;
        }
      }
      figure.save_png_svg(plots / "strip_shapes");
      drawn.emplace_back("strip_shapes");
    }
  }

  std::string page = fmt::format("# Run report: {}\n\n", run_folder.filename().string());
  const auto summary_path = run_folder / "summary.json";
  if (std::filesystem::exists(summary_path)) {
    const auto summary = io::read_json(summary_path);
    page += fmt::format("Case `{}`, scenario `{}`, status **{}**.\n\n", summary.value("case", "?"),
                        summary.value("scenario", "?"), summary.value("status", "?"));
    if (summary.contains("responses") && summary["responses"].is_object()) {
      page += "| response | value |\n|---|---|\n" + number_rows(summary["responses"]) + "\n";
    }
  }
  return finish_report(run_folder, page, drawn,
                       "Files: `case.resolved.toml` (re-run with `bfsi run case.resolved.toml`), `history.csv`, "
                       "`summary.json`, `log.txt`.\n");
}

std::filesystem::path write_flow_report(const std::filesystem::path& run_folder) {
  const auto plots = run_folder / "plots";
  std::vector<std::string> drawn;
  const auto history_path = run_folder / "history.csv";
  if (std::filesystem::exists(history_path)) {
    const io::CsvTable history = io::CsvTable::read(history_path);
    if (history.has_column("iteration") && history.has_column("time") && history.n_rows() > 1) {
      // An unsteady run's rows are its physical steps: against the time; a steady run's against the iteration.
      const auto time = history.numbers("time");
      const bool unsteady = time.front() != time.back();
      const auto x = unsteady ? time : history.numbers("iteration");
      const std::string xlabel = unsteady ? "t (s)" : "iteration";
      Figure residuals;
      residuals.title("Residuals").xlabel(xlabel).ylabel("log10 residual");
      for (const char* column : {"res_rho", "res_mx", "res_my", "res_mz", "res_e"}) {
        if (!history.has_column(column)) continue;
        auto values = history.numbers(column);
        if (std::all_of(values.begin(), values.end(), [](double v) { return v == 0.0; })) continue;  // 2D: res_mz
        for (double& v : values) v = std::log10(std::max(v, 1e-300));
        residuals.add_line(column, x, values);
      }
      if (!residuals.series().empty()) {
        residuals.save_png_svg(plots / "residuals");
        drawn.emplace_back("residuals");
      }
      Figure coefficients;
      coefficients.title("Force and moment coefficients").xlabel(xlabel).ylabel("coefficient");
      for (const auto& [column, legend] : {std::pair{"cl", "C_L"}, std::pair{"cd", "C_D"}, std::pair{"cm", "C_m"}}) {
        if (history.has_column(column)) coefficients.add_line(legend, x, history.numbers(column));
      }
      if (!coefficients.series().empty()) {
        coefficients.save_png_svg(plots / "coefficients");
        drawn.emplace_back("coefficients");
      }
    }
  }
  std::string page = fmt::format("# Flow report: {}\n\n", run_folder.filename().string());
  const auto summary_path = run_folder / "summary.json";
  if (std::filesystem::exists(summary_path)) {
    const auto summary = io::read_json(summary_path);
    page += fmt::format("Finite-volume flow run, status **{}**.\n\n", summary.value("status", "?"));
    page += "| quantity | value |\n|---|---|\n" + number_rows(summary) + "\n";
  }
  return finish_report(run_folder, page, drawn,
                       "Files: `case.resolved.toml`, `history.csv`, `summary.json`, `log.txt`; the flow fields in "
                       "`fields/flow.pvd` (ParaView).\n");
}

void write_overlay(const std::vector<std::filesystem::path>& run_folders, const std::vector<std::string>& labels,
                   const std::string& column, const std::string& title, const std::filesystem::path& stem) {
  Figure figure;
  figure.title(title).xlabel("t (s)").ylabel(column);
  for (std::size_t i = 0; i < run_folders.size(); ++i) {
    const auto path = run_folders[i] / "history.csv";
    if (!std::filesystem::exists(path)) continue;
    const io::CsvTable history = io::CsvTable::read(path);
    if (!history.has_column(column) || !history.has_column("t")) continue;
    figure.add_line(i < labels.size() ? labels[i] : run_folders[i].filename().string(), history.numbers("t"),
                    history.numbers(column));
  }
  if (!figure.series().empty()) figure.save_png_svg(stem);
}

}  // namespace bfsi::report
