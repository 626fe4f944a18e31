// The sensitivity and uncertainty part of a DOE campaign: its case-file keys, the design options they set, and
// the indices, statistics and charts of the sensitivity, morris and monte_carlo designs in the campaign report.
#include "cli/campaign_sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.hpp"
#include "core/log.hpp"
#include "doe/distribution.hpp"
#include "doe/sensitivity_analysis.hpp"
#include "doe/sensitivity_design.hpp"
#include "doe/text_table.hpp"
#include "report/sensitivity_charts.hpp"

namespace bfsi::cli {

void add_sensitivity_keys(io::Schema& campaign, io::Schema& factor_table) {
  campaign.add_bool("campaign.second_order", false)
      .doc("sensitivity design: also the BA_i blocks, for S_ij (N (2k + 2) runs)");
  campaign.add_integer("campaign.levels", 4).range(2, 100).doc("morris design: levels p of the trajectory grid (even)");
  campaign.add_integer("campaign.bootstrap", 1000)
      .range(0, 100000)
      .doc("Bootstrap resamples of the Sobol' and Morris intervals");
  campaign.add_real("campaign.confidence", 0.95).range(0.5, 0.9999).doc("Level of the confidence intervals");
  campaign.add_strings("campaign.limits", {})
      .doc("Limits whose exceedance probability is reported, \"RESPONSE>VALUE\" or \"RESPONSE<VALUE\"");
  doe::add_distribution_keys(factor_table);
}

void set_sensitivity_spec(const io::Case& campaign, doe::DesignSpec& spec) {
  spec.second_order = campaign.boolean("campaign.second_order");
  spec.levels = static_cast<int>(campaign.integer("campaign.levels"));
  const auto& tables = campaign.tables("campaign.factor");
  bool any = false;
  std::vector<doe::Distribution> distributions;
  for (std::size_t j = 0; j < tables.size() && j < spec.factors.size(); ++j) {
    distributions.push_back(doe::distribution_from_table(tables[j], spec.factors[j]));
    any = any || !tables[j].string("distribution").empty();
  }
  const doe::DesignType type = doe::design_types().parse(campaign, "campaign.design");
  if (any && (type == doe::DesignType::morris || type == doe::DesignType::morris_radial)) {
    throw core::InputError(campaign.describe("campaign.design",
                                             "a morris design screens over the factor ranges: "
                                             "remove the factors' distributions"));
  }
  if (any && !doe::is_sensitivity_design(type)) {
    throw core::InputError(campaign.describe(
        "campaign.design", "factor distributions need a sensitivity, monte_carlo or quasi_monte_carlo design"));
  }
  spec.distributions = std::move(distributions);
  for (const auto& limit : campaign.strings("campaign.limits")) {
    try {
      const auto parsed = doe::parse_limit(limit);
      const auto& responses = campaign.strings("campaign.responses");
      if (std::find(responses.begin(), responses.end(), parsed.response) == responses.end())
        throw core::InputError(fmt::format("'{}' is not one of campaign.responses", parsed.response));
    } catch (const core::InputError& e) {
      throw core::InputError(campaign.describe("campaign.limits", e.what()));
    }
  }
}

std::string sensitivity_section(const io::Case& campaign, const doe::Design& design, const io::CsvTable& design_table,
                                const std::filesystem::path& root, nlohmann::json& summary) {
  // The sensitivity designs are labelled with their type's spelling.
  const auto* entry = doe::design_types().find(design.type);
  if (entry == nullptr || !doe::is_sensitivity_design(entry->value)) return "";
  const doe::DesignType type = entry->value;
  const doe::SensitivityMethod method = type == doe::DesignType::sensitivity ? doe::SensitivityMethod::sobol
                                        : type == doe::DesignType::morris || type == doe::DesignType::morris_radial
                                            ? doe::SensitivityMethod::morris
                                            : doe::SensitivityMethod::uncertainty;
  std::vector<doe::Limit> limits;
  for (const auto& l : campaign.strings("campaign.limits")) limits.push_back(doe::parse_limit(l));
  doe::SobolOptions options;
  options.bootstrap = static_cast<std::size_t>(campaign.integer("campaign.bootstrap"));
  options.confidence = campaign.real("campaign.confidence");
  options.seed = static_cast<std::uint64_t>(campaign.integer("campaign.seed"));
  std::vector<std::string> names;
  for (const auto& f : design.factors) names.push_back(f.name);

  std::string page = fmt::format("## Sensitivity and uncertainty ({} design)\n\n", design.type);
  for (const auto& note : design.notes) page += fmt::format("- {}\n", note);
  page += "\n";
  for (const auto& response : campaign.strings("campaign.responses")) {
    doe::SensitivityResult result;
    try {
      result = doe::analyze_sensitivity(design.coded, doe::response_column(design_table, response), names, response,
                                        method, options, limits);
    } catch (const core::InputError& e) {
      core::logger("campaign")->warn("no sensitivity of {}: {}", response, e.what());
      page += fmt::format("### {}\n\nNo sensitivity: {}\n\n", response, e.what());
      continue;
    }
    const auto folder = root / "sensitivity" / response;
    const std::string text = doe::to_text(result);
    io::write_atomic(folder / "sensitivity.txt", text);
    io::write_json(folder / "sensitivity.json", doe::to_json(result));
    summary["sensitivity"][response] = doe::to_json(result);
    page += fmt::format("### {}\n\n```\n{}```\n\n", response, text);
    for (const auto& chart : report::write_sensitivity_charts(result, limits, folder))
      page += fmt::format("![{}]({})\n\n", chart.stem().string(), std::filesystem::relative(chart, root).string());
  }
  return page;
}

}  // namespace bfsi::cli
