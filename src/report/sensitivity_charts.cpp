// Charts of sensitivity and uncertainty studies: Sobol' indices as bars with their intervals, the Morris
// mu*-sigma plane, and the histogram and empirical CDF of a propagated response with its limit.
#include "report/sensitivity_charts.hpp"

#include <fmt/format.h>

#include "core/strings.hpp"

#include <algorithm>
#include <cmath>

namespace bfsi::report {
namespace {

constexpr std::size_t kColours = 7;  // Figure cycles through 7 series colours

// Bars as one outline path along the axis: up, across and down at each bar (the baseline joins them).
Series bar_outline(std::string label, const std::vector<double>& centres, const std::vector<double>& heights,
                   double half_width, double base = 0.0) {
  Series s{std::move(label), {}, {}, SeriesStyle::line};
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const double h = std::isfinite(heights[i]) ? heights[i] : base;
    for (auto [x, y] : {std::pair{centres[i] - half_width, base},
                        {centres[i] - half_width, h},
                        {centres[i] + half_width, h},
                        {centres[i] + half_width, base}}) {
      s.x.push_back(x);
      s.y.push_back(y);
    }
  }
  return s;
}

// Adds empty series until the next one gets colour `colour` (the index of the bars it belongs to).
void pad_to_colour(Figure& fig, std::size_t colour) {
  while (fig.series().size() % kColours != colour % kColours) fig.add(Series{"", {}, {}, SeriesStyle::line});
}

// Groups of bars (one per estimate kind) over named items, each bar with its interval as a whisker.
Figure grouped_bars(const std::vector<std::string>& items, const std::vector<std::string>& groups,
                    const std::vector<std::vector<doe::Estimate>>& values, const std::string& title,
                    const std::string& ylabel) {
  Figure fig;
  const double n_groups = static_cast<double>(groups.size());
  const double width = 0.8 / n_groups;
  double lo = 0.0, hi = 1.0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<double> x, h;
    for (std::size_t i = 0; i < items.size(); ++i) {
      x.push_back(static_cast<double>(i + 1) - 0.4 + width * (static_cast<double>(g) + 0.5));
      h.push_back(values[g][i].value);
      lo = std::min(lo, values[g][i].low);
      hi = std::max(hi, values[g][i].high);
    }
    fig.add(bar_outline(groups[g], x, h, 0.42 * width));
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      const double x = static_cast<double>(i + 1) - 0.4 + width * (static_cast<double>(g) + 0.5);
      const auto& e = values[g][i];
      if (!std::isfinite(e.low) || !std::isfinite(e.high) || e.low == e.high) continue;
      pad_to_colour(fig, g);
      const double cap = 0.15 * width;
      fig.add(Series{"",
                     {x, x, x - cap, x + cap, x, x, x - cap, x + cap},
                     {e.low, e.high, e.high, e.high, e.high, e.low, e.low, e.low},
                     SeriesStyle::line});
    }
  }
  const double span = hi - lo;
  for (std::size_t i = 0; i < items.size(); ++i)
    fig.add_label(static_cast<double>(i + 1) - 0.45, lo - 0.06 * span, items[i]);
  fig.add_hline(0.0);
  fig.xlim(0.4, static_cast<double>(items.size()) + 0.6).ylim(lo - 0.1 * span, hi + 0.15 * span);
  fig.title(title).ylabel(ylabel).xlabel("");
  return fig;
}

}  // namespace

Figure sobol_chart(const doe::SobolIndices& s, const std::string& response) {
  return grouped_bars(
      s.factors, {"first order S_i", "total S_Ti"}, {s.first, s.total},
      fmt::format("Sobol' indices of {} (N = {}, {:.0f}% intervals)", response, s.n_used, 100 * s.confidence), "index");
}

Figure sobol_pairs_chart(const doe::SobolIndices& s, const std::string& response) {
  if (s.second.empty()) return Figure{};
  std::vector<std::string> pairs;
  std::vector<doe::Estimate> values;
  for (const auto& p : s.second) {
    pairs.push_back(s.factors[p.i] + ":" + s.factors[p.j]);
    values.push_back(p.index);
  }
  return grouped_bars(
      pairs, {"second order S_ij"}, {values},
      fmt::format("Second-order Sobol' indices of {} ({:.0f}% intervals)", response, 100 * s.confidence), "index");
}

