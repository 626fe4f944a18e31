// Line, scatter and bar charts written as PNG or SVG through PLplot (cairo and svg drivers).
#include "report/plot.hpp"

#include <plplot/plstream.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "core/error.hpp"

namespace bfsi::report {
namespace {

// PLplot keeps global state per stream creation; serialise figure output across threads.
std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

// Colour map 0: white background, black axes, then a colour-blind-safe palette (Okabe-Ito).
void set_palette(plstream& pls) {
  PLINT r[] = {255, 0, 0, 230, 86, 213, 0, 204, 240, 120};
  PLINT g[] = {255, 0, 114, 159, 180, 94, 158, 121, 228, 120};
  PLINT b[] = {255, 0, 178, 0, 233, 0, 115, 167, 66, 120};
  pls.scmap0(r, g, b, 10);
}

constexpr int kFirstSeriesColour = 2;
constexpr int kSeriesColours = 7;

std::unique_ptr<plstream> open(const std::filesystem::path& path, int width, int height) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const std::string ext = path.extension().string();
  const char* device = ext == ".png" ? "pngcairo" : ext == ".svg" ? "svg" : nullptr;
  if (device == nullptr) throw core::RuntimeError(fmt::format("{}: plots are written as .png or .svg", path.string()));
  auto pls = std::make_unique<plstream>();
  pls->sdev(device);
  pls->sfnam(path.string().c_str());
  pls->spage(0, 0, width, height, 0, 0);
  set_palette(*pls);
  pls->setopt("quiet", "");
  pls->init();
  pls->schr(0, 0.95);
  pls->font(1);
  return pls;
}

std::pair<double, double> padded(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (hi - lo < 1e-300 * std::max(1.0, std::abs(hi))) {
    const double half = std::abs(hi) > 0 ? 0.1 * std::abs(hi) : 1.0;
    return {lo - half, hi + half};
  }
  const double margin = 0.05 * (hi - lo);
  return {lo - margin, hi + margin};
}

}  // namespace

Figure& Figure::title(std::string text) {
  title_ = std::move(text);
  return *this;
}
Figure& Figure::xlabel(std::string text) {
  xlabel_ = std::move(text);
  return *this;
}
Figure& Figure::ylabel(std::string text) {
  ylabel_ = std::move(text);
  return *this;
}
Figure& Figure::add(Series series) {
  if (series.x.size() != series.y.size()) throw core::LogicError("plot: series x and y differ in length");
  series_.push_back(std::move(series));
  return *this;
}
Figure& Figure::add_line(std::string label, std::vector<double> x, std::vector<double> y) {
  return add({std::move(label), std::move(x), std::move(y), SeriesStyle::line});
}
Figure& Figure::add_points(std::string label, std::vector<double> x, std::vector<double> y) {
  return add({std::move(label), std::move(x), std::move(y), SeriesStyle::points});
}
Figure& Figure::add_hline(double y, std::string label) {
  hlines_.emplace_back(y, std::move(label));
  return *this;
}
Figure& Figure::add_vline(double x, std::string label) {
  vlines_.emplace_back(x, std::move(label));
  return *this;
}
Figure& Figure::add_label(double x, double y, std::string text) {
  labels_.push_back({x, y, std::move(text)});
  return *this;
}
Figure& Figure::xlim(double lo, double hi) {
  fixed_x_ = true;
  xlo_ = lo;
  xhi_ = hi;
  return *this;
}
Figure& Figure::ylim(double lo, double hi) {
  fixed_y_ = true;
  ylo_ = lo;
  yhi_ = hi;
  return *this;
}
Figure& Figure::size(int width_px, int height_px) {
  width_ = width_px;
  height_ = height_px;
  return *this;
}

