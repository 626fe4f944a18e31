// DOE charts: Pareto of effects with its significance line, half-normal, main effects, interactions, residuals,
// contributions.
#include "report/doe_charts.hpp"

#include <boost/math/distributions/normal.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace bfsi::report {
namespace {

struct Bar {
  std::string label;
  double value;
};

std::vector<Bar> standardized_effects(const doe::Analysis& a) {
  std::vector<Bar> bars;
  if (!a.effects.empty()) {
    for (const auto& e : a.effects) bars.push_back({e.term, std::abs(e.standardized)});
  } else {
    for (const auto& c : a.fit.coefficients) {
      if (c.term != "1") bars.push_back({c.term, std::abs(c.t)});
    }
  }
  bars.erase(std::remove_if(bars.begin(), bars.end(), [](const Bar& b) { return !std::isfinite(b.value); }),
             bars.end());
  std::stable_sort(bars.begin(), bars.end(), [](const Bar& x, const Bar& y) { return x.value > y.value; });
  return bars;
}

// Interpolation between plotted levels: coded value of a natural level of a factor.
double coded_level(const doe::Analysis& a, const std::string& factor, double natural) {
  for (const auto& f : a.data.factors) {
    if (f.name == factor) return f.to_coded(natural);
  }
  return natural;
}

// Axis limits with room at the top for the legend, which sits inside the top-right corner.
void leave_room_for_legend(Figure& fig, double extra_x_right = 0.05,
                           double include_x = std::numeric_limits<double>::quiet_NaN()) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& s : fig.series()) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  }
  if (!std::isfinite(xmin) || !std::isfinite(ymin)) return;
  if (std::isfinite(include_x)) xmax = std::max(xmax, include_x);
  const double dx = xmax > xmin ? xmax - xmin : 1.0, dy = ymax > ymin ? ymax - ymin : 1.0;
  fig.xlim(xmin - 0.05 * dx, xmax + extra_x_right * dx);
  fig.ylim(ymin - 0.06 * dy, ymax + 0.12 * dy + 0.09 * dy * static_cast<double>(fig.series().size()));
}

std::string safe(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return out;
}

}  // namespace

BarChart pareto_chart(const doe::Analysis& a) {
  BarChart chart;
  const auto bars = standardized_effects(a);
  for (const auto& b : bars) chart.add_bar(b.label, b.value);
  const double alpha = a.options.alpha;
  double line = std::numeric_limits<double>::quiet_NaN();
  std::string basis;
  if (a.lenth) {
    line = a.lenth->t;
    basis = fmt::format("Lenth's PSE = {:.4g}", a.lenth->pse);
  } else if (a.fit.df_residual > 0) {
    line = doe::t_quantile(1.0 - alpha, a.fit.df_residual);
    basis = fmt::format("{} residual df", a.fit.df_residual);
  }
  if (std::isfinite(line)) chart.add_reference(line, fmt::format("{:.3g}", line));
  chart.title(fmt::format("Pareto chart of standardized effects: {} (alpha = {:g})", a.options.response, alpha))
      .xlabel(a.lenth ? "|effect| / PSE (" + basis + ")" : "|t| (" + basis + ")");
  chart.size(900, std::max(400, 120 + 36 * static_cast<int>(bars.size())));
  return chart;
}

Figure half_normal_plot(const doe::Analysis& a) {
  Figure fig;
  std::vector<std::pair<double, std::string>> effects;
  for (const auto& e : a.effects) effects.emplace_back(std::abs(e.effect), e.term);
  std::sort(effects.begin(), effects.end());
  const boost::math::normal normal;
  std::vector<double> x, y;
  const auto m = static_cast<double>(effects.size());
  for (std::size_t i = 0; i < effects.size(); ++i) {
    x.push_back(effects[i].first);
    y.push_back(boost::math::quantile(normal, 0.5 + 0.5 * (static_cast<double>(i) + 0.5) / m));
  }
  fig.add_points("effects", x, y);
  for (std::size_t i = 0; i < effects.size(); ++i) fig.add_label(x[i], y[i], effects[i].second);
  if (a.lenth) {
    // Labels low on the plot: the legend takes the top-right corner.
    const double z_label = y.empty() ? 0.1 : 0.25 * y.front() + 0.02;
    fig.add_vline(a.lenth->me);
    fig.add_label(a.lenth->me, z_label, fmt::format("ME {:.3g}", a.lenth->me));
    fig.add_vline(a.lenth->sme);
    fig.add_label(a.lenth->sme, z_label, fmt::format("SME {:.3g}", a.lenth->sme));
    // Effects that are noise lie on the line |effect| = PSE * z.
    const double zmax = y.empty() ? 2.0 : y.back();
    fig.add({"noise (slope PSE)", {0.0, a.lenth->pse * zmax}, {0.0, zmax}, SeriesStyle::dashed});
  } else if (a.fit.df_residual > 0 && std::isfinite(a.fit.s)) {
    const double critical = 2.0 * doe::t_quantile(1.0 - a.options.alpha, a.fit.df_residual) * a.fit.s /
                            std::sqrt(static_cast<double>(a.fit.n_obs));
    fig.add_vline(critical);
    fig.add_label(critical, y.empty() ? 0.1 : 0.25 * y.front() + 0.02, fmt::format("critical effect {:.3g}", critical));
  }
  double x_right = x.empty() ? 1.0 : x.back();
  if (a.lenth) x_right = std::max(x_right, a.lenth->sme);
  leave_room_for_legend(fig, 0.2, x_right);
  fig.title(fmt::format("Half-normal plot of effects: {}", a.options.response))
      .xlabel("|effect|")
      .ylabel("half-normal score");
  return fig;
}