Figure morris_chart(const doe::MorrisResult& r, const std::string& response) {
  Figure fig;
  std::vector<double> mu_star, sigma;
  double top = 0.0;
  for (const auto& e : r.effects) {
    mu_star.push_back(e.mu_star.value);
    sigma.push_back(e.sigma);
    top = std::max({top, e.mu_star.high, e.sigma});
  }
  fig.add_points("factors", mu_star, sigma);
  for (std::size_t i = 0; i < r.effects.size(); ++i) {
    const auto& e = r.effects[i].mu_star;
    if (e.low != e.high) {
      pad_to_colour(fig, 0);
      fig.add(Series{"", {e.low, e.high}, {sigma[i], sigma[i]}, SeriesStyle::line});
    }
    fig.add_label(mu_star[i], sigma[i], r.factors[i]);
  }
  const double end = top > 0 ? 1.1 * top : 1.0;
  pad_to_colour(fig, 1);
  fig.add(Series{"sigma = mu*", {0.0, end}, {0.0, end}, SeriesStyle::dashed});
  fig.xlim(0.0, end).ylim(0.0, end);
  fig.title(fmt::format("Morris screening of {} ({} {}, {} runs)", response, r.repetitions,
                        r.scheme == doe::MorrisScheme::trajectory ? "trajectories" : "radial blocks", r.n_runs))
      .xlabel("mu* (mean |elementary effect|, per factor range)")
      .ylabel("sigma (sd of the elementary effects)");
  return fig;
}

Figure histogram_chart(const std::vector<double>& values, const std::string& response,
                       const std::vector<doe::Limit>& limits) {
  std::vector<double> v;
  for (double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  Figure fig;
  if (v.empty()) return fig;
  const auto [lo_it, hi_it] = std::minmax_element(v.begin(), v.end());
  const double lo = *lo_it, hi = *hi_it > *lo_it ? *hi_it : *lo_it + 1.0;
  const auto bins = std::clamp<std::size_t>(static_cast<std::size_t>(std::sqrt(static_cast<double>(v.size()))), 5, 40);
  const double width = (hi - lo) / static_cast<double>(bins);
  std::vector<double> count(bins, 0.0), centre(bins);
  for (double x : v) count[std::min(bins - 1, static_cast<std::size_t>((x - lo) / width))] += 1.0;
  for (std::size_t b = 0; b < bins; ++b) {
    centre[b] = lo + (static_cast<double>(b) + 0.5) * width;
    count[b] /= static_cast<double>(v.size()) * width;  // density
  }
  fig.add(bar_outline(fmt::format("{} samples", v.size()), centre, count, 0.5 * width));
  for (const auto& l : limits) {
    if (l.response == response) fig.add_vline(l.value, "limit " + core::format_number(l.value));
  }
  fig.title(fmt::format("Distribution of {}", response)).xlabel(response).ylabel("probability density");
  return fig;
}

Figure ecdf_chart(const std::vector<double>& values, const std::string& response,
                  const std::vector<doe::Limit>& limits) {
  const auto [x, p] = doe::empirical_cdf(values);
  Figure fig;
  if (x.empty()) return fig;
  Series s{"empirical CDF", {}, {}, SeriesStyle::line};
  double previous = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.x.push_back(x[i]);
    s.y.push_back(previous);
    s.x.push_back(x[i]);
    s.y.push_back(p[i]);
    previous = p[i];
  }
  fig.add(std::move(s));
  for (const auto& l : limits) {
    if (l.response == response) fig.add_vline(l.value, "limit " + core::format_number(l.value));
  }
  fig.ylim(0.0, 1.05)
      .title(fmt::format("Empirical CDF of {} ({} samples)", response, x.size()))
      .xlabel(response)
      .ylabel("P(Y <= y)");
  return fig;
}

std::vector<std::filesystem::path> write_sensitivity_charts(const doe::SensitivityResult& result,
                                                            const std::vector<doe::Limit>& limits,
                                                            const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> written;
  auto save = [&](const Figure& fig, const std::string& stem) {
    fig.save_png_svg(folder / stem);
    written.push_back(folder / (stem + ".png"));
  };
  if (result.sobol) {
    save(sobol_chart(*result.sobol, result.response), "sobol");
    if (!result.sobol->second.empty()) save(sobol_pairs_chart(*result.sobol, result.response), "sobol_pairs");
  }
  if (result.morris) save(morris_chart(*result.morris, result.response), "morris");
  if (result.uncertainty) {
    save(histogram_chart(result.values, result.response, limits), "histogram");
    save(ecdf_chart(result.values, result.response, limits), "ecdf");
  }
  return written;
}

}  // namespace bfsi::report
