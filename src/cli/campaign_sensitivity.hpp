// The sensitivity and uncertainty part of a DOE campaign: its case-file keys, the design options they set, and
// the indices, statistics and charts of the sensitivity, morris and monte_carlo designs in the campaign report.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "doe/design.hpp"
#include "doe/design_builder.hpp"
#include "io/files.hpp"
#include "io/schema.hpp"

namespace bfsi::cli {

/// Adds campaign.second_order, campaign.levels, campaign.bootstrap, campaign.confidence, campaign.limits
/// to the campaign schema and distribution, mean, sd to its [[campaign.factor]] table.
void add_sensitivity_keys(io::Schema& campaign, io::Schema& factor_table);

/// Sets the distributions, second order and Morris levels of the design from the campaign file.
void set_sensitivity_spec(const io::Case& campaign, doe::DesignSpec& spec);

/// For a sensitivity, morris, morris_radial, monte_carlo or quasi_monte_carlo design: the indices or
/// statistics of each response of `design_table` (the design runs in design order), written to
/// `root`/sensitivity/<response>/ (sensitivity.txt, sensitivity.json, charts) and into `summary`; returns
/// the Markdown section of the report (empty for other designs).
std::string sensitivity_section(const io::Case& campaign, const doe::Design& design, const io::CsvTable& design_table,
                                const std::filesystem::path& root, nlohmann::json& summary);

}  // namespace bfsi::cli