void Figure::save(const std::filesystem::path& path) const {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& s : series_) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  }
  for (const auto& [y, label] : hlines_) {
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  for (const auto& [x, label] : vlines_) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
  }
  auto [x0, x1] = fixed_x_ ? std::pair{xlo_, xhi_} : padded(xmin, xmax);
  auto [y0, y1] = fixed_y_ ? std::pair{ylo_, yhi_} : padded(ymin, ymax);

  std::lock_guard lock(plplot_mutex());
  auto pls = open(path, width_, height_);
  pls->col0(1);
  pls->adv(0);
  pls->vpor(0.1, 0.95, 0.12, 0.9);
  pls->wind(x0, x1, y0, y1);
  pls->width(1.0);
  pls->box("bcnstg", 0, 0, "bcnstvg", 0, 0);
  pls->lab(xlabel_.c_str(), ylabel_.c_str(), title_.c_str());

  std::vector<PLINT> opt, text_colours, line_colours, line_styles, symbol_colours, symbol_numbers;
  std::vector<PLFLT> line_widths, symbol_scales;
  std::vector<std::string> texts;
  std::vector<const char*> symbols;
  const char* kSymbol = "#(840)";

  int index = 0;
  for (const auto& s : series_) {
    const int colour = kFirstSeriesColour + index % kSeriesColours;
    const bool draw_line = s.style != SeriesStyle::points;
    const bool draw_points = s.style == SeriesStyle::points || s.style == SeriesStyle::line_points;
    pls->col0(colour);
    pls->width(2.0);
    pls->lsty(s.style == SeriesStyle::dashed ? 2 : 1);
    std::vector<PLFLT> x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end());
    if (draw_line && x.size() > 1) pls->line(static_cast<PLINT>(x.size()), x.data(), y.data());
    if (draw_points && !x.empty()) pls->string(static_cast<PLINT>(x.size()), x.data(), y.data(), kSymbol);
    pls->lsty(1);
    if (!s.label.empty()) {
      opt.push_back((draw_line ? PL_LEGEND_LINE : 0) | (draw_points ? PL_LEGEND_SYMBOL : 0));
      text_colours.push_back(1);
      line_colours.push_back(colour);
      line_styles.push_back(s.style == SeriesStyle::dashed ? 2 : 1);
      line_widths.push_back(2.0);
      symbol_colours.push_back(colour);
      symbol_scales.push_back(1.0);
      symbol_numbers.push_back(1);
      texts.push_back(s.label);
    }
    ++index;
  }
  pls->width(1.5);
  for (const auto& [y, label] : hlines_) {
    pls->col0(9);
    pls->lsty(2);
    PLFLT xs[] = {x0, x1}, ys[] = {y, y};
    pls->line(2, xs, ys);
    pls->lsty(1);
    if (!label.empty()) pls->ptex(x1 - 0.01 * (x1 - x0), y + 0.01 * (y1 - y0), 1, 0, 1.0, label.c_str());
  }
  for (const auto& [x, label] : vlines_) {
    pls->col0(9);
    pls->lsty(2);
    PLFLT xs[] = {x, x}, ys[] = {y0, y1};
    pls->line(2, xs, ys);
    pls->lsty(1);
    if (!label.empty()) pls->ptex(x + 0.01 * (x1 - x0), y1 - 0.04 * (y1 - y0), 1, 0, 0.0, label.c_str());
  }
  pls->col0(1);
  for (const auto& label : labels_) {
    if (!std::isfinite(label.x) || !std::isfinite(label.y)) continue;
    pls->ptex(label.x + 0.012 * (x1 - x0), label.y, 1, 0, 0.0, label.text.c_str());
  }
  if (!texts.empty()) {
    for (std::size_t i = 0; i < texts.size(); ++i) symbols.push_back(kSymbol);
    std::vector<const char*> text_pointers;
    for (const auto& t : texts) text_pointers.push_back(t.c_str());
    PLFLT legend_width = 0, legend_height = 0;
    const auto n = static_cast<PLINT>(texts.size());
    std::vector<PLINT> box_colours(texts.size(), 0), box_patterns(texts.size(), 0);
    std::vector<PLFLT> box_scales(texts.size(), 0.0), box_widths(texts.size(), 0.0);
    pls->legend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE, 0.02, 0.02, 0.1, 0, 1, 1, 0, 0, n, opt.data(),
                1.0, 1.0, 2.0, 1.0, text_colours.data(), text_pointers.data(), box_colours.data(), box_patterns.data(),
                box_scales.data(), box_widths.data(), line_colours.data(), line_styles.data(), line_widths.data(),
                symbol_colours.data(), symbol_scales.data(), symbol_numbers.data(), symbols.data());
  }
}

void Figure::save_png_svg(const std::filesystem::path& stem) const {
  save(stem.string() + ".png");
  save(stem.string() + ".svg");
}

BarChart& BarChart::title(std::string text) {
  title_ = std::move(text);
  return *this;
}
BarChart& BarChart::xlabel(std::string text) {
  xlabel_ = std::move(text);
  return *this;
}
BarChart& BarChart::add_bar(std::string label, double value) {
  bars_.emplace_back(std::move(label), value);
  return *this;
}
BarChart& BarChart::add_reference(double value, std::string label) {
  references_.emplace_back(value, std::move(label));
  return *this;
}
BarChart& BarChart::size(int width_px, int height_px) {
  width_ = width_px;
  height_ = height_px;
  return *this;
}

void BarChart::save(const std::filesystem::path& path) const {
  double lo = 0.0, hi = 0.0;
  for (const auto& [label, value] : bars_) {
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
  for (const auto& [value, label] : references_) {
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
  if (hi - lo <= 0) hi = lo + 1.0;
  const double span = hi - lo;
  const double x0 = lo < 0 ? lo - 0.05 * span : 0.0, x1 = hi + 0.08 * span;
  const double n = static_cast<double>(std::max<std::size_t>(bars_.size(), 1));

  std::lock_guard lock(plplot_mutex());
  auto pls = open(path, width_, height_);
  pls->col0(1);
  pls->adv(0);
  pls->vpor(0.18, 0.95, 0.12, 0.9);
  pls->wind(x0, x1, 0.0, n);
  pls->box("bcnstg", 0, 0, "bc", 0, 0);
  pls->lab(xlabel_.c_str(), "", title_.c_str());
  // Bars from the top down, in the order given.
  for (std::size_t i = 0; i < bars_.size(); ++i) {
    const double top = n - static_cast<double>(i) - 0.15, bottom = n - static_cast<double>(i) - 0.85;
    const double value = bars_[i].second;
    PLFLT xs[] = {0.0, value, value, 0.0}, ys[] = {bottom, bottom, top, top};
    pls->col0(kFirstSeriesColour);
    pls->fill(4, xs, ys);
    pls->col0(1);
    PLFLT xo[] = {0.0, value, value, 0.0, 0.0}, yo[] = {bottom, bottom, top, top, bottom};
    pls->line(5, xo, yo);
    pls->mtex("lv", 0.5, 1.0 - (static_cast<double>(i) + 0.5) / n, 1.0, bars_[i].first.c_str());
  }
  for (const auto& [value, label] : references_) {
    pls->col0(3);
    pls->width(2.0);
    pls->lsty(2);
    PLFLT xs[] = {value, value}, ys[] = {0.0, n};
    pls->line(2, xs, ys);
    pls->lsty(1);
    pls->width(1.0);
    if (!label.empty()) pls->ptex(value + 0.01 * span, n - 0.3, 1, 0, 0.0, label.c_str());
  }
}

void BarChart::save_png_svg(const std::filesystem::path& stem) const {
  save(stem.string() + ".png");
  save(stem.string() + ".svg");
}

}  // namespace bfsi::report
