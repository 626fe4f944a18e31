// bfsi mesh CASE: builds the mesh of a case ([mesh]) and reports its size and quality; optionally
// writes it as .msh (for gmshToFoam) and as a VTU file with the cell volumes for ParaView.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/file_kind.hpp"
#include "cli/schemas.hpp"
#include "core/log.hpp"
#include "fluid/fv/vtu.hpp"
#include "io/files.hpp"
#include "mesh/gmsh_io.hpp"
#include "mesh/mesh_case.hpp"
#include "mesh/quality.hpp"

namespace bfsi::cli {

void add_mesh_command(CLI::App& app, Globals& globals, Action& action) {
  auto* command = app.add_subcommand("mesh", "Build the mesh of a case and report its size and quality");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  auto vtu = std::make_shared<std::string>();
  command->add_option("CASE", *file, "Case file (TOML) with a [mesh] section")->required();
  command->add_option("--set", globals.overrides, "Override a key: --set mesh.naca0012.refinement=1 (repeatable)");
  command->add_option("--json", *json, "Also write the report as JSON here");
  command->add_option("--vtu", *vtu, "Also write the mesh (cell volumes) as VTU here");
  command->callback([&globals, &action, file, json, vtu] {
    action = [&globals, file, json, vtu] {
      require_case_sections(*file, globals.overrides, {"mesh"}, "bfsi mesh");
      const io::Case config = load_any_case(*file, globals.overrides);
      const mesh::Mesh m(mesh::mesh_data_from_case(config));
      const mesh::QualityReport report = mesh::assess_quality(m);
      std::fputs(report.to_text().c_str(), stdout);
      if (!json->empty()) io::write_json(*json, report.to_json());
      if (!vtu->empty()) {
        fluid::fv::CellField volume{"volume", 1, {}};
        for (mesh::Index c = 0; c < m.n_cells(); ++c) volume.values.push_back(m.cell_volume(c));
        fluid::fv::write_vtu(*vtu, m, {volume});
      }
      return 0;
    };
  });
}

}  // namespace bfsi::cli
