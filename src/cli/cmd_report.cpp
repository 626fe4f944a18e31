// bfsi report DIR: renders the report and plots of a run, flow run, study or campaign folder again from
// the files the run stored (no simulation), with the same functions the commands that wrote it use.
#include <fmt/format.h>

#include <filesystem>

#include "cli/campaign.hpp"
#include "cli/commands.hpp"
#include "cli/study.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/files.hpp"
#include "report/run_report.hpp"

namespace bfsi::cli {
namespace {

namespace fs = std::filesystem;

/// The kind of an output folder, told by the files its command writes first.
enum class FolderKind { run, flow, study, campaign };

/// Throws core::InputError naming `file` unless `folder` holds it.
void require(const fs::path& folder, const std::string& file, const std::string& kind) {
  std::error_code ec;
  if (!fs::is_regular_file(folder / file, ec)) {
    throw core::InputError(
        fmt::format("{}: this {} folder has no {}: it cannot be reported", (folder / file).string(), kind, file));
  }
}

FolderKind folder_kind(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw core::InputError(fmt::format("{}: no such folder", folder.string()));
  const auto has = [&](const char* file) { return fs::exists(folder / file, ec); };
  if (has("campaign.resolved.toml")) {
    require(folder, "results.csv", "campaign");
    return FolderKind::campaign;
  }
  if (has("study.resolved.toml")) {
    require(folder, "results.csv", "study");
    return FolderKind::study;
  }
  if (has("case.resolved.toml") || has("summary.json")) {
    require(folder, "case.resolved.toml", "run");
    require(folder, "summary.json", "run");
    // `bfsi run` names its scenario in the summary; `bfsi flow` does not.
    return io::read_json(folder / "summary.json").contains("scenario") ? FolderKind::run : FolderKind::flow;
  }
  throw core::InputError(
      fmt::format("{}: not a run, study or campaign folder of bfsi (it has none of case.resolved.toml, "
                  "study.resolved.toml, campaign.resolved.toml)",
                  folder.string()));
}

int render_report(fs::path folder) {
  // The reports name their folder: out/run/ is out/run.
  if (folder.filename().empty()) folder = folder.parent_path();
  fs::path report;
  switch (folder_kind(folder)) {
    case FolderKind::run:
      report = report::write_run_report(folder);
      break;
    case FolderKind::flow:
      report = report::write_flow_report(folder);
      break;
    case FolderKind::study:
      report = write_study_report(folder);
      break;
    case FolderKind::campaign:
      report = write_campaign_report(folder);
      break;
  }
  core::logger("report")->info("{}", report.string());
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, Globals&, Action& action) {
  auto* command = app.add_subcommand(
      "report", "Render the report and plots of a run, flow run, study or campaign folder again (no simulation)");
  auto folder = std::make_shared<std::string>();
  command->add_option("DIR", *folder, "The folder a bfsi run, flow, study or doe run wrote")->required();
  command->callback([&action, folder] { action = [folder] { return render_report(*folder); }; });
}

}  // namespace bfsi::cli
