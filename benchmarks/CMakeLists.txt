# Micro benchmarks (Google Benchmark): one executable per part, run as build/release/benchmarks/bench_*.
file(GLOB bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE bfsi_options bfsi_cli benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE BFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} bfsi_gmsh_module)  # opened at run time by the mesh generators
endforeach()
