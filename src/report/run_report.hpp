// The report of one run: plots of its history and a Markdown page with its responses.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bfsi::report {

/// Draws the plots of a run folder (from history.csv and strip_shapes.csv, where present) into
/// plots/ as PNG and SVG, and writes report.md with the summary's responses and the plots.
/// Returns the path of report.md.
std::filesystem::path write_run_report(const std::filesystem::path& run_folder);

/// Draws the plots of a flow run folder of `bfsi flow` (from its history.csv: residuals and force
/// coefficients against the iteration, or the time of an unsteady run) into plots/ as PNG and SVG, and
/// writes report.md with the summary's numbers and the plots. Returns the path of report.md.
std::filesystem::path write_flow_report(const std::filesystem::path& run_folder);

/// Overlays one column of several runs' history.csv against t (a study's plot): writes
/// `stem`.png and `stem`.svg. Runs without the file or the column are left out.
void write_overlay(const std::vector<std::filesystem::path>& run_folders, const std::vector<std::string>& labels,
                   const std::string& column, const std::string& title, const std::filesystem::path& stem);

}  // namespace bfsi::report
