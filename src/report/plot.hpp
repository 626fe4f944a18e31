// Line, scatter and bar charts written as PNG or SVG through PLplot (cairo and svg drivers).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bfsi::report {

enum class SeriesStyle { line, points, line_points, dashed };

struct Series {
  std::string label;  ///< legend entry; empty for none
  std::vector<double> x;
  std::vector<double> y;
  SeriesStyle style = SeriesStyle::line;
};

/// A 2D chart of x-y series with axes, title and legend.
class Figure {
 public:
  Figure& title(std::string text);
  Figure& xlabel(std::string text);
  Figure& ylabel(std::string text);
  Figure& add(Series series);
  Figure& add_line(std::string label, std::vector<double> x, std::vector<double> y);
  Figure& add_points(std::string label, std::vector<double> x, std::vector<double> y);
  /// A horizontal reference line across the plot.
  Figure& add_hline(double y, std::string label = "");
  /// A vertical reference line across the plot.
  Figure& add_vline(double x, std::string label = "");
  /// A text label with its left end at (x, y) in data coordinates (point labels on a half-normal plot).
  Figure& add_label(double x, double y, std::string text);
  /// Fixes the axis limits (otherwise taken from the data with a margin).
  Figure& xlim(double lo, double hi);
  Figure& ylim(double lo, double hi);
  Figure& size(int width_px, int height_px);

  /// Writes the figure; the extension (.png or .svg) picks the format. Throws core::RuntimeError.
  void save(const std::filesystem::path& path) const;
  /// Writes `stem`.png and `stem`.svg.
  void save_png_svg(const std::filesystem::path& stem) const;

  const std::vector<Series>& series() const { return series_; }

 private:
  std::string title_, xlabel_, ylabel_;
  std::vector<Series> series_;
  std::vector<std::pair<double, std::string>> hlines_, vlines_;
  struct Label {
    double x, y;
    std::string text;
  };
  std::vector<Label> labels_;
  bool fixed_x_ = false, fixed_y_ = false;
  double xlo_ = 0, xhi_ = 1, ylo_ = 0, yhi_ = 1;
  int width_ = 900, height_ = 600;
};

/// A horizontal bar chart (a Pareto chart when sorted), with optional vertical reference lines.
class BarChart {
 public:
  BarChart& title(std::string text);
  BarChart& xlabel(std::string text);
  BarChart& add_bar(std::string label, double value);
  BarChart& add_reference(double value, std::string label);
  BarChart& size(int width_px, int height_px);
  void save(const std::filesystem::path& path) const;
  void save_png_svg(const std::filesystem::path& stem) const;

 private:
  std::string title_, xlabel_;
  std::vector<std::pair<std::string, double>> bars_;
  std::vector<std::pair<double, std::string>> references_;
  int width_ = 900, height_ = 600;
};

}  // namespace bfsi::report
