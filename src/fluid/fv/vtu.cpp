// VTU and PVD writers.
#include "fluid/fv/vtu.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/files.hpp"

namespace bfsi::fluid::fv {

namespace {

int vtk_type(mesh::CellType type) {
  switch (type) {
    case mesh::CellType::triangle:
      return 5;
    case mesh::CellType::quadrilateral:
      return 9;
    case mesh::CellType::tetrahedron:
      return 10;
    case mesh::CellType::hexahedron:
      return 12;
    case mesh::CellType::prism:
      return 13;
    case mesh::CellType::pyramid:
      return 14;
  }
  return 0;
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const mesh::Mesh& mesh, const std::vector<CellField>& fields) {
  std::string out;
  out.reserve(static_cast<std::size_t>(mesh.n_cells()) * 200);
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "<UnstructuredGrid>\n";
  out += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", mesh.n_nodes(), mesh.n_cells());
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vector3& x : mesh.nodes()) out += fmt::format("{:.12g} {:.12g} {:.12g}\n", x.x(), x.y(), x.z());
  out += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) out += fmt::format("{}\n", fmt::join(mesh.cell_nodes(c), " "));
  out += "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) {
    offset += mesh.cell_nodes(c).size();
    out += fmt::format("{}\n", offset);
  }
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) out += fmt::format("{}\n", vtk_type(mesh.cell_type(c)));
  out += "</DataArray>\n</Cells>\n<CellData>\n";
  for (const CellField& field : fields) {
    BFSI_REQUIRE(field.values.size() == static_cast<std::size_t>(mesh.n_cells() * field.n_components),
                 core::LogicError(fmt::format("field {} has {} values for {} cells", field.name, field.values.size(),
                                              mesh.n_cells())));
    out += fmt::format("<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
                       field.name, field.n_components);
    for (std::size_t i = 0; i < field.values.size(); ++i) {
      out += fmt::format("{:.10g}", field.values[i]);
      out += (i + 1) % static_cast<std::size_t>(field.n_components) == 0 ? '\n' : ' ';
    }
    out += "</DataArray>\n";
  }
  out += "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  io::write_atomic(file, out);
}

void write_pvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& entries) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [time, name] : entries) {
    out += fmt::format("<DataSet timestep=\"{:.12g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", time, name);
  }
  out += "</Collection>\n</VTKFile>\n";
  io::write_atomic(file, out);
}

}  // namespace bfsi::fluid::fv
