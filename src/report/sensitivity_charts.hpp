// Charts of sensitivity and uncertainty studies: Sobol' indices as bars with their intervals, the Morris
// mu*-sigma plane, and the histogram and empirical CDF of a propagated response with its limit.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "doe/morris.hpp"
#include "doe/sensitivity_analysis.hpp"
#include "doe/sobol_indices.hpp"
#include "doe/uncertainty.hpp"
#include "report/plot.hpp"

namespace bfsi::report {

/// First-order and total indices of each factor side by side as bars, each with its bootstrap interval.
Figure sobol_chart(const doe::SobolIndices& indices, const std::string& response);
/// Second-order indices S_ij as bars with their intervals (empty figure without second order).
Figure sobol_pairs_chart(const doe::SobolIndices& indices, const std::string& response);
/// The Morris plane: sigma against mu* for each factor, labelled, mu* with its interval, and the line
/// sigma = mu* above which a factor acts mostly through interactions or non-linearity.
Figure morris_chart(const doe::MorrisResult& result, const std::string& response);
/// Histogram of the finite values (density, sqrt(n) bins up to 40), a dashed line at each limit.
Figure histogram_chart(const std::vector<double>& values, const std::string& response,
                       const std::vector<doe::Limit>& limits);
/// The empirical CDF of the finite values, a dashed line at each limit.
Figure ecdf_chart(const std::vector<double>& values, const std::string& response,
                  const std::vector<doe::Limit>& limits);

/// Writes the charts that apply to `result` into `folder` (PNG and SVG): sobol, sobol_pairs, morris,
/// histogram, ecdf. Returns the PNG paths.
std::vector<std::filesystem::path> write_sensitivity_charts(const doe::SensitivityResult& result,
                                                            const std::vector<doe::Limit>& limits,
                                                            const std::filesystem::path& folder);

}  // namespace bfsi::report
