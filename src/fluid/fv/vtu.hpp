// VTU (VTK XML unstructured grid) and PVD files for ParaView, written as ASCII.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.hpp"

namespace bfsi::fluid::fv {

/// One cell field: n_components values per cell, cell after cell.
struct CellField {
  std::string name;
  int n_components = 1;
  std::vector<double> values;
};

/// Writes the mesh and its cell fields as a .vtu file (atomically). Throws core::RuntimeError.
void write_vtu(const std::filesystem::path& file, const mesh::Mesh& mesh, const std::vector<CellField>& fields);

/// Writes a .pvd collection of (time, .vtu file relative to the .pvd) entries.
void write_pvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& entries);

}  // namespace bfsi::fluid::fv
