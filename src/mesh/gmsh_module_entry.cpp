// The one exported symbol of libbfsi_gmsh.so: the table of its entry points (mesh/gmsh_module.hpp).
#include "mesh/gmsh_internal.hpp"
#include "mesh/gmsh_module.hpp"

extern "C" __attribute__((visibility("default"))) const bfsi::mesh::GmshModule* bfsi_gmsh_module() {
  namespace backend = bfsi::mesh::gmsh_backend;
  static const bfsi::mesh::GmshModule table{
      .abi_version = bfsi::mesh::k_gmsh_module_abi,
      .table_size = sizeof(bfsi::mesh::GmshModule),
      .mesh_data_size = sizeof(bfsi::mesh::MeshData),
      .read_msh = &backend::read_msh,
      .generate_box = &backend::generate_box,
      .generate_channel_cylinder = &backend::generate_channel_cylinder,
      .generate_naca0012 = &backend::generate_naca0012,
      .write_msh_extruded = &backend::write_msh_extruded,
      .generate_square_flap = &backend::generate_square_flap,
      .generate_turek_hron = &backend::generate_turek_hron,
      .generate_capsule_strip = &backend::generate_capsule_strip,
      .remesh = &backend::remesh,
  };
  return &table;
}
