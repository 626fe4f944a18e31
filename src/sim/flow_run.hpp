// A finite-volume flow run (steady or unsteady) of a case's [mesh] and [fluid.fv] sections into a run
// folder, continued from a checkpoint on request.
#pragma once

#include <filesystem>

#include "io/run_folder.hpp"
#include "io/schema.hpp"
#include "mesh/mesh.hpp"

namespace bfsi::sim {

struct FlowRunOptions {
  /// A run folder holding checkpoint.bin to continue from; empty for a new run.
  std::filesystem::path restart;
};

/// Checks everything a flow run of `config` on `mesh` needs before a run folder is made: the [fluid.fv]
/// settings, a condition for every patch, the probes. Throws core::InputError.
void check_flow_case(const io::Case& config, const mesh::Mesh& mesh);

/// Runs the flow computation on `mesh` (built from the case's [mesh]) into `folder`: history.csv (appended to when
/// continuing), wall.csv, summary.json (status completed / interrupted / diverged), fields/ (VTU, PVD) and
/// checkpoint.bin (every fluid.fv.output.checkpoint_interval steps and at the end). On SIGINT or SIGTERM it finishes
/// the current iteration, writes everything and returns 128 + the signal; a diverging run writes its
/// summary and throws. Returns 0 when the run completed.
int run_flow(const io::Case& config, const mesh::Mesh& mesh, const io::RunFolder& folder,
             const FlowRunOptions& options);

}  // namespace bfsi::sim
