// bfsi flow CASE [--restart DIR]: a finite-volume flow run (steady or unsteady) from a case's [mesh] and
// [fluid.fv] sections; the run loop lives in sim/flow_run, the report (report.md, plots/) in report/.
#include <memory>

#include "cli/commands.hpp"
#include "cli/file_kind.hpp"
#include "cli/schemas.hpp"
#include "core/interrupt.hpp"
#include "io/run_folder.hpp"
#include "mesh/mesh_case.hpp"
#include "report/run_report.hpp"
#include "sim/flow_run.hpp"

namespace bfsi::cli {

void add_flow_command(CLI::App& app, Globals& globals, Action& action) {
  auto* command = app.add_subcommand("flow", "Run the finite-volume flow solver on a case ([mesh], [fluid.fv])");
  auto file = std::make_shared<std::string>();
  auto restart = std::make_shared<std::string>();
  command->add_option("CASE", *file, "Case file (TOML)")->required();
  command->add_option("--set", globals.overrides, "Override a key: --set fluid.fv.freestream.alpha=2 (repeatable)");
  command->add_option("--out", globals.out, "Run folder (default out/<case file name>; with --restart: DIR)");
  command->add_flag("--force", globals.force, "Replace the results of an earlier run in the run folder");
  command->add_option("--restart", *restart,
                      "Continue the run in DIR from its checkpoint.bin (raise fluid.fv.time.steps to go further)");
  command->callback([&globals, &action, file, restart] {
    action = [&globals, file, restart] {
      require_flow_case(*file, globals.overrides);
      const io::Case config = load_any_case(*file, globals.overrides);
      sim::FlowRunOptions options;
      options.restart = *restart;
      const bool in_place = !restart->empty() && globals.out.empty();
      const std::filesystem::path root =
          in_place ? std::filesystem::path(*restart) : io::default_run_folder(*file, globals.out);
      // Everything is checked, and the mesh made, before the run folder is touched.
      const io::ExistingRun policy = in_place        ? io::ExistingRun::resume
                                     : globals.force ? io::ExistingRun::replace
                                                     : io::ExistingRun::refuse;
      io::check_run_folder(root, policy);
      const mesh::Mesh mesh(mesh::mesh_data_from_case(config));
      sim::check_flow_case(config, mesh);
      const io::RunFolder folder(root, config, policy);
      core::install_interrupt_handlers();
      const int code = sim::run_flow(config, mesh, folder, options);
      report::write_flow_report(folder.root());
      return code;
    };
  });
}

}  // namespace bfsi::cli