Figure main_effects_plot(const doe::Analysis& a) {
  Figure fig;
  for (const auto& m : a.main_effects) {
    std::vector<double> x;
    for (double level : m.levels) x.push_back(coded_level(a, m.factor, level));
    fig.add({m.factor, x, m.means, SeriesStyle::line_points});
  }
  fig.add_hline(a.fit.mean, "mean");
  leave_room_for_legend(fig);
  fig.title(fmt::format("Main effects: mean of {} per level", a.options.response))
      .xlabel("factor level (coded)")
      .ylabel("mean " + a.options.response);
  return fig;
}

Figure interaction_plot(const doe::InteractionMeans& im, const std::string& response) {
  Figure fig;
  for (Eigen::Index b = 0; b < im.means.cols(); ++b) {
    std::vector<double> x, y;
    for (Eigen::Index r = 0; r < im.means.rows(); ++r) {
      if (!std::isfinite(im.means(r, b))) continue;
      x.push_back(im.levels_a[static_cast<std::size_t>(r)]);
      y.push_back(im.means(r, b));
    }
    fig.add({fmt::format("{} = {:.4g}", im.factor_b, im.levels_b[static_cast<std::size_t>(b)]), x, y,
             SeriesStyle::line_points});
  }
  leave_room_for_legend(fig);
  fig.title(fmt::format("Interaction {} x {}: mean of {}", im.factor_a, im.factor_b, response))
      .xlabel(im.factor_a)
      .ylabel("mean " + response);
  return fig;
}

Figure residual_normal_plot(const doe::Analysis& a) {
  Figure fig;
  std::vector<double> r(a.fit.residuals.data(), a.fit.residuals.data() + a.fit.residuals.size());
  std::sort(r.begin(), r.end());
  const boost::math::normal normal;
  std::vector<double> z;
  const auto n = static_cast<double>(r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    z.push_back(boost::math::quantile(normal, (static_cast<double>(i) + 1 - 0.375) / (n + 0.25)));
  fig.add_points("residuals", r, z);
  if (std::isfinite(a.fit.s) && a.fit.s > 0 && !z.empty()) {
    fig.add({"normal, sd = s", {z.front() * a.fit.s, z.back() * a.fit.s}, {z.front(), z.back()}, SeriesStyle::dashed});
  }
  leave_room_for_legend(fig);
  fig.title(fmt::format("Normal probability plot of residuals: {}", a.options.response))
      .xlabel("residual")
      .ylabel("normal score (Blom)");
  return fig;
}

Figure residual_fitted_plot(const doe::Analysis& a) {
  Figure fig;
  std::vector<double> x(a.fit.fitted.data(), a.fit.fitted.data() + a.fit.fitted.size());
  std::vector<double> y(a.fit.residuals.data(), a.fit.residuals.data() + a.fit.residuals.size());
  fig.add_points("residuals", x, y);
  fig.add_hline(0.0);
  leave_room_for_legend(fig);
  fig.title(fmt::format("Residuals versus fitted values: {}", a.options.response))
      .xlabel("fitted value")
      .ylabel("residual");
  return fig;
}

BarChart contribution_chart(const doe::Analysis& a) {
  BarChart chart;
  std::vector<doe::Contribution> items = a.contributions;
  std::stable_sort(items.begin(), items.end(), [](const auto& x, const auto& y) { return x.percent > y.percent; });
  for (const auto& c : items) chart.add_bar(c.source, c.percent);
  chart.title(fmt::format("Percent contribution to the total sum of squares: {}", a.options.response))
      .xlabel("contribution (%)");
  chart.size(900, std::max(400, 120 + 36 * static_cast<int>(items.size())));
  return chart;
}

Figure sn_main_effects_plot(const doe::Analysis& a) {
  Figure fig;
  if (!a.taguchi) return fig;
  for (const auto& t : a.taguchi->tables) {
    std::vector<double> x;
    for (double level : t.levels) x.push_back(coded_level(a, t.factor, level));
    fig.add({t.factor, x, t.mean_sn, SeriesStyle::line_points});
  }
  fig.add_hline(a.taguchi->grand_sn, "mean S/N");
  leave_room_for_legend(fig);
  fig.title(fmt::format("Main effects on S/N ({}): {}", doe::to_string(a.taguchi->kind), a.options.response))
      .xlabel("factor level (coded)")
      .ylabel("mean S/N (dB)");
  return fig;
}

std::vector<std::filesystem::path> write_doe_charts(const doe::Analysis& a, const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> written;
  auto save = [&](const auto& chart, const std::string& stem) {
    const auto path = folder / stem;
    chart.save_png_svg(path);
    written.push_back(path);
  };
  if (!standardized_effects(a).empty()) save(pareto_chart(a), "pareto");
  if (a.effects.size() >= 2) save(half_normal_plot(a), "half_normal");
  if (!a.main_effects.empty()) save(main_effects_plot(a), "main_effects");
  for (const auto& im : a.interactions)
    save(interaction_plot(im, a.options.response), "interaction_" + safe(im.factor_a) + "_" + safe(im.factor_b));
  if (a.fit.df_residual > 0) {
    save(residual_normal_plot(a), "residuals_normal");
    save(residual_fitted_plot(a), "residuals_fitted");
  }
  if (!a.contributions.empty()) save(contribution_chart(a), "contributions");
  if (a.taguchi) save(sn_main_effects_plot(a), "sn_main_effects");
  return written;
}

}  // namespace bfsi::report
